// SPDX-License-Identifier: BSD-3-Clause
// Successive shortest paths with potentials (see min_cost_flow.hpp). A super source feeds the
// supplies and a super sink drains the demands; each round runs Dijkstra on reduced costs from
// the super source, augments the bottleneck along the path and lifts the potentials by
// min(dist(v), dist(sink)), which keeps every residual reduced cost non-negative.
#include "flow/min_cost_flow.hpp"

#include <algorithm>
#include <deque>
#include <limits>
#include <queue>
#include <stdexcept>

namespace redplan::flow {

MinCostFlow::MinCostFlow(int nodeCount)
    : n_(nodeCount), adjacency_(static_cast<std::size_t>(nodeCount) + 2),
      supply_(static_cast<std::size_t>(nodeCount), 0),
      potential_(static_cast<std::size_t>(nodeCount) + 2), cut_(static_cast<std::size_t>(nodeCount), 0) {
  if (nodeCount < 0) throw std::invalid_argument("MinCostFlow: negative node count");
}

int MinCostFlow::addArc(int from, int to, std::int64_t capacity, LexCost cost) {
  if (from < 0 || from >= n_ || to < 0 || to >= n_ || capacity < 0)
    throw std::invalid_argument("MinCostFlow: bad arc");
  const int id = static_cast<int>(capacity_.size());
  capacity_.push_back(capacity);
  arcs_.push_back({to, capacity, cost});
  arcs_.push_back({from, 0, LexCost{} - cost});
  adjacency_[from].push_back(2 * id);
  adjacency_[to].push_back(2 * id + 1);
  return id;
}

void MinCostFlow::setSupply(int v, std::int64_t supply) {
  if (v < 0 || v >= n_) throw std::invalid_argument("MinCostFlow: bad node");
  supply_[v] = supply;
}

LexCost MinCostFlow::totalCost() const {
  LexCost total;
  for (int a = 0; a < arcCount(); ++a) total = total + arcCost(a) * static_cast<double>(flow(a));
  return total;
}

// Label-correcting Bellman-Ford (queue based) from all nodes at distance 0: valid potentials
// for arbitrary costs without negative cycles. Returns false on a negative cycle.
bool MinCostFlow::initialPotentials() {
  const int total = n_ + 2;
  std::fill(potential_.begin(), potential_.end(), LexCost{});
  std::deque<int> queue;
  std::vector<char> queued(static_cast<std::size_t>(total), 1);
  std::vector<int> relaxCount(static_cast<std::size_t>(total), 0);
  for (int v = 0; v < total; ++v) queue.push_back(v);
  while (!queue.empty()) {
    const int u = queue.front();
    queue.pop_front();
    queued[u] = 0;
    for (int e : adjacency_[u]) {
      const Residual& r = arcs_[e];
      if (r.residual <= 0) continue;
      const LexCost candidate = potential_[u] + r.cost;
      if (lexLess(candidate, potential_[r.to])) {
        potential_[r.to] = candidate;
        if (++relaxCount[r.to] > total) return false;
        if (!queued[r.to]) { queued[r.to] = 1; queue.push_back(r.to); }
      }
    }
  }
  return true;
}

bool MinCostFlow::shortestPath(int source, std::vector<int>& parentArc, std::vector<LexCost>& dist,
                               std::vector<char>& reached) {
  const int total = n_ + 2;
  std::fill(parentArc.begin(), parentArc.end(), -1);
  std::fill(reached.begin(), reached.end(), 0);
  std::vector<char> done(static_cast<std::size_t>(total), 0);
  // Binary heap of (distance, node); stale entries are skipped via `done`.
  auto greater = [](const std::pair<LexCost, int>& a, const std::pair<LexCost, int>& b) {
    return lexLess(b.first, a.first);
  };
  std::priority_queue<std::pair<LexCost, int>, std::vector<std::pair<LexCost, int>>, decltype(greater)>
      heap(greater);
  dist[source] = LexCost{};
  reached[source] = 1;
  heap.push({dist[source], source});
  while (!heap.empty()) {
    const auto [d, u] = heap.top();
    heap.pop();
    if (done[u]) continue;
    done[u] = 1;
    for (int e : adjacency_[u]) {
      const Residual& r = arcs_[e];
      if (r.residual <= 0 || done[r.to]) continue;
      LexCost reduced = r.cost + potential_[u] - potential_[r.to];
      // Rounding may push an exact zero slightly below; Dijkstra needs non-negative lengths.
      if (reduced.primary < 0) reduced.primary = std::max(reduced.primary, 0.0);
      if (nearlyEqual(reduced.primary, 0.0) && reduced.secondary < 0) reduced.secondary = 0.0;
      const LexCost candidate = d + reduced;
      if (!reached[r.to] || lexLess(candidate, dist[r.to])) {
        dist[r.to] = candidate;
        reached[r.to] = 1;
        parentArc[r.to] = e;
        heap.push({candidate, r.to});
      }
    }
  }
  return true;
}

FlowStatus MinCostFlow::run() {
  // Reset flows and drop the super arcs of a previous run.
  const int userArcs = arcCount();
  arcs_.resize(static_cast<std::size_t>(2 * userArcs));
  for (auto& list : adjacency_)
    list.erase(std::remove_if(list.begin(), list.end(), [&](int e) { return e >= 2 * userArcs; }),
               list.end());
  for (int a = 0; a < userArcs; ++a) {
    arcs_[2 * a].residual = capacity_[a];
    arcs_[2 * a].flowOf = 0;
    arcs_[2 * a + 1].residual = 0;
  }
  std::fill(cut_.begin(), cut_.end(), 0);
  const int source = n_, sink = n_ + 1;
  std::int64_t required = 0, balance = 0;
  auto superArc = [&](int from, int to, std::int64_t cap) {
    const int id = static_cast<int>(arcs_.size() / 2);
    arcs_.push_back({to, cap, LexCost{}});
    arcs_.push_back({from, 0, LexCost{}});
    adjacency_[from].push_back(2 * id);
    adjacency_[to].push_back(2 * id + 1);
  };
  for (int v = 0; v < n_; ++v) {
    balance += supply_[v];
    if (supply_[v] > 0) { superArc(source, v, supply_[v]); required += supply_[v]; }
    if (supply_[v] < 0) superArc(v, sink, -supply_[v]);
  }
  if (balance != 0) throw std::invalid_argument("MinCostFlow: supplies do not sum to zero");
  if (!initialPotentials()) throw std::invalid_argument("MinCostFlow: negative-cost cycle");

  const int total = n_ + 2;
  std::vector<int> parentArc(static_cast<std::size_t>(total));
  std::vector<LexCost> dist(static_cast<std::size_t>(total));
  std::vector<char> reached(static_cast<std::size_t>(total));
  std::int64_t sent = 0;
  while (sent < required) {
    shortestPath(source, parentArc, dist, reached);
    if (!reached[sink]) {
      for (int v = 0; v < n_; ++v) cut_[v] = reached[v];
      return FlowStatus::Infeasible;
    }
    for (int v = 0; v < total; ++v) {
      const LexCost lift = (reached[v] && lexLess(dist[v], dist[sink])) ? dist[v] : dist[sink];
      potential_[v] = potential_[v] + lift;
    }
    std::int64_t bottleneck = required - sent;
    for (int v = sink; v != source; v = arcs_[parentArc[v] ^ 1].to)
      bottleneck = std::min(bottleneck, arcs_[parentArc[v]].residual);
    for (int v = sink; v != source; v = arcs_[parentArc[v] ^ 1].to) {
      const int e = parentArc[v];
      arcs_[e].residual -= bottleneck;
      arcs_[e ^ 1].residual += bottleneck;
      arcs_[e & ~1].flowOf += (e & 1) ? -bottleneck : bottleneck;
    }
    sent += bottleneck;
  }
  return FlowStatus::Optimal;
}

}  // namespace redplan::flow
