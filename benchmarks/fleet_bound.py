#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Fleet-bound benchmark (issue 11 item 4; docs/design/model.md "Cost bounds", fleet bounds).

Paper mission: `redplan solve missions/paper/lunar-transterra.xml --time-limit T --seed 1 --json`
for each T in PAPER_TIMES (default 60,600; psi_m = 0, the default), with model.fleet-bound on:
status, best cost, proved bound, energy of the best plan; side by side the same run with the SAF
weight set to 0 (`--weights 1,-100,0`): then cost = E/E_max - 100 SAT and (bound + 100) * E_max
bounds E alone (SAT = 1 without allow-partial), the energy bound after T, and its plan's energy.
The root energy bound (one node) is given with the fleet bounds on and off.

Generated missions (`redplan generate`, sizes SIZES, seeds SEEDS): root bound with the fleet bounds
on and off (one node of bab), and the cost, bound and gap after GEN_TIME seconds (default 10) with
each. Every final plan is re-checked with `redplan verify`.

Usage: benchmarks/fleet_bound.py [BUILD_DIR]   environment: PAPER_TIMES=60,600 GEN_TIME=10
  SEEDS=1,2,3 SIZES="2,4,3,4 3,8,4,8 4,16,6,16 6,32,8,32" OUT=benchmarks/results/fleet-bound
  REDUCED_TIME=60 (also solve the paper mission without CREX and CoyoteIII, SAF-free, that long)
"""
import concurrent.futures
import csv
import json
import os
import subprocess
import sys
import tempfile

PAPER = "missions/paper/lunar-transterra.xml"
# CSV columns (every row has them; None where they do not apply).
FIELDS = dict.fromkeys(["mission", "seed", "time_limit", "fleet_bound", "status", "cost", "bound", "gap", "saf", "energy_kwh",
                        "energy_bound_kwh", "energy_bound_off_kwh", "root_bound", "root_bound_off", "verified",
                        "energy_run_status", "energy_run_kwh", "energy_run_bound_kwh", "energy_run_verified"])


def run(cmd):
    return subprocess.run(cmd, capture_output=True, text=True)


def solve(redplan, mission, args, plan=None):
    cmd = [redplan, "solve", mission, "--seed", "1", "--json"] + args + (["--out", plan] if plan else [])
    r = run(cmd)
    out = json.loads(r.stdout) if r.stdout.strip().startswith("{") else {}
    verified = None
    if plan and out.get("plan"):
        verified = run([redplan, "verify", mission, plan]).returncode == 0
    return out, verified


def root_bound(redplan, mission, fleet, extra=()):
    out, _ = solve(redplan, mission, ["--strategy", "bab", "--node-limit", "1", "--model.fleet-bound", fleet] + list(extra))
    return out.get("bound")


def fmt(x, digits=4):
    return "-" if x is None else f"{x:.{digits}f}"


def reduced_fleet(mission_text, drop):
    """The mission without the agent types in `drop` (their resources and their counts in the
    start requirement): a smaller search space in which the same solver looks for the plans the
    full fleet's search misses (every plan of it is a plan of the full mission, the dropped
    agents staying at the start)."""
    import re
    for t in drop:
        mission_text = re.sub(r"\s*<resource>\s*<model>[^<]*#" + t + r"</model>\s*<maxCardinality>\d+</maxCardinality>\s*</resource>",
                              "", mission_text)
        mission_text = re.sub(r"\s*<resource>\s*<model>[^<]*#" + t + r"</model>\s*<minCardinality>\d+</minCardinality>\s*</resource>",
                              "", mission_text, count=1)
    return mission_text


def main():
    build = sys.argv[1] if len(sys.argv) > 1 else "build"
    redplan = os.path.join(build, "redplan")
    out_base = os.environ.get("OUT", "benchmarks/results/fleet-bound")
    paper_times = [float(t) for t in os.environ.get("PAPER_TIMES", "60,600").split(",") if t]
    gen_time = os.environ.get("GEN_TIME", "10")
    seeds = [int(s) for s in os.environ.get("SEEDS", "1,2,3").split(",") if s]
    sizes = [tuple(int(v) for v in s.split(",")) for s in os.environ.get("SIZES", "2,4,3,4 3,8,4,8 4,16,6,16 6,32,8,32").split()]
    rows = []
    work = tempfile.mkdtemp(prefix="fleet-bound-")
    # Paper: energy bound from the root of the SAF-free cost, fleet bounds on and off.
    energy_bound = {}
    for fleet in ("true", "false"):
        out, _ = solve(redplan, PAPER, ["--strategy", "bab", "--node-limit", "1", "--weights", "1,-100,0",
                                        "--model.fleet-bound", fleet])
        b, emax = out.get("bound"), out.get("e_max", {}).get("kwh")
        energy_bound[fleet] = None if b is None or emax is None else (b + 100.0) * emax
    for limit in paper_times:
        print(f"fleet-bound: paper mission, {limit:g} s (default weights and SAF weight 0, side by side)", file=sys.stderr)
        # The two runs of one limit run side by side (two processes), the only overlap in the benchmark.
        with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
            plan = os.path.join(work, f"paper-{limit:g}.json")
            eplan = os.path.join(work, f"paper-energy-{limit:g}.json")
            fut = pool.submit(solve, redplan, PAPER, ["--time-limit", f"{limit:g}"], plan)
            efut = pool.submit(solve, redplan, PAPER, ["--time-limit", f"{limit:g}", "--weights", "1,-100,0"], eplan)
            out, verified = fut.result()
            eout, everified = efut.result()
        cost = out.get("plan", {}).get("cost", {}) if out.get("plan") else {}
        ecost = eout.get("plan", {}).get("cost", {}) if eout.get("plan") else {}
        eb, emax = eout.get("bound"), eout.get("e_max", {}).get("kwh")
        rows.append({"mission": PAPER, "seed": 1, "time_limit": limit, "fleet_bound": "true", "status": out.get("status"),
                     "cost": cost.get("cost"), "bound": out.get("bound"), "gap": out.get("gap"), "saf": cost.get("saf"),
                     "energy_kwh": cost.get("energy_kwh"), "energy_bound_kwh": energy_bound["true"],
                     "energy_bound_off_kwh": energy_bound["false"], "root_bound": root_bound(redplan, PAPER, "true"),
                     "root_bound_off": root_bound(redplan, PAPER, "false"), "verified": verified,
                     "energy_run_status": eout.get("status"), "energy_run_kwh": ecost.get("energy_kwh"),
                     "energy_run_bound_kwh": None if eb is None or emax is None else (eb + 100.0) * emax,
                     "energy_run_verified": everified})
    reduced_time = os.environ.get("REDUCED_TIME", "")
    if reduced_time:
        # The paper mission without CREX and CoyoteIII, SAF-free, same limit: what the search finds
        # when the agents it keeps moving for nothing are gone (E_max differs, so only E compares).
        text = open(PAPER).read()
        variant = os.path.join(work, "paper-sherpa-only.xml")
        with open(variant, "w") as f:
            f.write(reduced_fleet(text, ["CREX", "CoyoteIII"]))
        plan = os.path.join(work, "paper-sherpa-only.json")
        out, verified = solve(redplan, variant, ["--time-limit", reduced_time, "--weights", "1,-100,0"], plan)
        cost = out.get("plan", {}).get("cost", {}) if out.get("plan") else {}
        reduced = {"time_limit": float(reduced_time), "status": out.get("status"), "energy_kwh": cost.get("energy_kwh"),
                   "verified": verified}
        rows.append(dict(FIELDS, mission="paper without CREX and CoyoteIII", seed=1, time_limit=float(reduced_time),
                         fleet_bound="true", energy_run_status=out.get("status"), energy_run_kwh=cost.get("energy_kwh"),
                         energy_run_verified=verified))
    else:
        reduced = None
    for (n, p, l, r) in sizes:
        for seed in seeds:
            tag = f"{n}-{p}-{l}-{r}-s{seed}"
            mission = os.path.join(work, tag + ".xml")
            g = run([redplan, "generate", "--mobile", str(n), "--payloads", str(p), "--sites", str(l), "--requirements",
                     str(r), "--seed", str(seed), "-o", mission])
            if g.returncode != 0:
                raise SystemExit(f"fleet-bound: generate failed for {tag}: {g.stderr}")
            roots = {f: root_bound(redplan, mission, f) for f in ("true", "false")}
            for fleet in ("true", "false"):
                print(f"fleet-bound: {tag}, fleet-bound {fleet}", file=sys.stderr)
                plan = os.path.join(work, f"{tag}-{fleet}.json")
                out, verified = solve(redplan, mission, ["--time-limit", gen_time, "--model.fleet-bound", fleet], plan)
                cost = out.get("plan", {}).get("cost", {}) if out.get("plan") else {}
                rows.append({"mission": f"generated ({n},{p},{l},{r})", "seed": seed, "time_limit": float(gen_time),
                             "fleet_bound": fleet, "status": out.get("status"), "cost": cost.get("cost"),
                             "bound": out.get("bound"), "gap": out.get("gap"), "saf": cost.get("saf"),
                             "energy_kwh": cost.get("energy_kwh"), "energy_bound_kwh": None, "energy_bound_off_kwh": None,
                             "root_bound": roots[fleet], "root_bound_off": roots["false"], "verified": verified,
                             "energy_run_status": None, "energy_run_kwh": None, "energy_run_bound_kwh": None,
                             "energy_run_verified": None})
    fields = list(FIELDS)
    with open(out_base + ".csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields)
        w.writeheader()
        w.writerows(rows)
    md = ["# Fleet bounds: paper mission and generated missions", "",
          "`benchmarks/fleet_bound.py` (docs/design/model.md, \"Cost bounds\", fleet bounds). Default options "
          "(lns, psi_m = 0, seed 1), every final plan re-checked with `redplan verify`. Root bound: after root "
          "propagation (one bab node). Energy bound: (root bound + 100) x E_max of the same model with the SAF "
          "weight 0 (`--weights 1,-100,0`), a bound on E alone. Shared 2-core machine.", "",
          "## Paper mission", "",
          "Each limit runs the default weights and the SAF-free weights (`--weights 1,-100,0`: cost = E/E_max - 100) "
          "side by side. E bound after T: (bound + 100) x E_max of the SAF-free run (its proved bound on E). "
          "E best: the least energy of the two runs' plans.", "",
          "| limit | status | cost | bound | gap | SAF | E [kWh] | SAF-free run: E [kWh] | E bound after T [kWh] | root E bound [kWh] | root E bound without fleet bounds [kWh] | E best / E bound | verified |",
          "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for x in rows:
        if x["mission"] != PAPER:
            continue
        energies = [e for e in (x["energy_kwh"], x["energy_run_kwh"]) if e]
        best = min(energies) if energies else None
        bound_e = x["energy_run_bound_kwh"] or x["energy_bound_kwh"]
        ratio = best / bound_e if best and bound_e else None
        md.append(f"| {x['time_limit']:g} s | {x['status']} | {fmt(x['cost'])} | {fmt(x['bound'])} | "
                  f"{fmt(100 * x['gap'] if x['gap'] is not None else None, 3)} % | {fmt(x['saf'])} | {fmt(x['energy_kwh'], 2)} | "
                  f"{fmt(x['energy_run_kwh'], 2)} | {fmt(x['energy_run_bound_kwh'], 2)} | {fmt(x['energy_bound_kwh'], 2)} | "
                  f"{fmt(x['energy_bound_off_kwh'], 2)} | {fmt(ratio, 1)} | {x['verified']} / {x['energy_run_verified']} |")
    if reduced:
        md += ["", "Paper mission without CREX and CoyoteIII (their resources and start counts removed; "
               f"SAF-free, {reduced['time_limit']:g} s): status {reduced['status']}, "
               f"E {fmt(reduced['energy_kwh'], 2)} kWh, verified {reduced['verified']}. Its plan with the dropped "
               "agents left at the lander is a plan of the full mission."]
    md += ["", f"## Generated missions ({gen_time} s)", "",
           "| size (N,P,L,R) | seed | fleet bound | root bound | status | cost | bound | gap | SAF | verified |",
           "|---|---|---|---|---|---|---|---|---|---|"]
    for x in rows:
        if not x["mission"].startswith("generated"):
            continue
        gap = fmt(100 * x["gap"], 2) if x["gap"] is not None else "-"
        md.append(f"| {x['mission'].split(' ')[1]} | {x['seed']} | {x['fleet_bound']} | {fmt(x['root_bound'])} | {x['status']} | "
                  f"{fmt(x['cost'])} | {fmt(x['bound'])} | {gap} % | {fmt(x['saf'])} | {x['verified']} |")
    with open(out_base + ".md", "w") as f:
        f.write("\n".join(md) + "\n")
    print("\n".join(md))


if __name__ == "__main__":
    main()
