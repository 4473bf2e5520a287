// SPDX-License-Identifier: BSD-3-Clause
// Test support: tiny random flow networks (fixed seeds) and an exhaustive solver that knows
// nothing of LPs: it enumerates every origin -> waypoints -> destination path per commodity and
// every assignment of items to paths (multisets for identical items), which enumerates every
// integral flow of a DAG up to path decomposition, and keeps the lexicographically cheapest
// assignment within all capacities. Costs are small integers, so comparisons are exact.
#pragma once

#include <algorithm>
#include <cstdint>
#include <functional>
#include <optional>
#include <random>
#include <set>
#include <vector>

#include "flow/multi_commodity_flow.hpp"
#include "flow/network.hpp"

namespace redplan::flow::test {

/// Shape knobs of a random instance.
struct RandomShape {
  int layers = 3;        ///< node layers (>= 2)
  int width = 2;         ///< nodes per layer
  int commodities = 2;   ///< commodities
  int maxUnits = 2;      ///< items per commodity, 1..maxUnits
  double unlimitedShare = 0.3;  ///< share of arcs without a total capacity
  bool classes = true;   ///< use one class with per-arc limits
  bool secondary = true; ///< random secondary costs
  int minCapacity = 0;   ///< finite total capacities are drawn from [minCapacity, maxCapacity]
  int maxCapacity = 3;   ///< see minCapacity
};

/// A layered random DAG with random capacities, costs and commodities.
inline Network randomNetwork(std::mt19937& rng, const RandomShape& shape) {
  auto pick = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  auto chance = [&](double p) { return std::uniform_real_distribution<double>(0, 1)(rng) < p; };
  NetworkBuilder b;
  std::vector<std::vector<NodeId>> layer(static_cast<std::size_t>(shape.layers));
  for (auto& l : layer)
    for (int i = 0; i < shape.width; ++i) l.push_back(b.addNode());
  const ClassId bulky = shape.classes ? b.addClass() : ClassId();
  auto addRandomArc = [&](NodeId u, NodeId v) {
    const std::int64_t cap = chance(shape.unlimitedShare) ? kUnlimited : pick(shape.minCapacity, shape.maxCapacity);
    const ArcId a = b.addArc(u, v, cap, pick(0, 3));
    if (shape.secondary && chance(0.5)) b.setSecondaryCost(a, pick(0, 2));
    if (bulky.valid() && chance(0.3)) b.setClassCapacity(a, bulky, pick(0, 2));
  };
  for (int l = 0; l + 1 < shape.layers; ++l)
    for (NodeId u : layer[static_cast<std::size_t>(l)])
      for (NodeId v : layer[static_cast<std::size_t>(l + 1)]) {
        if (chance(0.85)) addRandomArc(u, v);
        if (chance(0.15)) addRandomArc(u, v);  // a parallel arc (another carrier)
        if (l + 2 < shape.layers && chance(0.1))
          addRandomArc(u, layer[static_cast<std::size_t>(l + 2)][static_cast<std::size_t>(pick(0, shape.width - 1))]);
      }
  for (int k = 0; k < shape.commodities; ++k) {
    Commodity c;
    c.origin = layer.front()[static_cast<std::size_t>(pick(0, shape.width - 1))];
    c.destination = layer.back()[static_cast<std::size_t>(pick(0, shape.width - 1))];
    c.units = pick(1, shape.maxUnits);
    c.size = chance(0.2) ? pick(0, 2) : 1;
    if (bulky.valid() && chance(0.5)) c.cls = bulky;
    if (shape.layers > 2 && chance(0.3))
      c.waypoints.push_back(layer[static_cast<std::size_t>(pick(1, shape.layers - 2))]
                                 [static_cast<std::size_t>(pick(0, shape.width - 1))]);
    b.addCommodity(c);
  }
  return b.build();
}

/// The same network with every capacity not in `keep` removed.
inline Network keepOnly(const Network& n, const std::set<CapacityRef>& keep) {
  NetworkBuilder b;
  for (int v = 0; v < n.nodeCount(); ++v) b.addNode(n.nodeLabel(NodeId(v)));
  for (int c = 0; c < n.classCount(); ++c) b.addClass();
  for (int e = 0; e < n.arcCount(); ++e) {
    const Arc& arc = n.arc(ArcId(e));
    const bool total = keep.count({ArcId(e), ClassId()}) > 0;
    const ArcId a = b.addArc(arc.from, arc.to, total ? arc.capacity : kUnlimited, arc.cost);
    b.setSecondaryCost(a, arc.secondaryCost);
    for (const ClassCapacity& cc : arc.classCapacities)
      if (keep.count({ArcId(e), cc.cls})) b.setClassCapacity(a, cc.cls, cc.capacity);
  }
  for (const Commodity& c : n.commodities()) b.addCommodity(c);
  return b.build();
}

/// Every capacity of n.
inline std::set<CapacityRef> allCapacities(const Network& n) {
  std::set<CapacityRef> all;
  for (int e = 0; e < n.arcCount(); ++e) {
    if (n.arc(ArcId(e)).capacity != kUnlimited) all.insert({ArcId(e), ClassId()});
    for (const ClassCapacity& cc : n.arc(ArcId(e)).classCapacities) all.insert({ArcId(e), cc.cls});
  }
  return all;
}

/// The exhaustive optimum: nullopt when infeasible; otherwise (primary, secondary).
struct BruteForceResult {
  bool feasible = false;
  double primary = 0.0;
  double secondary = 0.0;
  std::int64_t assignments = 0;  ///< how many item-to-path assignments were evaluated
};

/// All paths origin -> destination of commodity k that visit all its waypoints.
inline std::vector<std::vector<ArcId>> allPaths(const Network& n, const Commodity& c) {
  std::vector<std::vector<ArcId>> out;
  if (c.origin == c.destination) {
    if (std::all_of(c.waypoints.begin(), c.waypoints.end(), [&](NodeId w) { return w == c.origin; }))
      out.push_back({});
    return out;
  }
  std::vector<ArcId> path;
  std::function<void(NodeId)> dfs = [&](NodeId v) {
    if (v == c.destination) {
      bool all = true;
      for (NodeId w : c.waypoints) {
        bool seen = (w == c.origin);
        for (ArcId a : path) seen = seen || n.arc(a).to == w;
        all = all && seen;
      }
      if (all) out.push_back(path);
      return;
    }
    for (ArcId a : n.outArcs(v)) {
      path.push_back(a);
      dfs(n.arc(a).to);
      path.pop_back();
    }
  };
  dfs(c.origin);
  return out;
}

/// Exhaustive search; gives up (returns nullopt) beyond `limit` assignments.
inline std::optional<BruteForceResult> bruteForce(const Network& n, std::int64_t limit = 300000) {
  struct Item { int commodity; std::size_t minPath; };
  std::vector<std::vector<std::vector<ArcId>>> paths;
  double combos = 1.0;
  for (const Commodity& c : n.commodities()) {
    paths.push_back(allPaths(n, c));
    combos *= std::pow(static_cast<double>(std::max<std::size_t>(paths.back().size(), 1)), static_cast<double>(c.units));
  }
  if (combos > static_cast<double>(limit)) return std::nullopt;
  BruteForceResult best;
  std::vector<std::int64_t> load(static_cast<std::size_t>(n.arcCount()), 0);
  std::vector<std::vector<std::int64_t>> classLoad(static_cast<std::size_t>(n.classCount()),
                                                   std::vector<std::int64_t>(static_cast<std::size_t>(n.arcCount()), 0));
  std::vector<Item> items;
  for (int k = 0; k < n.commodityCount(); ++k)
    for (std::int64_t u = 0; u < n.commodity(CommodityId(k)).units; ++u) items.push_back({k, 0});
  double primary = 0.0, secondary = 0.0;
  std::function<void(std::size_t, std::size_t)> rec = [&](std::size_t i, std::size_t from) {
    if (i == items.size()) {
      ++best.assignments;
      for (int e = 0; e < n.arcCount(); ++e) {
        const Arc& arc = n.arc(ArcId(e));
        if (arc.capacity != kUnlimited && load[static_cast<std::size_t>(e)] > arc.capacity) return;
        for (const ClassCapacity& cc : arc.classCapacities)
          if (classLoad[cc.cls.index()][static_cast<std::size_t>(e)] > cc.capacity) return;
      }
      if (!best.feasible || primary < best.primary || (primary == best.primary && secondary < best.secondary)) {
        best.feasible = true;
        best.primary = primary;
        best.secondary = secondary;
      }
      return;
    }
    const int k = items[i].commodity;
    const Commodity& c = n.commodity(CommodityId(k));
    // Identical items of one commodity take paths in non-decreasing order (multisets).
    const bool sameAsPrevious = i > 0 && items[i - 1].commodity == k;
    const auto& ps = paths[static_cast<std::size_t>(k)];
    for (std::size_t p = sameAsPrevious ? from : 0; p < ps.size(); ++p) {
      for (ArcId a : ps[p]) {
        load[a.index()] += c.size;
        if (c.cls.valid()) ++classLoad[c.cls.index()][a.index()];
        primary += n.arc(a).cost;
        secondary += n.arc(a).secondaryCost;
      }
      rec(i + 1, p);
      for (ArcId a : ps[p]) {
        load[a.index()] -= c.size;
        if (c.cls.valid()) --classLoad[c.cls.index()][a.index()];
        primary -= n.arc(a).cost;
        secondary -= n.arc(a).secondaryCost;
      }
    }
  };
  rec(0, 0);
  return best;
}

}  // namespace redplan::flow::test
