#!/usr/bin/env bash
# `make run`: the main job. Solves the bundled paper mission (60 s, LNS: on the paper mission it
# measured the best cost of the strategies, benchmarks/results/solve-paper.md) and prints the plan;
# without a solve command it shows the bundled TransTerrA organisation model.
set -euo pipefail
build=${1:-build}
cd "$(dirname "$0")/.."
if "$build/redplan" solve --help >/dev/null 2>&1; then
  exec "$build/redplan" solve missions/paper/lunar-transterra.xml --time-limit 60 --strategy lns
fi
exec "$build/redplan" om show missions/orgmodels/transterra.toml
