// SPDX-License-Identifier: BSD-3-Clause
// STN by Bellman-Ford (see stn.hpp). Negative cycles are found with all distances starting at 0
// (a virtual source to every node), then walked back along predecessors n times to land inside
// the cycle, which is then read off. O(n m); missions have at most a few hundred timepoints.
#include "cp/temporal/stn.hpp"

#include <algorithm>

namespace redplan::cp {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kEps = 1e-9;
}  // namespace

void SimpleTemporalNetwork::addUpperBound(std::size_t from, std::size_t to, double weight, std::string label,
                                          SourcePos pos) {
  edges_.push_back({from, to, weight, std::move(label), std::move(pos)});
}

void SimpleTemporalNetwork::addLowerBound(std::size_t from, std::size_t to, double weight, std::string label,
                                          SourcePos pos) {
  edges_.push_back({to, from, -weight, std::move(label), std::move(pos)});
}

StnSolution SimpleTemporalNetwork::solve() const {
  StnSolution out;
  // The origin is node n_: x_t >= 0 (edge t -> origin, weight 0) and anchors x_a <= 0.
  std::vector<StnEdge> all = edges_;
  const std::size_t origin = n_, nodes = n_ + 1;
  for (std::size_t t = 0; t < n_; ++t) all.push_back({t, origin, 0.0, "times are not negative", {}});
  for (auto a : anchors_) all.push_back({origin, a, 0.0, "the first timepoint is at time 0", {}});

  // 1. negative cycles: all distances start at 0 (a virtual source to every node).
  std::vector<double> dist(nodes, 0.0);
  std::vector<long> pred(nodes, -1);
  long changed = -1;
  for (std::size_t round = 0; round < nodes + 1; ++round) {
    changed = -1;
    for (std::size_t e = 0; e < all.size(); ++e) {
      const auto& ed = all[e];
      if (dist[ed.from] + ed.weight < dist[ed.to] - kEps) {
        dist[ed.to] = dist[ed.from] + ed.weight;
        pred[ed.to] = static_cast<long>(e);
        changed = static_cast<long>(ed.to);
      }
    }
    if (changed < 0) break;
  }
  if (changed >= 0) {
    out.consistent = false;
    std::size_t v = static_cast<std::size_t>(changed);
    for (std::size_t i = 0; i < nodes; ++i) v = all[static_cast<std::size_t>(pred[v])].from;
    std::size_t u = v;
    do {
      const auto& ed = all[static_cast<std::size_t>(pred[u])];
      out.negativeCycle.push_back(ed);
      u = ed.from;
    } while (u != v && out.negativeCycle.size() <= nodes);
    std::reverse(out.negativeCycle.begin(), out.negativeCycle.end());
    return out;
  }
  // 2. earliest(t) = -(shortest path t -> origin); latest(t) = shortest path origin -> t.
  std::vector<double> toOrigin(nodes, kInf), fromOrigin(nodes, kInf);
  toOrigin[origin] = fromOrigin[origin] = 0.0;
  for (std::size_t round = 0; round < nodes; ++round) {
    bool any = false;
    for (const auto& ed : all) {
      if (toOrigin[ed.to] < kInf && ed.weight + toOrigin[ed.to] < toOrigin[ed.from] - kEps) {
        toOrigin[ed.from] = ed.weight + toOrigin[ed.to];
        any = true;
      }
      if (fromOrigin[ed.from] < kInf && fromOrigin[ed.from] + ed.weight < fromOrigin[ed.to] - kEps) {
        fromOrigin[ed.to] = fromOrigin[ed.from] + ed.weight;
        any = true;
      }
    }
    if (!any) break;
  }
  out.earliest.resize(n_);
  out.latest.resize(n_);
  for (std::size_t t = 0; t < n_; ++t) {
    out.earliest[t] = std::max(0.0, -toOrigin[t]);
    out.latest[t] = fromOrigin[t];
  }
  return out;
}

}  // namespace redplan::cp
