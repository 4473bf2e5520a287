// SPDX-License-Identifier: BSD-3-Clause
// Simple temporal network: constraints x_v - x_u <= w over timepoints plus an origin (time 0,
// every timepoint >= 0). Gives earliest and latest times (Bellman-Ford from the origin on the
// distance graph and its reverse), or, if inconsistent, one negative cycle as the list of the
// constraints that form it, so that a diagnostic can name them.
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "common/diagnostic.hpp"

namespace redplan::cp {

/// One difference constraint x_to - x_from <= weight, with where it came from.
struct StnEdge {
  std::size_t from = 0;  ///< u
  std::size_t to = 0;    ///< v
  double weight = 0;     ///< w (seconds)
  std::string label;     ///< human description ("t1 < t2", "duration t1..t2 <= 100 s")
  SourcePos pos;         ///< where the constraint was written
};

/// Result of solving an STN.
struct StnSolution {
  bool consistent = true;       ///< no negative cycle
  std::vector<double> earliest; ///< per timepoint, >= 0
  std::vector<double> latest;   ///< per timepoint, +infinity if unbounded
  std::vector<StnEdge> negativeCycle;  ///< the constraints of one negative cycle, in cycle order
};

/// A simple temporal network over n timepoints; the origin is implicit.
class SimpleTemporalNetwork {
 public:
  explicit SimpleTemporalNetwork(std::size_t n) : n_(n) {}
  /// x_to - x_from <= weight.
  void addUpperBound(std::size_t from, std::size_t to, double weight, std::string label, SourcePos pos = {});
  /// x_to - x_from >= weight (i.e. x_from - x_to <= -weight).
  void addLowerBound(std::size_t from, std::size_t to, double weight, std::string label, SourcePos pos = {});
  /// Fix timepoint t at time 0 (the mission's first timepoint, semantics §3).
  void anchor(std::size_t t) { anchors_.push_back(t); }
  /// Earliest / latest times, or a negative cycle.
  [[nodiscard]] StnSolution solve() const;
  [[nodiscard]] std::size_t size() const { return n_; }
  [[nodiscard]] const std::vector<StnEdge>& edges() const { return edges_; }

 private:
  std::size_t n_;
  std::vector<StnEdge> edges_;
  std::vector<std::size_t> anchors_;
};

}  // namespace redplan::cp
