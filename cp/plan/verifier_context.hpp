// SPDX-License-Identifier: BSD-3-Clause
// Internal to the verifier: the state one verification run shares between its check groups
// (times, assignments, motion, model constraints, score), each in its own .cpp.
#pragma once

#include <string>
#include <vector>

#include "cp/mission/mission.hpp"
#include "cp/plan/plan.hpp"
#include "cp/plan/plan_index.hpp"
#include "cp/plan/semantic_options.hpp"
#include "cp/plan/verifier.hpp"

namespace redplan::cp::detail {

/// Everything a check needs, plus the output list.
struct VerifyContext {
  const Mission& mission;
  const Plan& plan;
  const SemanticOptions& options;
  PlanIndex index;
  std::vector<Violation>& out;

  void add(ViolationKind kind, std::string message) const { out.push_back({kind, std::move(message)}); }
  /// Short type name of an agent ("SherpaTT").
  [[nodiscard]] const std::string& typeName(AgentId a) const {
    return mission.poolEntry(mission.agent(a).type).name;
  }
  /// The satisfied assignment of a requirement as agent ids (unknown names and duplicates dropped).
  [[nodiscard]] std::vector<AgentId> assigned(RequirementId r) const;
  /// Whether the requirement is satisfied according to the plan (present and flagged).
  [[nodiscard]] bool satisfied(RequirementId r) const;
};

/// "12.5 s" style time for messages.
std::string seconds(double t);

void checkTimes(const VerifyContext& ctx);
void checkAssignments(const VerifyContext& ctx);
void checkRoutes(const VerifyContext& ctx);
void checkLegs(const VerifyContext& ctx);
void checkModelConstraints(const VerifyContext& ctx);

}  // namespace redplan::cp::detail
