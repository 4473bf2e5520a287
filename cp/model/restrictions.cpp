// SPDX-License-Identifier: BSD-3-Clause
// The restrictions of the layered model and the lemmas that remove them (restrictions.hpp,
// docs/model.md "Exactness").
#include "cp/model/restrictions.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "cp/mission/mission.hpp"
#include "cp/model/timepoint_order.hpp"

namespace redplan::cp {
namespace {

/// Can an agent of type t serve requirement r at all: the type is allowed and either some minimal
/// composition uses it or the psi cap of its kind admits an extra one.
bool canServe(const ModelInstance& in, int t, const ModelRequirement& r) {
  const auto ti = static_cast<std::size_t>(t);
  if (r.maxCount[ti] <= 0) return false;
  const int psi = in.types[ti].mobile ? in.options.psiMobile : in.options.psiImmobile;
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

/// The conditions the lone-mover lemmas share (docs/design/model.md, "Exactness"): exactly one
/// available mobile agent, a move can only cost (alpha >= 0), no arrival is asked for, every
/// requirement must hold, and the mover is pinned (present somewhere, serving) at every layer
/// strictly between the first layer and the last layer at which a requirement starts. Returns the
/// mover's index, or -1.
int loneMover(const ModelInstance& in) {
  int mover = -1;
  for (int a = 0; a < in.agentCount(); ++a) {
    if (!in.isMobile(a)) continue;
    if (mover >= 0) return -1;
    mover = a;
  }
  if (mover < 0) return -1;
  if (in.options.semantics.alpha < 0 || in.options.semantics.allowPartial) return -1;
  for (const auto& c : in.constraints)
    if (c.kind == ModelCardinalityConstraint::Kind::MinAccess && c.value > 0) return -1;
  int lastStart = 0;
  for (const auto& r : in.requirements) lastStart = std::max(lastStart, in.layerOf(r.from));
  const auto perType = in.agentsPerType();
  for (int k = 1; k < lastStart; ++k)
    if (!pinnedAt(in, mover, k, perType)) return -1;
  return mover;
}

}  // namespace

bool loneMoverLemmaHolds(const ModelInstance& in) {
  if (loneMover(in) < 0 || !triangleInequality(in)) return false;
  // Nothing worth carrying: no immobile agent can serve a requirement away from its start.
  for (const auto& a : in.agents) {
    if (in.types[static_cast<std::size_t>(a.type)].mobile) continue;
    for (const auto& r : in.requirements)
      if (!r.start && r.location != a.start && canServe(in, a.type, r)) return false;
  }
  return true;
}

int loneCarrierWaypoints(const ModelInstance& in, double cost) {
  const int mover = loneMover(in);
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
  if (carryForced) forced[static_cast<std::size_t>(mover)] = true;
  double watts = 0.0;
  for (int a = 0; a < in.agentCount(); ++a)
    if (forced[static_cast<std::size_t>(a)]) watts += in.typeOf(a).powerWatts;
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

bool stationaryLemmaHolds(const ModelInstance& in) {
  // Nothing mobile: every leg needs a mobile carrier, so no valid plan has one.
  const bool anyMobile = std::any_of(in.agents.begin(), in.agents.end(),
                                     [&](const ModelAgent& a) { return in.types[static_cast<std::size_t>(a.type)].mobile; });
  if (!anyMobile) return true;
  if (in.options.semantics.alpha < 0) return false;  // a pointless move would then pay (E rewarded)
  for (const auto& c : in.constraints)
    if (c.kind == ModelCardinalityConstraint::Kind::MinAccess && c.value > 0) return false;
  for (const auto& a : in.agents)
    for (const auto& r : in.requirements)
      if (!r.start && r.location != a.start && canServe(in, a.type, r)) return false;
  return true;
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
  bool oneLegExact = stationaryLemmaHolds(in) || loneMoverLemmaHolds(in);
  if (coverage.allExtensions && oneLegExact && !order.unique()) {
    // Every order is searched with its own layer order; the lemma must hold in each of them.
    order.forEachExtension([&](const std::vector<int>& classOrder) {
      ModelInstance copy = in;
      copy.layerOrder = order.layerOrder(classOrder);
      oneLegExact = stationaryLemmaHolds(copy) || loneMoverLemmaHolds(copy);
      return oneLegExact;
    });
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
