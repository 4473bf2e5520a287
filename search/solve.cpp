// SPDX-License-Identifier: BSD-3-Clause
// search::solve: instance -> root space with branching -> engine -> plans with status and bound.
#include "search/solve.hpp"

#include <fmt/format.h>

#include <cmath>

#include "cp/model/mission_model.hpp"
#include "cp/model/model_size.hpp"
#include "search/branching.hpp"

namespace redplan::search {
namespace {

void fillStatistics(cp::Plan& plan, const EngineStats& st) {
  plan.statistics.nodes = st.nodes;
  plan.statistics.fails = st.fails;
  plan.statistics.restarts = st.restarts;
  plan.statistics.solutions = st.solutions;
  plan.statistics.timeSeconds = st.elapsedSeconds;
}

/// The flow check's shared counters (every clone of `root` writes to the same ones).
FlowStats flowStats(const cp::MissionModel& root) {
  FlowStats out;
  const auto& shared = root.transportFlow();
  if (const auto& st = shared.stats) {
    out.checks = st->checks.load();
    out.lpChecks = st->lpChecks.load();
    out.failures = st->failures.load();
    out.suggestions = st->suggestions.load();
    out.seconds = static_cast<double>(st->nanoseconds.load()) * 1e-9;
  }
  if (const auto& ng = shared.nogoods) {
    out.nogoodsLearnt = ng->learnt();
    out.nogoodsUsed = ng->used();
  }
  return out;
}

}  // namespace

std::string_view toString(SolveStatus s) {
  switch (s) {
    case SolveStatus::Optimal: return "optimal";
    case SolveStatus::Feasible: return "feasible";
    case SolveStatus::Infeasible: return "infeasible";
    case SolveStatus::LimitReached: return "unknown";
    case SolveStatus::ModelError: return "model-error";
  }
  return "unknown";
}

cp::PlanStatus toPlanStatus(SolveStatus s) {
  switch (s) {
    case SolveStatus::Optimal: return cp::PlanStatus::Optimal;
    case SolveStatus::Feasible: return cp::PlanStatus::Feasible;
    case SolveStatus::Infeasible: return cp::PlanStatus::Infeasible;
    default: return cp::PlanStatus::Unknown;
  }
}

double relativeGap(double cost, double bound) {
  return std::max(0.0, (cost - bound) / std::max(std::fabs(cost), 1e-9));
}

SolveResult solve(const cp::Mission& mission, const PlannerOptions& options, SolutionObserver* observer) {
  // Non-owning handle: the caller keeps the mission alive for the duration of the call.
  std::shared_ptr<const cp::Mission> handle(std::shared_ptr<const cp::Mission>{}, &mission);
  return solve(handle, options, observer);
}

SolveResult solve(const std::shared_ptr<const cp::Mission>& mission, const PlannerOptions& options,
                  SolutionObserver* observer) {
  SolveResult result;
  const auto t0 = Clock::now();
  auto built = cp::buildModelInstance(mission, options.model);
  result.diagnostics = built.diagnostics;
  if (!built.instance) {
    result.status = SolveStatus::ModelError;
    return result;
  }
  const auto& instance = *built.instance;
  const double res = instance.options.costResolution;
  result.stats.eMaxKwh = instance.eMaxKwh;
  result.stats.eMaxRule = instance.eMaxRule;
  const SourcePos where{mission->sourceFile(), 0, 0};
  if (instance.requirements.empty()) {
    // Nothing to decide: a plan would be empty and its SAT undefined (0 of 0), so say so.
    result.diagnostics.error(where, "the mission has no requirements: there is nothing to plan");
    result.status = SolveStatus::ModelError;
    return result;
  }
  if (const auto size = cp::estimateModelSize(instance);
      options.model.maxModelSize > 0 && size.total() > options.model.maxModelSize) {
    // Posting such a model alone takes minutes and gigabytes; refuse it as a limit, not an error.
    result.diagnostics.warning(where, fmt::format("not solved: the layered model would need {} (total {} above "
                                                  "model.max-size = {})",
                                                  cp::describe(size, instance), size.total(),
                                                  options.model.maxModelSize));
    result.stats.modelSeconds = std::chrono::duration<double>(Clock::now() - t0).count();
    result.status = SolveStatus::LimitReached;
    return result;
  }

  cp::MissionModel root(built.instance);
  postMissionBranching(root, options.search, options.seed);
  const bool rootFailed = root.status() == Gecode::SS_FAILED;
  {
    Gecode::IntVarArgs ints;
    Gecode::BoolVarArgs bools;
    missionDecisions(root, ints, bools);
    result.stats.variables = ints.size() + bools.size();
  }
  result.stats.modelSeconds = std::chrono::duration<double>(Clock::now() - t0).count();
  if (rootFailed) {
    result.status = SolveStatus::Infeasible;
    return result;
  }
  const double rootBound = root.cost().min() / res;
  result.stats.rootBound = rootBound;

  auto onSolution = [&](const cp::MissionModel& s, const EngineStats& st) {
    if (observer == nullptr) return;
    cp::Plan plan = cp::extractPlan(s);
    Progress p;
    p.cost = s.realCost();
    p.bound = rootBound;
    p.gap = relativeGap(p.cost, rootBound);
    p.stats = st;
    plan.cost.bound = p.bound;
    plan.cost.gap = p.gap;
    fillStatistics(plan, st);
    observer->onPlan(plan, p);
  };
  DecisionVars<cp::MissionModel> decisions = missionDecisions;
  auto run = runEngine<cp::MissionModel>(root, options.search, options.seed, onSolution, decisions);
  result.stats.engine = run.stats;
  result.stats.flow = flowStats(root);

  if (run.best) {
    const bool optimal = run.outcome == EngineOutcome::Complete;
    result.status = optimal ? SolveStatus::Optimal : SolveStatus::Feasible;
    cp::Plan plan = cp::extractPlan(*run.best);
    // The engine bounds the model's integer cost; the plan's cost is the exact score, equal to it
    // up to 1/costResolution. Report bound and gap against the exact score so that gap 0 means
    // optimal and bound <= cost always holds.
    const double cost = plan.cost.cost;
    result.bound = optimal ? cost : std::min(rootBound, cost);
    result.gap = relativeGap(cost, *result.bound);
    plan.status = toPlanStatus(result.status);
    plan.cost.bound = result.bound;
    plan.cost.gap = result.gap;
    fillStatistics(plan, run.stats);
    result.best = std::move(plan);
  } else {
    result.status = run.outcome == EngineOutcome::Complete ? SolveStatus::Infeasible
                                                           : SolveStatus::LimitReached;
    if (result.status == SolveStatus::LimitReached) result.bound = rootBound;
  }
  return result;
}

}  // namespace redplan::search
