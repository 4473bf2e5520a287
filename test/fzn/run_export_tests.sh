#!/usr/bin/env bash
# redplan export-mzn on every tiny mission (missions/tiny), run by ctest as fzn_export:
#   - `minizinc --solver redplan` on the export reaches redplan's optimum: the exact score of its
#     best solution equals the cost of `redplan solve --strategy bab` within 1e-6 where redplan
#     proves optimality, and it is UNSATISFIABLE where redplan proves infeasibility;
#   - the FlatZinc compiled for redplan calls the redplan_ globals (no silent decomposition);
#   - `minizinc --solver gecode` through share/minizinc/redplan/decomposition agrees too, on the
#     missions listed in GECODE_MISSIONS (docs/embedding.md "Limits": Gecode's float linear
#     overflows on the long-horizon Weibull hazards of relay-three-sites and infeasible-in-time);
#   - a bad output path is refused at once with exit 2 and leaves no file.
# Usage: run_export_tests.sh SOURCE_DIR BUILD_DIR
set -u
src=$1 build=$2
export MZN_SOLVER_PATH=$build/share/minizinc/solvers-build
GECODE_MISSIONS="one-rover-one-payload two-sites-two-payloads two-rovers-image carriers-too-few no-carrier"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
status=0
command -v minizinc >/dev/null || { echo "minizinc not installed (scripts/install-deps.sh)"; exit 1; }

# agree NAME WHAT REDPLAN_STATUS REDPLAN_COST MINIZINC_OUTPUT_FILE
# The export is the layered model itself, so a restricted answer of redplan (one leg per gap) is
# the answer the export must give too, unless the mission allows several timepoint orders:
# redplan solve searches them all, the export writes one (docs/embedding.md "Limits"), so those
# missions (PARTIAL_ORDER) are skipped.
# Likewise redplan solve adds waypoint layers (several legs per gap) where the lone-carrier lemma
# asks for them, and the export writes one leg per gap: missions whose optimum needs more legs
# (SEVERAL_LEGS) are skipped; on the others the extra legs do not change the optimum, which the
# comparison below checks.
PARTIAL_ORDER="partial-order-visits-a partial-order-visits-b"
SEVERAL_LEGS="ferry-three-basecamps"
agree() {
  local name=$1 what=$2 st=$3 cost=$4 out=$5
  case " $PARTIAL_ORDER " in *" $name "*) echo "skip $name ($what): several timepoint orders, the export writes one"; return ;; esac
  case " $SEVERAL_LEGS " in *" $name "*) echo "skip $name ($what): the optimum needs several legs per gap, the export writes one"; return ;; esac
  case "$st" in
    optimal-under-restriction) grep -q '"timepoint-order"' "$tmp/$name.json" || st=optimal ;;
    infeasible-under-restriction) grep -q '"timepoint-order"' "$tmp/$name.json" || st=infeasible ;;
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
    echo "skip $name ($what): redplan did not prove its answer ($st)"
  fi
}

for mission in "$src"/missions/tiny/*.xml; do
  name=$(basename "$mission" .xml)
  "$build/redplan" solve "$mission" --strategy bab --time-limit 60 --json >"$tmp/$name.json" 2>/dev/null
  st=$(sed -n 's/^  "status": "\([a-z-]*\)",\{0,1\}$/\1/p' "$tmp/$name.json" | head -1)
  cost=$(sed -n 's/^ *"cost": \(-\{0,1\}[0-9][0-9.e+-]*\),\{0,1\}$/\1/p' "$tmp/$name.json" | head -1)
  "$build/redplan" export-mzn "$mission" -o "$tmp/$name.mzn" 2>"$tmp/$name.export.err" \
    || { echo "FAIL $name: export-mzn failed"; cat "$tmp/$name.export.err"; status=1; continue; }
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
  case " $GECODE_MISSIONS " in
    *" $name "*)
      timeout 300 minizinc --solver gecode -I "$src/share/minizinc/redplan/decomposition" "$tmp/$name.mzn" \
        >"$tmp/$name.gecode.out" 2>&1
      agree "$name" "minizinc --solver gecode, decompositions" "$st" "$cost" "$tmp/$name.gecode.out" ;;
  esac
done

# A missing output directory: exit 2 at once, no file.
"$build/redplan" export-mzn "$src/missions/tiny/two-rovers-image.xml" -o "$tmp/no/such/dir/x.mzn" 2>"$tmp/bad.err"
rc=$?
if [ $rc -ne 2 ] || [ -e "$tmp/no/such/dir/x.mzn" ] || ! grep -q "error:" "$tmp/bad.err"; then
  echo "FAIL bad output path: exit $rc"; cat "$tmp/bad.err"; status=1
else
  echo "ok   bad output path: $(head -1 "$tmp/bad.err")"
fi
exit $status
