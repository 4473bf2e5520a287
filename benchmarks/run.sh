#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Benchmark runner for `redplan solve`: missions x strategies x seeds -> one CSV/JSON row per run
# and a markdown table in benchmarks/results/ (bench_solve does the work; this script picks the
# mission lists and limits). Usage: benchmarks/run.sh [BUILD_DIR] [corpus|paper|all]
#   TIME=10 STRATEGIES=bab,lns SEEDS=1 benchmarks/run.sh build corpus
# paper: the default strategy (lns) for PAPER_TIME (300 s) per psi_m -> solve-paper.*, and bab for
# BAB_TIME (60 s) -> solve-paper-bab.* for comparison.
set -euo pipefail
build=${1:-build}
which=${2:-all}
cd "$(dirname "$0")/.."
bench="$build/bench_solve"
[[ -x "$bench" ]] || { echo "run.sh: $bench not built (cmake --build $build --target bench_solve)" >&2; exit 2; }
mkdir -p benchmarks/results
if [[ "$which" == corpus || "$which" == all ]]; then
  "$bench" --missions benchmarks/solve_missions.txt --strategies "${STRATEGIES:-bab,lns}" --seeds "${SEEDS:-1}" \
    --set search.time-limit="${TIME:-10}" --out benchmarks/results/solve 2>benchmarks/results/solve.log
fi
if [[ "$which" == paper || "$which" == all ]]; then
  "$bench" --missions benchmarks/paper_missions.txt --strategies "${PAPER_STRATEGIES:-lns}" \
    --seeds "${SEEDS:-1}" --set search.time-limit="${PAPER_TIME:-300}" --out benchmarks/results/solve-paper \
    2>benchmarks/results/solve-paper.log
  "$bench" --missions benchmarks/paper_missions.txt --strategies bab \
    --seeds "${SEEDS:-1}" --set search.time-limit="${BAB_TIME:-60}" --out benchmarks/results/solve-paper-bab \
    2>benchmarks/results/solve-paper-bab.log
fi
