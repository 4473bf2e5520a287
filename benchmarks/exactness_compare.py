#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
# Before/after table of the exactness work (issue 10): joins two bench_solve CSVs on
# (mission, strategy) and writes markdown with status, cost, nodes and times of both.
# Usage: benchmarks/exactness_compare.py BEFORE.csv AFTER.csv > OUT.md
import csv, sys

def rows(path):
    with open(path) as f:
        return {(r["mission"], r["strategy"]): r for r in csv.DictReader(f)}

before, after = rows(sys.argv[1]), rows(sys.argv[2])
def short(m):
    return m.replace("../shared/corpus/templ/test/data/", "corpus:").replace("missions/", "")
def num(r, k, fmt="{:.4f}"):
    v = r.get(k, "") if r else ""
    try:
        return fmt.format(float(v))
    except ValueError:
        return "-"
print("| mission | strategy | status before | status after | restrictions after | cost before | cost after | nodes before | nodes after | first plan before [s] | after [s] | total before [s] | after [s] |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
proved_before = proved_after = solvable = 0
exact_after = 0
for key in after:
    b, a = before.get(key), after[key]
    if a["expected"] == "solvable" and key[1] == "bab":
        solvable += 1
        proved_before += b is not None and b["status"] in ("optimal",)
        proved_after += a["status"] in ("optimal", "optimal-under-restriction")
        exact_after += a["status"] == "optimal"
    print("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |".format(
        short(key[0]), key[1], b["status"] if b else "-", a["status"], a.get("restrictions", "") or "none",
        num(b, "cost"), num(a, "cost"), b["nodes"] if b else "-", a["nodes"],
        num(b, "time_first", "{:.3f}"), num(a, "time_first", "{:.3f}"), num(b, "elapsed", "{:.3f}"), num(a, "elapsed", "{:.3f}")))
print()
print(f"Solvable missions (bab): {solvable}; searched to the end before: {proved_before}; after: {proved_after} "
      f"(of which exact `optimal`: {exact_after}).")
