// SPDX-License-Identifier: BSD-3-Clause
// Small lookups on the Plan value and the status names of the plan file.
#include "cp/plan/plan.hpp"

namespace redplan::cp {

std::string_view toString(PlanStatus s) {
  switch (s) {
    case PlanStatus::Optimal: return "optimal";
    case PlanStatus::Feasible: return "feasible";
    case PlanStatus::Infeasible: return "infeasible";
    case PlanStatus::Unknown: return "unknown";
  }
  return "unknown";
}

std::optional<PlanStatus> parsePlanStatus(std::string_view s) {
  for (auto st : {PlanStatus::Optimal, PlanStatus::Feasible, PlanStatus::Infeasible, PlanStatus::Unknown}) {
    if (toString(st) == s) return st;
  }
  return std::nullopt;
}

std::optional<double> Plan::timeOf(std::string_view timepoint) const {
  for (const auto& t : times) {
    if (t.name == timepoint) return t.time;
  }
  return std::nullopt;
}

const AgentRoute* Plan::routeOf(std::string_view agent) const {
  for (const auto& r : agents) {
    if (r.agent == agent) return &r;
  }
  return nullptr;
}

}  // namespace redplan::cp
