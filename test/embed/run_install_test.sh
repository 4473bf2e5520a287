#!/usr/bin/env bash
# The installed package (docs/embedding.md): install the build into a temporary prefix, configure
# and build examples/embed against it with find_package(redplan), run it on the installed tiny
# mission two-rovers-image with CoyoteIII#0 kept away from siteA, and check that
#   - redplan's own optimum (installed `redplan solve`) sends CoyoteIII#0 to siteA (the side
#     constraint bites),
#   - the example's plan passes the installed `redplan verify`, and CoyoteIII#0 never is at siteA,
#   - the example's space derives from no redplan class (it posts the model into its own Home).
# Usage: run_install_test.sh SOURCE_DIR BUILD_DIR [COMPILER_LAUNCHER]
set -eu
src=$1 build=$2 launcher=${3:-}
if grep -nE 'public +redplan::' "$src/examples/embed/embed_example.cpp"; then
  echo "FAIL: the example's space derives from a redplan class; it must post into its own Home"; exit 1
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
prefix=$tmp/prefix
cmake --install "$build" --prefix "$prefix" >"$tmp/install.log"
cmake -S "$src/examples/embed" -B "$tmp/example" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release \
  ${launcher:+-DCMAKE_CXX_COMPILER_LAUNCHER=$launcher} >"$tmp/configure.log" \
  || { cat "$tmp/configure.log"; exit 1; }
cmake --build "$tmp/example" >"$tmp/build.log" 2>&1 || { cat "$tmp/build.log"; exit 1; }
mission=$prefix/share/redplan/missions/tiny/two-rovers-image.xml
[ -f "$mission" ] || { echo "FAIL: the package does not install the tiny missions"; exit 1; }

# The route of one agent in a plan file: the locations of its stays, one per line.
route() {  # route PLAN AGENT
  awk -v agent="\"agent\": \"$2\"" '
    index($0, agent) { inside = 1; next }
    inside && /"agent":/ { inside = 0 }
    inside && /"legs"/ { inside = 0 }
    inside && /"location":/ { gsub(/[",]/, "", $2); print $2 }' "$1"
}

# A plan is exit 0, or 8 when it is best only within the layered model's restrictions.
rc=0
"$prefix/bin/redplan" solve "$mission" --strategy bab --time-limit 30 --out "$tmp/free.json" >/dev/null 2>&1 || rc=$?
[ "$rc" -eq 0 ] || [ "$rc" -eq 8 ] || { echo "FAIL: redplan solve exited $rc"; exit 1; }
route "$tmp/free.json" CoyoteIII#0 | grep -qx siteA \
  || { echo "FAIL: redplan's optimum no longer sends CoyoteIII#0 to siteA; pick another side constraint"; exit 1; }

"$tmp/example/embed_example" "$mission" CoyoteIII#0 siteA "$tmp/host.json" | tee "$tmp/example.out"
grep -q "^verifier: valid" "$tmp/example.out" || { echo "FAIL: the example's plan is not valid"; exit 1; }
"$prefix/bin/redplan" verify "$mission" "$tmp/host.json" >/dev/null || { echo "FAIL: redplan verify rejects the plan"; exit 1; }
if route "$tmp/host.json" CoyoteIII#0 | grep -qx siteA; then
  echo "FAIL: CoyoteIII#0 is at siteA in the host's plan"; exit 1
fi
route "$tmp/host.json" CoyoteIII#0 | grep -q . || { echo "FAIL: no route of CoyoteIII#0 in the host's plan"; exit 1; }
echo "ok: installed package, example built with find_package(redplan), plan verified, side constraint respected"
