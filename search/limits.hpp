// SPDX-License-Identifier: BSD-3-Clause
// Limits of a run (time, nodes, fails) in one struct, and the Gecode stop object that enforces
// them. A run may consist of several engines (LNS runs one per neighbourhood), so the stop counts
// what earlier engines used (`charge`) on top of what the current engine reports, and an engine
// may carry a local fail budget of its own (one neighbourhood) next to the global limits.
#pragma once

#include <gecode/search.hh>

#include <chrono>
#include <cstdint>

#include "search/planner_options.hpp"

namespace redplan::search {

using Clock = std::chrono::steady_clock;

/// The thresholds of a run. 0 means "no limit".
struct Limits {
  double timeSeconds = 0;    ///< wall clock from the start of the run
  std::uint64_t nodes = 0;   ///< nodes over all engines of the run
  std::uint64_t fails = 0;   ///< fails over all engines of the run

  /// The limits of the search options.
  static Limits from(const SearchOptions& o);
};

/// Gecode stop for the global limits plus an optional per-engine fail budget.
class LimitStop : public Gecode::Search::Stop {
 public:
  LimitStop(const Limits& limits, Clock::time_point start) : limits_(limits), start_(start) {}

  /// Called by Gecode engines: true stops the current engine.
  bool stop(const Gecode::Search::Statistics& s, const Gecode::Search::Options& o) override;

  /// Account for an engine that finished, before the next one starts.
  void charge(const Gecode::Search::Statistics& s);
  /// Fail budget of the next engine (0 = none), counted from its start.
  void setLocalFailBudget(std::uint64_t fails) { localFails_ = fails; }

  /// Have the global limits been reached (by the engines charged so far, or the clock)?
  [[nodiscard]] bool globalLimitReached() const;
  /// Seconds since the start of the run.
  [[nodiscard]] double elapsed() const;
  [[nodiscard]] std::uint64_t chargedNodes() const { return nodes_; }  ///< nodes of finished engines
  [[nodiscard]] std::uint64_t chargedFails() const { return fails_; }  ///< fails of finished engines

 private:
  [[nodiscard]] bool timeUp() const;

  Limits limits_;
  Clock::time_point start_;
  std::uint64_t nodes_ = 0;
  std::uint64_t fails_ = 0;
  std::uint64_t localFails_ = 0;
};

}  // namespace redplan::search
