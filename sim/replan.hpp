// SPDX-License-Identifier: BSD-3-Clause
// One run of the physical semantics with re-planning (docs/simulation.md, "Re-planning"): play
// the plan until the first failure that breaks a requirement, build the remaining mission from
// the state at that moment (remaining_mission.hpp), re-solve it with search::solve, check the new
// plan with the independent verifier, and continue with it on the same component failure times.
#pragma once

#include <cstdint>
#include <vector>

#include "cp/mission/mission.hpp"
#include "cp/plan/plan.hpp"
#include "search/planner_options.hpp"
#include "search/solve.hpp"
#include "sim/plan_structure.hpp"

namespace redplan::sim {

/// How re-planning solves.
struct ReplanOptions {
  search::PlannerOptions planner;  ///< solver options (time limit, strategy, seed); progress off
  int maxReplans = 4;              ///< at most this many re-plans per run; later breaks stand
  bool warmStart = true;           ///< seed each solve with the rest of the plan in force (search/warm_start.hpp)
};

/// Planner options for re-planning: branch and bound (complete, so a solve that finishes within
/// the limit gives the same plan on every machine), one thread, no output.
[[nodiscard]] search::PlannerOptions defaultReplanPlannerOptions(double timeLimitSeconds);

/// One re-planning.
struct ReplanEvent {
  double time = 0.0;              ///< simulation time of the breaking failure [s]
  double seconds = 0.0;           ///< wall time of building and solving the remainder
  search::SolveStatus status = search::SolveStatus::ModelError;  ///< solver outcome
  bool remainderValid = false;    ///< the remainder mission validated
  bool planVerified = false;      ///< the new plan passed the verifier (false also without plan)
  std::size_t violations = 0;     ///< verifier violations of the new plan
  int warmStartLevel = -1;        ///< search::Stats::warmStartLevel of the solve
  double firstPlanSeconds = -1.0; ///< from the start of the re-planning to the solver's first plan (-1: none)
  double cost = 0.0;              ///< cost of the new plan (with one)
};

/// Outcome of one run.
struct ReplannedRun {
  std::vector<std::uint8_t> held;  ///< per requirement of the original CompiledPlan
  bool success = false;            ///< every requirement held
  std::vector<ReplanEvent> events; ///< re-plannings, in time order
};

/// Run the original plan (`compiled` from compilePlan(original, plan, table)) on the failure
/// times `failures` (sampleComponentFailures), re-planning at breaks.
[[nodiscard]] ReplannedRun replanRun(const std::shared_ptr<const cp::Mission>& original, const cp::Plan& plan,
                                     const CompiledPlan& compiled, const ComponentTable& table,
                                     const std::vector<double>& failures, const ReplanOptions& options);

}  // namespace redplan::sim
