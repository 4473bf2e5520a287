// SPDX-License-Identifier: BSD-3-Clause
// Bounds from the size of the fleet (issue 11, "bounds that prove"; docs/design/model.md "Cost
// bounds"). Two facts, both valid under the full semantics (any number of legs per gap, any layer
// order of the model, rho >= 0):
//
//  * Shared travel. r1 ends (layer of r1.to) no later than r2 starts (layer of r2.from), at
//    different locations. If, for every pair of admissible compositions c1, c2, some type m has
//    c1_m + c2_m > pool_m, at least one agent of that type serves both, so it is at l1 at tau(r1.to)
//    and at l2 at tau(r2.from): tau(r2.from) - tau(r1.to) >= min over the composition pairs of
//    the largest closure_m(l1, l2) over such types. Agents serving a non-start requirement are used,
//    so for two non-start requirements the pool may be the number of *used* agents of the type.
//  * Fleet profile. For a vector u of used agents per mobile type, the shared-travel facts with
//    pool u, the duration minima, min-activity, the strict relations and the requirement start
//    bounds give earliest layer times (a longest path over the layers, forward edges only), hence a
//    horizon floor H(u), each requirement's earliest start and least duration, and so a ceiling of
//    its reliability (its best admissible composition within u, psi and its count caps, over the
//    shortest, earliest interval: reliability never rises with the interval's length and, for the
//    failure models with non-decreasing hazard, with its start), hence a SAF ceiling S(u). The
//    power of a plan with used counts u is sum_m P_m u_m plus the immobile agents the requirements
//    active at one layer need at distinct locations. propagators/fleet_profile combines them:
//    energy and SAF are bounded together, for the u of the plan, not each at its own best u.
#pragma once

#include <gecode/int.hh>

#include <map>
#include <vector>

#include "cp/model/model_instance.hpp"
#include "propagators/fleet_profile.hpp"
#include "propagators/layer_distance.hpp"

namespace redplan::cp {

class MissionVars;

/// tau(second.from) - tau(first.to) >= seconds in every plan (indices into the requirements).
struct SharedTravel {
  int first = 0;
  int second = 0;
  int seconds = 0;
};

/// The shared-travel facts when at most `usedPool[t]` agents of type t serve non-start requirements
/// (agentsPerType() when nothing more is known). `budget` counts composition-pair checks; when it
/// runs out the remaining pairs are skipped (fewer facts, still valid).
[[nodiscard]] std::vector<SharedTravel> sharedTravel(const ModelInstance& in, const std::vector<int>& usedPool,
                                                     long long& budget);

/// tau(layer to) - tau(layer from) >= seconds in every plan.
struct LayerFact {
  int from = 0;
  int to = 0;
  int seconds = 0;
};

/// Occupancy travel: at layer k the requirements active there hold, at each location, at least the
/// least number of agents of a class (one type, all mobile or all immobile types) any of their
/// compositions has. A requirement r2 starting after k at l2 that needs more of the class than
/// the agents not held elsewhere takes some from where they are held: tau(r2.from) - tau(k) >=
/// the travel of the e-th nearest held agent (e: the excess), for its best composition. At most
/// `usedPool[t]` agents of type t serve non-start requirements (start requirements hold nothing).
[[nodiscard]] std::vector<LayerFact> occupancyTravel(const ModelInstance& in, const std::vector<int>& usedPool,
                                                     long long& budget);

/// Transport travel: between a layer k where requirements end and a later layer k2 where some
/// start, per class, the agents held at k (at least heldAt per location; the rest of the pool
/// anywhere) must meet the demand at k2; tau(k2) - tau(k) >= the least d such that a transport
/// moving no agent farther than d (travel closure) meets it (a bottleneck transportation
/// problem, decided by flow::MinCostFlow per candidate d). Joint over all locations, where
/// occupancy travel looks at one requirement at a time. `memo`: results by (class, supply, demand).
[[nodiscard]] std::vector<LayerFact> transportTravel(const ModelInstance& in, const std::vector<int>& usedPool,
                                                     long long& budget,
                                                     std::map<std::vector<long long>, long long>* memo = nullptr);

/// Earliest layer times and least requirement durations implied by the time constraints, the
/// requirement start bounds, `facts` and `layerFacts` (longest paths over the layers).
struct TimeFloors {
  bool feasible = true;                 ///< false: the facts contradict the layer order or horizon
  std::vector<long long> earliest;      ///< per layer [s]
  std::vector<long long> duration;      ///< per requirement: tau(to) - tau(from) [s]
  std::vector<long long> tail;          ///< per layer: H - tau(layer) [s] (longest path to the last layer)
};
[[nodiscard]] TimeFloors timeFloors(const ModelInstance& in, const std::vector<SharedTravel>& facts,
                                    const std::vector<LayerFact>& layerFacts);

/// The horizon floor of plans that use at most pool[t] agents of type t (non-start requirements
/// are served by used agents): the time floors' horizon (shared and occupancy travel with this
/// pool) and, with `visits`, the carrier-visit routing floor (cp/model/visit_bounds.hpp);
/// horizonMax + 1 when no such plan fits the horizon cap. What fleetProfileTable uses per vector.
/// It holds for every plan whose times follow the layer order, whatever its legs.
[[nodiscard]] long long poolHorizonFloor(const ModelInstance& in, const std::vector<int>& pool, bool visits);

/// The fleet profile: the mobile types enumerated (those with agents) and one entry per used-count
/// vector that is not impossible. Empty `types` and entries when it does not apply (allow-partial,
/// alpha < 0, epsilon > 0, or more than `maxEntries` vectors).
struct FleetProfileTable {
  std::vector<int> types;
  propagators::FleetProfileData data;
};
[[nodiscard]] FleetProfileTable fleetProfileTable(const ModelInstance& in, int maxEntries = 4096);

/// The scaled energy term's factor: e = floor(scale * P_used [W] * H [s]).
[[nodiscard]] double energyScale(const ModelInstance& in);
/// The integer cost's weight of one unit of the scaled SAF (<= 0 for the default weights).
[[nodiscard]] int safetyCostCoefficient(const ModelInstance& in);

/// Post the shared-travel facts of the whole pool (reified on both requirements being satisfied
/// under allow-partial); returns them as layer-distance facts with their Booleans.
void postSharedTravel(Gecode::Home home, const MissionVars& vars, std::vector<propagators::LayerDistanceData::Fact>& facts,
                      Gecode::BoolVarArgs& active);

/// Post the fleet profile on z = energy term + safetyCostCoefficient * safety, and cost = z +
/// `satisfactionTerm` (the SAT part of the cost); nothing when the table does not apply.
void postFleetProfile(Gecode::Home home, const MissionVars& vars, Gecode::IntVar satisfactionTerm);

}  // namespace redplan::cp
