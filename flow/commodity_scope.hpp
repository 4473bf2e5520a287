// SPDX-License-Identifier: BSD-3-Clause
// Internal to flow/: which arcs a commodity can use at all, and the per-arc item bound its
// own capacities impose. In a DAG, a path through waypoints w1..wr visits them in topological
// order, so the usable arcs are the union over consecutive chain nodes (a, b) of the arcs on
// some a -> b path; segments are arc-disjoint and meet only at waypoints, which makes the
// waypoint rows of the formulation redundant (docs/design/flow.md, "Pruning").
#pragma once

#include <cstdint>
#include <vector>

#include "flow/multi_commodity_flow.hpp"
#include "flow/network.hpp"

namespace redplan::flow::detail {

/// One segment a -> b of a commodity's chain with the arcs on a -> b paths.
struct Segment {
  NodeId from;              ///< chain node a
  NodeId to;                ///< chain node b
  std::vector<ArcId> arcs;  ///< arcs on some a -> b path
};

/// What one commodity may use.
struct CommodityScope {
  bool routable = true;             ///< every chain node reaches the next one
  bool trivial = false;             ///< origin == destination, nothing to route
  std::vector<Segment> segments;    ///< chain segments in order
  std::vector<char> usable;         ///< per arc: in some segment
};

/// Scopes of all commodities of n.
[[nodiscard]] std::vector<CommodityScope> computeScopes(const Network& n);

/// Items of commodity k that arc a admits by itself: min(units, capacity / size, class cap).
/// With ignoreCapacities only `units` counts (capacities then live in rows only).
[[nodiscard]] std::int64_t itemBound(const Network& n, ArcId a, CommodityId k, bool ignoreCapacities);

/// Which of an item bound's limits produces it: the total capacity or the class capacity.
[[nodiscard]] CapacityRef bindingCapacity(const Network& n, ArcId a, CommodityId k);

/// A capacity constraint that can bind: sum over commodities in scope of coef * x <= capacity.
struct CapacityConstraint {
  CapacityRef ref;                 ///< which capacity
  std::int64_t capacity = 0;       ///< its value
  std::vector<CommodityId> commodities;  ///< commodities that can use the arc (and class)
  std::vector<std::int64_t> coefs;       ///< size (total) or 1 (class), per commodity
};

/// Capacity constraints that may bind given item bounds (ignoreCapacities as in itemBound):
/// those with sum coef * bound > capacity. Empty iff the problem decomposes per commodity.
[[nodiscard]] std::vector<CapacityConstraint> bindingCapacityConstraints(
    const Network& n, const std::vector<CommodityScope>& scopes, bool ignoreCapacities);

}  // namespace redplan::flow::detail
