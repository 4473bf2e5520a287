// SPDX-License-Identifier: BSD-3-Clause
// Name resolution between a Plan (names) and its Mission (ids), shared by scoring, verifier,
// analyser and exporters so that every tool matches the plan's entries the same way.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/strong_id.hpp"
#include "cp/mission/mission.hpp"
#include "cp/plan/plan.hpp"

namespace redplan::cp {

/// Lookups from plan names to mission entities, built once per (mission, plan).
class PlanIndex {
 public:
  PlanIndex(const Mission& mission, const Plan& plan);

  /// Agent id of a name, invalid if unknown.
  [[nodiscard]] AgentId agent(const std::string& name) const;
  /// Location id of a name, invalid if unknown.
  [[nodiscard]] LocationId location(const std::string& name) const;
  /// Time of a mission timepoint in the plan (nullopt if the plan lacks it).
  [[nodiscard]] std::optional<double> time(TimepointIndex t) const;
  /// The plan's entry for a mission requirement (matched by any of its file ids), or null.
  [[nodiscard]] const RequirementAssignment* assignment(RequirementId r) const;
  /// The route of an agent in the plan, or null.
  [[nodiscard]] const AgentRoute* route(AgentId a) const;
  /// Horizon: max time minus min time over the plan's timepoint times (0 if none).
  [[nodiscard]] double horizon() const;

 private:
  std::map<std::string, AgentId> agents_;
  std::vector<std::optional<double>> times_;
  std::vector<const RequirementAssignment*> assignments_;
  std::vector<const AgentRoute*> routes_;
  const Mission& mission_;
};

}  // namespace redplan::cp
