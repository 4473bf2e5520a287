// SPDX-License-Identifier: BSD-3-Clause
// extractPlan: the Plan of a solved MissionModel. Legs: every agent going l -> l' between the
// same two layers forms a group; carried agents get carriers with the fewest transfers
// (carrier_assignment.hpp) and the group is written as one leg per carrier (the carrier and what
// it carries) when that split exists, fits the gap and is connectable, else as one group leg.
// Each leg departs at tau_k, or when its reconfiguration time rho after the last member's arrival
// has passed if that is later, and arrives after the travel time of its slowest mobile member; the LegTiming propagator guarantees group legs fit before
// tau_{k+1}, and split legs are only kept when they fit too. Objectives are recomputed in real numbers from the
// assignment (the model's integer cost only orders solutions).
#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

#include "common/version.hpp"
#include "cp/mission/mission.hpp"
#include "cp/model/carrier_assignment.hpp"
#include "cp/model/mission_vars.hpp"
#include "orgmodel/coalition.hpp"
#include "propagators/leg_timing.hpp"

namespace redplan::cp {

namespace {

/// A leg and the agent indices travelling on it.
struct WrittenLeg {
  Leg leg;
  std::vector<int> members;
};

/// Whether the agents can travel as one group (physically connectable, semantics §3.4), by the
/// organisation model when the instance has one; synthetic instances impose nothing.
bool connectable(const ModelInstance& in, const std::vector<int>& members) {
  if (!in.mission || !in.mission->model()) return true;
  orgmodel::ModelPool pool;
  bool carried = false;
  for (int a : members) {
    const auto& ty = in.types[static_cast<std::size_t>(in.agents[static_cast<std::size_t>(a)].type)];
    pool[ty.iri] += 1;
    carried = carried || !ty.mobile;
  }
  if (!carried) return true;
  orgmodel::CoalitionOptions connectOnly;
  connectOnly.checkCapacity = false;
  connectOnly.checkClassLimits = false;
  return orgmodel::findCoalitionStructure(*in.mission->model(), pool, connectOnly).feasible;
}

/// All legs, layer by layer. Departure = max(tau_k, last member's arrival + rho), rho of the leg's
/// own members, partitioned by the leg each arrived on (the verifier's reading); arrival = departure + the slowest mobile member's
/// travel. With split = true, a group leg becomes one leg per loaded carrier (the carrier and the
/// agents assignment gives it) plus one leg of the carriers that carry nothing, when that fits before tau_k+1 and every sub-group is connectable; else it
/// stays one group leg. Returns nullopt if some group leg no longer fits its gap (only possible
/// after earlier splits changed the coalitions); split = false reproduces the model's timing.
template <class Tau>
std::optional<std::vector<WrittenLeg>> writeLegs(const ModelInstance& in, const std::vector<std::vector<int>>& pos,
                                                 const CarrierAssignment& assignment, const Tau& tau,
                                                 const propagators::LegTimingData& timing, bool split) {
  const int A = static_cast<int>(in.agents.size());
  const int K = static_cast<int>(in.layerOrder.size());
  const int L = static_cast<int>(in.locations.size());
  split = split && (assignment.status == CarrierAssignmentStatus::Assigned ||
                    assignment.status == CarrierAssignmentStatus::PartlyAssigned);
  std::vector<WrittenLeg> out;
  std::vector<int> lastLeg(static_cast<std::size_t>(A), -1);  // leg each agent last arrived on
  std::vector<double> arrivedAt(static_cast<std::size_t>(A), 0.0);  // and when
  auto p = [&](int a, int k) { return pos[static_cast<std::size_t>(a)][static_cast<std::size_t>(k)]; };
  auto mobile = [&](int a) { return in.types[static_cast<std::size_t>(in.agents[static_cast<std::size_t>(a)].type)].mobile; };
  // The leg of `members` going from -> to in gap k.
  auto make = [&](int k, int from, int to, const std::vector<int>& members) {
    WrittenLeg w;
    w.members = members;
    w.leg.from = in.locations[static_cast<std::size_t>(from)];
    w.leg.to = in.locations[static_cast<std::size_t>(to)];
    std::vector<long long> keys;
    int travel = 0;
    double latest = 0.0;  // the reconfiguration starts when the last member has arrived
    for (int a : members) {
      latest = std::max(latest, arrivedAt[static_cast<std::size_t>(a)]);
      const auto& ag = in.agents[static_cast<std::size_t>(a)];
      (mobile(a) ? w.leg.carriers : w.leg.carried).push_back(ag.name);
      if (mobile(a)) travel = std::max(travel, in.travelSeconds(ag.type, from, to));
      keys.push_back(lastLeg[static_cast<std::size_t>(a)] >= 0 ? lastLeg[static_cast<std::size_t>(a)]
                                                               : propagators::startCoalitionKey(a, timing));
    }
    const int rho = propagators::reconfigurationSeconds(keys, timing);
    w.leg.departure = rho > 0 ? std::max(tau(k), latest + rho) : tau(k);
    w.leg.arrival = w.leg.departure + travel;
    return w;
  };
  auto fits = [&](int k, const WrittenLeg& w) { return w.leg.arrival <= tau(k + 1) + 1e-9; };
  for (int k = 0; k + 1 < K; ++k) {
    std::map<int, std::vector<int>> groups;  // from * L + to -> agents
    for (int a = 0; a < A; ++a)
      if (p(a, k) != p(a, k + 1)) groups[p(a, k) * L + p(a, k + 1)].push_back(a);
    std::vector<WrittenLeg> layer;
    for (const auto& [id, members] : groups) {
      const int from = id / L, to = id % L;
      std::vector<WrittenLeg> parts;
      bool ok = split;
      for (int i : members)  // a group leg without a per-carrier packing stays whole
        if (ok && !mobile(i)) ok = assignment.carrierOf[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)] >= 0;
      if (ok) {
        std::vector<int> idle;  // carriers that carry nothing here travel together
        for (int c : members) {
          if (!mobile(c)) continue;
          std::vector<int> sub{c};
          for (int i : members)
            if (!mobile(i) && assignment.carrierOf[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)] == c)
              sub.push_back(i);
          if (sub.size() == 1) {
            idle.push_back(c);
            continue;
          }
          parts.push_back(make(k, from, to, sub));
          ok = ok && fits(k, parts.back()) && connectable(in, sub);
        }
        if (!idle.empty()) {
          parts.push_back(make(k, from, to, idle));
          ok = ok && fits(k, parts.back());
        }
      }
      if (!ok) {
        parts.assign(1, make(k, from, to, members));
        if (split && !fits(k, parts.back())) return std::nullopt;
      }
      for (auto& w : parts) layer.push_back(std::move(w));
    }
    // Arrival legs are updated after the whole layer: departures of gap k see gap k-1's legs.
    for (auto& w : layer) {
      for (int a : w.members) {
        lastLeg[static_cast<std::size_t>(a)] = static_cast<int>(out.size());
        arrivedAt[static_cast<std::size_t>(a)] = w.leg.arrival;
      }
      out.push_back(std::move(w));
    }
  }
  return out;
}

}  // namespace

Plan extractPlan(const MissionVars& model) {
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
  // One leg per timepoint slot is the layered model's restriction unless waypoint layers add more.
  plan.options.legPolicy = in.waypointsPerGap > 0 ? LegPolicy::Free : LegPolicy::OnePerTimepointSlot;
  plan.status = PlanStatus::Feasible;
  auto tau = [&](int layer) { return static_cast<double>(model.times()[in.layerOrder[static_cast<std::size_t>(layer)]].val()); };
  for (std::size_t t = 0; t < static_cast<std::size_t>(in.missionTimepointCount()); ++t)  // no waypoint layer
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
  // Legs, layer by layer, with the timing rule of the LegTiming propagator. Carried agents are
  // first given carriers (carrier_assignment.hpp); a group leg is then written as one leg per
  // carrier where that split exists and still fits the layer gap, else as one group leg.
  propagators::LegTimingData timing;
  timing.locations = L;
  timing.coalitionSeconds = sem.rhoCoalitionSeconds();
  timing.agentSeconds = sem.rhoAgentSeconds();
  timing.upstreamFormula = sem.rho == RhoVariant::Upstream;
  for (const auto& ag : in.agents) timing.startGroup.push_back(ag.startGroup);
  std::vector<std::vector<int>> positions(static_cast<std::size_t>(A), std::vector<int>(static_cast<std::size_t>(K)));
  for (int a = 0; a < A; ++a)
    for (int k = 0; k < K; ++k) positions[static_cast<std::size_t>(a)][static_cast<std::size_t>(k)] = model.position(a, k).val();
  const CarrierAssignment assignment = assignCarriers(in, positions);
  auto legs = writeLegs(in, positions, assignment, tau, timing, true);
  if (!legs) legs = writeLegs(in, positions, assignment, tau, timing, false);  // group legs always fit
  std::vector<AgentRoute> routes(static_cast<std::size_t>(A));
  for (int a = 0; a < A; ++a) {
    const auto& ag = in.agents[static_cast<std::size_t>(a)];
    routes[static_cast<std::size_t>(a)].agent = ag.name;
    routes[static_cast<std::size_t>(a)].type = in.types[static_cast<std::size_t>(ag.type)].iri;
    routes[static_cast<std::size_t>(a)].stays.push_back({in.locations[static_cast<std::size_t>(positions[static_cast<std::size_t>(a)][0])], 0.0, std::nullopt});
  }
  for (const auto& w : *legs) {
    for (int a : w.members) {
      auto& stays = routes[static_cast<std::size_t>(a)].stays;
      stays.back().departure = w.leg.departure;
      stays.push_back({w.leg.to, w.leg.arrival, std::nullopt});
    }
    plan.legs.push_back(w.leg);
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
