#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Scaling benchmark (issue 11 item 2): generated missions of growing size, solved with default
options. For every (size, seed): `redplan generate` (mission + witness), `redplan solve --time-limit
T --json --out plan` under /usr/bin/time (peak memory), `redplan verify` of the plan. One row per
run in benchmarks/results/scaling.csv/.json, a markdown table in scaling.md and a plot of the
time to the first verified plan and the gap against the size in scaling.svg (gnuplot).

Cost and gap at 10 s come from the short runs; the long runs (LONG_TIME, few seeds, because the
machine is shared) report their final cost and gap, and their progress lines give the best cost
at 10 s as well.

Usage: benchmarks/scaling.py [BUILD_DIR]   environment: SEEDS=1,2,3 SHORT_TIME=10 LONG_TIME=60
  LONG_SEEDS=1 SIZES="2,4,3,4 3,8,4,8 ..." (default: the six sizes of issue 11) OUT=benchmarks/results/scaling
"""
import csv
import json
import os
import re
import subprocess
import sys
import tempfile

SIZES = [(2, 4, 3, 4), (3, 8, 4, 8), (4, 16, 6, 16), (6, 32, 8, 32), (8, 64, 12, 64), (12, 128, 16, 128)]
PROGRESS = re.compile(r"\[\s*([0-9.]+)s\] plan (\d+): cost (\S+) bound (\S+) gap")


def ints(text):
    return [int(x) for x in text.split(",") if x]


def run(cmd, **kw):
    return subprocess.run(cmd, capture_output=True, text=True, **kw)


def solve_row(redplan, size, seed, limit, work):
    n, p, l, r = size
    tag = f"{n}-{p}-{l}-{r}-s{seed}"
    mission, witness = os.path.join(work, tag + ".xml"), os.path.join(work, tag + ".witness.json")
    plan = os.path.join(work, f"{tag}.t{limit}.plan.json")
    g = run([redplan, "generate", "--mobile", str(n), "--payloads", str(p), "--sites", str(l), "--requirements", str(r),
             "--seed", str(seed), "-o", mission, "--plan", witness])
    if g.returncode != 0:
        raise SystemExit(f"scaling: generate failed for {tag}: {g.stderr}")
    with open(witness) as f:
        wcost = json.load(f)["cost"]
    t = run(["/usr/bin/time", "-f", "MAXRSS %M", redplan, "solve", mission, "--time-limit", str(limit), "--seed", "1",
             "--json", "--out", plan])
    out = json.loads(t.stdout) if t.stdout.strip().startswith("{") else {}
    rss = re.search(r"MAXRSS (\d+)", t.stderr)
    progress = [(float(a), float(c), float(b)) for a, _, c, b in PROGRESS.findall(t.stderr)]
    at10 = [c for (a, c, b) in progress if a <= 10.0]
    verified = None
    if out.get("plan"):
        v = run([redplan, "verify", mission, plan])
        verified = v.returncode == 0
    search = out.get("search", {})
    plan_cost = out.get("plan", {}).get("cost", {}) if out.get("plan") else {}
    row = {
        "mobile": n, "payloads": p, "sites": l, "requirements": r, "seed": seed, "time_limit": limit,
        "status": out.get("status", f"exit {t.returncode}"),
        "time_to_first": search.get("time_to_first"), "time_to_best": search.get("time_to_best"),
        "verified": verified,
        "cost": plan_cost.get("cost"), "saf": plan_cost.get("saf"), "energy_kwh": plan_cost.get("energy_kwh"),
        "bound": out.get("bound"), "gap": out.get("gap"),
        "cost_at_10s": at10[-1] if at10 else None,
        "witness_cost": wcost["cost"], "witness_saf": wcost["saf"], "witness_energy_kwh": wcost["energy_kwh"],
        "peak_mb": int(rss.group(1)) / 1024.0 if rss else None,
        "nodes": search.get("nodes"), "solutions": search.get("solutions"),
    }
    print(f"scaling: {tag} {limit}s: {row['status']} first {row['time_to_first']} cost {row['cost']} gap {row['gap']} "
          f"witness {row['witness_cost']:.4f} peak {row['peak_mb']} MB", file=sys.stderr)
    return row


def fmt(v, spec):
    return "-" if v is None else format(v, spec)


def markdown(rows, short, long_):
    out = ["# Scaling benchmark: generated TransTerrA missions", "",
           "`benchmarks/scaling.py` (docs/generator.md): `redplan generate --mobile N --payloads P --sites L "
           "--requirements R --seed S`, then `redplan solve --time-limit T --seed 1` with default options (lns), "
           "every plan re-checked with `redplan verify`. Peak memory: /usr/bin/time maximum RSS. "
           f"Short runs {short} s for every seed; long runs {long_} s for few seeds only (shared 2-core machine, "
           "8 engineers). Costs: lower is better (cost = E/E_max - 100 SAT - 10 SAF).", "",
           "| size (N,P,L,R) | seed | limit | status | first plan [s] | verified | cost | SAF | gap | cost at 10 s | "
           "witness cost | witness SAF | beats witness | peak MB |",
           "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        beats = None if r["cost"] is None else r["cost"] <= r["witness_cost"] + 1e-9
        out.append(f"| ({r['mobile']},{r['payloads']},{r['sites']},{r['requirements']}) | {r['seed']} | {r['time_limit']} s | "
                   f"{r['status']} | {fmt(r['time_to_first'], '.3f')} | {'-' if r['verified'] is None else ('yes' if r['verified'] else 'NO')} | "
                   f"{fmt(r['cost'], '.4f')} | {fmt(r['saf'], '.4f')} | {fmt(None if r['gap'] is None else 100 * r['gap'], '.2f')} % | "
                   f"{fmt(r['cost_at_10s'], '.4f')} | {r['witness_cost']:.4f} | {r['witness_saf']:.4f} | "
                   f"{'-' if beats is None else ('yes' if beats else 'no')} | {fmt(r['peak_mb'], '.0f')} |")
    return "\n".join(out) + "\n"


def plot(rows, base):
    dat = base + ".dat"
    with open(dat, "w") as f:
        f.write("# agents first_plan_s gap_percent time_limit\n")
        for r in rows:
            agents = r["mobile"] + r["payloads"]
            first = r["time_to_first"] if r["time_to_first"] is not None else r["time_limit"]
            gap = 100 * r["gap"] if r["gap"] is not None else 100
            f.write(f"{agents} {first} {gap} {r['time_limit']}\n")
    script = f"""set terminal svg size 900,420
set output '{base}.svg'
set multiplot layout 1,2
set logscale x 2
set xlabel 'agents (N + P)'
set logscale y
set ylabel 'time to first verified plan [s]'
plot '{dat}' using 1:($4<=10?$2:1/0) with points pt 7 title 'short runs', '' using 1:($4>10?$2:1/0) with points pt 6 ps 1.5 title 'long runs'
unset logscale y
set ylabel 'gap at the end [%]'
plot '{dat}' using 1:($4<=10?$3:1/0) with points pt 7 title 'short runs', '' using 1:($4>10?$3:1/0) with points pt 6 ps 1.5 title 'long runs'
unset multiplot
"""
    g = subprocess.run(["gnuplot"], input=script, text=True, capture_output=True)
    if g.returncode != 0:
        print("scaling: gnuplot failed: " + g.stderr, file=sys.stderr)


def main():
    build = sys.argv[1] if len(sys.argv) > 1 else "build"
    redplan = os.path.abspath(os.path.join(build, "redplan"))
    if not os.access(redplan, os.X_OK):
        raise SystemExit(f"scaling: {redplan} not built")
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    base = os.environ.get("OUT", os.path.join(root, "benchmarks", "results", "scaling"))
    sizes = [tuple(ints(s)) for s in os.environ["SIZES"].split()] if "SIZES" in os.environ else SIZES
    seeds, long_seeds = ints(os.environ.get("SEEDS", "1,2,3")), ints(os.environ.get("LONG_SEEDS", "1"))
    short, long_ = int(os.environ.get("SHORT_TIME", "10")), int(os.environ.get("LONG_TIME", "60"))
    rows = []
    with tempfile.TemporaryDirectory(prefix="redplan-scaling-") as work:
        for size in sizes:
            for seed in seeds:
                rows.append(solve_row(redplan, size, seed, short, work))
            if long_ > 0:
                for seed in long_seeds:
                    rows.append(solve_row(redplan, size, seed, long_, work))
    with open(base + ".json", "w") as f:
        json.dump(rows, f, indent=1)
    with open(base + ".csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    with open(base + ".md", "w") as f:
        f.write(markdown(rows, short, long_))
    plot(rows, base)


if __name__ == "__main__":
    main()
