// SPDX-License-Identifier: BSD-3-Clause
// Posting the mission model (docs/model.md): times, compositions, assignments, layered routes,
// transport capacity, leg timing, model constraints, symmetry breaking and the cost.
#include "cp/model/mission_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "cp/model/cost_bounds.hpp"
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

int nReq(const ModelInstance& in) { return static_cast<int>(in.requirements.size()); }
int nTypes(const ModelInstance& in) { return static_cast<int>(in.types.size()); }
int nAgents(const ModelInstance& in) { return static_cast<int>(in.agents.size()); }
int nLayers(const ModelInstance& in) { return static_cast<int>(in.layerOrder.size()); }
int nLoc(const ModelInstance& in) { return static_cast<int>(in.locations.size()); }
}  // namespace

MissionModel::MissionModel(std::shared_ptr<const ModelInstance> instance) : instance_(std::move(instance)) {
  const auto& in = *instance_;
  if (in.layerOrder.empty()) throw std::invalid_argument("MissionModel: instance has no timepoints");
  times_ = IntVarArray(*this, static_cast<int>(in.timepoints.size()), 0, std::max(0, in.horizonMax));
  composition_ = IntVarArray(*this, nReq(in) * nTypes(in), 0, Int::Limits::max);
  counts_ = IntVarArray(*this, nReq(in) * nTypes(in), 0, Int::Limits::max);
  assignment_ = BoolVarArray(*this, nReq(in) * nAgents(in), 0, 1);
  positions_ = IntVarArray(*this, nAgents(in) * nLayers(in), 0, std::max(0, nLoc(in) - 1));
  satisfied_ = BoolVarArray(*this, nReq(in), 0, 1);
  used_ = BoolVarArray(*this, nAgents(in), 0, 1);
  reliability_ = IntVarArray(*this, nReq(in), 0, in.options.safetyResolution);
  postTime();
  postCompositions();
  if (in.options.formulation == RouteFormulation::Visits) postRoutesVisits();
  else postRoutesLayered();
  if (in.options.formulation == RouteFormulation::Layered) postTransportFlow();
  postModelConstraints();
  if (in.options.symmetryBreaking) postSymmetryBreaking();
  postCost();
}

MissionModel::MissionModel(MissionModel& other)
    : IntMinimizeSpace(other), instance_(other.instance_), transportFlow_(other.transportFlow_) {
  times_.update(*this, other.times_);
  gaps_.update(*this, other.gaps_);
  horizon_.update(*this, other.horizon_);
  composition_.update(*this, other.composition_);
  counts_.update(*this, other.counts_);
  assignment_.update(*this, other.assignment_);
  positions_.update(*this, other.positions_);
  satisfied_.update(*this, other.satisfied_);
  used_.update(*this, other.used_);
  reliability_.update(*this, other.reliability_);
  satCount_.update(*this, other.satCount_);
  safety_.update(*this, other.safety_);
  power_.update(*this, other.power_);
  energyTerm_.update(*this, other.energyTerm_);
  cost_.update(*this, other.cost_);
}

Space* MissionModel::copy() { return new MissionModel(*this); }

IntVar MissionModel::composition(int r, int t) const { return composition_[r * nTypes(*instance_) + t]; }
IntVar MissionModel::count(int r, int t) const { return counts_[r * nTypes(*instance_) + t]; }
BoolVar MissionModel::assigned(int r, int a) const { return assignment_[r * nAgents(*instance_) + a]; }
IntVar MissionModel::position(int a, int layer) const { return positions_[a * nLayers(*instance_) + layer]; }

IntVarArgs MissionModel::mobilePositions() const {
  IntVarArgs v;
  const auto& in = *instance_;
  for (int k = 0; k < nLayers(in); ++k)
    for (int a = 0; a < nAgents(in); ++a)
      if (in.types[static_cast<std::size_t>(in.agents[static_cast<std::size_t>(a)].type)].mobile) v << position(a, k);
  return v;
}

IntVarArgs MissionModel::immobilePositions() const {
  IntVarArgs v;
  const auto& in = *instance_;
  for (int k = 0; k < nLayers(in); ++k)
    for (int a = 0; a < nAgents(in); ++a)
      if (!in.types[static_cast<std::size_t>(in.agents[static_cast<std::size_t>(a)].type)].mobile) v << position(a, k);
  return v;
}

void MissionModel::postTime() {
  const auto& in = *instance_;
  const auto& sem = in.options.semantics;
  const int K = nLayers(in);
  rel(*this, times_[in.layerOrder[0]] == 0);
  // The layer order is a linear extension of the qualitative network: times follow it. The gaps
  // are variables of their own so that leg timing bounds them and durations add them up.
  gaps_ = IntVarArray(*this, std::max(0, K - 1), 0, std::max(0, in.horizonMax));
  for (int k = 0; k + 1 < K; ++k)
    rel(*this, times_[in.layerOrder[static_cast<std::size_t>(k + 1)]] == times_[in.layerOrder[static_cast<std::size_t>(k)]] + gaps_[k]);
  for (const auto& r : in.relations) {
    switch (r.kind) {
      case ModelRelation::Kind::Less: rel(*this, times_[r.lhs] + 1 <= times_[r.rhs]); break;
      case ModelRelation::Kind::LessEqual: rel(*this, times_[r.lhs] <= times_[r.rhs]); break;
      case ModelRelation::Kind::Equal: rel(*this, times_[r.lhs] == times_[r.rhs]); break;
      case ModelRelation::Kind::Distinct: rel(*this, times_[r.lhs] != times_[r.rhs]); break;
    }
  }
  for (const auto& d : in.durations) {
    rel(*this, times_[d.from] < times_[d.to]);
    if (d.min >= 0) rel(*this, times_[d.to] - times_[d.from] >= static_cast<int>(std::min<long long>(d.min, Int::Limits::max)));
    if (d.max >= 0) rel(*this, times_[d.to] - times_[d.from] <= static_cast<int>(std::min<long long>(d.max, Int::Limits::max)));
  }
  const int minActivity = requirementMinSeconds(sem);
  for (const auto& r : in.requirements) rel(*this, times_[r.to] - times_[r.from] >= minActivity);
  horizon_ = times_[in.layerOrder[static_cast<std::size_t>(K - 1)]];
}

void MissionModel::postCompositions() {
  const auto& in = *instance_;
  const int T = nTypes(in), A = nAgents(in);
  const auto perType = in.agentsPerType();
  for (int r = 0; r < nReq(in); ++r) {
    const auto& req = in.requirements[static_cast<std::size_t>(r)];
    IntVarArgs comp, cnt;
    for (int t = 0; t < T; ++t) {
      comp << composition(r, t);
      cnt << count(r, t);
      rel(*this, composition(r, t) <= perType[static_cast<std::size_t>(t)]);
      rel(*this, count(r, t) <= std::min(perType[static_cast<std::size_t>(t)], req.maxCount[static_cast<std::size_t>(t)]));
      BoolVarArgs members;
      for (int a = 0; a < A; ++a)
        if (in.agents[static_cast<std::size_t>(a)].type == t) members << assigned(r, a);
      linear(*this, members, IRT_EQ, count(r, t));
      rel(*this, count(r, t) >= composition(r, t));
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
      fail();
      return;
    }
    extensional(*this, comp, ts);
    if (!partial) {
      rel(*this, satisfied_[r], IRT_EQ, 1);
      // Redundant with the composition's domain, but it narrows the counts directly.
      propagators::compositionSupport(*this, cnt, req.rows);
    } else {
      rel(*this, satisfied_[r] == (sum(comp) >= 1));
      for (int t = 0; t < T; ++t) rel(*this, count(r, t) <= perType[static_cast<std::size_t>(t)] * satisfied_[r]);
    }
    // ψ: agents beyond the chosen minimal composition, per requirement, mobile / immobile.
    IntVarArgs extraMobile, extraImmobile;
    for (int t = 0; t < T; ++t) {
      IntVar extra = expr(*this, count(r, t) - composition(r, t));
      (in.types[static_cast<std::size_t>(t)].mobile ? extraMobile : extraImmobile) << extra;
    }
    if (extraMobile.size() > 0) linear(*this, extraMobile, IRT_LQ, in.options.psiMobile);
    if (extraImmobile.size() > 0) linear(*this, extraImmobile, IRT_LQ, in.options.psiImmobile);
  }
}

void MissionModel::postRoutesLayered() {
  const auto& in = *instance_;
  const int A = nAgents(in), K = nLayers(in), L = nLoc(in), R = nReq(in), T = nTypes(in);
  // Start positions and presence.
  propagators::PresenceData presence;
  for (const auto& req : in.requirements) {
    presence.location.push_back(req.location);
    presence.first.push_back(in.layerOf(req.from));
    presence.last.push_back(in.layerOf(req.to));
  }
  for (int a = 0; a < A; ++a) {
    rel(*this, position(a, 0), IRT_EQ, in.agents[static_cast<std::size_t>(a)].start);
    BoolVarArgs x;
    IntVarArgs p;
    for (int r = 0; r < R; ++r) x << assigned(r, a);
    for (int k = 0; k < K; ++k) p << position(a, k);
    propagators::routePresence(*this, x, p, presence);
  }
  // Capacity dimensions: 0 transport units; then per-class limits; then docking (connectivity).
  propagators::TransportData transport;
  transport.locations = L;
  {
    std::vector<int> dem, cap;
    for (const auto& ag : in.agents) {
      const auto& ty = in.types[static_cast<std::size_t>(ag.type)];
      dem.push_back(ty.mobile ? 0 : std::max(1, ty.demand));
      cap.push_back(ty.mobile ? std::max(0, ty.capacity) : 0);
    }
    transport.demand.push_back(dem);
    transport.capacity.push_back(cap);
    for (std::size_t d = 0; d < in.limitClasses.size(); ++d) {
      std::vector<int> dm, cp;
      for (const auto& ag : in.agents) {
        const auto& ty = in.types[static_cast<std::size_t>(ag.type)];
        dm.push_back(!ty.mobile && d < ty.limitMember.size() ? ty.limitMember[d] : 0);
        cp.push_back(ty.mobile && d < ty.limitCapacity.size() ? ty.limitCapacity[d] : 0);
      }
      transport.demand.push_back(dm);
      transport.capacity.push_back(cp);
    }
  }
  propagators::LegTimingData timing;
  timing.locations = L;
  for (const auto& ag : in.agents) {
    timing.type.push_back(ag.type);
    timing.mobile.push_back(in.types[static_cast<std::size_t>(ag.type)].mobile);
  }
  for (int t = 0; t < T; ++t) {
    std::vector<int> tt(static_cast<std::size_t>(L * L));
    for (int a = 0; a < L; ++a)
      for (int b = 0; b < L; ++b) tt[static_cast<std::size_t>(a * L + b)] = in.travelSeconds(t, a, b);
    timing.travel.push_back(std::move(tt));
  }
  timing.coalitionSeconds = in.options.semantics.rhoCoalitionSeconds();
  timing.agentSeconds = in.options.semantics.rhoAgentSeconds();
  timing.upstreamFormula = in.options.semantics.rho == RhoVariant::Upstream;
  for (int k = 0; k + 1 < K; ++k) {
    IntVarArgs from, to, history;
    for (int a = 0; a < A; ++a) {
      from << position(a, k);
      to << position(a, k + 1);
      for (int j = 0; j <= k + 1; ++j) history << position(a, j);
    }
    propagators::transportCapacity(*this, from, to, transport);
    auto data = timing;
    data.layer = k;
    propagators::legTiming(*this, history, gaps_[k], std::move(data));
  }
  // Immobile agents of a type nothing mobile can carry stay where they are.
  // Occupancy: requirements active at the same layer at different locations share the pool.
  const auto perType = in.agentsPerType();
  for (int k = 0; k < K; ++k) {
    for (int t = 0; t < T; ++t) {
      IntVarArgs perLocation;
      for (int l = 0; l < L; ++l) {
        IntVarArgs here;
        for (int r = 0; r < R; ++r) {
          const auto& req = in.requirements[static_cast<std::size_t>(r)];
          if (req.location == l && in.layerOf(req.from) <= k && k <= in.layerOf(req.to)) here << count(r, t);
        }
        if (here.size() == 1) perLocation << here[0];
        else if (here.size() > 1) perLocation << expr(*this, max(here));
      }
      if (perLocation.size() > 1) linear(*this, perLocation, IRT_LQ, perType[static_cast<std::size_t>(t)]);
    }
  }
  // used[a]: serves a non-start requirement or moves.
  for (int a = 0; a < A; ++a) {
    BoolVarArgs reasons;
    for (int r = 0; r < R; ++r)
      if (!in.requirements[static_cast<std::size_t>(r)].start) reasons << assigned(r, a);
    for (int k = 0; k + 1 < K; ++k) reasons << expr(*this, position(a, k) != position(a, k + 1));
    if (reasons.size() == 0) rel(*this, used_[a], IRT_EQ, 0);
    else rel(*this, BOT_OR, reasons, used_[a]);
  }
}

void MissionModel::postRoutesVisits() {
  // Prototype for the formulation comparison (docs/model.md): no position variables; for every
  // agent and every pair of requirements at different locations that it serves, one must end
  // (plus travel) before the other starts. Mobile agents only; routes are read off the order.
  const auto& in = *instance_;
  const int A = nAgents(in), R = nReq(in), K = nLayers(in);
  for (int a = 0; a < A; ++a) {
    const auto& ag = in.agents[static_cast<std::size_t>(a)];
    if (!in.types[static_cast<std::size_t>(ag.type)].mobile)
      throw std::invalid_argument("MissionModel: the visits formulation handles mobile agents only");
    for (int k = 0; k < K; ++k) rel(*this, position(a, k), IRT_EQ, ag.start);  // unused by this formulation
    for (int r = 0; r < R; ++r) {
      const auto& s = in.requirements[static_cast<std::size_t>(r)];
      const int fromStart = in.travelSeconds(ag.type, ag.start, s.location);
      if (s.location != ag.start) rel(*this, assigned(r, a) >> (times_[s.from] >= fromStart));
      for (int r2 = r + 1; r2 < R; ++r2) {
        const auto& s2 = in.requirements[static_cast<std::size_t>(r2)];
        const int t12 = in.travelSeconds(ag.type, s.location, s2.location);
        const int t21 = in.travelSeconds(ag.type, s2.location, s.location);
        if (s.location == s2.location) continue;
        rel(*this, (assigned(r, a) && assigned(r2, a)) >>
                       ((times_[s.to] + t12 <= times_[s2.from]) || (times_[s2.to] + t21 <= times_[s.from])));
      }
    }
    BoolVarArgs reasons;
    for (int r = 0; r < R; ++r)
      if (!in.requirements[static_cast<std::size_t>(r)].start) reasons << assigned(r, a);
    if (reasons.size() == 0) rel(*this, used_[a], IRT_EQ, 0);
    else rel(*this, BOT_OR, reasons, used_[a]);
  }
}

void MissionModel::postModelConstraints() {
  const auto& in = *instance_;
  const bool compat = in.options.semantics.templCompat;
  const int A = nAgents(in), K = nLayers(in);
  for (const auto& c : in.constraints) {
    std::vector<int> ofType;
    for (int a = 0; a < A; ++a)
      if (in.agents[static_cast<std::size_t>(a)].type == c.type) ofType.push_back(a);
    using Kind = ModelCardinalityConstraint::Kind;
    auto inAny = [&](int a) {
      BoolVarArgs b;
      for (int r : c.requirements) b << assigned(r, a);
      return expr(*this, sum(b) >= 1);
    };
    auto inAll = [&](int a) {
      BoolVarArgs b;
      for (int r : c.requirements) b << assigned(r, a);
      return expr(*this, sum(b) == static_cast<int>(c.requirements.size()));
    };
    switch (c.kind) {
      case Kind::MinCard:
      case Kind::MaxCard: {
        const IntRelType irt = c.kind == Kind::MinCard ? IRT_GQ : IRT_LQ;
        if (compat) {
          BoolVarArgs any;
          for (int a : ofType) any << inAny(a);
          linear(*this, any, irt, c.value);
        } else {
          for (int r : c.requirements) rel(*this, count(r, c.type), irt, c.value);
        }
        break;
      }
      case Kind::AllDistinct:
        for (int a : ofType) {
          BoolVarArgs b;
          for (int r : c.requirements) b << assigned(r, a);
          linear(*this, b, IRT_LQ, 1);
        }
        break;
      case Kind::MinDistinct:
      case Kind::MaxDistinct: {
        const IntRelType irt = c.kind == Kind::MinDistinct ? IRT_GQ : IRT_LQ;
        for (std::size_t i = 0; i < c.requirements.size(); ++i)
          for (std::size_t j = i + 1; j < c.requirements.size(); ++j) {
            const int r = c.requirements[i], r2 = c.requirements[j];
            if (compat) {
              BoolVarArgs diff;
              for (int a : ofType) diff << expr(*this, assigned(r, a) != assigned(r2, a));
              linear(*this, diff, irt, c.value);
            } else {
              rel(*this, expr(*this, abs(count(r, c.type) - count(r2, c.type))), irt, c.value);
            }
          }
        break;
      }
      case Kind::MinEqual:
      case Kind::MaxEqual: {
        BoolVarArgs all;
        for (int a : ofType) all << inAll(a);
        linear(*this, all, c.kind == Kind::MinEqual ? IRT_GQ : IRT_LQ, c.value);
        break;
      }
      case Kind::AllEqual:
        for (int a : ofType)
          for (std::size_t i = 1; i < c.requirements.size(); ++i)
            rel(*this, assigned(c.requirements[0], a), IRT_EQ, assigned(c.requirements[i], a));
        break;
      case Kind::MinAccess:
      case Kind::MaxAccess: {
        if (in.options.formulation == RouteFormulation::Visits) break;
        BoolVarArgs arrivals;
        for (int a : ofType)
          for (int k = 0; k + 1 < K; ++k)
            arrivals << expr(*this, position(a, k) != c.location && position(a, k + 1) == c.location);
        linear(*this, arrivals, c.kind == Kind::MinAccess ? IRT_GQ : IRT_LQ, c.value);
        break;
      }
    }
  }
}

void MissionModel::postSymmetryBreaking() {
  // Agents of one type with one start are interchangeable: keep the lexicographically largest
  // (assignment column, then route) first. Valid because no constraint names an agent.
  const auto& in = *instance_;
  const int A = nAgents(in), R = nReq(in), K = nLayers(in);
  auto signature = [&](int a) {
    IntVarArgs s;
    for (int r = 0; r < R; ++r) s << channel(*this, assigned(r, a));
    if (in.options.formulation == RouteFormulation::Layered)
      for (int k = 1; k < K; ++k) s << position(a, k);
    return s;
  };
  for (int a = 0; a < A; ++a) {
    for (int b = a + 1; b < A; ++b) {
      const auto& x = in.agents[static_cast<std::size_t>(a)];
      const auto& y = in.agents[static_cast<std::size_t>(b)];
      if (x.type != y.type || x.start != y.start) continue;
      rel(*this, signature(a), IRT_GQ, signature(b));
      break;  // chain to the next interchangeable agent only
    }
  }
}

void MissionModel::postCost() {
  const auto& in = *instance_;
  const auto& sem = in.options.semantics;
  const int R = nReq(in), A = nAgents(in), T = nTypes(in);
  const int K = in.options.safetyResolution;
  // Reliability per requirement and SAF over the satisfied ones.
  IntVarArgs safIn;
  IntVarArgs durations;  // per requirement, for the layer-distance bound (cost_bounds)
  for (int r = 0; r < R; ++r) {
    const auto& req = in.requirements[static_cast<std::size_t>(r)];
    IntVarArgs cnt;
    for (int t = 0; t < T; ++t) cnt << count(r, t);
    // Duration = the gaps between its layers (so it sees the legs made inside the requirement).
    IntVarArgs inside;
    for (int k = in.layerOf(req.from); k < in.layerOf(req.to); ++k) inside << gaps_[k];
    // Its lower bound is stated, not left to propagation: dur = te - ts alone only gives
    // te.min - ts.max (negative until times are fixed), and the reliability bound reads dur.min.
    // Without it the safety bound of every open requirement was R over 0 s, so BAB could not
    // prune a subtree whose routes were fixed and enumerated the times second by second
    // (relay-three-sites: 1.6 M nodes in 5 s without a proof).
    IntVar dur(*this, std::min(requirementMinSeconds(sem), std::max(0, in.horizonMax)), std::max(0, in.horizonMax));
    if (inside.size() > 0) linear(*this, inside, IRT_EQ, dur);
    durations << dur;
    rel(*this, dur == times_[req.to] - times_[req.from]);
    propagators::reliabilityBound(*this, cnt, times_[req.from], times_[req.to], dur, reliability_[r], req.reliability, K);
    IntVar s(*this, 0, K);
    rel(*this, s, IRT_EQ, reliability_[r], Reify(satisfied_[r], RM_IMP));
    rel(*this, s, IRT_EQ, K, Reify(expr(*this, !satisfied_[r]), RM_IMP));
    if (!req.start) safIn << s;  // start requirements are not part of SAF (docs/semantics-notes.md)
  }
  safety_ = IntVar(*this, 0, K);
  if (safIn.size() > 0) min(*this, safIn, safety_);
  else rel(*this, safety_, IRT_EQ, K);
  satCount_ = IntVar(*this, 0, std::max(0, R));
  linear(*this, satisfied_, IRT_EQ, satCount_);
  // Epsilon-constraint restrictions (redplan pareto): the scaled SAF is floor(R * K), so
  // SAF_int >= ceil(s * K) holds exactly when the real SAF reaches s on the K grid.
  if (in.options.minSafety > 0)
    rel(*this, safety_, IRT_GQ, static_cast<int>(std::ceil(in.options.minSafety * K - 1e-9)));
  if (in.options.minEfficacy > 0)
    rel(*this, satCount_, IRT_GQ, static_cast<int>(std::ceil(in.options.minEfficacy * R - 1e-9)));
  // Energy.
  std::vector<double> watts;
  IntArgs wattsInt;
  for (int a = 0; a < A; ++a) {
    const double w = in.types[static_cast<std::size_t>(in.agents[static_cast<std::size_t>(a)].type)].powerWatts;
    watts.push_back(std::max(0.0, w));
    wattsInt << static_cast<int>(std::lround(std::max(0.0, w)));
  }
  power_ = IntVar(*this, 0, Int::Limits::max);
  linear(*this, wattsInt, used_, IRT_EQ, power_);
  const double res = in.options.costResolution;
  const double scale = std::abs(sem.alpha) * res / (3.6e6 * std::max(1e-12, in.eMaxKwh));
  energyTerm_ = IntVar(*this, 0, Int::Limits::max);
  // Horizon and power lower bounds (cp/model/cost_bounds.hpp) make the energy term bite early.
  IntVar powerFloor = postCostBounds(*this, durations);
  propagators::energyBound(*this, used_, horizon_, energyTerm_, watts, scale, powerFloor);
  // cost = sign(alpha) * e + sum_r bcoef * sat_r + ecoef * SAF  (units of 1/costResolution)
  const int bcoef = R > 0 ? static_cast<int>(std::lround(sem.beta * res / R)) : 0;
  const int ecoef = static_cast<int>(std::lround(sem.epsilon * res / K));
  IntArgs coef;
  IntVarArgs vars;
  coef << (sem.alpha >= 0 ? 1 : -1);
  vars << energyTerm_;
  for (int r = 0; r < R; ++r) {
    coef << bcoef;
    vars << channel(*this, satisfied_[r]);
  }
  coef << ecoef;
  vars << safety_;
  cost_ = IntVar(*this, Int::Limits::min, Int::Limits::max);
  linear(*this, coef, vars, IRT_EQ, cost_);
}

double MissionModel::realCost() const {
  return static_cast<double>(cost_.val()) / instance_->options.costResolution;
}

namespace {
/// Positions, branched layer by layer (index i = layer * agents + agent): stay where the agent
/// was at the previous layer if possible, else the smallest location.
int stayValue(const Space& home, IntVar x, int i) {
  const auto& m = static_cast<const MissionModel&>(home);
  const int A = static_cast<int>(m.instance().agents.size());
  const int a = i % A, k = i / A;
  if (k > 0) {
    IntVar prev = m.position(a, k - 1);
    if (prev.assigned() && x.in(prev.val())) return prev.val();
  }
  return x.min();
}
}  // namespace

void MissionModel::branchDefault() {
  const auto& in = *instance_;
  const int A = nAgents(in), K = nLayers(in);
  branch(*this, satisfied_, BOOL_VAR_NONE(), BOOL_VAL_MAX());
  branch(*this, composition_, INT_VAR_NONE(), INT_VAL_MIN());
  branch(*this, assignment_, BOOL_VAR_NONE(), BOOL_VAL_MAX());
  // Routes layer by layer, so leg timing and capacity see whole gaps early.
  IntVarArgs layerMajor;
  for (int k = 0; k < K; ++k)
    for (int a = 0; a < A; ++a) layerMajor << position(a, k);
  branch(*this, layerMajor, INT_VAR_NONE(), INT_VAL(&stayValue));
  branch(*this, times_, INT_VAR_NONE(), INT_VAL_MIN());
}

}  // namespace redplan::cp
