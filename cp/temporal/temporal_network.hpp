// SPDX-License-Identifier: BSD-3-Clause
// The temporal structure of a mission: the qualitative point-algebra network of its timepoints
// (file relations, requirement intervals from < to, durations) closed by path consistency, and
// the simple temporal network of its quantitative bounds (earliest / latest times). Building it
// is the temporal validation: a cycle such as a < b < a, or durations that cannot all hold,
// become diagnostics that name the constraints involved.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "common/diagnostic.hpp"
#include "common/strong_id.hpp"
#include "cp/mission/mission.hpp"
#include "cp/temporal/point_algebra.hpp"

namespace redplan::cp {

/// Options of the temporal network.
struct TemporalOptions {
  Duration minActivity{0.0};       ///< every requirement lasts at least this long (semantics §3)
  std::size_t minimiseUpTo = 40;   ///< compute minimal labels for networks up to this many timepoints
};

struct TemporalNetworkResult;

/// Immutable temporal network of one mission.
class TemporalNetwork {
 public:
  /// Build and validate; errors name the conflicting constraints with their positions.
  [[nodiscard]] static TemporalNetworkResult build(const Mission& mission, const TemporalOptions& options = {});

  [[nodiscard]] std::size_t size() const { return pa_.size(); }  ///< number of timepoints
  /// Relations a ? b still allowed (subset of {<, =, >}).
  [[nodiscard]] PointRelation relation(TimepointIndex a, TimepointIndex b) const {
    return pa_.relation(a.index(), b.index());
  }
  /// a < b in every plan.
  [[nodiscard]] bool mustPrecede(TimepointIndex a, TimepointIndex b) const { return relation(a, b) == kBefore; }
  /// a < b in some plan (exact when labelsMinimal(), else an over-approximation).
  [[nodiscard]] bool mayPrecede(TimepointIndex a, TimepointIndex b) const { return (relation(a, b) & kBefore) != 0; }
  /// Whether relation() is minimal (every label realised by some consistent order).
  [[nodiscard]] bool labelsMinimal() const { return minimal_; }
  /// Number of ordered pairs a != b whose relation is fixed to one basic relation.
  [[nodiscard]] std::size_t fixedPairs() const;

  /// Earliest time (s) of a timepoint, >= 0.
  [[nodiscard]] Duration earliest(TimepointIndex t) const { return Duration(earliest_.at(t.index())); }
  /// Latest time (s); +infinity if no bound applies.
  [[nodiscard]] Duration latest(TimepointIndex t) const { return Duration(latest_.at(t.index())); }
  /// The timepoint that precedes or equals all others (tau = 0), invalid if there is none.
  [[nodiscard]] TimepointIndex first() const { return first_; }
  /// Timepoints in one consistent order (ties by earliest time, then index).
  [[nodiscard]] const std::vector<TimepointIndex>& order() const { return order_; }
  /// Rank of each timepoint in that order (equal ranks: equal times).
  [[nodiscard]] int rank(TimepointIndex t) const { return rank_.at(t.index()); }
  [[nodiscard]] const TemporalOptions& options() const { return options_; }

 private:
  TemporalNetwork(PointAlgebraNetwork pa) : pa_(std::move(pa)) {}
  PointAlgebraNetwork pa_;
  bool minimal_ = false;
  std::vector<double> earliest_, latest_;
  TimepointIndex first_;
  std::vector<TimepointIndex> order_;
  std::vector<int> rank_;
  TemporalOptions options_;
};

/// A network, or none plus the errors.
struct TemporalNetworkResult {
  std::optional<TemporalNetwork> network;  ///< empty iff diagnostics has errors
  Diagnostics diagnostics;                 ///< errors (cycles) and notes
};

}  // namespace redplan::cp
