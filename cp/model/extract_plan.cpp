// SPDX-License-Identifier: BSD-3-Clause
// extractPlan: the Plan of a solved MissionModel. Legs are the groups of agents that go l -> l'
// between the same two layers; each departs at tau_k plus its reconfiguration time rho and
// arrives after the travel time of its slowest mobile member, which the LegTiming propagator
// guarantees to fit before tau_{k+1}. Objectives are recomputed in real numbers from the
// assignment (the model's integer cost only orders solutions).
#include <algorithm>
#include <cmath>
#include <map>

#include "common/version.hpp"
#include "cp/model/mission_model.hpp"
#include "propagators/leg_timing.hpp"

namespace redplan::cp {

Plan extractPlan(const MissionModel& model) {
  const ModelInstance& in = model.instance();
  const auto& sem = in.options.semantics;
  const int A = static_cast<int>(in.agents.size());
  const int K = static_cast<int>(in.layerOrder.size());
  const int L = static_cast<int>(in.locations.size());
  const int R = static_cast<int>(in.requirements.size());
  const int T = static_cast<int>(in.types.size());
  Plan plan;
  plan.generator = std::string("redplan ") + versionString();
  plan.missionFile = in.missionFile;
  plan.options = sem;
  plan.options.legPolicy = LegPolicy::OnePerTimepointSlot;  // the layered model's restriction
  plan.status = PlanStatus::Feasible;
  auto tau = [&](int layer) { return static_cast<double>(model.times()[in.layerOrder[static_cast<std::size_t>(layer)]].val()); };
  for (std::size_t t = 0; t < in.timepoints.size(); ++t)
    plan.times.push_back({in.timepoints[t], static_cast<double>(model.times()[static_cast<int>(t)].val())});
  // Requirements.
  double saf = 1.0;
  bool anySatisfied = false;
  int satisfied = 0;
  for (int r = 0; r < R; ++r) {
    const auto& req = in.requirements[static_cast<std::size_t>(r)];
    RequirementAssignment ra;
    ra.id = req.id;
    ra.location = in.locations[static_cast<std::size_t>(req.location)];
    ra.from = in.timepoints[static_cast<std::size_t>(req.from)];
    ra.to = in.timepoints[static_cast<std::size_t>(req.to)];
    ra.satisfied = model.satisfied()[r].val() == 1;
    std::vector<int> counts(static_cast<std::size_t>(T), 0);
    for (int a = 0; a < A; ++a)
      if (model.assigned(r, a).val() == 1) {
        ra.agents.push_back(in.agents[static_cast<std::size_t>(a)].name);
        ++counts[static_cast<std::size_t>(in.agents[static_cast<std::size_t>(a)].type)];
      }
    ra.reliability = in.reliability(r, counts, model.times()[req.from].val(), model.times()[req.to].val());
    if (ra.satisfied) {
      ++satisfied;
      if (!req.start) {  // start requirements are not part of SAF (docs/semantics-notes.md)
        saf = anySatisfied ? std::min(saf, ra.reliability) : ra.reliability;
        anySatisfied = true;
      }
    }
    plan.requirements.push_back(std::move(ra));
  }
  // Legs, layer by layer, with the timing rule of the LegTiming propagator.
  propagators::LegTimingData timing;
  timing.locations = L;
  timing.coalitionSeconds = sem.rhoCoalitionSeconds();
  timing.agentSeconds = sem.rhoAgentSeconds();
  timing.upstreamFormula = sem.rho == RhoVariant::Upstream;
  auto pos = [&](int a, int k) { return model.position(a, k).val(); };
  // arrival[a]: time the agent reached its current location; routes built alongside.
  std::vector<AgentRoute> routes(static_cast<std::size_t>(A));
  for (int a = 0; a < A; ++a) {
    const auto& ag = in.agents[static_cast<std::size_t>(a)];
    routes[static_cast<std::size_t>(a)].agent = ag.name;
    routes[static_cast<std::size_t>(a)].type = in.types[static_cast<std::size_t>(ag.type)].iri;
    routes[static_cast<std::size_t>(a)].stays.push_back({in.locations[static_cast<std::size_t>(pos(a, 0))], 0.0, std::nullopt});
  }
  for (int k = 0; k + 1 < K; ++k) {
    std::map<int, std::vector<int>> groups;  // leg -> agents
    for (int a = 0; a < A; ++a)
      if (pos(a, k) != pos(a, k + 1)) groups[pos(a, k) * L + pos(a, k + 1)].push_back(a);
    for (const auto& [legId, members] : groups) {
      const int from = legId / L, to = legId % L;
      std::vector<long long> keys;
      int travel = 0;
      Leg leg;
      leg.from = in.locations[static_cast<std::size_t>(from)];
      leg.to = in.locations[static_cast<std::size_t>(to)];
      for (int a : members) {
        const auto& ag = in.agents[static_cast<std::size_t>(a)];
        const bool mobile = in.types[static_cast<std::size_t>(ag.type)].mobile;
        (mobile ? leg.carriers : leg.carried).push_back(ag.name);
        if (mobile) travel = std::max(travel, in.travelSeconds(ag.type, from, to));
        long long key = -1 - a;
        for (int j = k - 1; j >= 0; --j)
          if (pos(a, j) != pos(a, j + 1)) {
            key = (static_cast<long long>(j) * L + pos(a, j)) * L + pos(a, j + 1);
            break;
          }
        keys.push_back(key);
      }
      leg.departure = tau(k) + propagators::reconfigurationSeconds(keys, timing);
      leg.arrival = leg.departure + travel;
      for (int a : members) {
        auto& stays = routes[static_cast<std::size_t>(a)].stays;
        stays.back().departure = leg.departure;
        stays.push_back({leg.to, leg.arrival, std::nullopt});
      }
      plan.legs.push_back(std::move(leg));
    }
  }
  plan.agents = std::move(routes);
  // Objectives.
  const double horizon = static_cast<double>(model.horizon().val());
  double watts = 0.0;
  for (int a = 0; a < A; ++a)
    if (model.used()[a].val() == 1) watts += in.types[static_cast<std::size_t>(in.agents[static_cast<std::size_t>(a)].type)].powerWatts;
  plan.cost.energyKwh = watts * horizon / 3.6e6;
  plan.cost.eMaxKwh = in.eMaxKwh;
  plan.cost.sat = R > 0 ? static_cast<double>(satisfied) / R : 1.0;
  plan.cost.saf = anySatisfied ? saf : 1.0;
  plan.cost.cost = sem.alpha * (in.eMaxKwh > 0 ? plan.cost.energyKwh / in.eMaxKwh : 0.0) + sem.beta * plan.cost.sat +
                   sem.epsilon * plan.cost.saf;
  return plan;
}

}  // namespace redplan::cp
