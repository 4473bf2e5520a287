// SPDX-License-Identifier: BSD-3-Clause
// Reconfiguration time rho (semantics §1): forming general agent GA from the coalitions of a
// structure CS costs t_a x |CS| + t_b x |GA| (paper: t_a = 600 s, t_b = 100 s). Upstream MoreOrg
// uses t_b = 180 s and sums, per target coalition T, t_a + t_b x |T n S| over every source
// coalition S != T; that variant is offered for comparisons. Agents are named atomic agents (roles).
#pragma once

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "common/strong_id.hpp"

namespace redplan::orgmodel {

/// A coalition: the names of its atomic agents (roles, e.g. "Sherpa#0").
using Coalition = std::set<std::string>;
/// A coalition structure: disjoint coalitions.
using CoalitionStructure = std::vector<Coalition>;

/// Which formula and constants.
struct ReconfigurationParams {
  Duration coalitionTime{600.0};  ///< t_a [s] per source coalition involved
  Duration perAgentTime{100.0};   ///< t_b [s] per atomic agent of the formed coalition
  bool upstreamFormula = false;   ///< use MoreOrg's sum (see file comment)
  /// The paper's defaults (t_a 600 s, t_b 100 s, paper formula).
  static ReconfigurationParams paper() { return {}; }
  /// MoreOrg's defaults (t_a 600 s, t_b 180 s, its formula).
  static ReconfigurationParams upstream() { return {Duration{600.0}, Duration{180.0}, true}; }
};

/// rho(GA, CS), paper formula: 0 if GA already is a coalition of CS; else t_a x (number of
/// coalitions of CS that contribute an agent to GA) + t_b x |GA|.
[[nodiscard]] Duration formationTime(const Coalition& target, const CoalitionStructure& from,
                                     const ReconfigurationParams& params = {});
/// rho(CS_from, CS_to) = sum over GA in CS_to of rho(GA, CS_from) (paper), or the upstream sum.
/// nullopt with the upstream formula if the two structures do not hold the same atomic agents.
[[nodiscard]] std::optional<Duration> reconfigurationTime(const CoalitionStructure& from,
                                                          const CoalitionStructure& to,
                                                          const ReconfigurationParams& params = {});

}  // namespace redplan::orgmodel
