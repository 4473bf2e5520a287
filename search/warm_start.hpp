// SPDX-License-Identifier: BSD-3-Clause
// Warm start (search.warm-start, docs/options.md): a plan of the mission, or of an earlier version
// of it (re-planning hands over the rest of the plan in force, sim/replan.cpp), seeds the search.
// Before the main search, branch and bound runs on clones of the root with the hint's choices
// fixed, coarser at each level until one yields a plan:
//   1. every assignment the hint makes (agent serves requirement; where a requirement's hint names
//      an agent the model lacks, only the agents it keeps are fixed) and, for the agents the hint
//      moves or assigns, the position at every timepoint layer;
//   2. only the assignments of agents to requirements the hint makes (no zeros, no positions).
// Each level has a fail budget (kWarmStartFails) and a quarter of the time limit; its best plan
// becomes the incumbent, so the main search only looks for better plans (search/solve.cpp). Names
// the model does not know (withdrawn agents, dropped requirements) are skipped, so a hint that no
// longer verifies still guides. A hint that verifies also bounds the result: solve never returns
// a plan worse than it.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "common/diagnostic.hpp"
#include "cp/mission/mission.hpp"
#include "cp/model/mission_model.hpp"
#include "cp/plan/plan.hpp"
#include "search/engine.hpp"

namespace redplan::search {

/// Fail budget of one warm-start level.
inline constexpr std::int64_t kWarmStartFails = 2000;

/// How much of a hint a mission knows.
struct HintMatch {
  int requirements = 0;         ///< hint requirements whose id is a requirement of the mission
  int agents = 0;               ///< hint routes whose agent is an available agent of the mission
  int unknownRequirements = 0;  ///< hint requirement ids the mission lacks
  int unknownAgents = 0;        ///< hint agents the mission lacks (or has withdrawn)
};
[[nodiscard]] HintMatch matchHint(const cp::Mission& mission, const cp::Plan& hint);

/// Read the hint file `file` for `mission`: nullopt with an error in `diags` if it is not a plan
/// file or names none of the mission's requirements and agents; a warning if it names some it
/// lacks.
[[nodiscard]] std::optional<cp::Plan> loadWarmStart(const std::string& file, const cp::Mission& mission,
                                                    Diagnostics& diags);

/// Post level `level` (1 or 2, above) of `hint` on `space`; false if the space failed.
bool postHint(cp::MissionModel& space, const cp::Plan& hint, int level);

/// The warm-start search on clones of `root` (propagated, branchers posted).
struct WarmStartResult {
  std::unique_ptr<cp::MissionModel> best;  ///< best plan of the first level that had one
  int level = 0;                           ///< that level (0: none)
  EngineStats stats;                       ///< counters of every level run
};
[[nodiscard]] WarmStartResult searchNearHint(cp::MissionModel& root, const cp::Plan& hint, const SearchOptions& options,
                                             std::uint64_t seed, const SolutionCallback<cp::MissionModel>& onSolution);

}  // namespace redplan::search
