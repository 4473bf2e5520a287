#!/usr/bin/env bash
# `make run`: the main job. Solves the bundled paper mission and prints the plan; until the solver
# lands it shows the bundled TransTerrA organisation model.
set -euo pipefail
build=${1:-build}
cd "$(dirname "$0")/.."
if "$build/redplan" solve --help >/dev/null 2>&1; then
  exec "$build/redplan" solve missions/paper/lunar-transterra.xml --time-limit 60
fi
exec "$build/redplan" om show missions/orgmodels/transterra.toml
