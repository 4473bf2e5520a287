// SPDX-License-Identifier: BSD-3-Clause
// The transport flow check (see flow_feasibility.hpp): network construction, the checker, and
// the propagator that fails nodes whose immobile agents cannot be carried and learns nogoods.
#include "propagators/flow_feasibility.hpp"

#include <algorithm>
#include <chrono>
#include <map>

#include "propagators/argument_error.hpp"

namespace redplan::propagators {

using namespace Gecode;
using Int::BoolView;
using Int::IntView;

namespace {

std::size_t legIndex(int L, int k, int l, int l2) {
  return (static_cast<std::size_t>(k) * static_cast<std::size_t>(L) + static_cast<std::size_t>(l)) *
             static_cast<std::size_t>(L) + static_cast<std::size_t>(l2);
}

LegCapacities zeroCapacities(const FlowCheckData& d) {
  const std::size_t n = static_cast<std::size_t>(std::max(0, d.layers - 1)) * static_cast<std::size_t>(d.locations) *
                        static_cast<std::size_t>(d.locations);
  LegCapacities c;
  c.total.assign(n, 0);
  c.cls.assign(static_cast<std::size_t>(d.classes), std::vector<std::int64_t>(n, 0));
  return c;
}

int classCapacityOf(const FlowCheckData& d, int cls, int m) {
  const auto& row = d.mobileClassCapacity[static_cast<std::size_t>(cls)];
  return static_cast<std::size_t>(m) < row.size() ? row[static_cast<std::size_t>(m)] : 0;
}

}  // namespace

LegCapacities legCapacities(const FlowCheckData& d, const std::vector<int>& mobile) {
  LegCapacities c = zeroCapacities(d);
  const int K = d.layers, L = d.locations;
  for (int m = 0; m < d.mobileCount(); ++m)
    for (int k = 0; k + 1 < K; ++k) {
      const int l = mobile[static_cast<std::size_t>(m * K + k)], l2 = mobile[static_cast<std::size_t>(m * K + k + 1)];
      if (l == l2) continue;
      const std::size_t e = legIndex(L, k, l, l2);
      c.total[e] += d.mobileCapacity[static_cast<std::size_t>(m)];
      for (int cl = 0; cl < d.classes; ++cl) c.cls[static_cast<std::size_t>(cl)][e] += classCapacityOf(d, cl, m);
    }
  return c;
}

std::vector<int> flowWaypoints(const FlowCheckData& d, const std::vector<int>& immobile,
                               const std::vector<int>& assigned, bool& conflict) {
  const int K = d.layers;
  std::vector<int> w = immobile;
  conflict = false;
  for (std::size_t j = 0; j < d.boolAgent.size(); ++j) {
    if (assigned[j] != 1) continue;
    for (int k = std::max(0, d.boolFirst[j]); k <= std::min(K - 1, d.boolLast[j]); ++k) {
      int& slot = w[static_cast<std::size_t>(d.boolAgent[j] * K + k)];
      if (slot == -1) slot = d.boolLocation[j];
      else if (slot != d.boolLocation[j]) conflict = true;
    }
  }
  for (int i = 0; i < d.immobileCount(); ++i) {
    int& s0 = w[static_cast<std::size_t>(i * K)];
    if (s0 != -1 && s0 != d.immobileStart[static_cast<std::size_t>(i)]) conflict = true;
  }
  return w;
}

TransportFlow solveTransportFlow(const FlowCheckData& d, const LegCapacities& caps, const std::vector<int>& waypoints,
                                 bool relaxation) {
  const int K = d.layers, L = d.locations, I = d.immobileCount();
  TransportFlow out;
  flow::NetworkBuilder b;
  for (int k = 0; k < K; ++k)
    for (int l = 0; l < L; ++l) (void)b.addNode();
  const flow::NodeId sink = b.addNode("sink");
  auto node = [&](int l, int k) { return flow::NodeId(k * L + l); };
  std::vector<flow::ClassId> cls;
  for (int c = 0; c < d.classes; ++c) cls.push_back(b.addClass());
  std::vector<TransportFlow::Leg> legOfArc;  // per arc; layer -1: not a moving arc
  auto plain = [&](flow::ArcId) { legOfArc.push_back({-1, 0, 0, -1}); };
  for (int k = 0; k + 1 < K; ++k)
    for (int l = 0; l < L; ++l) {
      plain(b.addArc(node(l, k), node(l, k + 1), flow::kUnlimited, 0.0));
      for (int l2 = 0; l2 < L; ++l2) {
        if (l2 == l) continue;
        const std::size_t e = legIndex(L, k, l, l2);
        // A move costs 1: the flow prefers routes that leave agents where they are (unused).
        const flow::ArcId a = b.addArc(node(l, k), node(l2, k + 1), caps.total[e], 1.0);
        legOfArc.push_back({k, l, l2, -1});
        for (int c = 0; c < d.classes; ++c)
          b.setClassCapacity(a, cls[static_cast<std::size_t>(c)], caps.cls[static_cast<std::size_t>(c)][e]);
      }
    }
  for (int l = 0; l < L; ++l) plain(b.addArc(node(l, K - 1), sink, flow::kUnlimited, 0.0));
  // Identical agents (same start, demand, class and waypoints) are one commodity with one unit
  // each: exact, since their items are interchangeable, and a group of payloads that travel
  // together is then a single-commodity problem (shortest paths, no MIP).
  std::vector<std::vector<int>> members;  // per commodity: agent indices, ascending
  std::map<std::vector<int>, int> commodityOf;
  for (int i = 0; i < I; ++i) {
    std::vector<int> key = {d.immobileStart[static_cast<std::size_t>(i)], std::max(1, d.immobileSize[static_cast<std::size_t>(i)]),
                            d.immobileClass[static_cast<std::size_t>(i)]};
    key.insert(key.end(), waypoints.begin() + static_cast<std::ptrdiff_t>(i) * K,
               waypoints.begin() + static_cast<std::ptrdiff_t>(i + 1) * K);
    auto [it, fresh] = commodityOf.emplace(std::move(key), static_cast<int>(members.size()));
    if (fresh) members.emplace_back();
    members[static_cast<std::size_t>(it->second)].push_back(i);
  }
  for (const auto& group : members) {
    const int i = group.front();
    flow::Commodity c;
    c.origin = node(d.immobileStart[static_cast<std::size_t>(i)], 0);
    c.destination = sink;
    c.units = static_cast<std::int64_t>(group.size());
    c.size = std::max(1, d.immobileSize[static_cast<std::size_t>(i)]);
    const int ic = d.immobileClass[static_cast<std::size_t>(i)];
    if (ic >= 0 && ic < d.classes) c.cls = cls[static_cast<std::size_t>(ic)];
    for (int k = 0; k < K; ++k) {
      const int v = waypoints[static_cast<std::size_t>(i * K + k)];
      if (v >= 0 && !(k == 0 && v == d.immobileStart[static_cast<std::size_t>(i)])) c.waypoints.push_back(node(v, k));
    }
    (void)b.addCommodity(std::move(c));
  }
  const flow::Network net = b.build();
  flow::FlowOptions opt = d.flow;
  opt.explain = true;  // the nogood needs it (flow.explain=false only skips minimisation budget)
  if (!d.flow.explain) opt.maxExplanationSolves = 0;
  const flow::FlowResult r = relaxation ? flow::solveRelaxation(net, opt) : flow::solve(net, opt);
  out.status = r.status;
  if (r.status == flow::FlowStatus::Infeasible && r.explanation) {
    const auto& ex = *r.explanation;
    out.structural = ex.structural;
    if (ex.structural && ex.commodity.valid()) {
      out.structuralAgents = members[ex.commodity.index()];
      out.commodity = out.structuralAgents.front();
    }
    for (const auto& ref : ex.capacities) {
      TransportFlow::Leg leg = legOfArc[ref.arc.index()];
      if (leg.layer < 0) continue;  // unlimited arcs are never explained; be safe
      leg.cls = ref.cls.valid() ? static_cast<int>(ref.cls.index()) : -1;
      out.explained.push_back(leg);
    }
  }
  if (r.status == flow::FlowStatus::Optimal && !relaxation && opt.integral) {
    out.routes.assign(static_cast<std::size_t>(I * K), -1);
    for (std::size_t g = 0; g < members.size(); ++g) {
      const auto paths = flow::decomposePaths(net, r, flow::CommodityId(static_cast<std::int32_t>(g)));
      for (std::size_t j = 0; j < members[g].size(); ++j) {
        const int i = members[g][j];
        out.routes[static_cast<std::size_t>(i * K)] = d.immobileStart[static_cast<std::size_t>(i)];
        if (j >= paths.size()) continue;
        for (flow::ArcId a : paths[j]) {
          const auto& arc = net.arc(a);
          if (arc.to == sink) break;
          const int k = static_cast<int>(arc.to.index()) / L;
          out.routes[static_cast<std::size_t>(i * K + k)] = static_cast<int>(arc.to.index()) % L;
        }
      }
    }
  }
  return out;
}

bool immobileRoutesCarried(const FlowCheckData& d, const std::vector<int>& mobile, const std::vector<int>& immobile,
                           const std::vector<int>& assigned) {
  const int K = d.layers, L = d.locations;
  for (int i = 0; i < d.immobileCount(); ++i)
    if (immobile[static_cast<std::size_t>(i * K)] != d.immobileStart[static_cast<std::size_t>(i)]) return false;
  for (std::size_t j = 0; j < d.boolAgent.size(); ++j) {
    if (assigned[j] != 1) continue;
    for (int k = d.boolFirst[j]; k <= d.boolLast[j]; ++k)
      if (immobile[static_cast<std::size_t>(d.boolAgent[j] * K + k)] != d.boolLocation[j]) return false;
  }
  const LegCapacities cap = legCapacities(d, mobile);
  LegCapacities need = zeroCapacities(d);
  for (int i = 0; i < d.immobileCount(); ++i)
    for (int k = 0; k + 1 < K; ++k) {
      const int l = immobile[static_cast<std::size_t>(i * K + k)], l2 = immobile[static_cast<std::size_t>(i * K + k + 1)];
      if (l == l2) continue;
      const std::size_t e = legIndex(L, k, l, l2);
      need.total[e] += std::max(1, d.immobileSize[static_cast<std::size_t>(i)]);
      const int c = d.immobileClass[static_cast<std::size_t>(i)];
      if (c >= 0 && c < d.classes) need.cls[static_cast<std::size_t>(c)][e] += 1;
    }
  for (std::size_t e = 0; e < need.total.size(); ++e) {
    if (need.total[e] > cap.total[e]) return false;
    for (int c = 0; c < d.classes; ++c)
      if (need.cls[static_cast<std::size_t>(c)][e] > cap.cls[static_cast<std::size_t>(c)][e]) return false;
  }
  return true;
}

std::vector<int> flowAnswerKey(const std::vector<int>& mobile, const std::vector<int>& waypoints) {
  std::vector<int> key = mobile;
  key.push_back(-2);  // separator
  key.insert(key.end(), waypoints.begin(), waypoints.end());
  return key;
}

// ---------------------------------------------------------------------------------------------

FlowFeasibility::FlowFeasibility(Home home, ViewArray<IntView>& mobile, ViewArray<IntView>& immobile,
                                 ViewArray<BoolView>& bools, Shared shared)
    : Propagator(home), mobile_(mobile), immobile_(immobile), bools_(bools), shared_(std::move(shared)) {
  mobile_.subscribe(home, *this, Int::PC_INT_VAL);
  immobile_.subscribe(home, *this, Int::PC_INT_VAL);
  bools_.subscribe(home, *this, Int::PC_BOOL_VAL);
  home.notice(*this, AP_DISPOSE);
}

FlowFeasibility::FlowFeasibility(Space& home, FlowFeasibility& other)
    : Propagator(home, other), shared_(other.shared_), witness_(other.witness_) {
  mobile_.update(home, other.mobile_);
  immobile_.update(home, other.immobile_);
  bools_.update(home, other.bools_);
}

Propagator* FlowFeasibility::copy(Space& home) { return new (home) FlowFeasibility(home, *this); }

PropCost FlowFeasibility::cost(const Space&, const ModEventDelta&) const {
  return PropCost::crazy(PropCost::HI, mobile_.size() + immobile_.size());
}

void FlowFeasibility::reschedule(Space& home) {
  mobile_.reschedule(home, *this, Int::PC_INT_VAL);
  immobile_.reschedule(home, *this, Int::PC_INT_VAL);
  bools_.reschedule(home, *this, Int::PC_BOOL_VAL);
}

std::size_t FlowFeasibility::dispose(Space& home) {
  home.ignore(*this, AP_DISPOSE);
  mobile_.cancel(home, *this, Int::PC_INT_VAL);
  immobile_.cancel(home, *this, Int::PC_INT_VAL);
  bools_.cancel(home, *this, Int::PC_BOOL_VAL);
  shared_.~Shared();
  witness_.~shared_ptr();
  (void)Propagator::dispose(home);
  return sizeof(*this);
}

void FlowFeasibility::learn(const TransportFlow& f) const {
  if (!shared_.nogoods) return;
  const FlowCheckData& d = *shared_.data;
  const int K = d.layers, M = d.mobileCount();
  std::vector<NogoodLiteral> lits;
  // Capacity side: keep every agent that could raise an explained capacity off its leg.
  for (const auto& leg : f.explained) {
    for (int m = 0; m < M; ++m) {
      const int c = leg.cls < 0 ? d.mobileCapacity[static_cast<std::size_t>(m)] : classCapacityOf(d, leg.cls, m);
      if (c <= 0) continue;
      const IntView& x = mobile_[m * K + leg.layer];
      const IntView& y = mobile_[m * K + leg.layer + 1];
      if (!x.in(leg.from)) lits.push_back({false, m * K + leg.layer, false, leg.from});
      else if (!y.in(leg.to)) lits.push_back({false, m * K + leg.layer + 1, false, leg.to});
      // else: possibly on the leg, so already counted in the capacity the flow saw.
    }
  }
  // Commodity side: the causes of the waypoints (of the unroutable agent only, if structural).
  auto relevant = [&](int i) {
    return !f.structural || f.structuralAgents.empty() ||
           std::find(f.structuralAgents.begin(), f.structuralAgents.end(), i) != f.structuralAgents.end();
  };
  std::vector<char> covered(static_cast<std::size_t>(immobile_.size()), 0);
  for (int j = 0; j < bools_.size(); ++j) {
    if (!bools_[j].one() || !relevant(d.boolAgent[static_cast<std::size_t>(j)])) continue;
    lits.push_back({true, j, true, 1});
    for (int k = d.boolFirst[static_cast<std::size_t>(j)]; k <= d.boolLast[static_cast<std::size_t>(j)]; ++k)
      covered[static_cast<std::size_t>(d.boolAgent[static_cast<std::size_t>(j)] * K + k)] = 1;
  }
  for (int p = 0; p < immobile_.size(); ++p)
    if (immobile_[p].assigned() && p % K != 0 && !covered[static_cast<std::size_t>(p)] && relevant(p / K))
      lits.push_back({false, M * K + p, true, immobile_[p].val()});
  (void)shared_.nogoods->add(std::move(lits));
}

ExecStatus FlowFeasibility::propagate(Space& home, const ModEventDelta&) {
  const FlowCheckData& d = *shared_.data;
  const bool mobileFixed = mobile_.assigned();
  const bool boolsFixed = bools_.assigned();
  const bool exact = mobileFixed && boolsFixed;
  // The LP check waits for the assignments (before them the waypoints are mostly unknown and the
  // relaxation almost never fails) and runs when a mobile position gets fixed (measured: at every
  // domain change it costs more than it saves).
  if (!exact && (shared_.mode != FlowCheckMode::Lp || !boolsFixed)) return ES_FIX;
  if (exact && witness_) {
    // The last exact answer still stands while its routes lie in the domains (mobile routes and
    // assignments cannot change below the node that computed it).
    bool ok = true;
    for (int p = 0; p < immobile_.size() && ok; ++p) ok = immobile_[p].in((*witness_)[static_cast<std::size_t>(p)]);
    if (ok) return immobile_.assigned() ? home.ES_SUBSUMED(*this) : ES_FIX;
  }
  std::vector<int> immobile(static_cast<std::size_t>(immobile_.size()), -1);
  for (int p = 0; p < immobile_.size(); ++p)
    if (immobile_[p].assigned()) immobile[static_cast<std::size_t>(p)] = immobile_[p].val();
  std::vector<int> assigned(static_cast<std::size_t>(bools_.size()), -1);
  for (int j = 0; j < bools_.size(); ++j)
    if (bools_[j].assigned()) assigned[static_cast<std::size_t>(j)] = bools_[j].val();
  bool conflict = false;
  const std::vector<int> waypoints = flowWaypoints(d, immobile, assigned, conflict);
  if (conflict) return ES_FAILED;  // a fixed position contradicts a served requirement or the start
  LegCapacities caps = zeroCapacities(d);
  const int K = d.layers, L = d.locations;
  std::vector<int> mobile;
  if (exact) {
    mobile.resize(static_cast<std::size_t>(mobile_.size()));
    for (int p = 0; p < mobile_.size(); ++p) mobile[static_cast<std::size_t>(p)] = mobile_[p].val();
    caps = legCapacities(d, mobile);
  } else {
    // Relaxation: every mobile agent counts on every leg it may still take.
    for (int m = 0; m < d.mobileCount(); ++m)
      for (int k = 0; k + 1 < K; ++k)
        for (Int::ViewValues<IntView> u(mobile_[m * K + k]); u(); ++u)
          for (Int::ViewValues<IntView> v(mobile_[m * K + k + 1]); v(); ++v) {
            if (u.val() == v.val()) continue;
            const std::size_t e = legIndex(L, k, u.val(), v.val());
            caps.total[e] += d.mobileCapacity[static_cast<std::size_t>(m)];
            for (int c = 0; c < d.classes; ++c) caps.cls[static_cast<std::size_t>(c)][e] += classCapacityOf(d, c, m);
          }
  }
  if (shared_.stats) (exact ? shared_.stats->checks : shared_.stats->lpChecks).fetch_add(1);
  const auto started = std::chrono::steady_clock::now();
  const TransportFlow f = solveTransportFlow(d, caps, waypoints, false);
  if (shared_.stats)
    shared_.stats->nanoseconds.fetch_add(
        std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - started).count());
  if (f.status == flow::FlowStatus::Infeasible) {
    if (shared_.stats) shared_.stats->failures.fetch_add(1);
    learn(f);
    return ES_FAILED;
  }
  if (exact && f.status == flow::FlowStatus::Optimal && !f.routes.empty()) {
    witness_ = std::make_shared<const std::vector<int>>(f.routes);
    if (shared_.cache) shared_.cache->store(flowAnswerKey(mobile, waypoints), witness_);
    if (immobile_.assigned()) return home.ES_SUBSUMED(*this);
  }
  return ES_FIX;
}

ExecStatus FlowFeasibility::post(Home home, ViewArray<IntView>& mobile, ViewArray<IntView>& immobile,
                                 ViewArray<BoolView>& bools, Shared shared) {
  (void)new (home) FlowFeasibility(home, mobile, immobile, bools, std::move(shared));
  return ES_OK;
}

void flowFeasibility(Home home, const IntVarArgs& mobile, const IntVarArgs& immobile, const BoolVarArgs& bools,
                     FlowFeasibility::Shared shared) {
  if (shared.mode == FlowCheckMode::Off || !shared.data) return;
  const FlowCheckData& d = *shared.data;
  const int K = d.layers;
  if (mobile.size() != d.mobileCount() * K || immobile.size() != d.immobileCount() * K ||
      bools.size() != static_cast<int>(d.boolAgent.size()) || d.boolLocation.size() != d.boolAgent.size() ||
      d.boolFirst.size() != d.boolAgent.size() || d.boolLast.size() != d.boolAgent.size() ||
      d.immobileSize.size() != d.immobileStart.size() || d.immobileClass.size() != d.immobileStart.size() ||
      static_cast<int>(d.mobileClassCapacity.size()) != d.classes)
    throw ArgumentError("flowFeasibility", "array sizes disagree with the data");
  GECODE_POST;
  if (d.immobileCount() == 0 || K == 0) return;
  if (shared.nogoods) {
    IntVarArgs ints = mobile;
    ints << immobile;
    nogoodCheck(home, ints, bools, shared.nogoods);
  }
  ViewArray<IntView> m(home, mobile);
  ViewArray<IntView> i(home, immobile);
  ViewArray<BoolView> b(home, bools);
  GECODE_ES_FAIL(FlowFeasibility::post(home, m, i, b, std::move(shared)));
}

}  // namespace redplan::propagators
