// SPDX-License-Identifier: BSD-3-Clause
// Verifier checks of routes and legs (semantics §3.3/§3.4): start location at time 0, one place
// at a time, every movement on exactly one leg, mobile agents move themselves, immobile ones are
// carried within capacity and per-class limits and can dock to a carrier, travel time at least
// distance / v of the slowest carrier, departure after reconfiguration (rho), leg policy.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "cp/plan/verifier_context.hpp"
#include "orgmodel/agent_properties.hpp"
#include "orgmodel/coalition.hpp"
#include "orgmodel/connectivity.hpp"
#include "orgmodel/reconfiguration.hpp"

namespace redplan::cp::detail {
namespace {

bool near(double a, double b) { return std::fabs(a - b) <= kTimeTolerance * std::max(1.0, std::fabs(b)); }

std::string legName(const Leg& leg) {
  return fmt::format("leg {}->{} [{}, {}]", leg.from, leg.to, seconds(leg.departure), seconds(leg.arrival));
}

/// Can `carried` dock to at least one carrier (some pair of compatible interface slots)? Models
/// without any interface compatibility information impose nothing.
bool canDock(const orgmodel::OrganizationModel& model, const orgmodel::Iri& carried,
             const std::vector<orgmodel::Iri>& carriers) {
  if (model.compatible.empty()) return true;
  const auto mine = orgmodel::interfaceSlots(model, carried);
  for (const auto& c : carriers) {
    for (const auto& [a, na] : orgmodel::interfaceSlots(model, c)) {
      for (const auto& [b, nb] : mine) {
        if (na > 0 && nb > 0 && orgmodel::interfacesCompatible(model, a, b)) return true;
      }
    }
  }
  return false;
}

/// Index of the leg matching a movement of `agent` (or -1).
int findLeg(const Plan& plan, const std::string& agent, const Stay& from, const Stay& to) {
  for (std::size_t i = 0; i < plan.legs.size(); ++i) {
    const auto& l = plan.legs[i];
    if (l.from != from.location || l.to != to.location || !from.departure) continue;
    if (!near(l.departure, *from.departure) || !near(l.arrival, to.arrival)) continue;
    const bool member = std::find(l.carriers.begin(), l.carriers.end(), agent) != l.carriers.end() ||
                        std::find(l.carried.begin(), l.carried.end(), agent) != l.carried.end();
    if (member) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace

void checkRoutes(const VerifyContext& ctx) {
  const auto& m = ctx.mission;
  for (const auto& route : ctx.plan.agents) {
    const auto a = ctx.index.agent(route.agent);
    if (!a.valid()) continue;
    const auto& agent = m.agent(a);
    if (!agent.available()) {
      ctx.add(ViolationKind::UnavailableAgent, fmt::format("agent {} has a route but no start requirement names it", agent.name));
      continue;
    }
    if (route.stays.empty()) {
      ctx.add(ViolationKind::RouteStart, fmt::format("agent {}: empty route", agent.name));
      continue;
    }
    const auto& first = route.stays.front();
    const auto& start = m.location(agent.start).name;
    if (first.location != start || std::fabs(first.arrival) > kTimeTolerance) {
      ctx.add(ViolationKind::RouteStart, fmt::format("agent {}: route starts at {} at {}, expected {} at 0 s", agent.name,
                                                     first.location, seconds(first.arrival), start));
    }
    for (std::size_t k = 0; k < route.stays.size(); ++k) {
      const auto& s = route.stays[k];
      if (s.departure && *s.departure < s.arrival - kTimeTolerance) {
        ctx.add(ViolationKind::RouteOrder, fmt::format("agent {}: stay {} at {} departs ({}) before it arrives ({})", agent.name,
                                                       k, s.location, seconds(*s.departure), seconds(s.arrival)));
      }
      if (k + 1 == route.stays.size()) break;
      const auto& n = route.stays[k + 1];
      if (!s.departure) {
        ctx.add(ViolationKind::RouteOrder, fmt::format("agent {}: stay {} at {} has no departure but is followed by {}",
                                                       agent.name, k, s.location, n.location));
      } else if (n.arrival < *s.departure - kTimeTolerance) {
        ctx.add(ViolationKind::RouteOrder, fmt::format("agent {}: arrives at {} ({}) before leaving {} ({})", agent.name,
                                                       n.location, seconds(n.arrival), s.location, seconds(*s.departure)));
      }
      if (n.location == s.location) {
        ctx.add(ViolationKind::RouteOrder, fmt::format("agent {}: consecutive stays {} and {} are both at {}", agent.name, k,
                                                       k + 1, s.location));
      }
    }
  }
}

void checkLegs(const VerifyContext& ctx) {
  const auto& m = ctx.mission;
  const auto& model = *m.model();
  const auto& plan = ctx.plan;
  // Every movement of every route must lie on a leg that lists the agent.
  std::vector<std::set<std::string>> matched(plan.legs.size());
  // arrivalLeg[agent][stay index] = index of the leg it arrived on (-1: start stay)
  std::map<std::string, std::vector<int>> arrivalLeg;
  for (const auto& route : plan.agents) {
    auto& arr = arrivalLeg[route.agent];
    arr.assign(route.stays.size(), -1);
    for (std::size_t k = 0; k + 1 < route.stays.size(); ++k) {
      const auto& s = route.stays[k];
      const auto& n = route.stays[k + 1];
      if (!s.departure) continue;  // reported by checkRoutes
      const int leg = findLeg(plan, route.agent, s, n);
      if (leg < 0) {
        ctx.add(ViolationKind::LegMismatch, fmt::format("agent {} moves {}->{} [{}, {}] on no leg that lists it", route.agent,
                                                        s.location, n.location, seconds(*s.departure), seconds(n.arrival)));
        continue;
      }
      arr[k + 1] = leg;
      matched[static_cast<std::size_t>(leg)].insert(route.agent);
    }
  }
  const orgmodel::ReconfigurationParams rho = ctx.options.rho == RhoVariant::Paper
                                                  ? orgmodel::ReconfigurationParams::paper()
                                                  : orgmodel::ReconfigurationParams::upstream();
  for (std::size_t i = 0; i < plan.legs.size(); ++i) {
    const auto& leg = plan.legs[i];
    const std::string what = legName(leg);
    const auto from = m.findLocation(leg.from), to = m.findLocation(leg.to);
    if (!from.valid() || !to.valid()) continue;  // reported by checkNames
    if (from == to) ctx.add(ViolationKind::LegMismatch, what + ": starts and ends at the same location");
    std::set<std::string> members;
    for (const auto* group : {&leg.carriers, &leg.carried}) {
      for (const auto& n : *group) {
        if (!members.insert(n).second) ctx.add(ViolationKind::LegMismatch, fmt::format("{}: {} listed twice", what, n));
        if (ctx.index.agent(n).valid() && matched[i].count(n) == 0) {
          ctx.add(ViolationKind::LegMismatch, fmt::format("{}: {} has no such movement in its route", what, n));
        }
      }
    }
    // Carriers move themselves: they must be mobile. Immobile agents must be carried.
    std::vector<orgmodel::Iri> carrierTypes;
    double capacity = 0.0, slowest = std::numeric_limits<double>::infinity();
    double minTravel = 0.0;
    std::string slowestName;
    for (const auto& n : leg.carriers) {
      const auto a = ctx.index.agent(n);
      if (!a.valid()) continue;
      const auto& pe = m.poolEntry(m.agent(a).type);
      if (!pe.mobile) {
        ctx.add(ViolationKind::SelfMobility, fmt::format("{}: {} is immobile and cannot move itself", what, n));
        continue;
      }
      carrierTypes.push_back(pe.type);
      capacity += orgmodel::atomicProperties(model, pe.type).transportCapacity;
      const double t = m.travelTime(pe.id, from, to).value;
      if (t > minTravel || slowestName.empty()) {
        minTravel = std::max(minTravel, t);
        slowest = m.velocity(pe.id);
        slowestName = n;
      }
    }
    double demand = 0.0;
    for (const auto& n : leg.carried) {
      const auto a = ctx.index.agent(n);
      if (!a.valid()) continue;
      const auto& type = m.poolEntry(m.agent(a).type).type;
      demand += orgmodel::atomicProperties(model, type).transportDemand;
      if (!carrierTypes.empty() && !canDock(model, type, carrierTypes)) {
        ctx.add(ViolationKind::Connectivity, fmt::format("{}: {} has no interface compatible with any carrier", what, n));
      }
    }
    // The whole travelling group must split into physically connectable groups that each move
    // (semantics §3.4); capacity and class limits are checked below with their own messages.
    if (!leg.carried.empty() && !carrierTypes.empty()) {
      orgmodel::ModelPool travelling;
      for (const auto* group : {&leg.carriers, &leg.carried}) {
        for (const auto& n : *group) {
          if (const auto a = ctx.index.agent(n); a.valid()) travelling[m.poolEntry(m.agent(a).type).type] += 1;
        }
      }
      orgmodel::CoalitionOptions connectOnly;
      connectOnly.checkCapacity = false;
      connectOnly.checkClassLimits = false;
      if (!orgmodel::findCoalitionStructure(model, travelling, connectOnly).feasible) {
        ctx.add(ViolationKind::Connectivity,
                fmt::format("{}: the travelling agents cannot be split into connectable groups that each move", what));
      }
    }
    if (!leg.carried.empty() && carrierTypes.empty()) {
      ctx.add(ViolationKind::TransportCapacity, fmt::format("{}: {} carried agents but no mobile carrier", what, leg.carried.size()));
    } else if (demand > capacity + 1e-9) {
      ctx.add(ViolationKind::TransportCapacity, fmt::format("{}: carried demand {:g} exceeds the carriers' capacity {:g}", what,
                                                            demand, capacity));
    }
    // Per-class limits: for every class some carrier limits, the carried members of that class
    // must fit the sum of the limits (a carrier without a limit for the class adds its capacity).
    std::set<orgmodel::Iri> limited;
    for (const auto& t : carrierTypes) {
      for (const auto& [cls, k] : model.agentTypes.at(t).transportLimits) limited.insert(cls);
    }
    for (const auto& cls : limited) {
      double allowed = 0.0;
      for (const auto& t : carrierTypes) {
        const auto& limits = model.agentTypes.at(t).transportLimits;
        auto it = limits.find(cls);
        allowed += it != limits.end() ? double(it->second) : orgmodel::atomicProperties(model, t).transportCapacity;
      }
      std::size_t count = 0;
      for (const auto& n : leg.carried) {
        const auto a = ctx.index.agent(n);
        if (a.valid() && model.isSubClassOf(m.poolEntry(m.agent(a).type).type, cls)) ++count;
      }
      if (double(count) > allowed + 1e-9) {
        ctx.add(ViolationKind::ClassLimit, fmt::format("{}: {} {} carried, the carriers take at most {:g}", what, count,
                                                       model.shortName(cls), allowed));
      }
    }
    if (!slowestName.empty() && !std::isfinite(minTravel)) {
      // A carrier that cannot move (velocity 0) makes every leg infinitely long; written as a
      // comparison with infinity the check below would read inf - inf and pass.
      ctx.add(ViolationKind::TravelTime, fmt::format("{}: {} cannot move (velocity {:g} m/s), no arrival time is "
                                                     "reachable", what, slowestName, slowest));
    } else if (!slowestName.empty() &&
               leg.arrival - leg.departure < minTravel - kTimeTolerance * std::max(1.0, minTravel)) {
      ctx.add(ViolationKind::TravelTime, fmt::format("{}: takes {}, at least {} needed at {:g} m/s ({})", what,
                                                     seconds(leg.arrival - leg.departure), seconds(minTravel), slowest,
                                                     slowestName));
    } else if (leg.arrival < leg.departure - kTimeTolerance) {
      ctx.add(ViolationKind::TravelTime, what + ": arrives before it departs");
    }
    // Reconfiguration: the departing group is formed from the groups its members arrived with.
    std::map<int, orgmodel::Coalition> byArrival;  // arrival leg (or -1 - agent index for a start stay)
    double latestArrival = 0.0;
    orgmodel::Coalition group;
    // Start stays get keys -1, -2, ...: each start agent is its own coalition, except the agents
    // of a start requirement marked <start-coalition/>, which start docked as one (one key each
    // such requirement, below every per-agent key).
    int startKey = 0;
    const int docked = -1 - static_cast<int>(m.agents().size());
    for (const auto& n : members) {
      const auto* route = plan.routeOf(n);
      if (route == nullptr) continue;
      for (std::size_t k = 0; k + 1 < route->stays.size(); ++k) {
        const auto& s = route->stays[k];
        if (s.location != leg.from || !s.departure || !near(*s.departure, leg.departure)) continue;
        const int arrivedOn = arrivalLeg[n][k];
        int key = arrivedOn;
        if (arrivedOn < 0) {
          const auto a = ctx.index.agent(n);
          const auto sr = a.valid() ? m.agent(a).startRequirement : RequirementId{};
          key = k == 0 && sr.valid() && m.requirement(sr).startCoalition ? docked - sr.value : --startKey;
        }
        byArrival[key].insert(n);
        latestArrival = std::max(latestArrival, s.arrival);
        group.insert(n);
        break;
      }
    }
    if (byArrival.size() > 1) {
      orgmodel::CoalitionStructure cs;
      for (auto& [k, c] : byArrival) cs.push_back(c);
      const double need = orgmodel::formationTime(group, cs, rho).value;
      if (leg.departure < latestArrival + need - kTimeTolerance) {
        ctx.add(ViolationKind::Reconfiguration,
                fmt::format("{}: group of {} formed from {} coalitions at {} needs rho {} after the last arrival at {}", what,
                            group.size(), cs.size(), leg.from, seconds(need), seconds(latestArrival)));
      }
    }
  }
  if (ctx.options.legPolicy == LegPolicy::OnePerTimepointSlot) {
    std::vector<double> times;
    for (const auto& t : plan.times) times.push_back(t.time);
    std::sort(times.begin(), times.end());
    times.erase(std::unique(times.begin(), times.end(), [](double a, double b) { return near(a, b); }), times.end());
    for (const auto& route : plan.agents) {
      std::map<long, int> perSlot;
      for (std::size_t k = 0; k + 1 < route.stays.size(); ++k) {
        if (!route.stays[k].departure) continue;
        const double d = *route.stays[k].departure + kTimeTolerance;
        const long slot = std::upper_bound(times.begin(), times.end(), d) - times.begin();
        if (++perSlot[slot] == 2) {
          ctx.add(ViolationKind::LegPolicy, fmt::format("agent {}: more than one leg between consecutive timepoints "
                                                        "(leg policy one-per-timepoint-slot)", route.agent));
        }
      }
    }
  }
}

}  // namespace redplan::cp::detail
