#!/usr/bin/env bash
# Fails when a folder includes a header from a folder to its right in the dependency chain
#   common -> orgmodel -> cp/mission -> cp/temporal -> cp/plan -> cp/generator -> flow -> propagators -> cp/model -> search -> sim -> api -> app
# or when orgmodel/ or flow/ include Gecode (or flow/ includes mission types).
set -u
cd "$(dirname "$0")/.."
order=(common orgmodel cp/mission cp/temporal cp/plan cp/generator flow propagators cp/model search sim api app)
status=0
for i in "${!order[@]}"; do
  dir=${order[$i]}
  [ -d "$dir" ] || continue
  for j in "${!order[@]}"; do
    [ "$j" -gt "$i" ] || continue
    right=${order[$j]}
    hits=$(grep -rnE "#include \"${right}/" "$dir" --include='*.hpp' --include='*.cpp' 2>/dev/null \
           | grep -v "^${right}/" || true)
    if [ -n "$hits" ]; then
      echo "layering: $dir must not include $right:"; echo "$hits"; status=1
    fi
  done
done
for dir in orgmodel flow; do
  hits=$(grep -rnE '#include <gecode/' "$dir" 2>/dev/null || true)
  [ -n "$hits" ] && { echo "layering: $dir must not include Gecode:"; echo "$hits"; status=1; }
done
hits=$(grep -rnE '#include "(cp|orgmodel)/' flow 2>/dev/null || true)
[ -n "$hits" ] && { echo "layering: flow/ is generic and must not include mission or model types:"; echo "$hits"; status=1; }
[ $status -eq 0 ] && echo "layering: ok"
exit $status
