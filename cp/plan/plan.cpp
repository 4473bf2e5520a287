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
    case PlanStatus::OptimalUnderRestriction: return "optimal-under-restriction";
    case PlanStatus::InfeasibleUnderRestriction: return "infeasible-under-restriction";
  }
  return "unknown";
}

std::optional<PlanStatus> parsePlanStatus(std::string_view s) {
  for (auto st : {PlanStatus::Optimal, PlanStatus::Feasible, PlanStatus::Infeasible, PlanStatus::Unknown,
                  PlanStatus::OptimalUnderRestriction, PlanStatus::InfeasibleUnderRestriction}) {
    if (toString(st) == s) return st;
  }
  return std::nullopt;
}

PlanStatus exhaustedPlanStatus(bool plan, bool restricted) {
  if (plan) return restricted ? PlanStatus::OptimalUnderRestriction : PlanStatus::Optimal;
  return restricted ? PlanStatus::InfeasibleUnderRestriction : PlanStatus::Infeasible;
}

bool carriesNoPlan(PlanStatus s) {
  return s == PlanStatus::Infeasible || s == PlanStatus::Unknown || s == PlanStatus::InfeasibleUnderRestriction;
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
