// SPDX-License-Identifier: BSD-3-Clause
// redplan's global constraints for Gecode's FlatZinc interpreter (docs/embedding.md, "MiniZinc").
// registerFlatZincGlobals() adds one poster per global to Gecode::FlatZinc::registry(), so any
// FlatZinc driver built on Gecode 6.2 (fzn-redplan is one) accepts the calls that
// share/minizinc/redplan/redplan.mzn declares. FlatZinc 6.2 carries no string arguments, so the
// organisation-model data arrives as flat integer and float tables (layouts in redplan.mzn).
// A malformed call (wrong arity, type or table size) is reported as Gecode::FlatZinc::Error
// naming the constraint and the argument, which the parser prints with the line number.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace redplan::fzn {

/// The FlatZinc names registered (all start with "redplan_").
[[nodiscard]] const std::vector<std::string>& globalNames();

/// Add redplan's posters to Gecode's FlatZinc registry (idempotent).
void registerFlatZincGlobals();

/// The call a poster refused last: its name and which call of that name it was (1 = the first
/// posted). Gecode's parser posts constraints in file order without reporting their position,
/// so a driver finds the line from these (locateCall). Empty name: no call was refused.
struct RefusedCall {
  std::string name;
  int occurrence = 0;
};
[[nodiscard]] const RefusedCall& lastRefusedCall();

/// 1-based line and column of the occurrence-th "name(" call in FlatZinc text; {0, 0} if absent.
[[nodiscard]] std::pair<int, int> locateCall(const std::string& text, const RefusedCall& call);

}  // namespace redplan::fzn
