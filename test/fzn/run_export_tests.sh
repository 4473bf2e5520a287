#!/usr/bin/env bash
# redplan export-mzn on every tiny mission (missions/tiny), run by ctest as fzn_export:
#   - `minizinc --solver redplan` on the export reaches redplan's optimum: the exact score of its
#     best solution equals the cost of `redplan solve --model.transit-legs 0 --strategy bab` (the layered
#     leg timing the export writes) within 1e-6 where redplan
#     proves optimality, and it is UNSATISFIABLE where redplan proves infeasibility;
#   - the FlatZinc compiled for redplan calls the redplan_ globals (no silent decomposition);
#   - the export's header names the restrictions redplan solve names;
#   - `minizinc --solver gecode` through share/minizinc/redplan/decomposition agrees too;
#   - a bad output path is refused at once with exit 2 and leaves no file.
# Usage: run_export_tests.sh SOURCE_DIR BUILD_DIR
set -u
src=$1 build=$2
export MZN_SOLVER_PATH=$build/share/minizinc/solvers-build
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
status=0
command -v minizinc >/dev/null || { echo "minizinc not installed (scripts/install-deps.sh)"; exit 1; }

# agree NAME WHAT REDPLAN_STATUS REDPLAN_COST MINIZINC_OUTPUT_FILE
# The export covers what redplan solve searches (every timepoint order it searches, the waypoint
# layers its deepening ends with) and names the same restrictions, so a proved answer of redplan,
# restricted or not, is the answer the export must give: the same optimum within 1e-6, or
# unsatisfiable. A plan the export admits but redplan's model does not (an invalid one) would
# show as a better score.
agree() {
  local name=$1 what=$2 st=$3 cost=$4 out=$5
  case "$st" in
    optimal-under-restriction) st=optimal ;;
    infeasible-under-restriction) st=infeasible ;;
  esac
  if [ "$st" = optimal ]; then
    local score
    score=$(sed -n 's/^score: //p' "$out" | tail -1)
    if [ -z "$score" ]; then
      echo "FAIL $name ($what): no solution (redplan: optimal $cost)"; head -5 "$out"; status=1
    elif awk -v a="$score" -v b="$cost" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d <= 1e-6) }'; then
      echo "ok   $name ($what): $score = redplan $cost"
    else
      echo "FAIL $name ($what): $score != redplan $cost"; status=1
    fi
  elif [ "$st" = infeasible ]; then
    if grep -q "=====UNSATISFIABLE=====" "$out"; then echo "ok   $name ($what): unsatisfiable = redplan infeasible"
    else echo "FAIL $name ($what): not unsatisfiable (redplan: infeasible)"; head -5 "$out"; status=1; fi
  else
    echo "FAIL $name ($what): redplan did not prove its answer ($st); every tiny mission is proved in seconds"; status=1
  fi
}

for mission in "$src"/missions/tiny/*.xml; do
  name=$(basename "$mission" .xml)
  "$build/redplan" solve "$mission" --model.transit-legs 0 --search.relaxation-proof=false --strategy bab --time-limit 60 --json >"$tmp/$name.json" 2>/dev/null
  st=$(sed -n 's/^  "status": "\([a-z-]*\)",\{0,1\}$/\1/p' "$tmp/$name.json" | head -1)
  cost=$(sed -n 's/^ *"cost": \(-\{0,1\}[0-9][0-9.e+-]*\),\{0,1\}$/\1/p' "$tmp/$name.json" | head -1)
  "$build/redplan" export-mzn "$mission" -o "$tmp/$name.mzn" 2>"$tmp/$name.export.err" \
    || { echo "FAIL $name: export-mzn failed"; cat "$tmp/$name.export.err"; status=1; continue; }
  # The header names the restrictions redplan solve names (ids of cp/model/restrictions.hpp).
  want=$(sed -n 's/^ *"id": "\([a-z-]*\)",\{0,1\}$/\1/p' "$tmp/$name.json" | sort -u | tr '\n' ' ')
  have=$(sed -n '/^% Restrictions/,/^include/s/^%   \([a-z][a-z-]*\): .*/\1/p' "$tmp/$name.mzn" | sort -u | tr '\n' ' ')
  if [ "$want" != "$have" ]; then echo "FAIL $name: the export names restrictions '$have', redplan solve '$want'"; status=1; fi
  minizinc --solver redplan -c "$tmp/$name.mzn" --fzn "$tmp/$name.fzn" --ozn "$tmp/$name.ozn" 2>/dev/null
  # A model the MiniZinc compiler already finds inconsistent (an unprovidable requirement: no
  # admissible composition) compiles to one false constraint; there is no call to look for.
  if grep -qx "constraint bool_eq(false,true);" "$tmp/$name.fzn"; then
    timeout 300 minizinc --solver redplan "$tmp/$name.mzn" >"$tmp/$name.redplan.out" 2>&1
    agree "$name" "minizinc --solver redplan, inconsistent at compile time" "$st" "$cost" "$tmp/$name.redplan.out"
    continue
  fi
  # Every global the export calls reaches the FlatZinc as a call; some are called always.
  for g in reliability transport_capacity energy_bound route_presence leg_timing; do
    grep -q "redplan_$g(" "$tmp/$name.mzn" || { echo "FAIL $name: the export does not call redplan_$g"; status=1; }
  done
  for g in composition_support reliability transport_capacity energy_bound route_presence leg_timing; do
    if grep -q "redplan_$g(" "$tmp/$name.mzn" && ! grep -q "constraint redplan_$g(" "$tmp/$name.fzn"; then
      echo "FAIL $name: no redplan_$g call in the FlatZinc"; status=1
    fi
  done
  timeout 300 minizinc --solver redplan "$tmp/$name.mzn" >"$tmp/$name.redplan.out" 2>&1
  agree "$name" "minizinc --solver redplan" "$st" "$cost" "$tmp/$name.redplan.out"
  timeout 300 minizinc --solver gecode -I "$src/share/minizinc/redplan/decomposition" "$tmp/$name.mzn" \
    >"$tmp/$name.gecode.out" 2>&1
  agree "$name" "minizinc --solver gecode, decompositions" "$st" "$cost" "$tmp/$name.gecode.out"
done

# A restricted export names its restriction and keeps solve's answer under it: one timepoint
# order (--max-orders 0, solve's model.max-orders = 0), and a fixed waypoint count below what the
# lone-carrier lemma asks for.
po=$src/missions/tiny/partial-order-visits-a.xml
"$build/redplan" solve "$po" --model.transit-legs 0 --search.relaxation-proof=false --strategy bab --model.max-orders 0 --json >"$tmp/po0.json" 2>/dev/null
cost=$(sed -n 's/^ *"cost": \(-\{0,1\}[0-9][0-9.e+-]*\),\{0,1\}$/\1/p' "$tmp/po0.json" | head -1)
"$build/redplan" export-mzn "$po" --max-orders 0 -o "$tmp/po0.mzn" 2>/dev/null
grep -q '^%   timepoint-order: ' "$tmp/po0.mzn" || { echo "FAIL --max-orders 0: the header does not name timepoint-order"; status=1; }
timeout 300 minizinc --solver redplan "$tmp/po0.mzn" >"$tmp/po0.out" 2>&1
agree "partial-order-visits-a --max-orders 0" "minizinc --solver redplan" optimal-under-restriction "$cost" "$tmp/po0.out"
"$build/redplan" export-mzn "$src/missions/tiny/ferry-three-basecamps.xml" --waypoints 1 -o "$tmp/f1.mzn" 2>/dev/null
grep -q '^%   legs-per-gap: at most 2 legs' "$tmp/f1.mzn" || { echo "FAIL --waypoints 1: the header does not name legs-per-gap"; status=1; }

# Agents that start docked (<start-coalition/> on the start requirement of relay-three-sites): the
# export passes the start groups to redplan_leg_timing, and the optimum moves with solve's.
docked=$tmp/relay-docked.xml
awk '/<\/resource-requirement>/ && !done { print; print "      <start-coalition/>"; done = 1; next } { print }' \
  "$src/missions/tiny/relay-three-sites.xml" >"$docked"
"$build/redplan" solve "$docked" --model.transit-legs 0 --search.relaxation-proof=false --strategy bab --time-limit 60 --json >"$tmp/docked.json" 2>/dev/null
st=$(sed -n 's/^  "status": "\([a-z-]*\)",\{0,1\}$/\1/p' "$tmp/docked.json" | head -1)
cost=$(sed -n 's/^ *"cost": \(-\{0,1\}[0-9][0-9.e+-]*\),\{0,1\}$/\1/p' "$tmp/docked.json" | head -1)
"$build/redplan" export-mzn "$docked" -o "$tmp/docked.mzn" 2>/dev/null
grep -q 'redplan_leg_timing(.*, \[0, 0, 0, 0, 0\]));' "$tmp/docked.mzn" \
  || { echo "FAIL relay-docked: the export does not pass the start groups"; status=1; }
timeout 300 minizinc --solver redplan "$tmp/docked.mzn" >"$tmp/docked.redplan.out" 2>&1
agree relay-docked "minizinc --solver redplan" "$st" "$cost" "$tmp/docked.redplan.out"
timeout 300 minizinc --solver gecode -I "$src/share/minizinc/redplan/decomposition" "$tmp/docked.mzn" >"$tmp/docked.gecode.out" 2>&1
agree relay-docked "minizinc --solver gecode, decompositions" "$st" "$cost" "$tmp/docked.gecode.out"

# A missing output directory: exit 2 at once, no file.
"$build/redplan" export-mzn "$src/missions/tiny/two-rovers-image.xml" -o "$tmp/no/such/dir/x.mzn" 2>"$tmp/bad.err"
rc=$?
if [ $rc -ne 2 ] || [ -e "$tmp/no/such/dir/x.mzn" ] || ! grep -q "error:" "$tmp/bad.err"; then
  echo "FAIL bad output path: exit $rc"; cat "$tmp/bad.err"; status=1
else
  echo "ok   bad output path: $(head -1 "$tmp/bad.err")"
fi
exit $status
