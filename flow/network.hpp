// SPDX-License-Identifier: BSD-3-Clause
// The generic flow network: a DAG of (space-time) nodes, arcs with a total capacity and optional
// per-class capacities, costs, and indivisible commodities with origin, destination and required
// waypoints. No mission types: the caller (cp/model) maps carriers and payloads onto it.
//
// Units. A commodity consists of `units` indivisible items (usually 1: one immobile agent); each
// item follows one path and consumes `size` units of every arc's total capacity it crosses (its
// transport consumption). A class capacity limits the number of items of that class on an arc
// ("at most 2 bulky agents"), independent of size. Parallel arcs are allowed (one per carrier
// group, say). Built once by NetworkBuilder, then immutable.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "common/strong_id.hpp"

namespace redplan::flow {

struct NodeTag {};
struct ArcTag {};
struct CommodityTag {};
struct ClassTag {};
using NodeId = StrongId<NodeTag>;            ///< a node of a Network
using ArcId = StrongId<ArcTag>;              ///< an arc of a Network
using CommodityId = StrongId<CommodityTag>;  ///< a commodity of a Network
using ClassId = StrongId<ClassTag>;          ///< a commodity class (bulky, ...); invalid = none

/// Capacity that never binds.
inline constexpr std::int64_t kUnlimited = std::numeric_limits<std::int64_t>::max();

/// A limit on the number of items of one class on one arc.
struct ClassCapacity {
  ClassId cls;                ///< which class
  std::int64_t capacity = 0;  ///< at most this many items of the class on the arc
};

/// A directed arc.
struct Arc {
  NodeId from;                          ///< tail
  NodeId to;                            ///< head
  std::int64_t capacity = kUnlimited;   ///< sum over items of their size, at most this
  double cost = 0.0;                    ///< primary cost per item crossing the arc
  double secondaryCost = 0.0;           ///< tie-break cost among primary optima (e.g. transfers)
  std::vector<ClassCapacity> classCapacities;  ///< per-class item limits (sorted by class)
};

/// Items to route from origin to destination, each through every waypoint.
struct Commodity {
  NodeId origin;                 ///< where the items start
  NodeId destination;            ///< where the items must end
  std::int64_t units = 1;        ///< number of indivisible items (>= 1)
  std::int64_t size = 1;         ///< capacity each item consumes on an arc (>= 0)
  ClassId cls;                   ///< class for class capacities; invalid: none
  std::vector<NodeId> waypoints; ///< nodes every item must pass (any order given; DAG decides)
  std::string name;              ///< for messages only
};

/// An immutable validated network (acyclic, ids in range).
class Network {
 public:
  [[nodiscard]] int nodeCount() const { return static_cast<int>(outArcs_.size()); }  ///< nodes
  [[nodiscard]] int arcCount() const { return static_cast<int>(arcs_.size()); }      ///< arcs
  [[nodiscard]] int commodityCount() const { return static_cast<int>(commodities_.size()); }  ///< commodities
  [[nodiscard]] int classCount() const { return classCount_; }  ///< classes declared
  [[nodiscard]] const Arc& arc(ArcId a) const { return arcs_[a.index()]; }  ///< one arc
  [[nodiscard]] const Commodity& commodity(CommodityId k) const { return commodities_[k.index()]; }  ///< one commodity
  [[nodiscard]] const std::vector<Arc>& arcs() const { return arcs_; }  ///< all arcs
  [[nodiscard]] const std::vector<Commodity>& commodities() const { return commodities_; }  ///< all commodities
  [[nodiscard]] const std::vector<ArcId>& outArcs(NodeId v) const { return outArcs_[v.index()]; }  ///< arcs leaving v
  [[nodiscard]] const std::vector<ArcId>& inArcs(NodeId v) const { return inArcs_[v.index()]; }    ///< arcs entering v
  [[nodiscard]] const std::vector<NodeId>& topologicalOrder() const { return topo_; }  ///< tails first
  /// Position of v in topologicalOrder().
  [[nodiscard]] int topologicalRank(NodeId v) const { return rank_[v.index()]; }
  /// Capacity of arc a for class c (kUnlimited when the arc sets no limit for c).
  [[nodiscard]] std::int64_t classCapacity(ArcId a, ClassId c) const;
  [[nodiscard]] const std::string& nodeLabel(NodeId v) const { return labels_[v.index()]; }  ///< label

 private:
  friend class NetworkBuilder;  // the builder is the only way to make a validated Network
  std::vector<Arc> arcs_;
  std::vector<Commodity> commodities_;
  std::vector<std::vector<ArcId>> outArcs_;
  std::vector<std::vector<ArcId>> inArcs_;
  std::vector<NodeId> topo_;
  std::vector<int> rank_;
  std::vector<std::string> labels_;
  int classCount_ = 0;
};

/// Collects nodes, arcs and commodities, then validates once. Misuse (bad ids, negative
/// capacities, units < 1, a cycle) throws std::invalid_argument: networks are built by code.
class NetworkBuilder {
 public:
  NodeId addNode(std::string label = {});  ///< a new node
  ClassId addClass();                      ///< a new commodity class
  /// A new arc from -> to with total capacity and primary cost.
  ArcId addArc(NodeId from, NodeId to, std::int64_t capacity = kUnlimited, double cost = 0.0);
  void setSecondaryCost(ArcId a, double cost);  ///< tie-break cost of arc a
  void setClassCapacity(ArcId a, ClassId c, std::int64_t capacity);  ///< limit items of c on a
  CommodityId addCommodity(Commodity k);  ///< a new commodity
  [[nodiscard]] int nodeCount() const { return static_cast<int>(labels_.size()); }  ///< nodes so far
  [[nodiscard]] int arcCount() const { return static_cast<int>(arcs_.size()); }     ///< arcs so far
  /// The validated network; throws std::invalid_argument on a cycle.
  [[nodiscard]] Network build() const;

 private:
  std::vector<Arc> arcs_;
  std::vector<Commodity> commodities_;
  std::vector<std::string> labels_;
  int classCount_ = 0;
};

}  // namespace redplan::flow
