// SPDX-License-Identifier: BSD-3-Clause
// Single-commodity integral min-cost flow by successive shortest paths (Ahuja, Magnanti, Orlin,
// "Network Flows", §9.7) with Dijkstra on reduced costs. Initial potentials come from
// Bellman-Ford, so negative arc costs are fine; a cycle of negative cost is misuse (the flow
// graphs here are DAGs). Costs are lexicographic pairs (flow/lex_cost.hpp). Complexity
// O(F · m log n) for total supply F, which is small here (agents, not litres).
//
// Besides the flow it exposes node potentials (the dual), so tests can check the optimality
// certificate: every residual arc has non-negative reduced cost c(u,v) + pi(u) - pi(v), and
// the dual objective equals the flow cost. On infeasibility the source side of a minimum cut
// is available (nodes reachable from the supplies in the final residual graph).
#pragma once

#include <cstdint>
#include <vector>

#include "flow/flow_status.hpp"
#include "flow/lex_cost.hpp"

namespace redplan::flow {

/// A small stand-alone min-cost flow problem on nodes 0..n-1.
class MinCostFlow {
 public:
  explicit MinCostFlow(int nodeCount);  ///< n nodes, no arcs, zero supplies

  /// An arc u -> v with 0 <= flow <= capacity; returns its index.
  int addArc(int from, int to, std::int64_t capacity, LexCost cost);
  /// Supply (> 0) or demand (< 0) of node v; supplies must sum to zero.
  void setSupply(int v, std::int64_t supply);

  /// Route all supply to the demands at minimum cost. Infeasible when capacities do not allow
  /// it; then cutSide() marks the source side of a minimum cut.
  FlowStatus run();

  [[nodiscard]] std::int64_t flow(int arc) const { return arcs_[2 * arc].flowOf; }  ///< flow on an arc
  [[nodiscard]] LexCost potential(int v) const { return potential_[v]; }  ///< node potential pi(v)
  [[nodiscard]] LexCost totalCost() const;  ///< sum of cost x flow
  /// After an Infeasible run: true for nodes on the source side of a minimum cut.
  [[nodiscard]] bool cutSide(int v) const { return cut_[v] != 0; }
  [[nodiscard]] int nodeCount() const { return n_; }                              ///< nodes
  [[nodiscard]] int arcCount() const { return static_cast<int>(capacity_.size()); }  ///< arcs (user arcs only)
  [[nodiscard]] int arcFrom(int arc) const { return arcs_[2 * arc + 1].to; }   ///< tail
  [[nodiscard]] int arcTo(int arc) const { return arcs_[2 * arc].to; }         ///< head
  [[nodiscard]] std::int64_t arcCapacity(int arc) const { return capacity_[arc]; }  ///< capacity
  [[nodiscard]] LexCost arcCost(int arc) const { return arcs_[2 * arc].cost; }      ///< cost

 private:
  // Residual arcs in pairs: 2i forward, 2i+1 backward. `flowOf` lives on the forward arc.
  struct Residual {
    int to;
    std::int64_t residual;
    LexCost cost;
    std::int64_t flowOf = 0;
  };
  bool initialPotentials();
  bool shortestPath(int source, std::vector<int>& parentArc, std::vector<LexCost>& dist,
                    std::vector<char>& reached);

  int n_;
  std::vector<Residual> arcs_;
  std::vector<std::int64_t> capacity_;
  std::vector<std::vector<int>> adjacency_;
  std::vector<std::int64_t> supply_;
  std::vector<LexCost> potential_;
  std::vector<char> cut_;
};

}  // namespace redplan::flow
