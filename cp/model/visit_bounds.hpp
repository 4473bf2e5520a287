// SPDX-License-Identifier: BSD-3-Clause
// Carrier visits: a routing relaxation of the horizon (issue 11, "bounds that prove";
// docs/design/model.md "Cost bounds", visit routing). Valid under the full semantics: any number
// of legs per agent, legs across layers, rho >= 0, every order of the layers' times that the
// layer order allows (the plan's times follow the instance's layer order).
//
// A *visit* is a fact about every plan (with at most pool[t] used agents of type t): some mobile
// agent of an eligible type, not starting there for a presence visit, is at location l no later
// than tau(layer):
//  * delivery: every fitting composition of a requirement r at l needs more immobile agents of some
//    type than start at l, so one of them arrived on a leg into l by tau(r.from), and a carrier
//    was on that leg (eligible: the mobile types with capacity for it, or with a non-zero limit
//    in a transport class it belongs to);
//  * presence: every fitting composition needs more mobile agents of some type than start at l,
//    so an agent of that type that started elsewhere serves r: it has arrived by tau(r.from) and
//    stays there until tau(r.to).
// An agent that moves is used. So the used mobile agents cover all visits, each in some order
// from its start. With tail(k) the longest path from layer k to the last layer (the time floors'
// edges), H >= tau(k) + tail(k) >= arrival + tail(k) for every visit, so
//     H >= min over covers and orders of max over visits (arrival + tail(layer)),
// decided for a target T by deadlines T - tail per visit: per agent class (type, start) the sets
// of visits one agent can make in time (a dynamic programme over subsets and the last visit,
// with travel closures, presence stays and "an agent held at l until tau(k') reaches another
// location only for a later layer"), then whether the classes' agents cover all visits.
#pragma once

#include <map>
#include <vector>

#include "cp/model/model_instance.hpp"

namespace redplan::cp {

struct CarrierVisit {
  int location = 0;
  int layer = 0;            ///< arrival no later than tau(layer)
  int untilLayer = -1;      ///< presence: the agent stays until tau(untilLayer); -1: delivery
  long long stay = 0;       ///< presence: least tau(untilLayer) - tau(layer) [s]
  std::vector<char> types;  ///< eligible agent types (mobile)
};

/// The visits every plan makes when at most pool[t] agents of type t are used; `fit[r]`: the
/// compositions of requirement r within the pool (start requirements: ignored); `duration[r]`:
/// least tau(r.to) - tau(r.from). Dominated visits (same location, no later layer, fewer eligible
/// types) are dropped.
[[nodiscard]] std::vector<CarrierVisit> carrierVisits(const ModelInstance& in,
                                                      const std::vector<std::vector<const std::vector<int>*>>& fit,
                                                      const std::vector<long long>& duration);

/// Inputs of the routing bound that do not depend on the visits.
struct VisitRouting {
  std::vector<int> pool;              ///< used agents per type that may make visits
  std::vector<long long> earliest;    ///< per layer: tau floor [s] (TimeFloors::earliest)
  std::vector<long long> tail;        ///< per layer: least H - tau(layer) [s] (TimeFloors::tail)
  long long floor = 0;                ///< a known horizon floor (returned when nothing is stronger)
  const std::vector<std::vector<int>>* closure = nullptr;  ///< travelClosureSeconds(in)
};

/// The routing floor of the horizon: at least `r.floor`, and horizonMax + 1 when no cover meets
/// horizonMax (no plan with this pool fits the horizon cap). `maxVisits`: the visits with the
/// latest earliest arrival plus tail are kept up to this many (fewer visits: a weaker, valid
/// bound). `budget` counts elementary steps; when it runs out the bound returns what it has
/// proved so far (at least `r.floor`). `memo`: results by input (the profile's vectors repeat).
[[nodiscard]] long long visitHorizonFloor(const ModelInstance& in, std::vector<CarrierVisit> visits, const VisitRouting& r,
                                          long long& budget, int maxVisits = 10,
                                          std::map<std::vector<long long>, long long>* memo = nullptr);

}  // namespace redplan::cp
