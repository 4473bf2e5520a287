// SPDX-License-Identifier: BSD-3-Clause
// Reachability pruning and capacity classification for the flow formulations (see the header).
#include "flow/commodity_scope.hpp"

#include <algorithm>

namespace redplan::flow::detail {
namespace {

// Nodes reachable from `from` (forward) or reaching `to` (backward), restricted to the
// topological rank window [rank(from), rank(to)] since no a -> b path leaves it.
std::vector<char> reach(const Network& n, NodeId start, int lo, int hi, bool forward) {
  std::vector<char> seen(static_cast<std::size_t>(n.nodeCount()), 0);
  std::vector<NodeId> stack{start};
  seen[start.index()] = 1;
  while (!stack.empty()) {
    const NodeId v = stack.back();
    stack.pop_back();
    for (ArcId a : forward ? n.outArcs(v) : n.inArcs(v)) {
      const NodeId w = forward ? n.arc(a).to : n.arc(a).from;
      const int r = n.topologicalRank(w);
      if (seen[w.index()] || r < lo || r > hi) continue;
      seen[w.index()] = 1;
      stack.push_back(w);
    }
  }
  return seen;
}

}  // namespace

std::vector<CommodityScope> computeScopes(const Network& n) {
  std::vector<CommodityScope> scopes(static_cast<std::size_t>(n.commodityCount()));
  for (int i = 0; i < n.commodityCount(); ++i) {
    const Commodity& k = n.commodity(CommodityId(i));
    CommodityScope& s = scopes[static_cast<std::size_t>(i)];
    s.usable.assign(static_cast<std::size_t>(n.arcCount()), 0);
    std::vector<NodeId> chain{k.origin};
    std::vector<NodeId> inner;
    for (NodeId w : k.waypoints)
      if (w != k.origin && w != k.destination) inner.push_back(w);
    std::sort(inner.begin(), inner.end(),
              [&](NodeId a, NodeId b) { return n.topologicalRank(a) < n.topologicalRank(b); });
    inner.erase(std::unique(inner.begin(), inner.end()), inner.end());
    chain.insert(chain.end(), inner.begin(), inner.end());
    chain.push_back(k.destination);
    if (k.origin == k.destination) {
      // A DAG path cannot come back: only the empty route, and no inner waypoint on it.
      s.trivial = inner.empty();
      s.routable = inner.empty();
      continue;
    }
    for (std::size_t c = 0; c + 1 < chain.size(); ++c) {
      const NodeId a = chain[c], b = chain[c + 1];
      const int lo = n.topologicalRank(a), hi = n.topologicalRank(b);
      const auto fwd = reach(n, a, lo, hi, true);
      if (!fwd[b.index()]) { s.routable = false; break; }
      const auto bwd = reach(n, b, lo, hi, false);
      Segment seg{a, b, {}};
      for (int e = 0; e < n.arcCount(); ++e) {
        const Arc& arc = n.arc(ArcId(e));
        if (fwd[arc.from.index()] && bwd[arc.to.index()] && bwd[arc.from.index()]) {
          seg.arcs.push_back(ArcId(e));
          s.usable[static_cast<std::size_t>(e)] = 1;
        }
      }
      s.segments.push_back(std::move(seg));
    }
  }
  return scopes;
}

std::int64_t itemBound(const Network& n, ArcId a, CommodityId k, bool ignoreCapacities) {
  const Commodity& c = n.commodity(k);
  std::int64_t bound = c.units;
  if (ignoreCapacities) return bound;
  const Arc& arc = n.arc(a);
  if (arc.capacity != kUnlimited && c.size > 0) bound = std::min(bound, arc.capacity / c.size);
  return std::min(bound, n.classCapacity(a, c.cls));
}

CapacityRef bindingCapacity(const Network& n, ArcId a, CommodityId k) {
  const Commodity& c = n.commodity(k);
  const Arc& arc = n.arc(a);
  const std::int64_t total =
      (arc.capacity != kUnlimited && c.size > 0) ? arc.capacity / c.size : kUnlimited;
  if (n.classCapacity(a, c.cls) < total) return {a, c.cls};
  return {a, ClassId()};
}

std::vector<CapacityConstraint> bindingCapacityConstraints(
    const Network& n, const std::vector<CommodityScope>& scopes, bool ignoreCapacities) {
  std::vector<CapacityConstraint> out;
  for (int e = 0; e < n.arcCount(); ++e) {
    const ArcId a(e);
    const Arc& arc = n.arc(a);
    auto consider = [&](CapacityRef ref, std::int64_t capacity) {
      CapacityConstraint cc{ref, capacity, {}, {}};
      // Saturating sum: a kUnlimited-sized load must not overflow.
      std::int64_t load = 0;
      for (int i = 0; i < n.commodityCount(); ++i) {
        const CommodityId k(i);
        const Commodity& c = n.commodity(k);
        if (!scopes[static_cast<std::size_t>(i)].usable[static_cast<std::size_t>(e)]) continue;
        if (ref.cls.valid() && c.cls != ref.cls) continue;
        const std::int64_t coef = ref.cls.valid() ? 1 : c.size;
        if (coef == 0) continue;
        const std::int64_t bound = itemBound(n, a, k, ignoreCapacities);
        cc.commodities.push_back(k);
        cc.coefs.push_back(coef);
        if (bound > 0 && coef > (capacity + 1) / bound + 1) load = capacity + 1;
        else load = std::min(load + coef * bound, capacity + 1);
      }
      if (load > capacity) out.push_back(std::move(cc));
    };
    if (arc.capacity != kUnlimited) consider({a, ClassId()}, arc.capacity);
    for (const auto& cc : arc.classCapacities)
      if (cc.capacity != kUnlimited) consider({a, cc.cls}, cc.capacity);
  }
  return out;
}

}  // namespace redplan::flow::detail
