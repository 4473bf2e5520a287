// SPDX-License-Identifier: BSD-3-Clause
// Coalition feasibility (semantics §1, §3.4): can a set of co-located agents split into groups
// that are each physically connectable, support MoveTo, and carry their immobile members within
// capacity (sum of tcon <= sum of tcap of the mobile members) and within per-class carrying limits?
// A memoised search over multisets; the first structure found is returned as a certificate.
#pragma once

#include <vector>

#include "orgmodel/agent_pool.hpp"
#include "orgmodel/organization_model.hpp"

namespace redplan::orgmodel {

/// What a group must satisfy besides MoveTo support and connectability.
struct CoalitionOptions {
  bool checkCapacity = true;     ///< immobile members' tcon <= mobile members' tcap
  bool checkClassLimits = true;  ///< per-class hasTransportCapacity limits of the carriers
};

/// Outcome of the search.
struct CoalitionResult {
  bool feasible = false;             ///< a structure exists
  std::vector<ModelPool> coalitions; ///< one feasible structure (empty if infeasible or pool empty)
};

/// Whether one group can travel on its own under the options.
[[nodiscard]] bool isFeasibleCoalition(const OrganizationModel& model, const ModelPool& group,
                                       const CoalitionOptions& options = {});
/// Whether every immobile member of the group can be carried by its mobile members (capacity and
/// class limits per the options); true if it has no immobile member.
[[nodiscard]] bool canCarry(const OrganizationModel& model, const ModelPool& group,
                            const CoalitionOptions& options = {});
/// Find a partition of the pool into feasible coalitions. An empty pool is feasible (no groups).
[[nodiscard]] CoalitionResult findCoalitionStructure(const OrganizationModel& model, const ModelPool& pool,
                                                     const CoalitionOptions& options = {});

}  // namespace redplan::orgmodel
