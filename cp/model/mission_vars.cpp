// SPDX-License-Identifier: BSD-3-Clause
// Posting the mission model: one post function per constraint family of docs/design/model.md
// ("Constraints, and why"), called in that order by MissionVars::post. The cost bounds
// (cost_bounds.cpp), agent sequencing (agent_sequencing.cpp) and the transport flow check
// (transport_flow_model.cpp) have files of their own.
#include "cp/model/mission_vars.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "cp/model/agent_classes.hpp"
#include "cp/model/cost_bounds.hpp"
#include "cp/model/fleet_bounds.hpp"
#include "cp/model/position_value.hpp"
#include "propagators/agent_clocks.hpp"
#include "propagators/composition_support.hpp"
#include "propagators/energy_bound.hpp"
#include "propagators/leg_timing.hpp"
#include "propagators/reliability_bound.hpp"
#include "propagators/route_presence.hpp"
#include "propagators/transport_capacity.hpp"

namespace redplan::cp {

using namespace Gecode;

namespace {

/// The shortest a requirement may last [s]: min-activity, and at least 1 s (from < to).
int requirementMinSeconds(const SemanticOptions& sem) {
  return std::max(1, static_cast<int>(std::ceil(sem.minActivitySeconds - 1e-9)));
}

/// `x` clipped to Gecode's integer range.
int clipInt(long long x) { return static_cast<int>(std::min<long long>(x, Int::Limits::max)); }

}  // namespace

MissionVars MissionVars::post(Home home, std::shared_ptr<const ModelInstance> instance) {
  MissionVars v;
  v.instance_ = std::move(instance);
  const auto& in = *v.instance_;
  if (in.layerOrder.empty()) throw std::invalid_argument("MissionVars::post: instance has no timepoints");
  const int R = in.requirementCount(), T = in.typeCount(), A = in.agentCount();
  v.times_ = IntVarArray(home, static_cast<int>(in.timepoints.size()), 0, std::max(0, in.horizonMax));
  v.composition_ = IntVarArray(home, R * T, 0, Int::Limits::max);
  v.counts_ = IntVarArray(home, R * T, 0, Int::Limits::max);
  v.assignment_ = BoolVarArray(home, R * A, 0, 1);
  v.positions_ = IntVarArray(home, A * in.layerCount(), 0, std::max(0, in.locationCount() - 1));
  v.satisfied_ = BoolVarArray(home, R, 0, 1);
  v.used_ = BoolVarArray(home, A, 0, 1);
  v.reliability_ = IntVarArray(home, R, 0, in.options.safetyResolution);
  v.postTime(home);
  v.postCompositions(home);
  v.postPresence(home);
  v.postTransport(home);
  v.postLegTiming(home);
  v.postOccupancy(home);
  v.postUsed(home);
  v.postRelaxation(home);
  v.postTransportFlow(home);
  v.postModelConstraints(home);
  if (in.options.symmetryBreaking) v.postSymmetryBreaking(home);
  const IntVarArgs durations = v.postReliabilityAndSafety(home);
  postArrivalBounds(home, v);
  if (in.options.agentSequencing || in.options.fleetBound) v.postAgentSequencing(home, durations);
  v.postEnergy(home, postPowerFloor(home, v));
  v.postCost(home);
  return v;
}

void MissionVars::update(Space& home, MissionVars& other) {
  instance_ = other.instance_;
  transportFlow_ = other.transportFlow_;
  times_.update(home, other.times_);
  gaps_.update(home, other.gaps_);
  horizon_.update(home, other.horizon_);
  composition_.update(home, other.composition_);
  counts_.update(home, other.counts_);
  assignment_.update(home, other.assignment_);
  positions_.update(home, other.positions_);
  satisfied_.update(home, other.satisfied_);
  used_.update(home, other.used_);
  deliveryWho_.update(home, other.deliveryWho_);
  reliability_.update(home, other.reliability_);
  safety_.update(home, other.safety_);
  energyTerm_.update(home, other.energyTerm_);
  cost_.update(home, other.cost_);
}

IntVar MissionVars::composition(int r, int t) const { return composition_[r * instance_->typeCount() + t]; }
IntVar MissionVars::count(int r, int t) const { return counts_[r * instance_->typeCount() + t]; }
BoolVar MissionVars::assigned(int r, int a) const { return assignment_[r * instance_->agentCount() + a]; }
IntVar MissionVars::position(int a, int layer) const { return positions_[a * instance_->layerCount() + layer]; }

// Time: the layer order is a linear extension of the qualitative network, so times follow it
// through gap variables (leg timing bounds a gap itself, a duration is the sum of its gaps);
// qualitative relations, duration bounds, and every requirement lasts at least min-activity.
void MissionVars::postTime(Home home) {
  const auto& in = *instance_;
  const int K = in.layerCount();
  rel(home, times_[in.layerOrder.front()] == 0);
  gaps_ = IntVarArray(home, std::max(0, K - 1), 0, std::max(0, in.horizonMax));
  for (int k = 0; k + 1 < K; ++k) rel(home, layerTime(k + 1) == layerTime(k) + gaps_[k]);
  for (const auto& r : in.relations) {
    switch (r.kind) {
      case ModelRelation::Kind::Less: rel(home, times_[r.lhs] + 1 <= times_[r.rhs]); break;
      case ModelRelation::Kind::LessEqual: rel(home, times_[r.lhs] <= times_[r.rhs]); break;
      case ModelRelation::Kind::Equal: rel(home, times_[r.lhs] == times_[r.rhs]); break;
      case ModelRelation::Kind::Distinct: rel(home, times_[r.lhs] != times_[r.rhs]); break;
    }
  }
  for (const auto& d : in.durations) {
    rel(home, times_[d.from] < times_[d.to]);
    if (d.min >= 0) rel(home, times_[d.to] - times_[d.from] >= clipInt(d.min));
    if (d.max >= 0) rel(home, times_[d.to] - times_[d.from] <= clipInt(d.max));
  }
  const int minActivity = requirementMinSeconds(in.options.semantics);
  for (const auto& r : in.requirements) rel(home, times_[r.to] - times_[r.from] >= minActivity);
  horizon_ = layerTime(K - 1);
}

// Composition: the chosen minimal composition ranges over the admissible ones (plus zero with
// allow-partial), the counts cover it and sum the assignments, psi caps the extra agents.
void MissionVars::postCompositions(Home home) {
  const auto& in = *instance_;
  const int T = in.typeCount(), A = in.agentCount();
  const auto perType = in.agentsPerType();
  for (int r = 0; r < in.requirementCount(); ++r) {
    const auto& req = in.requirement(r);
    IntVarArgs comp, cnt;
    for (int t = 0; t < T; ++t) {
      const int pool = perType[static_cast<std::size_t>(t)];
      comp << composition(r, t);
      cnt << count(r, t);
      rel(home, composition(r, t) <= pool);
      rel(home, count(r, t) <= std::min(pool, req.maxCount[static_cast<std::size_t>(t)]));
      BoolVarArgs members;
      for (int a = 0; a < A; ++a)
        if (in.agent(a).type == t) members << assigned(r, a);
      linear(home, members, IRT_EQ, count(r, t));
      rel(home, count(r, t) >= composition(r, t));
    }
    const bool zeroIsAdmissible =
        std::any_of(req.compositions.begin(), req.compositions.end(),
                    [](const std::vector<int>& c) { return std::all_of(c.begin(), c.end(), [](int v) { return v == 0; }); });
    const bool partial = in.options.semantics.allowPartial && !req.start && !zeroIsAdmissible;
    TupleSet ts(T);
    for (const auto& c : req.compositions) ts.add(IntArgs(c));
    if (partial) ts.add(IntArgs(std::vector<int>(static_cast<std::size_t>(T), 0)));
    ts.finalize();
    if (ts.tuples() == 0) {
      home.fail();
      return;
    }
    extensional(home, comp, ts);
    if (!partial) {
      rel(home, satisfied_[r], IRT_EQ, 1);
      // Redundant with the composition's domain, but it narrows the counts directly.
      propagators::compositionSupport(home, cnt, req.rows);
    } else {
      rel(home, satisfied_[r] == (sum(comp) >= 1));
      for (int t = 0; t < T; ++t) rel(home, count(r, t) <= perType[static_cast<std::size_t>(t)] * satisfied_[r]);
    }
    // psi: agents beyond the chosen minimal composition, per requirement, mobile / immobile.
    IntVarArgs extraMobile, extraImmobile;
    for (int t = 0; t < T; ++t) {
      IntVar extra = expr(home, count(r, t) - composition(r, t));
      (in.types[static_cast<std::size_t>(t)].psiMobile() ? extraMobile : extraImmobile) << extra;
    }
    if (extraMobile.size() > 0) linear(home, extraMobile, IRT_LQ, in.options.psiMobile);
    if (extraImmobile.size() > 0) linear(home, extraImmobile, IRT_LQ, in.options.psiImmobile);
  }
}

// Presence: every agent starts at its start location; serving r fixes its position over r's
// layers, and an impossible position forbids serving (an agent is in one place at a time).
void MissionVars::postPresence(Home home) {
  const auto& in = *instance_;
  propagators::PresenceData presence;
  for (const auto& req : in.requirements) {
    presence.location.push_back(req.location);
    presence.first.push_back(in.layerOf(req.from));
    presence.last.push_back(in.layerOf(req.to));
  }
  for (int a = 0; a < in.agentCount(); ++a) {
    rel(home, position(a, 0), IRT_EQ, in.agent(a).start);
    BoolVarArgs x;
    for (int r = 0; r < in.requirementCount(); ++r) x << assigned(r, a);
    propagators::routePresence(home, x, route(a), presence);
  }
}

// Transport: per leg between consecutive layers, the carried demand fits the carriers' capacity
// (dimension 0: transport units; then one per transport-limit class).
void MissionVars::postTransport(Home home) {
  const auto& in = *instance_;
  propagators::TransportData transport;
  transport.locations = in.locationCount();
  auto dimension = [&](auto demandOf, auto capacityOf) {
    std::vector<int> dem, cap;
    for (int a = 0; a < in.agentCount(); ++a) {
      const auto& ty = in.typeOf(a);
      dem.push_back(ty.mobile ? 0 : demandOf(ty));
      cap.push_back(ty.mobile ? capacityOf(ty) : 0);
    }
    transport.demand.push_back(std::move(dem));
    transport.capacity.push_back(std::move(cap));
  };
  dimension([](const ModelAgentType& ty) { return std::max(1, ty.demand); },
            [](const ModelAgentType& ty) { return std::max(0, ty.capacity); });
  for (std::size_t d = 0; d < in.limitClasses.size(); ++d)
    dimension([d](const ModelAgentType& ty) { return d < ty.limitMember.size() ? ty.limitMember[d] : 0; },
              [d](const ModelAgentType& ty) { return d < ty.limitCapacity.size() ? ty.limitCapacity[d] : 0; });
  for (int k = 0; k + 1 < in.layerCount(); ++k) {
    IntVarArgs from, to;
    for (int a = 0; a < in.agentCount(); ++a) {
      from << position(a, k);
      to << position(a, k + 1);
    }
    propagators::transportCapacity(home, from, to, transport);
  }
}

// Leg timing: every leg made in a gap departs at max(tau_k, arrival of its last member + rho) and
// then travels at its slowest mobile member's speed (groups read from the positions up to the gap's end).
void MissionVars::postLegTiming(Home home) {
  const auto& in = *instance_;
  const int L = in.locationCount();
  propagators::LegTimingData timing;
  timing.locations = L;
  for (int a = 0; a < in.agentCount(); ++a) {
    timing.type.push_back(in.agent(a).type);
    timing.mobile.push_back(in.isMobile(a));
    timing.startGroup.push_back(in.agent(a).startGroup);
  }
  for (int t = 0; t < in.typeCount(); ++t) {
    std::vector<int> tt(static_cast<std::size_t>(L * L));
    for (int from = 0; from < L; ++from)
      for (int to = 0; to < L; ++to) tt[static_cast<std::size_t>(from * L + to)] = in.travelSeconds(t, from, to);
    timing.travel.push_back(std::move(tt));
  }
  timing.coalitionSeconds = in.options.semantics.rhoCoalitionSeconds();
  timing.agentSeconds = in.options.semantics.rhoAgentSeconds();
  timing.upstreamFormula = in.options.semantics.rho == RhoVariant::Upstream;
  if (in.transitLegs) {
    // Legs may span layers: one clock per agent, arrival by the layers where it is needed.
    propagators::AgentClocksData clocks;
    clocks.timing = std::move(timing);
    clocks.layers = in.layerCount();
    for (const auto& req : in.requirements) clocks.firstLayer.push_back(in.layerOf(req.from));
    if (std::any_of(in.agents.begin(), in.agents.end(), [](const ModelAgent& a) { return a.releaseSeconds > 0; }))
      for (const auto& a : in.agents) clocks.release.push_back(a.releaseSeconds);
    IntVarArgs taus;
    for (int k = 0; k < in.layerCount(); ++k) taus << layerTime(k);
    propagators::agentClocks(home, positions_, taus, assignment_, std::move(clocks));
    // Waypoint layers are then only slots that order an agent's legs within a gap: a leg departs
    // at max(tau, its members' arrival + rho), so putting every waypoint at the time of the layer
    // before it loses no plan (docs/design/model.md, "Legs across layers"), and a slot nobody
    // moves in can be closed up with the next (the same plan): the used slots come first.
    const int M = in.missionTimepointCount();
    auto isWaypoint = [&](int k) { return in.layerOrder[static_cast<std::size_t>(k)] >= M; };
    if (in.waypointsPerGap <= 0) return;
    std::vector<BoolVar> moved;
    for (int k = 0; k + 1 < in.layerCount(); ++k) {
      if (isWaypoint(k + 1)) rel(home, gaps_[k] == 0);
      BoolVarArgs any;
      for (int a = 0; a < in.agentCount(); ++a) any << expr(home, position(a, k) != position(a, k + 1));
      BoolVar m(home, 0, 1);
      rel(home, BOT_OR, any, m);
      moved.push_back(m);
    }
    for (int k = 0; k + 2 < in.layerCount(); ++k)
      if (isWaypoint(k + 1)) rel(home, moved[static_cast<std::size_t>(k)], IRT_GQ, moved[static_cast<std::size_t>(k + 1)]);
    return;
  }
  for (int k = 0; k + 1 < in.layerCount(); ++k) {
    IntVarArgs history, taus;
    for (int a = 0; a < in.agentCount(); ++a)
      for (int j = 0; j <= k + 1; ++j) history << position(a, j);
    for (int j = 0; j <= k + 1; ++j) taus << layerTime(j);  // rho may start at the last member's arrival
    auto data = timing;
    data.layer = k;
    propagators::legTiming(home, history, gaps_[k], taus, std::move(data));
  }
}

// Occupancy: per layer and type, requirements active at different locations share the pool.
void MissionVars::postOccupancy(Home home) {
  const auto& in = *instance_;
  const auto perType = in.agentsPerType();
  for (int k = 0; k < in.layerCount(); ++k) {
    for (int t = 0; t < in.typeCount(); ++t) {
      IntVarArgs perLocation;
      for (int l = 0; l < in.locationCount(); ++l) {
        IntVarArgs here;
        for (int r = 0; r < in.requirementCount(); ++r)
          if (in.requirement(r).location == l && in.activeAt(r, k)) here << count(r, t);
        if (here.size() == 1) perLocation << here[0];
        else if (here.size() > 1) perLocation << expr(home, max(here));
      }
      if (perLocation.size() > 1) linear(home, perLocation, IRT_LQ, perType[static_cast<std::size_t>(t)]);
    }
  }
}

// Used: an agent takes part (and draws power) iff it serves a non-start requirement or moves.
void MissionVars::postUsed(Home home) {
  const auto& in = *instance_;
  for (int a = 0; a < in.agentCount(); ++a) {
    BoolVarArgs reasons;
    for (int r = 0; r < in.requirementCount(); ++r)
      if (!in.requirement(r).start) reasons << assigned(r, a);
    for (int k = 0; k + 1 < in.layerCount(); ++k) reasons << expr(home, position(a, k) != position(a, k + 1));
    if (reasons.size() == 0) rel(home, used_[a], IRT_EQ, 0);
    else rel(home, BOT_OR, reasons, used_[a]);
  }
}

// The carry-free relaxation's facts about carrying (relaxation.hpp; docs/design/model.md, "Proof
// by relaxation"); nothing for an instance of the mission itself.
void MissionVars::postRelaxation(Home home) {
  const auto& in = *instance_;
  std::vector<int> carriers;  // the mission's carriers (a relaxed type keeps its capacity to say so)
  for (int a = 0; a < in.agentCount(); ++a)
    if (in.isMobile(a) && !in.typeOf(a).relaxedCarried && in.typeOf(a).capacity > 0) carriers.push_back(a);
  if (carriers.empty() ||
      std::none_of(in.types.begin(), in.types.end(), [](const ModelAgentType& t) { return t.relaxedCarried; }))
    return;
  // An agent that moves there on its own is carried in the mission, by a carrier that then takes part.
  BoolVarArgs carrierUsed;
  for (int c : carriers) carrierUsed << used_[c];
  BoolVar anyCarrier(home, 0, 1);
  rel(home, BOT_OR, carrierUsed, anyCarrier);
  for (int a = 0; a < in.agentCount(); ++a) {
    if (!in.typeOf(a).relaxedCarried) continue;
    for (int k = 0; k + 1 < in.layerCount(); ++k) rel(home, expr(home, position(a, k) != position(a, k + 1)) >> anyCarrier);
  }
  postRelaxedDelivery(home, carriers);
  // The lemma "no cargo" that makes the relaxation's layered model exact puts every agent at its
  // start or at requirement sites only (direct legs between the requirements it serves; a carrier
  // kept taking part makes one leg to a site it delivered to): other locations need no search.
  IntArgs sites;
  std::vector<bool> site(static_cast<std::size_t>(in.locationCount()), false);
  for (const auto& r : in.requirements) site[static_cast<std::size_t>(r.location)] = true;
  for (const auto& a : in.agents) site[static_cast<std::size_t>(a.start)] = true;
  for (int l = 0; l < in.locationCount(); ++l)
    if (site[static_cast<std::size_t>(l)]) sites << l;
  const IntSet allowed(sites);
  for (int a = 0; a < in.agentCount(); ++a)
    for (int k = 0; k < in.layerCount(); ++k) dom(home, position(a, k), allowed);
}

// Carry-free relaxation: deliveries. In a plan of the mission, an agent a that serves a
// requirement r away from its start was brought to r's site by some carrier c, arriving at a time
// x in [e, tau(r.from)] (e: a's release plus its fastest crossing; c's own crossing from its start
// too). Then c takes part; c is not at two sites at once: two deliveries by c to different sites
// are at least c's crossing apart (the fastest carrier's, here), and a requirement q that c serves
// elsewhere holds c there on [tau(q.from), tau(q.to)], so x is a crossing before or after it.
// `deliveryWho` (-1: no delivery) is branched by the relaxation proof; the times x are only
// propagated, so a relaxed plan found may leave them open (it then refutes nothing it should
// not: only an exhausted search proves; docs/design/model.md, "Proof by relaxation").
void MissionVars::postRelaxedDelivery(Home home, const std::vector<int>& carriers) {
  const auto& in = *instance_;
  const int C = static_cast<int>(carriers.size());
  const int hmax = std::max(0, in.horizonMax);
  struct Delivery {
    int agent, requirement, location;
    BoolVar active;
    IntVar who, x;
  };
  std::vector<Delivery> deliveries;
  IntVarArgs who;
  for (int a = 0; a < in.agentCount(); ++a) {
    if (!in.typeOf(a).relaxedCarried) continue;
    const int start = in.agent(a).start;
    for (int r = 0; r < in.requirementCount(); ++r) {
      const auto& req = in.requirement(r);
      if (req.start || req.location == start) continue;
      BoolVar active = assigned(r, a);
      if (active.zero()) continue;
      Delivery d{a, r, req.location, active, IntVar(home, -1, C - 1), IntVar(home, 0, hmax)};
      rel(home, d.who, IRT_GQ, 0, Reify(active, RM_EQV));
      const long long earliest =
          static_cast<long long>(in.agent(a).releaseSeconds) + in.travelSeconds(in.agent(a).type, start, req.location);
      if (earliest > hmax) {
        rel(home, active, IRT_EQ, 0);
        continue;
      }
      rel(home, d.x, IRT_GQ, static_cast<int>(earliest), Reify(active, RM_IMP));
      rel(home, d.x, IRT_LQ, layerTime(in.layerOf(req.from)), Reify(active, RM_IMP));
      for (int ci = 0; ci < C; ++ci) {
        const int c = carriers[static_cast<std::size_t>(ci)];
        BoolVar byC = expr(home, d.who == ci);
        rel(home, byC, BOT_IMP, used_[c], 1);
        const int approach = in.travelSeconds(in.agent(c).type, in.agent(c).start, req.location);
        if (approach > hmax) {
          rel(home, byC, IRT_EQ, 0);
          continue;
        }
        rel(home, d.x, IRT_GQ, approach, Reify(byC, RM_IMP));
        // Requirements c serves elsewhere: x a crossing before their start or after their end.
        for (int q = 0; q < in.requirementCount(); ++q) {
          const auto& other = in.requirement(q);
          if (other.location == req.location) continue;
          BoolVar there = assigned(q, c);
          if (there.zero()) continue;
          const int go = in.travelSeconds(in.agent(c).type, req.location, other.location);
          const int back = in.travelSeconds(in.agent(c).type, other.location, req.location);
          if (go > hmax || back > hmax) {
            rel(home, byC, BOT_AND, there, 0);
            continue;
          }
          BoolVar both = expr(home, byC && there);
          BoolVar before = expr(home, d.x + go <= layerTime(in.layerOf(other.from)));
          BoolVar after = expr(home, d.x >= layerTime(in.layerOf(other.to)) + back);
          rel(home, both >> (before || after));
        }
      }
      who << d.who;
      deliveries.push_back(d);
    }
  }
  // Two deliveries by one carrier to different sites: a crossing apart.
  std::vector<std::vector<int>> crossing(static_cast<std::size_t>(in.locationCount()),
                                         std::vector<int>(static_cast<std::size_t>(in.locationCount()), hmax + 1));
  for (int l = 0; l < in.locationCount(); ++l)
    for (int m = 0; m < in.locationCount(); ++m)
      for (int c : carriers)
        crossing[static_cast<std::size_t>(l)][static_cast<std::size_t>(m)] =
            std::min(crossing[static_cast<std::size_t>(l)][static_cast<std::size_t>(m)], in.travelSeconds(in.agent(c).type, l, m));
  // (Quadratic in the deliveries: left out on large missions, which only weakens the bound.)
  constexpr std::size_t kMaxPairwise = 200;
  for (std::size_t i = 0; i < deliveries.size() && deliveries.size() <= kMaxPairwise; ++i)
    for (std::size_t j = i + 1; j < deliveries.size(); ++j) {
      const auto& u = deliveries[i];
      const auto& v = deliveries[j];
      if (u.location == v.location) continue;
      const int uv = std::min(crossing[static_cast<std::size_t>(u.location)][static_cast<std::size_t>(v.location)], hmax + 1);
      const int vu = std::min(crossing[static_cast<std::size_t>(v.location)][static_cast<std::size_t>(u.location)], hmax + 1);
      BoolVar same = expr(home, u.active && v.active && (u.who == v.who));
      rel(home, same >> ((u.x + uv <= v.x) || (v.x + vu <= u.x)));
    }
  // One agent's deliveries: it left the site of a requirement it served before the next one's
  // site only after that requirement's end.
  for (const auto& u : deliveries)
    for (const auto& v : deliveries) {
      if (u.agent != v.agent || u.location == v.location) continue;
      const auto& first = in.requirement(u.requirement);
      const auto& next = in.requirement(v.requirement);
      if (in.layerOf(first.to) > in.layerOf(next.from)) continue;
      const int go = std::min(crossing[static_cast<std::size_t>(u.location)][static_cast<std::size_t>(v.location)], hmax + 1);
      rel(home, v.x, IRT_GQ, expr(home, layerTime(in.layerOf(first.to)) + go), Reify(expr(home, u.active && v.active), RM_IMP));
    }
  deliveryWho_ = IntVarArray(home, who);
}
// Model constraints (semantics §2): paper readings per requirement, upstream readings under
// templ-compat; access constraints count arrivals at the location.
void MissionVars::postModelConstraints(Home home) {
  const auto& in = *instance_;
  const bool compat = in.options.semantics.templCompat;
  for (const auto& c : in.constraints) {
    std::vector<int> ofType;
    for (int a = 0; a < in.agentCount(); ++a)
      if (in.agent(a).type == c.type) ofType.push_back(a);
    using Kind = ModelCardinalityConstraint::Kind;
    auto column = [&](int a) {
      BoolVarArgs b;
      for (int r : c.requirements) b << assigned(r, a);
      return b;
    };
    switch (c.kind) {
      case Kind::MinCard:
      case Kind::MaxCard: {
        const IntRelType irt = c.kind == Kind::MinCard ? IRT_GQ : IRT_LQ;
        if (compat) {
          BoolVarArgs any;
          for (int a : ofType) any << expr(home, sum(column(a)) >= 1);
          linear(home, any, irt, c.value);
        } else {
          for (int r : c.requirements) rel(home, count(r, c.type), irt, c.value);
        }
        break;
      }
      case Kind::AllDistinct:
        for (int a : ofType) linear(home, column(a), IRT_LQ, 1);
        break;
      case Kind::MinDistinct:
      case Kind::MaxDistinct: {
        const IntRelType irt = c.kind == Kind::MinDistinct ? IRT_GQ : IRT_LQ;
        for (std::size_t i = 0; i < c.requirements.size(); ++i)
          for (std::size_t j = i + 1; j < c.requirements.size(); ++j) {
            const int r = c.requirements[i], r2 = c.requirements[j];
            if (compat) {
              BoolVarArgs diff;
              for (int a : ofType) diff << expr(home, assigned(r, a) != assigned(r2, a));
              linear(home, diff, irt, c.value);
            } else {
              rel(home, expr(home, abs(count(r, c.type) - count(r2, c.type))), irt, c.value);
            }
          }
        break;
      }
      case Kind::MinEqual:
      case Kind::MaxEqual: {
        BoolVarArgs all;
        for (int a : ofType) all << expr(home, sum(column(a)) == static_cast<int>(c.requirements.size()));
        linear(home, all, c.kind == Kind::MinEqual ? IRT_GQ : IRT_LQ, c.value);
        break;
      }
      case Kind::AllEqual:
        for (int a : ofType)
          for (std::size_t i = 1; i < c.requirements.size(); ++i)
            rel(home, assigned(c.requirements[0], a), IRT_EQ, assigned(c.requirements[i], a));
        break;
      case Kind::MinAccess:
      case Kind::MaxAccess: {
        BoolVarArgs arrivals;
        for (int a : ofType)
          for (int k = 0; k + 1 < in.layerCount(); ++k)
            arrivals << expr(home, position(a, k) != c.location && position(a, k + 1) == c.location);
        linear(home, arrivals, c.kind == Kind::MinAccess ? IRT_GQ : IRT_LQ, c.value);
        break;
      }
    }
  }
}

// Symmetry: the agents of a class (one type, start and start group, cp/model/agent_classes.hpp) are
// interchangeable; keep the lexicographically largest (assignment column, then route) first. Valid
// because no constraint names an agent.
void MissionVars::postSymmetryBreaking(Home home) {
  const auto& in = *instance_;
  auto signature = [&](int a) {
    IntVarArgs s;
    for (int r = 0; r < in.requirementCount(); ++r) s << channel(home, assigned(r, a));
    for (int k = 1; k < in.layerCount(); ++k) s << position(a, k);
    return s;
  };
  // Each member is chained to the next member of its class only, posted in agent order.
  std::vector<int> next(static_cast<std::size_t>(in.agentCount()), -1);
  for (const auto& c : agentClasses(in))
    for (std::size_t i = 0; i + 1 < c.agents.size(); ++i) next[static_cast<std::size_t>(c.agents[i])] = c.agents[i + 1];
  for (int a = 0; a < in.agentCount(); ++a)
    if (const int b = next[static_cast<std::size_t>(a)]; b >= 0) rel(home, signature(a), IRT_GQ, signature(b));
}

// Reliability and SAF: reliability per requirement over its duration; SAF is the least over the
// satisfied non-start requirements. Returns the duration variables (te - ts per requirement).
IntVarArgs MissionVars::postReliabilityAndSafety(Home home) {
  const auto& in = *instance_;
  const int K = in.options.safetyResolution;
  IntVarArgs safIn;
  IntVarArgs durations;
  for (int r = 0; r < in.requirementCount(); ++r) {
    const auto& req = in.requirement(r);
    IntVarArgs cnt;
    for (int t = 0; t < in.typeCount(); ++t) cnt << count(r, t);
    // Duration = the gaps between its layers (so it sees the legs made inside the requirement).
    IntVarArgs inside;
    for (int k = in.layerOf(req.from); k < in.layerOf(req.to); ++k) inside << gaps_[k];
    // Its lower bound is stated, not left to propagation: dur = te - ts alone only gives
    // te.min - ts.max (negative until times are fixed), and the reliability bound reads dur.min.
    // Without it the safety bound of every open requirement was R over 0 s, so BAB could not
    // prune a subtree whose routes were fixed and enumerated the times second by second
    // (relay-three-sites: 1.6 M nodes in 5 s without a proof).
    const int hmax = std::max(0, in.horizonMax);
    // The mission's duration bounds of this very interval go on dur as well: stated on the times
    // only, a reliability bound below the minimum duration made the two constraints creep the
    // times towards each other one second per round across the whole horizon before failing
    // (generated (6,32,8,32) seed 3: one LNS neighbourhood, 92 nodes, 868 M propagations, 10 s).
    int durMin = std::min(requirementMinSeconds(in.options.semantics), hmax), durMax = hmax;
    for (const auto& d : in.durations) {
      if (d.from != req.from || d.to != req.to) continue;
      if (d.min >= 0) durMin = std::max<long long>(durMin, std::min<long long>(d.min, hmax));
      if (d.max >= 0) durMax = std::min<long long>(durMax, std::max<long long>(d.max, 0));
    }
    IntVar dur(home, std::min(durMin, durMax), durMax);
    if (inside.size() > 0) linear(home, inside, IRT_EQ, dur);
    durations << dur;
    rel(home, dur == times_[req.to] - times_[req.from]);
    propagators::reliabilityBound(home, cnt, times_[req.from], times_[req.to], dur, reliability_[r], req.reliability, K);
    IntVar s(home, 0, K);
    rel(home, s, IRT_EQ, reliability_[r], Reify(satisfied_[r], RM_IMP));
    rel(home, s, IRT_EQ, K, Reify(expr(home, !satisfied_[r]), RM_IMP));
    if (!req.start) safIn << s;  // start requirements are not part of SAF (docs/semantics-notes.md)
  }
  safety_ = IntVar(home, 0, K);
  if (safIn.size() > 0) min(home, safIn, safety_);
  else rel(home, safety_, IRT_EQ, K);
  // Epsilon-constraint restrictions (redplan pareto): the scaled SAF is floor(R * K), so
  // SAF_int >= ceil(s * K) holds exactly when the real SAF reaches s on the K grid.
  if (in.options.minSafety > 0)
    rel(home, safety_, IRT_GQ, static_cast<int>(std::ceil(in.options.minSafety * K - 1e-9)));
  if (in.options.minEfficacy > 0)
    linear(home, satisfied_, IRT_GQ,
           static_cast<int>(std::ceil(in.options.minEfficacy * in.requirementCount() - 1e-9)));
  return durations;
}

// Energy: E = P_used * H, scaled to the cost's integer units; `powerFloor` (cost_bounds) bounds
// the power of the used agents from below before they are committed.
void MissionVars::postEnergy(Home home, IntVar powerFloor) {
  const auto& in = *instance_;
  std::vector<double> watts;
  for (int a = 0; a < in.agentCount(); ++a) watts.push_back(std::max(0.0, in.typeOf(a).powerWatts));
  const double scale = energyScale(in);
  energyTerm_ = IntVar(home, 0, Int::Limits::max);
  propagators::energyBound(home, used_, horizon_, energyTerm_, watts, scale, powerFloor);
}

// Cost = sign(alpha) * energy term + sum_r bcoef * sat_r + ecoef * SAF (units of 1/costResolution).
void MissionVars::postCost(Home home) {
  const auto& in = *instance_;
  const auto& sem = in.options.semantics;
  const int R = in.requirementCount();
  const double res = in.options.costResolution;
  const int bcoef = R > 0 ? static_cast<int>(std::lround(sem.beta * res / R)) : 0;
  const int ecoef = safetyCostCoefficient(in);
  IntArgs satCoef;
  IntVarArgs sats;
  for (int r = 0; r < R; ++r) {
    satCoef << bcoef;
    sats << channel(home, satisfied_[r]);
  }
  IntVar satTerm(home, Int::Limits::min, Int::Limits::max);
  linear(home, satCoef, sats, IRT_EQ, satTerm);
  cost_ = IntVar(home, Int::Limits::min, Int::Limits::max);
  linear(home, IntArgs({sem.alpha >= 0 ? 1 : -1, 1, ecoef}), IntVarArgs({energyTerm_, satTerm, safety_}), IRT_EQ, cost_);
  // Energy and SAF bounded together per number of used agents (cp/model/fleet_bounds.hpp).
  postFleetProfile(home, *this, satTerm);
}

double MissionVars::realCost() const {
  return static_cast<double>(cost_.val()) / instance_->options.costResolution;
}

IntVar MissionVars::layerTime(int k) const { return times_[instance_->layerOrder[static_cast<std::size_t>(k)]]; }

IntVarArgs MissionVars::route(int a) const {
  IntVarArgs p;
  for (int k = 0; k < instance_->layerCount(); ++k) p << position(a, k);
  return p;
}

IntVarArgs MissionVars::positionsLayerMajor() const {
  IntVarArgs v;
  for (int k = 0; k < instance_->layerCount(); ++k)
    for (int a = 0; a < instance_->agentCount(); ++a) v << position(a, k);
  return v;
}

int MissionVars::layerMajorStayValue(const MissionVars& m, IntVar x, int i) {
  const int agents = m.instance().agentCount();
  const int a = i % agents, k = i / agents;
  const IntVar prev = k > 0 ? m.position(a, k - 1) : IntVar();
  return stayElseNearest(Int::IntView(x), k > 0 && prev.assigned() ? prev.val() : -1, nullptr, 0);
}

void MissionVars::branchDefault(Home home, const VarsLocator& locate) const {
  branch(home, satisfied_, BOOL_VAR_NONE(), BOOL_VAL_MAX());
  branch(home, composition_, INT_VAR_NONE(), INT_VAL_MIN());
  branch(home, assignment_, BOOL_VAR_NONE(), BOOL_VAL_MAX());
  // Routes layer by layer, so leg timing and capacity see whole gaps early.
  branch(home, positionsLayerMajor(), INT_VAR_NONE(),
         INT_VAL([locate](const Space& s, IntVar x, int i) { return layerMajorStayValue(locate(s), x, i); }));
  branch(home, times_, INT_VAR_NONE(), INT_VAL_MIN());
}

}  // namespace redplan::cp
