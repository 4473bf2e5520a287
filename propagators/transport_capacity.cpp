// SPDX-License-Identifier: BSD-3-Clause
// Per-leg transport capacity (see the header for the rule and the pruning).
#include "propagators/transport_capacity.hpp"

#include <algorithm>

#include "propagators/argument_error.hpp"

namespace redplan::propagators {

using namespace Gecode;
using Int::IntView;

bool legsWithinCapacity(const TransportData& data, const std::vector<int>& from, const std::vector<int>& to) {
  const int nl = data.locations;
  for (std::size_t d = 0; d < data.demand.size(); ++d) {
    std::vector<long long> need(static_cast<std::size_t>(nl * nl), 0), cap(need.size(), 0);
    for (std::size_t a = 0; a < from.size(); ++a) {
      if (from[a] == to[a]) continue;
      const std::size_t leg = static_cast<std::size_t>(from[a] * nl + to[a]);
      need[leg] += data.demand[d][a];
      cap[leg] += data.capacity[d][a];
    }
    for (std::size_t leg = 0; leg < need.size(); ++leg)
      if (need[leg] > cap[leg]) return false;
  }
  return true;
}

TransportCapacity::TransportCapacity(Home home, ViewArray<IntView>& from, ViewArray<IntView>& to,
                                     std::shared_ptr<const TransportData> data)
    : Propagator(home), from_(from), to_(to), data_(std::move(data)) {
  from_.subscribe(home, *this, Int::PC_INT_DOM);
  to_.subscribe(home, *this, Int::PC_INT_DOM);
  home.notice(*this, AP_DISPOSE);
}

TransportCapacity::TransportCapacity(Space& home, TransportCapacity& other)
    : Propagator(home, other), data_(other.data_) {
  from_.update(home, other.from_);
  to_.update(home, other.to_);
}

Propagator* TransportCapacity::copy(Space& home) { return new (home) TransportCapacity(home, *this); }

PropCost TransportCapacity::cost(const Space&, const ModEventDelta&) const {
  return PropCost::quadratic(PropCost::LO, from_.size());
}

void TransportCapacity::reschedule(Space& home) {
  from_.reschedule(home, *this, Int::PC_INT_DOM);
  to_.reschedule(home, *this, Int::PC_INT_DOM);
}

std::size_t TransportCapacity::dispose(Space& home) {
  home.ignore(*this, AP_DISPOSE);
  from_.cancel(home, *this, Int::PC_INT_DOM);
  to_.cancel(home, *this, Int::PC_INT_DOM);
  data_.~shared_ptr();
  (void)Propagator::dispose(home);
  return sizeof(*this);
}

ExecStatus TransportCapacity::propagate(Space& home, const ModEventDelta&) {
  // Per leg and dimension, with net_a = demand - capacity: sum over agents on the leg of net_a <= 0.
  // lb = committed positive net (agents fixed on the leg) + every negative net that may still join.
  // One pass sums lb for every leg from each agent's possible legs (the pairs of its from and to
  // domains), so its cost follows the domains, not agents x locations^2 (800 immobile agents over
  // 41 locations: each pass scanned 1.4e6 pairs per gap however many positions were fixed). The
  // prunings then use those sums; pruning only raises the lb of other legs, so a pruned bound is
  // still valid (sound, only weaker than a fresh one), and passes repeat until none changes a
  // domain: the same fixpoint as recomputing after each change (all rules are monotone).
  const TransportData& data = *data_;
  const int n = from_.size();
  const int nl = data.locations;
  const std::size_t legs = static_cast<std::size_t>(nl) * static_cast<std::size_t>(nl);
  const std::size_t dims = data.demand.size();
  std::vector<long long> lb(dims * legs);
  std::vector<char> demandPossible(dims * legs);
  std::vector<int> fromValues, toValues;
  auto values = [](IntView x, std::vector<int>& out) {
    out.clear();
    for (Int::ViewValues<IntView> v(x); v(); ++v) out.push_back(v.val());
  };
  // f(net, l, l2, index of (dimension, leg)) for every possible leg of agent a and every dimension
  // in which a has a non-zero net.
  auto forEachLeg = [&](int a, auto&& f) {
    values(from_[a], fromValues);
    values(to_[a], toValues);
    for (std::size_t d = 0; d < dims; ++d) {
      const long long net = data.demand[d][static_cast<std::size_t>(a)] - data.capacity[d][static_cast<std::size_t>(a)];
      if (net == 0) continue;
      for (int l : fromValues)
        for (int l2 : toValues)
          if (l != l2) f(net, l, l2, d * legs + static_cast<std::size_t>(l * nl + l2));
    }
  };
  bool changed = true;
  while (changed) {
    changed = false;
    std::fill(lb.begin(), lb.end(), 0);
    std::fill(demandPossible.begin(), demandPossible.end(), 0);
    for (int a = 0; a < n; ++a) {
      const bool sure = from_[a].assigned() && to_[a].assigned();
      forEachLeg(a, [&](long long net, int, int, std::size_t i) {
        if (net < 0) lb[i] += net;
        else {
          demandPossible[i] = 1;
          if (sure) lb[i] += net;
        }
      });
    }
    for (std::size_t i = 0; i < lb.size(); ++i)
      if (demandPossible[i] && lb[i] > 0) return ES_FAILED;
    for (int a = 0; a < n; ++a) {
      if (from_[a].assigned() && to_[a].assigned()) continue;
      // Decisions for this agent, applied once its domains are no longer iterated.
      std::vector<int> dropTo, dropFrom;
      int forceFrom = -1, forceTo = -1;
      bool twoForced = false;
      forEachLeg(a, [&](long long net, int l, int l2, std::size_t i) {
        if (!demandPossible[i]) return;
        if (net > 0 && lb[i] + net > 0) {
          // Does not fit: keep it off the leg where a single removal says so.
          if (from_[a].assigned()) dropTo.push_back(l2);
          else if (to_[a].assigned()) dropFrom.push_back(l);
        } else if (net < 0 && lb[i] - net > 0) {
          // Without this carrier the committed demand cannot be carried.
          if (forceFrom >= 0 && (forceFrom != l || forceTo != l2)) twoForced = true;
          forceFrom = l;
          forceTo = l2;
        }
      });
      if (twoForced) return ES_FAILED;  // indispensable on two legs at once
      for (int l2 : dropTo) {
        GECODE_ME_CHECK(to_[a].nq(home, l2));
        changed = true;
      }
      for (int l : dropFrom) {
        GECODE_ME_CHECK(from_[a].nq(home, l));
        changed = true;
      }
      if (forceFrom >= 0) {
        GECODE_ME_CHECK(from_[a].eq(home, forceFrom));
        GECODE_ME_CHECK(to_[a].eq(home, forceTo));
        changed = true;
      }
    }
  }
  if (from_.assigned() && to_.assigned()) return home.ES_SUBSUMED(*this);
  return ES_FIX;
}

ExecStatus TransportCapacity::post(Home home, ViewArray<IntView>& from, ViewArray<IntView>& to,
                                   std::shared_ptr<const TransportData> data) {
  (void) new (home) TransportCapacity(home, from, to, std::move(data));
  return ES_OK;
}

void transportCapacity(Home home, const IntVarArgs& from, const IntVarArgs& to, TransportData data) {
  if (from.size() != to.size()) throw ArgumentError("transportCapacity", "from and to differ in size");
  if (data.demand.size() != data.capacity.size())
    throw ArgumentError("transportCapacity", "demand and capacity differ in dimensions");
  for (std::size_t d = 0; d < data.demand.size(); ++d) {
    if (static_cast<int>(data.demand[d].size()) != from.size() ||
        static_cast<int>(data.capacity[d].size()) != from.size())
      throw ArgumentError("transportCapacity", "a dimension does not list every agent");
    for (std::size_t a = 0; a < data.demand[d].size(); ++a)
      if (data.demand[d][a] < 0 || data.capacity[d][a] < 0)
        throw ArgumentError("transportCapacity", "negative demand or capacity");
  }
  if (data.locations <= 0) throw ArgumentError("transportCapacity", "no locations");
  GECODE_POST;
  ViewArray<IntView> f(home, from), t(home, to);
  GECODE_ES_FAIL(TransportCapacity::post(home, f, t, std::make_shared<const TransportData>(std::move(data))));
}

}  // namespace redplan::propagators
