// SPDX-License-Identifier: BSD-3-Clause
// The restrictions of the layered model and the lemmas that remove them (restrictions.hpp,
// docs/model.md "Exactness").
#include "cp/model/restrictions.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "cp/mission/mission.hpp"
#include "cp/model/cost_bounds.hpp"
#include "cp/model/order_symmetry.hpp"
#include "cp/model/timepoint_order.hpp"

namespace redplan::cp {
namespace {

/// Can an agent of type t serve requirement r at all: the type is allowed and either some minimal
/// composition uses it or the psi cap of its kind admits an extra one.
bool canServe(const ModelInstance& in, int t, const ModelRequirement& r) {
  const auto ti = static_cast<std::size_t>(t);
  if (r.maxCount[ti] <= 0) return false;
  const int psi = in.types[ti].psiMobile() ? in.options.psiMobile : in.options.psiImmobile;
  if (psi > 0) return true;
  return std::any_of(r.compositions.begin(), r.compositions.end(), [&](const std::vector<int>& c) { return c[ti] > 0; });
}

/// Failure models whose hazard never decreases: constant, exponential, Weibull with beta >= 1.
/// Then an interval that starts no later and lasts no longer survives at least as well.
bool hazardNonDecreasing(const ModelInstance& in) {
  for (const auto& r : in.requirements)
    for (const auto& f : r.reliability) {
      const bool known = f.failureKind >= 0 && f.failureKind <= 2;
      if (!known || (f.failureKind == 2 && f.beta < 1.0)) return false;
    }
  return true;
}

/// Every valid plan has agent a at some location at layer k: some requirement active at layer k
/// needs an agent of a's type in each of its admissible compositions (or by its minimum count),
/// and a is the only available agent of its type. Without allow-partial every requirement holds.
bool pinnedAt(const ModelInstance& in, int a, int k, const std::vector<int>& perType) {
  const int t = in.agent(a).type;
  const auto ti = static_cast<std::size_t>(t);
  if (perType[ti] != 1) return false;
  for (int r = 0; r < in.requirementCount(); ++r) {
    if (!in.activeAt(r, k)) continue;
    const auto& req = in.requirement(r);
    if (req.minCount[ti] >= 1) return true;
    if (!req.compositions.empty() &&
        std::all_of(req.compositions.begin(), req.compositions.end(), [&](const std::vector<int>& c) { return c[ti] >= 1; }))
      return true;
  }
  return false;
}

/// d(a, c) <= d(a, b) + d(b, c) on the instance's locations (a direct leg is never longer).
bool triangleInequality(const ModelInstance& in) {
  const std::size_t L = in.locations.size();
  for (std::size_t a = 0; a < L; ++a)
    for (std::size_t b = 0; b < L; ++b)
      for (std::size_t c = 0; c < L; ++c)
        if (in.distance[a][c] > in.distance[a][b] + in.distance[b][c] + 1e-6 * (1.0 + in.distance[a][c])) return false;
  return true;
}

/// Some agent (only an immobile one, if `immobileOnly`) can serve a non-start requirement away
/// from its start: a plan may need to move (or carry) it.
bool someoneServesAway(const ModelInstance& in, bool immobileOnly) {
  for (const auto& a : in.agents) {
    if (immobileOnly && in.types[static_cast<std::size_t>(a.type)].mobile) continue;
    for (const auto& r : in.requirements)
      if (!r.start && r.location != a.start && canServe(in, a.type, r)) return true;
  }
  return false;
}

/// Some min-access constraint asks for arrivals.
bool asksArrivals(const ModelInstance& in) {
  return std::any_of(in.constraints.begin(), in.constraints.end(), [](const ModelCardinalityConstraint& c) {
    return c.kind == ModelCardinalityConstraint::Kind::MinAccess && c.value > 0;
  });
}

/// A move can only cost (alpha >= 0), no arrival is asked for, every requirement must hold.
bool movesOnlyCost(const ModelInstance& in) {
  return in.options.semantics.alpha >= 0 && !in.options.semantics.allowPartial && !asksArrivals(in);
}

bool anyMobile(const ModelInstance& in) {
  return std::any_of(in.agents.begin(), in.agents.end(),
                     [&](const ModelAgent& a) { return in.types[static_cast<std::size_t>(a.type)].mobile; });
}

/// The conditions the lone-mover lemmas share (docs/design/model.md, "Exactness"): exactly one
/// available mobile agent, a move can only cost (alpha >= 0), no arrival is asked for, every
/// requirement must hold, and the mover is pinned (present somewhere, serving) at every layer
/// strictly between the first layer and the last layer at which a requirement starts (not needed
/// when legs may span layers: the mover may then be on its way while a timepoint passes). Returns
/// the mover's index, or -1.
int loneMover(const ModelInstance& in, bool needPinning) {
  int mover = -1;
  for (int a = 0; a < in.agentCount(); ++a) {
    if (!in.isMobile(a)) continue;
    if (mover >= 0) return -1;
    mover = a;
  }
  if (mover < 0 || !movesOnlyCost(in)) return -1;
  if (!needPinning) return mover;
  int lastStart = 0;
  for (const auto& r : in.requirements) lastStart = std::max(lastStart, in.layerOf(r.from));
  const auto perType = in.agentsPerType();
  for (int k = 1; k < lastStart; ++k)
    if (!pinnedAt(in, mover, k, perType)) return -1;
  return mover;
}

/// The conditions of the lemma "no cargo" (docs/design/model.md), whatever the leg timing.
bool noCargoConditions(const ModelInstance& in) {
  return anyMobile(in) && movesOnlyCost(in) && !someoneServesAway(in, true) && triangleInequality(in);
}

}  // namespace

bool loneMoverLemmaHolds(const ModelInstance& in) {
  return loneMover(in, true) >= 0 && triangleInequality(in) && !someoneServesAway(in, true);
}

bool noCargoLemmaHolds(const ModelInstance& in) { return in.transitLegs && noCargoConditions(in); }

bool transitLemmaApplies(const ModelInstance& in) {
  if (stationaryLemmaHolds(in)) return false;  // no plan needs a leg: nothing to gain
  return noCargoConditions(in) || (in.options.semantics.alpha > 0 && loneMover(in, false) >= 0);
}

int loneCarrierWaypoints(const ModelInstance& in, double cost) {
  const int mover = loneMover(in, !in.transitLegs);
  const auto& sem = in.options.semantics;
  if (mover < 0 || sem.alpha <= 0) return -1;
  const auto& mt = in.typeOf(mover);
  if (mt.velocity <= 0) return -1;
  // The shortest leg of any plan: the mover's shortest crossing between two distinct declared
  // locations (a plan may stop anywhere the mission declares). A "leg" l -> l is dropped first: it
  // only merges coalitions, and merging at the next real departure instead costs no more
  // (t_a per coalition and t_b per agent are subadditive), so no later departure is delayed.
  double shortest = std::numeric_limits<double>::infinity();
  if (in.mission) {
    const auto& locs = in.mission->locations();
    for (const auto& a : locs)
      for (const auto& b : locs)
        if (a.id != b.id) shortest = std::min(shortest, in.mission->distance(a.id, b.id).value / mt.velocity);
  } else {
    for (std::size_t a = 0; a < in.locations.size(); ++a)
      for (std::size_t b = 0; b < in.locations.size(); ++b)
        if (a != b) shortest = std::min(shortest, in.distance[a][b] / mt.velocity);
  }
  if (shortest < 1.0 || !std::isfinite(shortest)) return -1;
  // Power that every valid plan pays over H: agents all of whose type a non-start requirement
  // needs (they take part), and the mover when one of them must leave its start.
  const auto perType = in.agentsPerType();
  std::vector<bool> forced(in.agents.size(), false);
  bool carryForced = false;
  for (const auto& r : in.requirements) {
    if (r.start) continue;
    for (int a = 0; a < in.agentCount(); ++a) {
      const auto t = static_cast<std::size_t>(in.agent(a).type);
      const bool all = r.minCount[t] >= perType[t] ||
                       (!r.compositions.empty() && std::all_of(r.compositions.begin(), r.compositions.end(),
                                                               [&](const std::vector<int>& c) { return c[t] >= perType[t]; }));
      if (!all) continue;
      forced[static_cast<std::size_t>(a)] = true;
      if (!in.isMobile(a) && r.location != in.agent(a).start) carryForced = true;
    }
  }
  // Some immobile agent must leave its start when a requirement needs more of its type than start there.
  for (const auto& r : in.requirements) {
    if (r.start || r.compositions.empty()) continue;
    for (int t = 0; t < in.typeCount(); ++t) {
      if (in.types[static_cast<std::size_t>(t)].mobile) continue;
      int use = std::numeric_limits<int>::max();
      for (const auto& c : r.compositions) use = std::min(use, c[static_cast<std::size_t>(t)]);
      int here = 0;
      for (const auto& a : in.agents) here += a.type == t && a.start == r.location ? 1 : 0;
      if (use > here) carryForced = true;
    }
  }
  if (carryForced) forced[static_cast<std::size_t>(mover)] = true;
  double watts = 0.0;
  for (int a = 0; a < in.agentCount(); ++a)
    if (forced[static_cast<std::size_t>(a)]) watts += in.typeOf(a).powerWatts;
  // Or the power the requirements' compositions need (cost_bounds.hpp), plus the mover when it
  // must move and no requirement can count it.
  double floor = static_cast<double>(missionPowerFloor(in));
  const bool moverCounted = std::any_of(in.requirements.begin(), in.requirements.end(), [&](const ModelRequirement& r) {
    return !r.start && canServe(in, in.agent(mover).type, r);
  });
  if (carryForced && !moverCounted) floor += mt.powerWatts;
  watts = std::max(watts, floor);
  if (watts <= 0 || in.eMaxKwh <= 0) return -1;
  // A plan cheaper than `cost` has alpha E / E_max < cost - beta - min(0, epsilon) (SAT = 1,
  // SAF in [0, 1]) and E >= watts * H / 3.6e6, so every gap is shorter than this H.
  // The search compares integer costs: SAF enters as floor(K SAF) times a rounded weight, so a
  // plan the search counts as cheaper may be up to half a weight unit per SAF step dearer in real
  // terms; the slack covers that and the energy term's floor.
  const double rounding = (0.5 * in.options.safetyResolution + 2.0) / std::max(1, in.options.costResolution);
  const double slack = cost - sem.beta - std::min(0.0, sem.epsilon) + rounding;
  if (slack <= 0) return 0;  // nothing cheaper exists at all
  const double horizon = slack * in.eMaxKwh * 3.6e6 / (sem.alpha * watts);
  const double legs = std::floor(horizon / shortest);
  return legs > 1e6 ? -1 : static_cast<int>(legs);
}

bool occupancyAdmits(const ModelInstance& in, const std::vector<int>& layerOrder) {
  if (in.options.semantics.allowPartial) return true;  // a requirement may then be dropped
  std::vector<int> layer(in.timepoints.size(), 0);
  for (std::size_t k = 0; k < layerOrder.size(); ++k) layer[static_cast<std::size_t>(layerOrder[k])] = static_cast<int>(k);
  const auto pool = in.agentsPerType();
  const int T = in.typeCount();
  // Per requirement and type: the fewest agents any admissible composition uses.
  std::vector<std::vector<int>> use;
  for (const auto& r : in.requirements) {
    std::vector<int> u(static_cast<std::size_t>(T), 0);
    if (!r.compositions.empty()) {
      for (int t = 0; t < T; ++t) {
        int m = std::numeric_limits<int>::max();
        for (const auto& c : r.compositions) m = std::min(m, c[static_cast<std::size_t>(t)]);
        u[static_cast<std::size_t>(t)] = m;
      }
    }
    use.push_back(std::move(u));
  }
  for (std::size_t k = 0; k < layerOrder.size(); ++k) {
    for (int t = 0; t < T; ++t) {
      std::vector<int> here(in.locations.size(), 0);  // per location: the most any active requirement there needs
      for (std::size_t r = 0; r < in.requirements.size(); ++r) {
        const auto& q = in.requirements[r];
        const int a = layer[static_cast<std::size_t>(q.from)], b = layer[static_cast<std::size_t>(q.to)];
        if (a > static_cast<int>(k) || static_cast<int>(k) > b) continue;
        auto& h = here[static_cast<std::size_t>(q.location)];
        h = std::max(h, use[r][static_cast<std::size_t>(t)]);
      }
      long long sum = 0;
      for (int h : here) sum += h;
      if (sum > pool[static_cast<std::size_t>(t)]) return false;
    }
  }
  return true;
}

OrderSelection selectOrders(const ModelInstance& in, int maxOrders) {
  OrderSelection out;
  const TimepointOrder order = timepointOrderOf(in);
  if (order.unique() || maxOrders <= 0) return out;
  constexpr std::uint64_t kVisit = 100000;
  const auto cap = static_cast<std::size_t>(maxOrders);
  std::uint64_t visited = 0;
  // Equivalent orders (an image of an order already kept under a twin symmetry) need no search.
  const auto symmetries = in.options.mergeOrders ? twinSymmetries(in) : std::vector<InstanceSymmetry>{};
  std::set<std::vector<int>> classes;
  out.complete = order.forEachExtension([&](const std::vector<int>& classOrder) {
    if (++visited > kVisit) return false;
    const auto layers = order.layerOrder(classOrder);
    if (!occupancyAdmits(in, layers)) return true;
    if (!symmetries.empty() && !classes.insert(canonicalLayerOrder(layers, symmetries)).second) ++out.merged;
    else out.orders.push_back(classOrder);
    return out.orders.size() <= cap;
  });
  return out;
}

bool stationaryLemmaHolds(const ModelInstance& in) {
  // Nothing mobile: every leg needs a mobile carrier, so no valid plan has one.
  if (!anyMobile(in)) return true;
  // alpha < 0 would reward a pointless move (E rewarded); allow-partial is fine here.
  return in.options.semantics.alpha >= 0 && !asksArrivals(in) && !someoneServesAway(in, false);
}

bool horizonLemmaHolds(const ModelInstance& in) {
  const auto& sem = in.options.semantics;
  if (sem.alpha < 0 || sem.epsilon > 0 || !hazardNonDecreasing(in)) return false;
  // Longest gap-minimal plan: every gap is held up by a leg (travel + rho) or by one lower-bound
  // constraint through it (`<`, `!=`, a requirement's minimum length) or by a duration minimum,
  // each duration at most once (docs/model.md, "Exactness").
  const double crossing = in.slowestCrossingSeconds();
  const double n = static_cast<double>(in.agents.size());
  const double rho = std::ceil((sem.rhoCoalitionSeconds() + sem.rhoAgentSeconds()) * n - 1e-9);
  const double activity = std::max(1.0, std::ceil(sem.minActivitySeconds - 1e-9));
  const double gaps = static_cast<double>(std::max<std::size_t>(1, in.layerOrder.size()) - 1);
  double longest = gaps * std::max(crossing + rho, activity);
  for (const auto& d : in.durations) longest += static_cast<double>(std::max(0LL, d.min));
  return longest <= static_cast<double>(in.horizonMax);
}

SearchRestriction horizonRestriction(const ModelInstance& in) {
  return {"horizon-cap", fmt::format("every timepoint at most {} s (the model's horizon bound, not proved to keep an "
                                     "optimal plan for these weights, failure models or this bound)",
                                     in.horizonMax)};
}

std::vector<SearchRestriction> searchRestrictions(const ModelInstance& in, OrderCoverage coverage) {
  std::vector<SearchRestriction> out;
  const TimepointOrder order = timepointOrderOf(in);
  if (!coverage.allExtensions && !order.unique()) {
    // The layer order is one linear extension; name it and say how many the network allows.
    std::vector<int> classOrder;
    std::vector<int> seen(static_cast<std::size_t>(order.classes()), 0);
    for (int t : in.layerOrder) {
      const int c = order.classOf[static_cast<std::size_t>(t)];
      if (!seen[static_cast<std::size_t>(c)]++) classOrder.push_back(c);
    }
    constexpr std::uint64_t kCap = 1000000;
    const auto count = order.countExtensions(kCap);
    out.push_back({"timepoint-order",
                   fmt::format("one order of the timepoints, {} ({} the network allows; model.max-orders = {})",
                               describeOrder(order, classOrder, in.timepoints),
                               count >= kCap ? std::string("one of more than a million orders")
                                             : fmt::format("one of {} orders", count),
                               in.options.maxOrders)});
  }
  auto exactIn = [](const ModelInstance& x) {
    return stationaryLemmaHolds(x) || loneMoverLemmaHolds(x) || noCargoLemmaHolds(x);
  };
  bool oneLegExact = exactIn(in);
  if (coverage.allExtensions && oneLegExact && !order.unique()) {
    // Every order is searched with its own layer order; the lemma must hold in each of them (the
    // orders left out have no plan at all).
    auto holdsIn = [&](const std::vector<int>& classOrder) {
      ModelInstance copy = in;
      copy.layerOrder = order.layerOrder(classOrder);
      oneLegExact = exactIn(copy);
      return oneLegExact;
    };
    if (coverage.orders.empty()) {
      order.forEachExtension(holdsIn);
    } else {
      for (const auto& o : coverage.orders)
        if (!holdsIn(o)) break;
    }
  }
  if (!oneLegExact) {
    out.push_back({"one-leg-per-gap",
                   "at most one leg per agent between consecutive timepoints: no leg spans a timepoint, and the "
                   "agents making the same move between two timepoints are charged rho as one group"});
  }
  if (!horizonLemmaHolds(in)) out.push_back(horizonRestriction(in));
  for (const auto& r : in.requirements)
    if (r.compositionsTruncated) {
      out.push_back({"composition-enumeration",
                     fmt::format("requirement {}: only the first {} minimal compositions were enumerated", r.id,
                                 r.compositions.size())});
      break;
    }
  return out;
}

}  // namespace redplan::cp
