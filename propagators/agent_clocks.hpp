// SPDX-License-Identifier: BSD-3-Clause
// AgentClocks: leg timing with legs that may span layers (the "transit" reading of the layered
// model, docs/design/model.md "Legs across layers").
//
// The per-gap LegTiming asks every leg made between layers k and k+1 to arrive by tau_{k+1}. Under
// semantics §3 an agent that is not needed at a layer may be on its way there: a rover on a long
// leg while a timepoint passes, or a carrier that leaves at one waypoint layer and arrives after
// several others that share its time. This propagator gives every agent a clock instead:
//   ready[a][0] = 0; if a stays between layers k and k+1, ready[a][k+1] = ready[a][k];
//   if a moves l -> l' in gap k with group G (every agent making that move in gap k; a group of
//   mobile agents only travels as one leg per agent, since a mobile agent carries itself and a
//   joint leg only adds rho and the slowest speed):
//     ready[b][k+1] = max(tau_k, max over b in G of ready[b][k] + rho(G)) + travel(G)
//   (and never before the agent's release time, 0 unless relaxed; rho from the coalitions the members arrived in, semantics §1; travel of the slowest mobile
//   member). An agent must have arrived where it is *needed*: for every requirement r it serves,
//   ready[a][first(r)] <= tau(first(r)) (presence then holds through r, whose layers pin the
//   position), and every agent has arrived by the last layer, ready[a][K-1] <= tau(K-1).
// Nothing else about a layer asks an agent to be there at tau_k, which is why a leg may span it.
// Before everything is known the propagator bounds the clocks from below (tau minima, certain
// group members: rho and travel only grow with the group) and raises the needed layer times,
// or removes an assignment the agent cannot reach in time; once positions and assignments are
// fixed, the exact rules are posted as linear constraints tau_m - tau_j >= c and it is subsumed.
#pragma once

#include <gecode/int.hh>

#include <memory>
#include <vector>

#include "propagators/leg_timing.hpp"

namespace redplan::propagators {

/// Constant data: the leg-timing tables of every gap plus the requirements' first layers.
struct AgentClocksData {
  LegTimingData timing;          ///< locations, per-agent type and mobility, travel, rho (layer unused)
  int layers = 0;                ///< K
  std::vector<int> firstLayer;   ///< per requirement: the layer of its start timepoint
  /// Per agent: no leg of it departs before this time [s] (empty: 0 for all). Used by the
  /// carry-free relaxation (cp/model/relaxation.hpp); every departure is max(..., release).
  std::vector<int> release;
};

/// Checker: the clocks of a full position matrix pos[agent][layer] hold, given which agent serves
/// which requirement (serves[r][a]) and the layer times tau[0..K-1].
[[nodiscard]] bool agentClocksHold(const AgentClocksData& data, const std::vector<std::vector<int>>& pos,
                                   const std::vector<std::vector<int>>& serves, const std::vector<int>& tau);

/// Arrival times of every agent at every layer (ready[a][k]) for full positions and layer times:
/// the timing the propagator enforces, used by plan extraction.
[[nodiscard]] std::vector<std::vector<double>> agentClockTimes(const AgentClocksData& data,
                                                               const std::vector<std::vector<int>>& pos,
                                                               const std::vector<double>& tau);

/// Post the clocks: pos agent-major (agents x K), tau the K layer times, serves requirement-major
/// (requirements x agents).
void agentClocks(Gecode::Home home, const Gecode::IntVarArgs& pos, const Gecode::IntVarArgs& tau,
                 const Gecode::BoolVarArgs& serves, AgentClocksData data);

}  // namespace redplan::propagators
