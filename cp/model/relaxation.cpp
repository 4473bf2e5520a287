// SPDX-License-Identifier: BSD-3-Clause
// The carry-free relaxation (relaxation.hpp; docs/design/model.md, "Proof by relaxation").
#include "cp/model/relaxation.hpp"

#include <algorithm>
#include <limits>

#include "cp/model/restrictions.hpp"
#include "propagators/leg_timing.hpp"

namespace redplan::cp {

std::shared_ptr<const ModelInstance> carryFreeRelaxation(const ModelInstance& in, std::string* why) {
  auto fail = [&](const char* reason) -> std::shared_ptr<const ModelInstance> {
    if (why != nullptr) *why = reason;
    return nullptr;
  };
  if (in.waypointsPerGap > 0 || in.missionTimepointCount() != static_cast<int>(in.timepoints.size()))
    return fail("the instance has waypoint layers");
  // The carriers: available mobile agents with a capacity. An immobile agent on a leg travels no
  // faster than the slowest carrier on it, so no faster than the fastest carrier of the pool.
  // An agent that demands no capacity may ride with any mobile agent: then every one is a carrier.
  const bool freeRiders = std::any_of(in.types.begin(), in.types.end(), [](const ModelAgentType& t) {
    return !t.mobile && t.demand <= 0;
  });
  std::vector<int> carriers;
  double fastest = 0.0;
  for (int a = 0; a < in.agentCount(); ++a) {
    const auto& ty = in.typeOf(a);
    if (!ty.mobile || (ty.capacity <= 0 && !freeRiders) || ty.velocity <= 0) continue;
    carriers.push_back(a);
    fastest = std::max(fastest, ty.velocity);
  }
  // The rho of an immobile agent's first departure: it leaves its start stay (its own coalition
  // unless it starts docked) with at least one carrier from another coalition, so the group has
  // at least two coalitions and two agents (the smallest rho of semantics §1, either formula).
  propagators::LegTimingData rho;
  rho.coalitionSeconds = in.options.semantics.rhoCoalitionSeconds();
  rho.agentSeconds = in.options.semantics.rhoAgentSeconds();
  rho.upstreamFormula = in.options.semantics.rho == RhoVariant::Upstream;
  const int dockingSeconds = propagators::reconfigurationSeconds({1, 2}, rho);

  ModelInstance out = in;
  for (auto& ty : out.types) {
    if (!ty.mobile && fastest > 0) {
      ty.mobile = true;
      ty.velocity = fastest;
      ty.relaxedCarried = true;
    }
    // Nobody is carried in the relaxation; a carrier keeps its capacity only to be known as one
    // (an agent that moves there on its own makes some carrier take part, mission_vars.cpp).
    std::fill(ty.limitMember.begin(), ty.limitMember.end(), 0);
    if (freeRiders && ty.mobile && !ty.relaxedCarried) ty.capacity = std::max(ty.capacity, 1);
  }
  for (int a = 0; a < in.agentCount(); ++a) {
    if (in.isMobile(a) || carriers.empty()) continue;
    auto& agent = out.agents[static_cast<std::size_t>(a)];
    if (agent.startGroup >= 0) continue;  // docked at the start: it may leave with a carrier at once, rho 0
    // The first departure waits for a carrier to reach the start (its own direct leg or longer,
    // triangle inequality; the relaxation is only used where it holds) and for the docking.
    int approach = std::numeric_limits<int>::max();
    for (int c : carriers) approach = std::min(approach, in.travelSeconds(in.agent(c).type, in.agent(c).start, agent.start));
    agent.releaseSeconds = static_cast<int>(std::min<long long>(static_cast<long long>(approach) + dockingSeconds,
                                                                std::numeric_limits<int>::max() / 4));
  }
  out.options.transitLegs = 1;  // legs across layers: the lemma "no cargo" needs them
  auto relaxed = finalizeInstance(std::move(out));
  if (!noCargoLemmaHolds(*relaxed) && !stationaryLemmaHolds(*relaxed))
    return fail("the lemma \"no cargo\" does not hold for the relaxation (alpha < 0, min-access, allow-partial, "
                "no triangle inequality, or an agent no carrier can move may serve away from its start)");
  return relaxed;
}

}  // namespace redplan::cp
