#!/usr/bin/env bash
# Installs the Debian 12 packages redplan builds and tests with. Idempotent: asks apt only for
# what is missing, and only runs `apt-get update` when something is missing.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libgecode-dev            # CP solver (6.2)
  libeigen3-dev            # distance / travel-time matrices
  libsuitesparse-dev       # AMD/COLAMD orderings used by GLPK
  libglpk-dev              # LP/MIP backend of flow/
  libraptor2-dev           # RDF/XML parser for OWL ontologies
  libpugixml-dev           # mission XML
  libtomlplusplus-dev      # TOML organisation models and config files
  nlohmann-json3-dev       # plan files, --json output
  libcli11-dev             # command line
  libfmt-dev               # formatting
  doctest-dev              # unit tests
  gnuplot-nox              # plots of `redplan bench report` and `redplan pareto` (SVG, PNG)
  clang libclang-rt-14-dev # libFuzzer targets run inside `make test`
  gnuplot-nox time python3 # benchmarks/scaling.py: plot, peak memory, the script itself
  jq                       # benchmark scripts read --json output (simulate.sh, upstream_comparison.sh)
  minizinc flatzinc        # MiniZinc route: fzn-redplan tests, Gecode's FlatZinc library and solver config
  chromium                 # the plan viewer's tests load its page in a real (headless) browser
  libpng-dev               # ... and decode the browser's screenshot
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "install-deps: installing ${missing[*]}" >&2
sudo=""
[ "$(id -u)" -ne 0 ] && sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
