// SPDX-License-Identifier: BSD-3-Clause
// Name resolution between a Plan and its Mission (see plan_index.hpp).
#include "cp/plan/plan_index.hpp"

#include <algorithm>

namespace redplan::cp {

PlanIndex::PlanIndex(const Mission& mission, const Plan& plan) : mission_(mission) {
  for (const auto& a : mission.agents()) agents_.emplace(a.name, a.id);
  times_.resize(mission.timepoints().size());
  for (const auto& t : plan.times) {
    const auto id = mission.findTimepoint(t.name);
    if (id.valid()) times_[id.index()] = t.time;
  }
  assignments_.assign(mission.requirements().size(), nullptr);
  for (const auto& ra : plan.requirements) {
    const auto id = mission.requirementOfFileId(ra.id);
    if (id.valid() && assignments_[id.index()] == nullptr) assignments_[id.index()] = &ra;
  }
  routes_.assign(mission.agents().size(), nullptr);
  for (const auto& r : plan.agents) {
    const auto id = agent(r.agent);
    if (id.valid() && routes_[id.index()] == nullptr) routes_[id.index()] = &r;
  }
}

AgentId PlanIndex::agent(const std::string& name) const {
  auto it = agents_.find(name);
  return it == agents_.end() ? AgentId() : it->second;
}

LocationId PlanIndex::location(const std::string& name) const { return mission_.findLocation(name); }

std::optional<double> PlanIndex::time(TimepointIndex t) const {
  if (!t.valid() || t.index() >= times_.size()) return std::nullopt;
  return times_[t.index()];
}

const RequirementAssignment* PlanIndex::assignment(RequirementId r) const {
  return r.valid() && r.index() < assignments_.size() ? assignments_[r.index()] : nullptr;
}

const AgentRoute* PlanIndex::route(AgentId a) const {
  return a.valid() && a.index() < routes_.size() ? routes_[a.index()] : nullptr;
}

double PlanIndex::horizon() const {
  double lo = 0.0, hi = 0.0;
  bool any = false;
  for (const auto& t : times_) {
    if (!t) continue;
    lo = any ? std::min(lo, *t) : *t;
    hi = any ? std::max(hi, *t) : *t;
    any = true;
  }
  return any ? hi - lo : 0.0;
}

}  // namespace redplan::cp
