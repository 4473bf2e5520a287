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
`--model.transit-legs 0` because the export writes the layered leg timing (docs/embedding.md);
both then name the same restriction ids. Writes orders-compare.csv and orders-compare.md.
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
           "--time-limit", str(limit), "--json"]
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
            "wall": wall, "orders": j.get("orders", {}).get("searched"), "merged": j.get("orders", {}).get("merged"),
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
            "flatten": float(stats["flatTime"]) if "flatTime" in stats else None}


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
                             ("status", "cost", "nodes", "seconds", "restrictions")}))
            rows.append(dict(mission=name, formulation="branch-unmerged", orders=bu.get("orders"), **{k: bu.get(k) for k in
                             ("status", "cost", "nodes", "seconds", "restrictions")}))
            rows.append(dict(mission=name, formulation="decision-redplan", orders=norders, status=exact(d["status"], rids),
                             cost=d["cost"], nodes=d["nodes"], seconds=d["seconds"], restrictions=rids))
            if name in gecode_subset:
                g = decision(build, mzn, args.gecode_limit, "gecode", env)
                rows.append(dict(mission=name, formulation="decision-gecode", orders=norders,
                                 status=exact(g["status"], rids), cost=g["cost"], nodes=g["nodes"], seconds=g["seconds"],
                                 restrictions=rids))
    out = Path(args.out)
    fields = ["mission", "formulation", "orders", "status", "cost", "nodes", "seconds", "restrictions"]
    with open(out / "orders-compare.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields)
        w.writeheader()
        for r in rows:
            w.writerow({k: r.get(k) for k in fields})
    print(f"wrote {out / 'orders-compare.csv'} ({len(rows)} rows)", file=sys.stderr)


if __name__ == "__main__":
    main()
