#!/usr/bin/env bash
# MiniZinc route tests (docs/embedding.md "MiniZinc"), run by ctest:
#   globals  every test model under models/ has the same solution set with fzn-redplan (native
#            propagators, through build/share/minizinc/solvers-build/redplan.msc) as with
#            stock Gecode through share/minizinc/redplan/decomposition, and the FlatZinc compiled
#            for redplan calls the redplan_ global (no silent decomposition);
#   bad      every hand-written file under bad/ is refused with exit 1 and one error naming the
#            constraint, never a crash (signal) or a solution; where the file says
#            "% expect-error-at: L:C", the error is reported as FILE:L:C: error: redplan_...
# Usage: run_fzn_tests.sh globals|bad SOURCE_DIR BUILD_DIR
set -u
mode=$1 src=$2 build=$3
here=$src/test/fzn
export MZN_SOLVER_PATH=$build/share/minizinc/solvers-build
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
status=0
if [ "$mode" = globals ]; then
  command -v minizinc >/dev/null || { echo "minizinc not installed (scripts/install-deps.sh)"; exit 1; }
  for model in "$here"/models/*.mzn; do
    name=$(basename "$model" .mzn)
    global=redplan_${name%%.*}   # models/GLOBAL.VARIANT.mzn test another form of GLOBAL
    minizinc --solver redplan -c "$model" --fzn "$tmp/$name.fzn" --ozn "$tmp/$name.ozn" 2>"$tmp/$name.err" \
      || { echo "FAIL $name: does not compile for redplan"; cat "$tmp/$name.err"; status=1; continue; }
    grep -q "constraint $global(" "$tmp/$name.fzn" \
      || { echo "FAIL $name: the FlatZinc for redplan has no $global call"; status=1; }
    minizinc --solver redplan -a "$model" 2>"$tmp/$name.native.err" | grep -v -e '^----------$' -e '^==========$' \
      | sort >"$tmp/$name.native"
    minizinc --solver gecode -I "$src/share/minizinc/redplan/decomposition" -a "$model" 2>"$tmp/$name.dec.err" \
      | grep -v -e '^----------$' -e '^==========$' | sort >"$tmp/$name.dec"
    n=$(wc -l <"$tmp/$name.native")
    if [ "$n" -eq 0 ]; then
      echo "FAIL $name: no solution with fzn-redplan"; cat "$tmp/$name.native.err"; status=1
    elif ! diff -q "$tmp/$name.native" "$tmp/$name.dec" >/dev/null; then
      echo "FAIL $name: native and decomposition solution sets differ"; diff "$tmp/$name.native" "$tmp/$name.dec" | head -20
      cat "$tmp/$name.dec.err"; status=1
    else
      echo "ok   $name: $n solutions, native = decomposition"
    fi
  done
elif [ "$mode" = bad ]; then
  for fzn in "$here"/bad/*.fzn; do
    name=$(basename "$fzn" .fzn)
    "$build/fzn-redplan" "$fzn" >"$tmp/out" 2>"$tmp/err"
    rc=$?
    if [ $rc -ne 1 ]; then
      echo "FAIL $name: exit $rc (expected 1)"; cat "$tmp/err"; status=1
    elif ! grep -q "redplan_" "$tmp/err"; then
      echo "FAIL $name: the error does not name the constraint"; cat "$tmp/err"; status=1
    elif grep -q -e '----------' "$tmp/out"; then
      echo "FAIL $name: printed a solution"; status=1
    elif at=$(sed -n 's/^% expect-error-at: //p' "$fzn") && [ -n "$at" ] \
         && ! grep -qF "$fzn:$at: error: redplan_" "$tmp/err"; then
      echo "FAIL $name: expected the error at $fzn:$at"; cat "$tmp/err"; status=1
    else
      echo "ok   $name: $(head -1 "$tmp/err")"
    fi
  done
else
  echo "usage: $0 globals|bad SOURCE_DIR BUILD_DIR"; exit 2
fi
exit $status
