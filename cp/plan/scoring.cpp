// SPDX-License-Identifier: BSD-3-Clause
// SAT, SAF, E, cost and the E_max rule (semantics §4; rule in scoring.hpp). Uses only the
// organisation-model queries and the mission value.
#include "cp/plan/scoring.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "cp/plan/plan_index.hpp"
#include "orgmodel/agent_properties.hpp"
#include "orgmodel/reliability.hpp"
#include "orgmodel/support.hpp"
#include "orgmodel/vocabulary.hpp"

namespace redplan::cp {
namespace {

double powerOf(const Mission& mission, AgentTypeId t) {
  return orgmodel::atomicProperty(*mission.model(), mission.poolEntry(t).type,
                                  orgmodel::vocab::kNominalPowerConsumption, 0.0);
}

}  // namespace

double deriveEMaxKwh(const Mission& mission, const SemanticOptions& options) {
  const auto used = mission.usedLocations();
  double dMax = 0.0;
  for (auto a : used) {
    for (auto b : used) dMax = std::max(dMax, mission.distance(a, b).value);
  }
  double vMin = std::numeric_limits<double>::infinity();
  double power = 0.0;
  for (const auto& agent : mission.agents()) {
    if (!agent.available()) continue;
    power += powerOf(mission, agent.type);
    const double v = mission.velocity(agent.type);
    if (agent.mobile && v > 0.0) vMin = std::min(vMin, v);
  }
  const double crossing = std::isfinite(vMin) ? dMax / vMin : 0.0;
  const double slots = mission.timepoints().empty() ? 0.0 : double(mission.timepoints().size() - 1);
  const double hRef = slots * (std::max(options.minActivitySeconds, 1.0) + crossing);
  return power * hRef / 3.6e6;
}

double eMaxKwh(const Mission& mission, const SemanticOptions& options) {
  return options.eMaxKwh ? *options.eMaxKwh : deriveEMaxKwh(mission, options);
}

double requirementReliability(const Mission& mission, const Requirement& requirement,
                              const std::vector<AgentId>& agents, double ts, double te) {
  const auto& model = *mission.model();
  orgmodel::ModelPool pool;
  for (auto a : agents) pool[mission.poolEntry(mission.agent(a).type).type] += 1;
  orgmodel::ModelPool named;
  for (std::size_t t = 0; t < requirement.minCount.size(); ++t) {
    if (requirement.minCount[t] > 0) named[mission.pool()[t].type] = requirement.minCount[t];
  }
  const std::set<orgmodel::Iri> fs(requirement.functionalities.begin(), requirement.functionalities.end());
  const auto req = orgmodel::requirementOf(model, fs, named);
  orgmodel::ReliabilityOptions ro;
  ro.start = Duration(ts);
  ro.end = Duration(std::max(ts, te));
  return orgmodel::reliability(model, pool, req, ro).value;
}

std::vector<AgentId> participatingAgents(const Mission& mission, const Plan& plan) {
  PlanIndex index(mission, plan);
  std::vector<bool> part(mission.agents().size(), false);
  for (const auto& r : mission.requirements()) {
    if (r.start) continue;
    if (const auto* ra = index.assignment(r.id)) {
      if (!ra->satisfied) continue;
      for (const auto& n : ra->agents) {
        if (auto a = index.agent(n); a.valid()) part[a.index()] = true;
      }
    }
  }
  for (const auto& leg : plan.legs) {
    for (const auto* group : {&leg.carriers, &leg.carried}) {
      for (const auto& n : *group) {
        if (auto a = index.agent(n); a.valid()) part[a.index()] = true;
      }
    }
  }
  std::vector<AgentId> out;
  for (std::size_t i = 0; i < part.size(); ++i) {
    if (part[i]) out.push_back(AgentId(static_cast<std::int32_t>(i)));
  }
  return out;
}

ScoreBreakdown scorePlan(const Mission& mission, const Plan& plan, const SemanticOptions& options) {
  PlanIndex index(mission, plan);
  ScoreBreakdown s;
  s.horizonSeconds = index.horizon();
  std::size_t satisfied = 0;
  bool anySatisfied = false;
  for (const auto& r : mission.requirements()) {
    RequirementScore rs;
    rs.requirement = r.id;
    const auto* ra = index.assignment(r.id);
    if (ra != nullptr && ra->satisfied) {
      rs.satisfied = true;
      ++satisfied;
      std::vector<AgentId> agents;
      for (const auto& n : ra->agents) {
        if (auto a = index.agent(n); a.valid()) agents.push_back(a);
      }
      const double ts = index.time(r.from).value_or(0.0);
      const double te = index.time(r.to).value_or(ts);
      rs.reliability = requirementReliability(mission, r, agents, ts, te);
      // Start requirements only say where agents begin: they carry no task and are left out of
      // SAF (docs/semantics-notes.md "Safety"), as upstream's first layer is.
      if (!r.start) {
        s.saf = anySatisfied ? std::min(s.saf, rs.reliability) : rs.reliability;
        anySatisfied = true;
      }
    }
    s.requirements.push_back(rs);
  }
  if (!anySatisfied) s.saf = 1.0;
  s.sat = mission.requirements().empty() ? 1.0 : double(satisfied) / double(mission.requirements().size());
  for (auto a : participatingAgents(mission, plan)) {
    AgentEnergy e;
    e.agent = mission.agent(a).name;
    e.powerWatts = powerOf(mission, mission.agent(a).type);
    e.energyKwh = e.powerWatts * s.horizonSeconds / 3.6e6;
    s.energyKwh += e.energyKwh;
    s.agents.push_back(std::move(e));
  }
  s.eMaxDerived = !options.eMaxKwh.has_value();
  s.eMaxKwh = eMaxKwh(mission, options);
  const double normalised = s.eMaxKwh > 0.0 ? s.energyKwh / s.eMaxKwh : 0.0;
  s.cost = options.alpha * normalised + options.beta * s.sat + options.epsilon * s.saf;
  return s;
}

}  // namespace redplan::cp
