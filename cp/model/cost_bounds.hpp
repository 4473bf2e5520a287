// SPDX-License-Identifier: BSD-3-Clause
// Lower bounds on the horizon and on the power of the used agents, the two factors of the energy
// term E = P_used * H (issue 5). Without them the energy part of the cost bound is 0 until agents are
// committed and times are fixed, so branch and bound cannot prove anything on the paper mission.
//
//  * Earliest arrival: an agent is at its start at time 0 and every leg takes at least the travel
//    time of a mobile member (legs of immobile agents: of the fastest carrier type), so the
//    shortest-path travel time from its start bounds when it can be anywhere.
//  * Requirement start: a requirement needs, for some admissible composition c, c_m distinct agents
//    of each type m at its location by tau(ts); the c_m-th earliest arrival of type m bounds tau(ts).
//  * Power floor: per layer, requirements active at different locations need disjoint agents, and
//    every agent serving a non-start requirement is used; the sum over locations of the largest
//    composition power there bounds the power of the used agents.
// All are implied by the model (sound): they only make its consequences visible before search.
#pragma once

#include <gecode/int.hh>

#include <vector>

#include "cp/model/model_instance.hpp"

namespace redplan::cp {

class MissionVars;

/// Value for "cannot get there at all" in the arrival table.
inline constexpr int kUnreachableSeconds = 1 << 29;

/// Per type: locations x locations (row-major) lower bound [s] on moving an agent of the type from
/// one location to another by any sequence of legs (immobile types: legs of the fastest carrier type).
[[nodiscard]] std::vector<std::vector<int>> travelClosureSeconds(const ModelInstance& in);

/// Per agent and location: a lower bound [s] on the first time the agent can be there (0 at its
/// start; kUnreachableSeconds if no sequence of legs reaches it).
[[nodiscard]] std::vector<std::vector<int>> earliestArrivalSeconds(const ModelInstance& in);

/// Per requirement: a lower bound [s] on tau(ts) if the requirement is satisfied (0 for start ones).
[[nodiscard]] std::vector<int> requirementStartBounds(const ModelInstance& in,
                                                      const std::vector<std::vector<int>>& arrival);

/// Per type: floor of the nominal power [W] (integer coefficients that never overestimate).
[[nodiscard]] std::vector<int> floorPowerWatts(const ModelInstance& in);

/// Per requirement: the least floor power [W] of its admissible compositions (0 for start ones).
[[nodiscard]] std::vector<int> requirementPowerBounds(const ModelInstance& in);

/// The static power floor [W] of the whole mission: max over layers of the sum over locations of
/// the largest requirement power bound active there.
[[nodiscard]] long long missionPowerFloor(const ModelInstance& in);

/// Post the time bounds above: tau(ts) of a satisfied requirement from its compositions and from
/// its counts (the j-th earliest arrival of a type serves j agents), and tau(layer k) >= earliest
/// arrival at position(a, k).
void postArrivalBounds(Gecode::Home home, const MissionVars& vars);

/// Post the power floor and return its variable f (f = sum of floor power of the used agents,
/// f <= true power; per layer, the largest requirement powers of the locations fit in f) for the
/// energy bound.
[[nodiscard]] Gecode::IntVar postPowerFloor(Gecode::Home home, const MissionVars& vars);

}  // namespace redplan::cp
