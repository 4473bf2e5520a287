// SPDX-License-Identifier: BSD-3-Clause
// NetworkBuilder validation and Network queries: ids in range, sane quantities, acyclicity
// (Kahn's algorithm gives the topological order every flow algorithm here relies on).
#include "flow/network.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace redplan::flow {

std::int64_t Network::classCapacity(ArcId a, ClassId c) const {
  if (!c.valid()) return kUnlimited;
  for (const auto& cc : arcs_[a.index()].classCapacities)
    if (cc.cls == c) return cc.capacity;
  return kUnlimited;
}

NodeId NetworkBuilder::addNode(std::string label) {
  labels_.push_back(std::move(label));
  return NodeId(static_cast<std::int32_t>(labels_.size() - 1));
}

ClassId NetworkBuilder::addClass() { return ClassId(classCount_++); }

namespace {
void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("flow::NetworkBuilder: " + what);
}
}  // namespace

ArcId NetworkBuilder::addArc(NodeId from, NodeId to, std::int64_t capacity, double cost) {
  require(from.valid() && from.index() < labels_.size(), "arc tail out of range");
  require(to.valid() && to.index() < labels_.size(), "arc head out of range");
  require(capacity >= 0, "negative arc capacity");
  require(cost == cost, "NaN arc cost");
  Arc a;
  a.from = from;
  a.to = to;
  a.capacity = capacity;
  a.cost = cost;
  arcs_.push_back(std::move(a));
  return ArcId(static_cast<std::int32_t>(arcs_.size() - 1));
}

void NetworkBuilder::setSecondaryCost(ArcId a, double cost) {
  require(a.valid() && a.index() < arcs_.size(), "arc out of range");
  require(cost == cost, "NaN secondary cost");
  arcs_[a.index()].secondaryCost = cost;
}

void NetworkBuilder::setClassCapacity(ArcId a, ClassId c, std::int64_t capacity) {
  require(a.valid() && a.index() < arcs_.size(), "arc out of range");
  require(c.valid() && c.value < classCount_, "class out of range");
  require(capacity >= 0, "negative class capacity");
  auto& list = arcs_[a.index()].classCapacities;
  auto it = std::find_if(list.begin(), list.end(), [&](const ClassCapacity& cc) { return cc.cls == c; });
  if (it != list.end()) {
    it->capacity = capacity;
    return;
  }
  list.push_back({c, capacity});
  std::sort(list.begin(), list.end(), [](const auto& x, const auto& y) { return x.cls < y.cls; });
}

CommodityId NetworkBuilder::addCommodity(Commodity k) {
  auto inRange = [&](NodeId v) { return v.valid() && v.index() < labels_.size(); };
  require(inRange(k.origin), "commodity origin out of range");
  require(inRange(k.destination), "commodity destination out of range");
  for (NodeId w : k.waypoints) require(inRange(w), "commodity waypoint out of range");
  require(k.units >= 1, "commodity needs at least one unit");
  require(k.size >= 0, "negative commodity size");
  require(!k.cls.valid() || k.cls.value < classCount_, "commodity class out of range");
  commodities_.push_back(std::move(k));
  return CommodityId(static_cast<std::int32_t>(commodities_.size() - 1));
}

Network NetworkBuilder::build() const {
  Network n;
  n.arcs_ = arcs_;
  n.commodities_ = commodities_;
  n.labels_ = labels_;
  n.classCount_ = classCount_;
  const std::size_t nodes = labels_.size();
  n.outArcs_.assign(nodes, {});
  n.inArcs_.assign(nodes, {});
  for (std::size_t i = 0; i < arcs_.size(); ++i) {
    const ArcId a(static_cast<std::int32_t>(i));
    n.outArcs_[arcs_[i].from.index()].push_back(a);
    n.inArcs_[arcs_[i].to.index()].push_back(a);
  }
  // Kahn: a node is emitted once all its in-arcs' tails are; leftovers lie on a cycle.
  std::vector<int> indegree(nodes);
  for (std::size_t v = 0; v < nodes; ++v) indegree[v] = static_cast<int>(n.inArcs_[v].size());
  for (std::size_t v = 0; v < nodes; ++v)
    if (indegree[v] == 0) n.topo_.push_back(NodeId(static_cast<std::int32_t>(v)));
  for (std::size_t head = 0; head < n.topo_.size(); ++head)
    for (ArcId a : n.outArcs_[n.topo_[head].index()])
      if (--indegree[arcs_[a.index()].to.index()] == 0) n.topo_.push_back(arcs_[a.index()].to);
  require(n.topo_.size() == nodes, "the network has a cycle");
  n.rank_.assign(nodes, 0);
  for (std::size_t i = 0; i < nodes; ++i) n.rank_[n.topo_[i].index()] = static_cast<int>(i);
  return n;
}

}  // namespace redplan::flow
