// SPDX-License-Identifier: BSD-3-Clause
// Why a mission is infeasible, in terms of the mission as written. First the reasons that need no
// search (cp/mission/infeasibility.hpp: unprovidable functionalities, too few agents, no carrier);
// otherwise a deletion filter: drop one element at a time (non-start requirements, model
// constraints, temporal constraints, durations), re-solve with a short depth-first run, and keep
// the drop whenever the rest stays infeasible. What is left is a conflict in which every element
// is necessary: without any one of them the rest has a plan (each of those answers was a solver
// call, so the claim holds under the options used, not beyond a call that hit its time limit).
// Start requirements are never dropped: they say where the agents are, and without them an agent
// is simply absent, which only makes a mission harder.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "cp/mission/infeasibility.hpp"
#include "cp/mission/mission.hpp"
#include "search/planner_options.hpp"

namespace redplan::search {

/// Budgets of the deletion filter.
struct ExplainOptions {
  double callSeconds = 2.0;    ///< time limit of one solver call
  double totalSeconds = 20.0;  ///< all calls together; past it the rest is kept unchecked
};

/// An explanation of infeasibility.
struct Explanation {
  /// The reasons, or the elements of the conflict, each with its place in the mission.
  std::vector<cp::InfeasibilityReason> items;
  bool beforeSearch = false;  ///< the items are reasons found without search (each alone suffices)
  /// Deletion filter: no solver call ended without an answer, so every item is necessary (shown by a
  /// call, or because dropping it would turn other requirements into start requirements).
  bool minimal = false;
  int solverCalls = 0;        ///< calls the deletion filter made
  double seconds = 0;         ///< time spent
  std::string summary;        ///< one sentence for the console
};

/// Explain why `mission` has no plan under `options` (the caller has seen status infeasible).
/// `progress` (may be empty) receives one line per solver call.
[[nodiscard]] Explanation explainInfeasible(const cp::Mission& mission, const PlannerOptions& options,
                                            const ExplainOptions& limits = {},
                                            const std::function<void(const std::string&)>& progress = {});

}  // namespace redplan::search
