// SPDX-License-Identifier: BSD-3-Clause
// How an infeasibility explanation (search/explain.hpp) is shown: console lines in the
// `file:line:col:` form editors jump to, and the JSON list under the key `explanation`
// (objects with kind, message, file, line). Shared by solve and check.
#pragma once

#include <nlohmann/json.hpp>

#include <iosfwd>
#include <vector>

#include "cp/mission/infeasibility.hpp"
#include "search/explain.hpp"

namespace redplan::app {

/// "why infeasible: SUMMARY" and one indented `file:line:col: kind: message` line per item.
void printExplanation(const search::Explanation& why, std::ostream& out);
/// The items as a JSON array of {kind, message, file, line}.
[[nodiscard]] nlohmann::json explanationJson(const std::vector<cp::InfeasibilityReason>& items);

}  // namespace redplan::app
