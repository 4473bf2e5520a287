#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Timepoint order: branch over the linear extensions (redplan solve) against the order as a
decision variable (redplan export-mzn, then MiniZinc), on missions with unordered timepoints.

Usage: benchmarks/orders_compare.py [--build build] [--limit 60] [--gecode-limit 30] [--out benchmarks/results]

Missions: the generated partial-order, twin and unordered ferry missions of the tests
(`build/bench_orders write DIR`) and missions/tiny/partial-order-visits-{a,b}.xml. Per mission:
  branch          redplan solve M --model.transit-legs 0 --strategy bab --time-limit L --json
  branch-unmerged the same with --model.merge-orders false (every admitted order searched)
  decision        redplan export-mzn M (the same orders, `var 1..N: order`), then
                  minizinc --solver redplan -s --time-limit L (fzn-redplan: Gecode with redplan's globals)
  decision-gecode the same export through stock Gecode and share/minizinc/redplan/decomposition
                  (a subset: it is slow), --time-limit G
`--model.transit-legs 0` because the export writes the layered leg timing (docs/embedding.md), and
`--search.relaxation-proof false` because the export cannot run that after-the-fact proof: both
then search the same restricted model and name the same restriction ids. Writes orders-compare.csv and orders-compare.md.
"""
import argparse
import csv
import json
import os
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

SRC = Path(__file__).resolve().parent.parent


def run(cmd, timeout, env=None):
    t0 = time.monotonic()
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, env=env)
        return p.returncode, p.stdout, p.stderr, time.monotonic() - t0
    except subprocess.TimeoutExpired as e:
        return -1, e.stdout or "", e.stderr or "", time.monotonic() - t0


def branch(build, mission, limit, merge):
    cmd = [str(build / "redplan"), "solve", str(mission), "--model.transit-legs", "0", "--strategy", "bab",
           "--time-limit", str(limit), "--json", "--search.relaxation-proof", "false"]
    if not merge:
        cmd += ["--model.merge-orders", "false"]
    rc, out, err, wall = run(cmd, limit + 120)
    try:
        j = json.loads(out)
    except json.JSONDecodeError:
        return {"status": f"error rc {rc}", "seconds": wall}
    plan = j.get("plan") or {}
    cost = (plan.get("cost") or {}).get("cost")
    return {"status": j["status"], "cost": cost, "nodes": j["search"]["nodes"], "seconds": j["search"]["elapsed"],
            "wall": wall, "setup": j["search"]["model_seconds"], "orders": j.get("orders", {}).get("searched"), "merged": j.get("orders", {}).get("merged"),
            "restrictions": " ".join(sorted(r["id"] for r in j["restrictions"]))}


def header_restrictions(mzn):
    ids, on = [], False
    for line in mzn.read_text().splitlines():
        if line.startswith("% Restrictions"):
            on = True
            continue
        if on:
            m = re.match(r"^%   ([a-z][a-z-]*): ", line)
            if m:
                ids.append(m.group(1))
            elif not line.startswith("%"):
                break
    return " ".join(sorted(set(ids)))


def header_orders(mzn):
    m = re.search(r"var 1\.\.(\d+): order", mzn.read_text())
    return int(m.group(1)) if m else 1


def decision(build, mzn, limit, solver, env):
    cmd = ["minizinc", "--solver", solver, "-s", "--time-limit", str(int(limit * 1000)), str(mzn)]
    if solver == "gecode":
        cmd[3:3] = ["-I", str(SRC / "share/minizinc/redplan/decomposition")]
    rc, out, err, wall = run(cmd, limit + 300, env)
    stats = dict(re.findall(r"%%%mzn-stat: (\w+)=(\S+)", out))
    scores = re.findall(r"^score: (\S+)", out, re.M)
    if "=====UNSATISFIABLE=====" in out:
        status = "infeasible"
    elif "==========" in out:
        status = "optimal"
    elif scores:
        status = "feasible"
    else:
        status = "unknown"
    nodes = stats.get("nodes")
    solve_time = stats.get("solveTime")
    return {"status": status, "cost": float(scores[-1]) if scores else None, "nodes": int(nodes) if nodes else None,
            "seconds": float(solve_time) if solve_time else wall, "wall": wall,
            "setup": float(stats["flatTime"]) if "flatTime" in stats else None}


def exact(status, restrictions):
    if not restrictions:
        return status
    return {"optimal": "optimal-under-restriction", "infeasible": "infeasible-under-restriction"}.get(status, status)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default=str(SRC / "build"))
    ap.add_argument("--limit", type=float, default=60)
    ap.add_argument("--gecode-limit", type=float, default=30)
    ap.add_argument("--out", default=str(SRC / "benchmarks/results"))
    args = ap.parse_args()
    build = Path(args.build).resolve()
    env = dict(os.environ, MZN_SOLVER_PATH=str(build / "share/minizinc/solvers-build"))
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        subprocess.run([str(build / "bench_orders"), "write", str(tmp / "m")], check=True)
        missions = sorted((tmp / "m").glob("*.xml")) + [SRC / "missions/tiny/partial-order-visits-a.xml",
                                                          SRC / "missions/tiny/partial-order-visits-b.xml"]
        gecode_subset = {"po-01", "po-02", "po-03", "twins-01", "twins-02", "twins-03",
                         "partial-order-visits-a", "partial-order-visits-b"}
        for m in missions:
            name = m.stem
            print(f"{name} ...", file=sys.stderr, flush=True)
            b = branch(build, m, args.limit, True)
            bu = branch(build, m, args.limit, False)
            mzn = tmp / f"{name}.mzn"
            rc, _, err, _ = run([str(build / "redplan"), "export-mzn", str(m), "-o", str(mzn), "--time-limit",
                                 str(args.limit)], args.limit + 120)
            if rc != 0:
                print(f"{name}: export-mzn failed: {err}", file=sys.stderr)
                continue
            rids = header_restrictions(mzn)
            norders = header_orders(mzn)
            d = decision(build, mzn, args.limit, "redplan", env)
            rows.append(dict(mission=name, formulation="branch", orders=b.get("orders"), **{k: b.get(k) for k in
                             ("status", "cost", "nodes", "seconds", "setup", "restrictions")}))
            rows.append(dict(mission=name, formulation="branch-unmerged", orders=bu.get("orders"), **{k: bu.get(k) for k in
                             ("status", "cost", "nodes", "seconds", "setup", "restrictions")}))
            rows.append(dict(mission=name, formulation="decision-redplan", orders=norders, status=exact(d["status"], rids),
                             cost=d["cost"], nodes=d["nodes"], seconds=d["seconds"], setup=d["setup"], restrictions=rids))
            if name in gecode_subset:
                g = decision(build, mzn, args.gecode_limit, "gecode", env)
                rows.append(dict(mission=name, formulation="decision-gecode", orders=norders,
                                 status=exact(g["status"], rids), cost=g["cost"], nodes=g["nodes"], seconds=g["seconds"],
                                 setup=g["setup"], restrictions=rids))
    out = Path(args.out)
    fields = ["mission", "formulation", "orders", "status", "cost", "nodes", "seconds", "setup", "restrictions"]
    with open(out / "orders-compare.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields)
        w.writeheader()
        for r in rows:
            w.writerow({k: r.get(k) for k in fields})
    print(f"wrote {out / 'orders-compare.csv'} ({len(rows)} rows)", file=sys.stderr)
    write_markdown(rows, out / "orders-compare.md", args)


def cell(r):
    if r is None:
        return "-"
    cost = "" if r.get("cost") is None else f" {r['cost']:.6f}"
    nodes = "-" if r.get("nodes") is None else r["nodes"]
    return f"{r['status']}{cost}, {nodes} nodes, {r['seconds']:.2f} s"


def write_markdown(rows, path, args):
    by = {}
    for r in rows:
        by.setdefault(r["mission"], {})[r["formulation"]] = r
    forms = ["branch", "branch-unmerged", "decision-redplan", "decision-gecode"]
    lines = ["# Timepoint order: branch over the orders against the order as a decision",
             "",
             "Generated by `benchmarks/orders_compare.py --limit {:g} --gecode-limit {:g}` (docs/design/model.md, "
             "\"Timepoint order: branch or decision\"). `orders`: the orders covered (after merging equivalent ones; "
             "unmerged: every admitted order). Status, best exact score, nodes, seconds of search (solve: search time, "
             "`setup` in the CSV: building and posting every order's model; MiniZinc: solveTime, `setup`: flatTime); "
             "a run stopped by the limit says feasible/unknown. solve runs with --search.relaxation-proof false, so that "
             "both formulations search the same restricted model and name the same restriction ids. Restriction ids are the same in every row of a mission "
             "(the export names what solve --model.transit-legs 0 names).".format(args.limit, args.gecode_limit),
             "",
             "| mission | orders (merged / all) | restrictions | branch (solve) | branch, unmerged | decision (fzn-redplan) | decision (stock Gecode) |",
             "|---|---|---|---|---|---|---|"]
    agree = total = 0
    sums = {f: [0.0, 0, 0, 0.0] for f in forms}  # seconds, nodes, missions proved, setup seconds (proved)
    for m, f in by.items():
        b, u = f.get("branch"), f.get("branch-unmerged")
        lines.append(f"| {m} | {b.get('orders')} / {u.get('orders')} | {b.get('restrictions') or 'none'} | "
                     + " | ".join(cell(f.get(x)) for x in forms[0:4]) + " |")
        d = f.get("decision-redplan")
        if b.get("cost") is not None and d and d.get("cost") is not None:
            total += 1
            agree += abs(b["cost"] - d["cost"]) <= 1e-6
        for x in forms:
            r = f.get(x)
            if r and r["status"] in ("optimal", "infeasible", "optimal-under-restriction", "infeasible-under-restriction"):
                sums[x][0] += r["seconds"]
                sums[x][1] += r["nodes"] or 0
                sums[x][2] += 1
                sums[x][3] += r.get("setup") or 0.0
    lines += ["", f"Scores equal (1e-6) between branch and decision (fzn-redplan) on {agree} of {total} missions with a plan in both.",
              "", "| formulation | missions proved | search seconds (proved ones) | setup seconds (proved ones) | nodes (proved ones) |", "|---|---|---|---|---|"]
    for x in forms:
        n = sum(1 for f in by.values() if x in f)
        lines.append(f"| {x} | {sums[x][2]} of {n} | {sums[x][0]:.2f} | {sums[x][3]:.2f} | {sums[x][1]} |")
    path.write_text("\n".join(lines) + "\n")
    print(f"wrote {path}", file=sys.stderr)


if __name__ == "__main__":
    main()
