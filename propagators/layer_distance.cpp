// SPDX-License-Identifier: BSD-3-Clause
// Layer distance propagator (see the header).
#include "propagators/layer_distance.hpp"

#include <algorithm>

#include "propagators/argument_error.hpp"

namespace redplan::propagators {

using namespace Gecode;
using Int::BoolView;
using Int::IntView;

namespace {

long long sumOf(const std::vector<int>& g, int from, int to) {
  long long s = 0;
  for (int k = from; k < to; ++k) s += g[static_cast<std::size_t>(k)];
  return s;
}

}  // namespace

bool layerDistanceHolds(const LayerDistanceData& data, const std::vector<int>& gaps, const std::vector<int>& active,
                        const std::vector<int>& durations) {
  for (int g : gaps)
    if (g < 0) return false;  // gaps are differences of ordered layer times
  for (std::size_t e = 0; e < data.facts.size(); ++e) {
    const auto& f = data.facts[e];
    if (active[e] == 1 && sumOf(gaps, f.from, f.to) < f.weight) return false;
  }
  for (std::size_t r = 0; r < data.intervals.size(); ++r) {
    const auto [a, b] = data.intervals[r];
    if (durations[r] < sumOf(gaps, a, b)) return false;
  }
  return true;
}

LayerDistance::LayerDistance(Home home, ViewArray<IntView>& gaps, ViewArray<BoolView>& active,
                             ViewArray<IntView>& durations, std::shared_ptr<const LayerDistanceData> data)
    : Propagator(home), gaps_(gaps), active_(active), durations_(durations), data_(std::move(data)) {
  gaps_.subscribe(home, *this, Int::PC_INT_BND);
  active_.subscribe(home, *this, Int::PC_BOOL_VAL);
  durations_.subscribe(home, *this, Int::PC_INT_BND);
  home.notice(*this, AP_DISPOSE);
}

LayerDistance::LayerDistance(Space& home, LayerDistance& other) : Propagator(home, other), data_(other.data_) {
  gaps_.update(home, other.gaps_);
  active_.update(home, other.active_);
  durations_.update(home, other.durations_);
}

Propagator* LayerDistance::copy(Space& home) { return new (home) LayerDistance(home, *this); }

PropCost LayerDistance::cost(const Space&, const ModEventDelta&) const {
  return PropCost::quadratic(PropCost::LO, gaps_.size() + active_.size());
}

void LayerDistance::reschedule(Space& home) {
  gaps_.reschedule(home, *this, Int::PC_INT_BND);
  active_.reschedule(home, *this, Int::PC_BOOL_VAL);
  durations_.reschedule(home, *this, Int::PC_INT_BND);
}

std::size_t LayerDistance::dispose(Space& home) {
  home.ignore(*this, AP_DISPOSE);
  gaps_.cancel(home, *this, Int::PC_INT_BND);
  active_.cancel(home, *this, Int::PC_BOOL_VAL);
  durations_.cancel(home, *this, Int::PC_INT_BND);
  data_.~shared_ptr();
  (void)Propagator::dispose(home);
  return sizeof(*this);
}

ExecStatus LayerDistance::propagate(Space& home, const ModEventDelta&) {
  const auto& d = *data_;
  const int G = gaps_.size();
  // Facts that can no longer hold (their gaps' maxima are too small) are switched off.
  std::vector<long long> maxPrefix(static_cast<std::size_t>(G + 1), 0);
  for (int k = 0; k < G; ++k) maxPrefix[static_cast<std::size_t>(k + 1)] = maxPrefix[static_cast<std::size_t>(k)] + gaps_[k].max();
  for (int e = 0; e < active_.size(); ++e) {
    const auto& f = d.facts[static_cast<std::size_t>(e)];
    if (active_[e].zero()) continue;
    if (maxPrefix[static_cast<std::size_t>(f.to)] - maxPrefix[static_cast<std::size_t>(f.from)] < f.weight)
      GECODE_ME_CHECK(active_[e].zero(home));
  }
  // Active facts by their end layer.
  std::vector<std::vector<int>> endingAt(static_cast<std::size_t>(G + 1));
  for (int e = 0; e < active_.size(); ++e)
    if (active_[e].one()) endingAt[static_cast<std::size_t>(d.facts[static_cast<std::size_t>(e)].to)].push_back(e);
  // Longest path from each interval start (a handful of distinct starts; K + facts each).
  std::vector<long long> dist(static_cast<std::size_t>(G + 1));
  std::vector<int> starts;
  for (const auto& iv : d.intervals) starts.push_back(iv.first);
  std::sort(starts.begin(), starts.end());
  starts.erase(std::unique(starts.begin(), starts.end()), starts.end());
  for (int a : starts) {
    dist[static_cast<std::size_t>(a)] = 0;
    for (int k = a + 1; k <= G; ++k) {
      long long best = dist[static_cast<std::size_t>(k - 1)] + gaps_[k - 1].min();
      for (int e : endingAt[static_cast<std::size_t>(k)]) {
        const auto& f = d.facts[static_cast<std::size_t>(e)];
        if (f.from >= a) best = std::max(best, dist[static_cast<std::size_t>(f.from)] + f.weight);
      }
      dist[static_cast<std::size_t>(k)] = best;
    }
    for (int r = 0; r < durations_.size(); ++r) {
      const auto [ra, rb] = d.intervals[static_cast<std::size_t>(r)];
      if (ra != a) continue;
      const long long lb = std::min<long long>(dist[static_cast<std::size_t>(rb)], Int::Limits::max);
      GECODE_ME_CHECK(durations_[r].gq(home, static_cast<int>(lb)));
    }
  }
  if (gaps_.assigned() && active_.assigned()) return home.ES_SUBSUMED(*this);
  return ES_FIX;
}

ExecStatus LayerDistance::post(Home home, ViewArray<IntView>& gaps, ViewArray<BoolView>& active,
                               ViewArray<IntView>& durations, std::shared_ptr<const LayerDistanceData> data) {
  (void) new (home) LayerDistance(home, gaps, active, durations, std::move(data));
  return ES_OK;
}

void layerDistance(Home home, const IntVarArgs& gaps, const BoolVarArgs& active, const IntVarArgs& durations,
                   LayerDistanceData data) {
  if (static_cast<int>(data.facts.size()) != active.size())
    throw ArgumentError("layerDistance", "one Boolean per fact is needed");
  if (static_cast<int>(data.intervals.size()) != durations.size())
    throw ArgumentError("layerDistance", "one duration per interval is needed");
  data.gaps = gaps.size();
  for (const auto& f : data.facts)
    if (f.from < 0 || f.to < f.from || f.to > data.gaps) throw ArgumentError("layerDistance", "fact outside the layers");
  for (const auto& [a, b] : data.intervals)
    if (a < 0 || b < a || b > data.gaps) throw ArgumentError("layerDistance", "interval outside the layers");
  GECODE_POST;
  for (int k = 0; k < gaps.size(); ++k)
    if (gaps[k].min() < 0) GECODE_ME_FAIL(IntView(gaps[k]).gq(home, 0));
  ViewArray<IntView> g(home, gaps);
  ViewArray<BoolView> b(home, active);
  ViewArray<IntView> dv(home, durations);
  GECODE_ES_FAIL(LayerDistance::post(home, g, b, dv, std::make_shared<const LayerDistanceData>(std::move(data))));
}

}  // namespace redplan::propagators
