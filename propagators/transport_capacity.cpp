// SPDX-License-Identifier: BSD-3-Clause
// Per-leg transport capacity (see the header for the rule and the pruning).
#include "propagators/transport_capacity.hpp"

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
  // The prunings below leave this leg's lb valid (a removed demand was not counted, a forced
  // carrier was counted already), so a sweep goes on after a change and sweeps repeat until none:
  // the same fixpoint as restarting the sweep after each change, which made one propagation
  // quadratic in the changes (generated (12,128,16,128) LNS neighbourhoods: 9 s in one node).
  const TransportData& data = *data_;
  const int n = from_.size();
  const int nl = data.locations;
  bool changed = true;
  while (changed) {
    changed = false;
    for (int l = 0; l < nl; ++l) {
      for (int l2 = 0; l2 < nl; ++l2) {
        if (l == l2) continue;
        for (std::size_t d = 0; d < data.demand.size(); ++d) {
          const auto& dem = data.demand[d];
          const auto& cap = data.capacity[d];
          long long lb = 0;
          bool demandPossible = false;
          for (int a = 0; a < n; ++a) {
            if (!(from_[a].in(l) && to_[a].in(l2))) continue;
            const long long net = dem[static_cast<std::size_t>(a)] - cap[static_cast<std::size_t>(a)];
            const bool sure = from_[a].assigned() && to_[a].assigned();
            if (net < 0) lb += net;
            else if (net > 0) {
              demandPossible = true;
              if (sure) lb += net;
            }
          }
          if (!demandPossible) continue;
          if (lb > 0) return ES_FAILED;
          for (int a = 0; a < n; ++a) {
            if (!(from_[a].in(l) && to_[a].in(l2))) continue;
            if (from_[a].assigned() && to_[a].assigned()) continue;
            const long long net = dem[static_cast<std::size_t>(a)] - cap[static_cast<std::size_t>(a)];
            if (net > 0 && lb + net > 0) {
              // Does not fit: keep it off the leg where a single removal says so.
              if (from_[a].assigned()) {
                GECODE_ME_CHECK(to_[a].nq(home, l2));
                changed = true;
              } else if (to_[a].assigned()) {
                GECODE_ME_CHECK(from_[a].nq(home, l));
                changed = true;
              }
            } else if (net < 0 && lb - net > 0) {
              // Without this carrier the committed demand cannot be carried.
              GECODE_ME_CHECK(from_[a].eq(home, l));
              GECODE_ME_CHECK(to_[a].eq(home, l2));
              changed = true;
            }
          }
        }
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
