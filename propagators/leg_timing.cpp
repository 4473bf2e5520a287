// SPDX-License-Identifier: BSD-3-Clause
// Leg timing between two layers: travel of the slowest mobile member plus reconfiguration.
#include "propagators/leg_timing.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "propagators/argument_error.hpp"

namespace redplan::propagators {

using namespace Gecode;
using Int::IntView;

int reconfigurationSeconds(const std::vector<long long>& keys, const LegTimingData& data) {
  std::map<long long, int> sizes;
  for (auto k : keys) ++sizes[k];
  if (sizes.size() <= 1) return 0;
  double t = 0.0;
  if (data.upstreamFormula) {
    // sum over source coalitions S != target of t_a + t_b * |target n S|; here every S is inside the target.
    for (const auto& [k, n] : sizes) t += data.coalitionSeconds + data.agentSeconds * n;
  } else {
    t = data.coalitionSeconds * static_cast<double>(sizes.size()) + data.agentSeconds * static_cast<double>(keys.size());
  }
  return static_cast<int>(std::ceil(t - 1e-9));
}

long long startCoalitionKey(int agent, const LegTimingData& data) {
  const auto a = static_cast<std::size_t>(agent);
  if (a < data.startGroup.size() && data.startGroup[a] >= 0)
    return -1 - static_cast<long long>(data.startGroup.size()) - data.startGroup[a];  // below every agent's own key
  return -1 - agent;
}

namespace {
/// Coalition key of agent a arriving at layer k: the last gap j < k in which it moved (with its
/// origin), or its start key (startCoalitionKey) if it never moved. `at(a, j)` gives positions.
template <class At>
long long coalitionKey(int a, int k, const LegTimingData& data, At at) {
  const long long locations = data.locations;
  for (int j = k - 1; j >= 0; --j) {
    if (at(a, j) != at(a, j + 1)) return (static_cast<long long>(j) * locations + at(a, j)) * locations + at(a, j + 1);
  }
  return startCoalitionKey(a, data);
}

/// The layer at which agent a last arrived before layer k (the end of its last move), 0 if never.
template <class At>
int arrivalLayer(int a, int k, At at) {
  for (int j = k - 1; j >= 0; --j)
    if (at(a, j) != at(a, j + 1)) return j + 1;
  return 0;
}
}  // namespace

bool legTimesHold(const LegTimingData& data, const std::vector<std::vector<int>>& pos, const std::vector<int>& tau) {
  const int k = data.layer;
  const int nl = data.locations;
  auto at = [&](int a, int j) { return pos[static_cast<std::size_t>(a)][static_cast<std::size_t>(j)]; };
  std::map<int, std::vector<long long>> keys;
  std::map<int, int> travel, arrived;  // leg -> slowest mobile member, latest arrival layer
  for (int a = 0; a < static_cast<int>(pos.size()); ++a) {
    const int l = at(a, k), l2 = at(a, k + 1);
    if (l == l2) continue;
    const int leg = l * nl + l2;
    keys[leg].push_back(coalitionKey(a, k, data, at));
    arrived[leg] = std::max(arrived[leg], arrivalLayer(a, k, at));
    if (data.mobile[static_cast<std::size_t>(a)])
      travel[leg] = std::max(travel[leg], data.travel[static_cast<std::size_t>(data.type[static_cast<std::size_t>(a)])][static_cast<std::size_t>(leg)]);
  }
  auto t = [&](int j) { return static_cast<long long>(tau[static_cast<std::size_t>(j)]); };
  for (const auto& [leg, ks] : keys) {
    const long long departure = std::max(t(k), t(arrived[leg]) + reconfigurationSeconds(ks, data));
    if (departure + travel[leg] > t(k + 1)) return false;
  }
  return true;
}

long long requiredGap(const LegTimingData& data, const std::vector<std::vector<int>>& pos) {
  const int k = data.layer;
  const int nl = data.locations;
  std::map<int, std::vector<long long>> keys;  // leg -> member keys
  std::map<int, int> travel;                   // leg -> max travel of mobile members
  auto at = [&](int a, int j) { return pos[static_cast<std::size_t>(a)][static_cast<std::size_t>(j)]; };
  for (int a = 0; a < static_cast<int>(pos.size()); ++a) {
    const int l = at(a, k), l2 = at(a, k + 1);
    if (l == l2) continue;
    const int leg = l * nl + l2;
    keys[leg].push_back(coalitionKey(a, k, data, at));
    if (data.mobile[static_cast<std::size_t>(a)]) {
      const int tt = data.travel[static_cast<std::size_t>(data.type[static_cast<std::size_t>(a)])][static_cast<std::size_t>(leg)];
      travel[leg] = std::max(travel[leg], tt);
    }
  }
  long long need = 0;
  for (const auto& [leg, ks] : keys) need = std::max<long long>(need, travel[leg] + reconfigurationSeconds(ks, data));
  return need;
}

LegTiming::LegTiming(Home home, ViewArray<IntView>& pos, IntView gap, ViewArray<IntView>& tau,
                     std::shared_ptr<const LegTimingData> data)
    : Propagator(home), pos_(pos), gap_(gap), tau_(tau), data_(std::move(data)) {
  pos_.subscribe(home, *this, Int::PC_INT_DOM);
  gap_.subscribe(home, *this, Int::PC_INT_BND);
  // The layer times are read, not subscribed to: a propagator per gap woken by every time change
  // cost 1.6x the nodes per second on the paper mission. Once the positions are fixed the time
  // rule becomes plain linear constraints (propagate), so nothing is lost at the leaves.
  home.notice(*this, AP_DISPOSE);
}

LegTiming::LegTiming(Space& home, LegTiming& other) : Propagator(home, other), data_(other.data_) {
  pos_.update(home, other.pos_);
  gap_.update(home, other.gap_);
  tau_.update(home, other.tau_);
}

Propagator* LegTiming::copy(Space& home) { return new (home) LegTiming(home, *this); }

PropCost LegTiming::cost(const Space&, const ModEventDelta&) const {
  return PropCost::linear(PropCost::HI, pos_.size());
}

void LegTiming::reschedule(Space& home) {
  pos_.reschedule(home, *this, Int::PC_INT_DOM);
  gap_.reschedule(home, *this, Int::PC_INT_BND);
}

std::size_t LegTiming::dispose(Space& home) {
  home.ignore(*this, AP_DISPOSE);
  pos_.cancel(home, *this, Int::PC_INT_DOM);
  gap_.cancel(home, *this, Int::PC_INT_BND);
  data_.~shared_ptr();
  (void)Propagator::dispose(home);
  return sizeof(*this);
}

ExecStatus LegTiming::propagate(Space& home, const ModEventDelta&) {
  const LegTimingData& d = *data_;
  const int k = d.layer;
  const int width = k + 2;
  const int n = pos_.size() / width;
  const int nl = d.locations;
  auto view = [&](int a, int j) -> IntView& { return pos_[a * width + j]; };
  // 1. Lower bound on the gap from the members certain to make each leg.
  std::map<int, std::vector<long long>> keys;
  std::map<int, int> travel, arrived;  // leg -> slowest certain mobile member, latest arrival layer
  const bool withTimes = tau_.size() == width;
  std::vector<std::pair<int, int>> timeRules;  // tau_{k+1} - tau_alpha >= c, per leg with rho
  bool allFixed = true;
  for (int a = 0; a < n; ++a) {
    IntView& p0 = view(a, k);
    IntView& p1 = view(a, k + 1);
    if (!p0.assigned() || !p1.assigned()) {
      allFixed = false;
      continue;
    }
    if (p0.val() == p1.val()) continue;
    const int leg = p0.val() * nl + p1.val();
    if (d.mobile[static_cast<std::size_t>(a)]) {
      const int tt = d.travel[static_cast<std::size_t>(d.type[static_cast<std::size_t>(a)])][static_cast<std::size_t>(leg)];
      travel[leg] = std::max(travel[leg], tt);
    }
    bool historyFixed = true;
    for (int j = 0; j < k && historyFixed; ++j) historyFixed = view(a, j).assigned();
    if (historyFixed) {
      auto fixedAt = [&](int b, int j) { return view(b, j).val(); };
      keys[leg].push_back(coalitionKey(a, k, d, fixedAt));
      arrived[leg] = std::max(arrived[leg], arrivalLayer(a, k, fixedAt));
    } else {
      allFixed = false;
    }
  }
  long long need = 0;
  for (const auto& [leg, t] : travel) need = std::max<long long>(need, t);
  for (const auto& [leg, ks] : keys) {
    auto it = travel.find(leg);
    const long long tt = it != travel.end() ? it->second : 0;
    const long long rho = reconfigurationSeconds(ks, d);
    if (!withTimes) {
      need = std::max<long long>(need, tt + rho);
    } else if (rho > 0) {
      // More members only add coalitions and arrive no earlier, so this bound stays valid.
      IntView& from = tau_[arrived[leg]];
      IntView& next = tau_[k + 1];
      timeRules.push_back({arrived[leg], static_cast<int>(rho + tt)});
      if (from.min() + rho + tt > Int::Limits::max) return ES_FAILED;
      GECODE_ME_CHECK(next.gq(home, static_cast<int>(from.min() + rho + tt)));
      GECODE_ME_CHECK(from.lq(home, static_cast<int>(next.max() - rho - tt)));
    }
  }
  if (need > Int::Limits::max) return ES_FAILED;
  GECODE_ME_CHECK(gap_.gq(home, static_cast<int>(need)));
  // 2. A mobile agent at a known place cannot go where it cannot arrive within the largest gap.
  const long long maxGap = gap_.max();
  for (int a = 0; a < n; ++a) {
    if (!d.mobile[static_cast<std::size_t>(a)]) continue;
    IntView& p0 = view(a, k);
    IntView& p1 = view(a, k + 1);
    if (!p0.assigned() || p1.assigned()) continue;
    const auto& tt = d.travel[static_cast<std::size_t>(d.type[static_cast<std::size_t>(a)])];
    Region r;
    int* drop = r.alloc<int>(nl);
    int nd = 0;
    for (Int::ViewValues<IntView> v(p1); v(); ++v) {
      if (v.val() != p0.val() && tt[static_cast<std::size_t>(p0.val() * nl + v.val())] > maxGap) drop[nd++] = v.val();
    }
    for (int i = 0; i < nd; ++i) GECODE_ME_CHECK(p1.nq(home, drop[i]));
  }
  if (allFixed) {
    // The legs are known: their time rules stay as linear constraints on the layer times.
    for (const auto& [alpha, c] : timeRules) {
      IntVarArgs x;
      x << IntVar(tau_[k + 1].varimp()) << IntVar(tau_[alpha].varimp());
      linear(home, IntArgs({1, -1}), x, IRT_GQ, c);
      if (home.failed()) return ES_FAILED;
    }
    return home.ES_SUBSUMED(*this);
  }
  return ES_NOFIX;
}

ExecStatus LegTiming::post(Home home, ViewArray<IntView>& pos, IntView gap, ViewArray<IntView>& tau,
                           std::shared_ptr<const LegTimingData> data) {
  (void) new (home) LegTiming(home, pos, gap, tau, std::move(data));
  return ES_OK;
}

void legTiming(Home home, const IntVarArgs& pos, IntVar gap, LegTimingData data) {
  legTiming(home, pos, gap, IntVarArgs(), std::move(data));
}

void legTiming(Home home, const IntVarArgs& pos, IntVar gap, const IntVarArgs& tau, LegTimingData data) {
  if (tau.size() != 0 && tau.size() != data.layer + 2) throw ArgumentError("legTiming", "tau must hold the layer times 0..layer+1");
  const int width = data.layer + 2;
  if (data.layer < 0 || pos.size() % width != 0) throw ArgumentError("legTiming", "positions are not agents x (layer+2)");
  const auto n = static_cast<std::size_t>(pos.size() / width);
  if (data.type.size() != n || data.mobile.size() != n) throw ArgumentError("legTiming", "agent data size mismatch");
  if (!data.startGroup.empty() && data.startGroup.size() != n)
    throw ArgumentError("legTiming", "start groups are not one per agent");
  for (const auto& t : data.travel)
    if (static_cast<int>(t.size()) != data.locations * data.locations)
      throw ArgumentError("legTiming", "travel table is not locations x locations");
  for (auto t : data.type)
    if (t < 0 || static_cast<std::size_t>(t) >= data.travel.size()) throw ArgumentError("legTiming", "unknown type");
  GECODE_POST;
  ViewArray<IntView> p(home, pos);
  ViewArray<IntView> t(home, tau);
  GECODE_ME_FAIL(IntView(gap).gq(home, 0));
  GECODE_ES_FAIL(LegTiming::post(home, p, IntView(gap), t, std::make_shared<const LegTimingData>(std::move(data))));
}

}  // namespace redplan::propagators
