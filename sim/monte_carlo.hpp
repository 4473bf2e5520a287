// SPDX-License-Identifier: BSD-3-Clause
// Monte-Carlo execution of a plan (docs/simulation.md): N runs, each on its own random stream
// (random_stream.hpp), decided under the formula or the physical semantics (semantics.hpp),
// optionally with re-planning (replan.hpp); aggregated in run order, so the report is the same
// for any number of threads.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cp/mission/mission.hpp"
#include "cp/plan/plan.hpp"
#include "sim/replan.hpp"
#include "sim/semantics.hpp"

namespace redplan::sim {

/// What to simulate.
struct SimulationOptions {
  std::size_t runs = 1000;          ///< number of runs
  std::uint64_t seed = 1;           ///< master seed
  Semantics semantics = Semantics::Physical;  ///< how requirements are decided
  unsigned threads = 1;             ///< worker threads (results do not depend on it)
  std::optional<ReplanOptions> replan;  ///< re-plan at breaks (physical semantics only)
};

/// Per requirement: prediction against observation.
struct RequirementStats {
  std::string label;          ///< "requirement 3 at b1 [t2,t3]"
  int id = -1;                ///< lowest file id
  double ts = 0.0, te = 0.0;  ///< interval [s]
  double predicted = 0.0;     ///< R(A_s, F_s) (verifier's scoring code)
  std::size_t held = 0;       ///< runs in which it held (without re-planning)
  double observed = 0.0;      ///< held / runs
  double ciLow = 0.0, ciHigh = 1.0;      ///< 95 % Wilson interval
  double ci99Low = 0.0, ci99High = 1.0;  ///< 99 % Wilson interval
  std::size_t heldReplanned = 0;         ///< runs in which it held with re-planning
};

/// The first failure that breaks a requirement, over the runs that have one.
struct FirstFailureStats {
  std::size_t runs = 0;                      ///< runs with a breaking failure
  std::vector<double> quantiles;             ///< times [s] at 10, 25, 50, 75, 90 %
  std::vector<std::pair<double, std::size_t>> histogram;  ///< (bin start [s], runs), 10 bins over [0, horizon]
  std::vector<std::pair<std::string, std::size_t>> causes;  ///< cause -> runs, most frequent first
};

/// Re-planning figures.
struct ReplanStats {
  std::size_t runsWithReplan = 0;   ///< runs that re-planned at least once
  std::size_t replans = 0;          ///< re-plannings in total
  std::size_t solved = 0;           ///< ... that produced a plan
  std::size_t verified = 0;         ///< ... whose plan passed the verifier
  std::size_t invalidRemainders = 0;///< remainder missions that did not validate
  std::size_t limitReached = 0;     ///< solves stopped by the limit (feasible/unknown): not reproducible
  std::size_t warmStarted = 0;      ///< solves whose first incumbent came from the warm start
  std::size_t missionSuccess = 0;   ///< runs in which every requirement held with re-planning
  double meanSeconds = 0.0, maxSeconds = 0.0;  ///< wall time per re-planning
  double meanFirstPlanSeconds = 0.0;  ///< time to the first plan, over the re-plannings with one
  double meanCost = 0.0;              ///< cost of the new plan, over the re-plannings with one
};

/// The report.
struct SimulationReport {
  std::size_t runs = 0;
  std::uint64_t seed = 0;
  Semantics semantics = Semantics::Physical;
  unsigned threads = 1;
  std::vector<RequirementStats> requirements;  ///< satisfied non-start requirements, mission order
  std::size_t missionSuccess = 0;              ///< runs in which every requirement held
  double missionRate = 0.0, missionCiLow = 0.0, missionCiHigh = 1.0;  ///< rate and 95 % interval
  double predictedMission = 1.0;               ///< product of the predictions (formula: independent requirements)
  double predictedSaf = 1.0;                   ///< min of the predictions (the plan's SAF)
  FirstFailureStats firstFailure;              ///< without re-planning
  std::optional<ReplanStats> replan;           ///< with --replan
  double seconds = 0.0;                        ///< wall time of the runs
  double runsPerSecond = 0.0;                  ///< runs / seconds
};

/// Progress: runs done so far of the total (called from worker threads, serialised).
using ProgressCallback = std::function<void(std::size_t done, std::size_t total)>;

/// Simulate `plan` of `mission`. Throws std::invalid_argument for re-planning under the formula semantics.
[[nodiscard]] SimulationReport simulate(const std::shared_ptr<const cp::Mission>& mission, const cp::Plan& plan,
                                        const SimulationOptions& options, const ProgressCallback& progress = {});

}  // namespace redplan::sim
