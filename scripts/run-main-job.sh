#!/usr/bin/env bash
# `make run`: the main job. Solves the bundled paper mission (60 s, LNS: on the paper mission it
# measured the best cost of the strategies, benchmarks/results/solve-paper.md) and prints the plan
# and the path of its HTML viewer;
# without a solve command it shows the bundled TransTerrA organisation model.
set -euo pipefail
build=${1:-build}
cd "$(dirname "$0")/.."
if "$build/redplan" solve --help >/dev/null 2>&1; then
  # The plan and its viewer page (docs/viewer.md) go to the build folder; the page's path is printed last.
  rc=0
  "$build/redplan" solve missions/paper/lunar-transterra.xml --time-limit 60 --strategy lns \
    --out "$build/paper-plan.json" --view "$build/paper-plan.html" || rc=$?
  echo "plan: $build/paper-plan.json"
  echo "plan viewer (open in a browser): $(realpath "$build/paper-plan.html")"
  exit $rc
fi
exec "$build/redplan" om show missions/orgmodels/transterra.toml
