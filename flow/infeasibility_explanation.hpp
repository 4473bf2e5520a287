// SPDX-License-Identifier: BSD-3-Clause
// Internal to flow/: explaining an infeasible (capacitated, routable) network by a set of
// capacities that stays infeasible when every other capacity is removed (docs/design/flow.md,
// "Explanations"). Two routes:
//  * LP-infeasible: solve the elastic LP (minimise the total capacity excess). Its optimum is
//    positive and the capacity rows with a non-zero dual carry the whole dual certificate, so
//    dropping every other row leaves the certificate valid: still LP-, hence integrally,
//    infeasible. A deletion filter over LP re-solves (warm started) then makes the set
//    irreducible for the LP.
//  * LP-feasible but integrally infeasible (indivisible items): a deletion filter over MIP
//    feasibility checks, capped by FlowOptions::maxExplanationSolves; when the cap is hit the
//    remaining set is still sound, just not minimal.
// Every step keeps the invariant "the current set alone is infeasible", so the answer is sound
// whatever the budget.
#pragma once

#include <vector>

#include "flow/commodity_scope.hpp"
#include "flow/multi_commodity_flow.hpp"

namespace redplan::flow::detail {

/// The explanation of an infeasible network whose commodities are all routable; `solves`
/// is increased by the backend solves spent.
[[nodiscard]] Explanation explainInfeasibility(const Network& n,
                                               const std::vector<CommodityScope>& scopes,
                                               const FlowOptions& options, int& solves);

}  // namespace redplan::flow::detail
