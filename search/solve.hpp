// SPDX-License-Identifier: BSD-3-Clause
// The solve driver: mission + options in, a SolveResult out (status, best plan, proved bound,
// gap, statistics), and each improving plan handed to an observer on the way. It builds the
// model instance, posts the branching of the strategy on the root, runs the engine and turns
// solved spaces into Plans (cp::extractPlan). It never prints and writes no files; app/ and
// benchmarks/ do that from the observer and the result.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "common/diagnostic.hpp"
#include "cp/mission/infeasibility.hpp"
#include "cp/mission/mission.hpp"
#include "cp/plan/plan.hpp"
#include "search/engine.hpp"
#include "search/planner_options.hpp"

namespace redplan::search {

/// Outcome of a run (semantics §4; docs/plan-format.md "status"). Optimal and Infeasible are
/// claims about the mission and appear only when SolveResult::restrictions is empty.
enum class SolveStatus {
  Optimal,       ///< every plan within the caps searched; the best plan is optimal for the mission
  Feasible,      ///< stopped (limit or DFS) with a plan
  Infeasible,    ///< proved that the mission has no plan within the caps
  LimitReached,  ///< stopped without a plan ("unknown")
  ModelError,    ///< the mission could not be modelled; see SolveResult::diagnostics
  OptimalUnderRestriction,     ///< search exhausted, but only over the plans the restrictions leave
  InfeasibleUnderRestriction,  ///< no plan within the restrictions; the mission may still have one
};
/// "optimal" | "feasible" | "infeasible" | "unknown" | "model-error" | "optimal-under-restriction" |
/// "infeasible-under-restriction"
std::string_view toString(SolveStatus s);
/// The status of an exhausted search (`plan`: it found one), honest about the restrictions:
/// Optimal / Infeasible only when `restrictions` is empty.
SolveStatus exhaustedStatus(bool plan, const std::vector<cp::SearchRestriction>& restrictions);
/// The plan-file status of a solve status (ModelError has none: Unknown).
cp::PlanStatus toPlanStatus(SolveStatus s);

/// Counters of the exact transport-flow check (docs/design/model.md, "Transport flow in the search"),
/// summed over every clone and thread of the run.
struct FlowStats {
  std::int64_t checks = 0;       ///< exact flow solves of the propagator
  std::int64_t lpChecks = 0;     ///< LP-relaxation solves (model.flow-check = lp)
  std::int64_t failures = 0;     ///< nodes the flow check failed
  std::int64_t suggestions = 0;  ///< flow solves for the route brancher (cache misses)
  double seconds = 0;            ///< wall time inside flow solves
  std::int64_t nogoodsLearnt = 0;  ///< explanations stored (model.flow-nogoods)
  std::int64_t nogoodsUsed = 0;    ///< nodes failed or pruned by a stored nogood
};

/// Statistics of a run.
struct Stats {
  EngineStats engine;               ///< nodes, fails, restarts, times to first/best
  double modelSeconds = 0;          ///< building the instance and posting the root
  double rootBound = 0;             ///< cost lower bound after root propagation (real)
  int variables = 0;                ///< decision variables (ints + bools)
  std::string eMaxRule;             ///< how E_max was obtained
  double eMaxKwh = 0;               ///< the E_max used
  FlowStats flow;                   ///< the transport-flow check (zero when it is off)
  int waypoints = 0;                ///< waypoint layers per gap of the last model searched
  bool transitLegs = false;         ///< legs could span layers (model.transit-legs, cp::ModelInstance::transitLegs)
  int orders = 1;                   ///< timepoint orders searched (one model each)
  int ordersMerged = 0;             ///< admitted orders not searched: equivalent to a searched one (cp::selectOrders)
  /// Warm start (search/warm_start.hpp): -1 no hint; 0 the hint's neighbourhood gave no plan;
  /// 1 or 2 the level whose plan became the first incumbent.
  int warmStartLevel = -1;
  bool warmStartKept = false;       ///< the hint itself was returned (the search found nothing better)
  /// Proof by relaxation (search/relaxation_proof.hpp): "not-tried", "not-applicable", "proved",
  /// "refuted", "limit-reached"; with the reason it does not apply, and its search effort.
  std::string relaxation = "not-tried";
  std::string relaxationDetail;
  std::uint64_t relaxationNodes = 0;
  double relaxationSeconds = 0;
};

/// What a run produced.
struct SolveResult {
  SolveStatus status = SolveStatus::LimitReached;  ///< outcome
  std::optional<cp::Plan> best;   ///< best plan (status, bound, gap, restrictions, caps filled in)
  /// What the search left out of semantics §3 (cp/model/restrictions.hpp); bound and status hold
  /// only among the plans these leave when non-empty.
  std::vector<cp::SearchRestriction> restrictions;
  std::optional<double> bound;    ///< proved lower bound on the cost (real), under the restrictions
  std::optional<double> gap;      ///< (cost - bound) / max(|cost|, 1e-9), when both are known
  Stats stats;                    ///< counters
  Diagnostics diagnostics;        ///< model-building problems (errors only with ModelError)
  /// Infeasible before search: the reasons (cp::reasonsBeforeSearch), each alone a proof.
  std::vector<cp::InfeasibilityReason> reasons;
};

/// Progress at an improving plan.
struct Progress {
  double cost = 0;     ///< the plan's cost
  double bound = 0;    ///< proved lower bound so far (root bound until the run completes)
  double gap = 0;      ///< relative gap
  EngineStats stats;   ///< counters at that moment
};

/// Receives each improving plan (already extracted, status Feasible) and the progress.
class SolutionObserver {
 public:
  virtual ~SolutionObserver() = default;
  /// Called on the solving thread, once per improving plan, in order of improvement.
  virtual void onPlan(const cp::Plan& plan, const Progress& progress) = 0;
};

/// Solve `mission` under `options`. The mission must outlive the call. `warmStart` (a plan of the
/// mission or of an earlier version of it) seeds the search (search/warm_start.hpp); without it,
/// options.search.warmStartFile names one (read here; a bad file is a ModelError).
[[nodiscard]] SolveResult solve(const std::shared_ptr<const cp::Mission>& mission,
                                const PlannerOptions& options, SolutionObserver* observer = nullptr,
                                const cp::Plan* warmStart = nullptr);
/// Same for a mission held elsewhere (not owned; must outlive the call).
[[nodiscard]] SolveResult solve(const cp::Mission& mission, const PlannerOptions& options,
                                SolutionObserver* observer = nullptr);

/// Relative gap (cost - bound) / max(|cost|, 1e-9), clamped at 0.
double relativeGap(double cost, double bound);

}  // namespace redplan::search
