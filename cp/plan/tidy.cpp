// SPDX-License-Identifier: BSD-3-Clause
// The verified tidy-up of a plan (see tidy.hpp).
#include "cp/plan/tidy.hpp"

#include <algorithm>
#include <cmath>

#include "cp/plan/verifier.hpp"

namespace redplan::cp {
namespace {

constexpr double kEps = 1e-6;

/// Does the stay serve a requirement the agent is assigned to (it is there during the whole interval)?
bool serves(const Plan& plan, const std::string& agent, const Stay& stay) {
  for (const auto& r : plan.requirements) {
    if (r.location != stay.location) continue;
    if (std::find(r.agents.begin(), r.agents.end(), agent) == r.agents.end()) continue;
    double from = -1, to = -1;
    for (const auto& t : plan.times) {
      if (t.name == r.from) from = t.time;
      if (t.name == r.to) to = t.time;
    }
    if (from + kEps >= stay.arrival && (!stay.departure || to <= *stay.departure + kEps)) return true;
  }
  return false;
}

/// The leg that brought `agent` to its last stay.
Leg* arrivingLeg(Plan& plan, const std::string& agent, const Stay& before, const Stay& last) {
  for (auto& l : plan.legs) {
    if (l.from != before.location || l.to != last.location) continue;
    if (!before.departure || std::fabs(l.departure - *before.departure) > kEps) continue;
    if (std::fabs(l.arrival - last.arrival) > kEps) continue;
    const bool on = std::find(l.carriers.begin(), l.carriers.end(), agent) != l.carriers.end() ||
                    std::find(l.carried.begin(), l.carried.end(), agent) != l.carried.end();
    if (on) return &l;
  }
  return nullptr;
}

/// The plan's cost block from a verified score.
void takeScore(Plan& plan, const ScoreBreakdown& score) {
  plan.cost.cost = score.cost;
  plan.cost.sat = score.sat;
  plan.cost.saf = score.saf;
  plan.cost.energyKwh = score.energyKwh;
}

/// Verify a changed `plan` and write the verifier's own reliabilities and cost into it (the
/// plan's stated ones are not checked: they belong to the plan before the change).
bool rescore(const Mission& mission, Plan& plan, const SemanticOptions& options) {
  for (auto& r : plan.requirements) r.reliabilityReported = false;
  const bool costReported = plan.costReported;
  plan.costReported = false;
  const auto report = verifyPlan(mission, plan, options);
  plan.costReported = costReported;
  if (!report.valid()) return false;
  for (auto& r : plan.requirements) {
    const auto id = mission.requirementOfFileId(r.id);
    for (const auto& rs : report.score.requirements)
      if (rs.requirement == id) r.reliability = rs.reliability;
    r.reliabilityReported = true;
  }
  takeScore(plan, report.score);
  return true;
}

/// Send idle mobile agents back to their start (tidy.hpp); returns how many.
int dropIdleAgents(const Mission& mission, Plan& plan, const SemanticOptions& options) {
  int dropped = 0;
  for (std::size_t i = 0; i < plan.agents.size(); ++i) {
    const std::string name = plan.agents[i].agent;
    bool carrier = false, carries = false;
    for (const auto& l : plan.legs)
      if (std::find(l.carriers.begin(), l.carriers.end(), name) != l.carriers.end()) {
        carrier = true;
        carries = carries || !l.carried.empty();
      }
    if (!carrier || carries) continue;
    Plan candidate = plan;
    auto& route = candidate.agents[i];
    const std::string start = route.stays.front().location;
    route.stays = {Stay{start, 0.0, std::nullopt}};
    for (auto& r : candidate.requirements)
      if (r.location != start) std::erase(r.agents, name);
    for (auto& l : candidate.legs) std::erase(l.carriers, name);
    std::erase_if(candidate.legs, [](const Leg& l) { return l.carriers.empty() && l.carried.empty(); });
    // Only an agent nothing needs: fulfilment and safety unchanged (a redundant agent that
    // raises SAF is the user's request, e.g. a Pareto point's SAF floor), energy lower.
    if (!rescore(mission, candidate, options) || candidate.cost.cost >= plan.cost.cost - 1e-9 ||
        candidate.cost.sat < plan.cost.sat - 1e-12 || candidate.cost.saf < plan.cost.saf - 1e-12)
      continue;
    plan = std::move(candidate);
    ++dropped;
  }
  return dropped;
}

}  // namespace

TidyResult tidyPlan(const Mission& mission, const Plan& plan, const SemanticOptions& options) {
  TidyResult out{plan, 0, 0};
  Plan& p = out.plan;
  for (bool changed = true; changed;) {
    changed = false;
    for (auto& route : p.agents) {
      if (route.stays.size() < 2) continue;
      const Stay last = route.stays.back();
      const Stay& before = route.stays[route.stays.size() - 2];
      if (serves(p, route.agent, last)) continue;
      Leg* leg = arrivingLeg(p, route.agent, before, last);
      if (leg == nullptr) continue;
      const bool carrier = std::find(leg->carriers.begin(), leg->carriers.end(), route.agent) != leg->carriers.end();
      if (carrier && !leg->carried.empty()) continue;  // someone rides with it: the move may be theirs
      std::erase(leg->carriers, route.agent);
      std::erase(leg->carried, route.agent);
      route.stays.pop_back();
      route.stays.back().departure.reset();
      ++out.removedStays;
      changed = true;
    }
    const auto before = p.legs.size();
    std::erase_if(p.legs, [](const Leg& l) { return l.carriers.empty() && l.carried.empty(); });
    out.removedLegs += static_cast<int>(before - p.legs.size());
  }
  const auto original = verifyPlan(mission, plan, options);
  if (out.removedStays > 0) {
    // Keep the tidied plan only if the verifier agrees and it costs no more than the original.
    const auto tidied = verifyPlan(mission, p, options);
    if (!tidied.valid() || (original.valid() && tidied.score.cost > original.score.cost + 1e-9)) out = {plan, 0, 0};
    else takeScore(p, tidied.score);
  }
  // The idle-rover step compares with the plan's cost block: only for a valid plan.
  if (original.valid()) out.idleAgents = dropIdleAgents(mission, out.plan, options);
  return out;
}

}  // namespace redplan::cp
