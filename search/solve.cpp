// SPDX-License-Identifier: BSD-3-Clause
// search::solve: instance -> root space with branching -> engine -> plans with status and bound.
#include "search/solve.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "cp/model/mission_model.hpp"
#include "cp/model/model_size.hpp"
#include "cp/plan/tidy.hpp"
#include "cp/model/restrictions.hpp"
#include "search/relaxation_proof.hpp"
#include "cp/model/timepoint_order.hpp"
#include "cp/model/waypoints.hpp"
#include "cp/plan/verifier.hpp"
#include "search/branching.hpp"
#include "search/constructive.hpp"
#include "search/neighbourhood.hpp"
#include "search/warm_start.hpp"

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
  const auto& shared = root.vars.transportFlow();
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

/// The restrictions are leg restrictions only (what the proof by relaxation can remove).
bool onlyLegRestrictions(const std::vector<cp::SearchRestriction>& rs) {
  return !rs.empty() && std::all_of(rs.begin(), rs.end(), [](const cp::SearchRestriction& r) {
    return r.id == "one-leg-per-gap" || r.id == "legs-per-gap";
  });
}

}  // namespace

std::string_view toString(SolveStatus s) {
  switch (s) {
    case SolveStatus::Optimal: return "optimal";
    case SolveStatus::Feasible: return "feasible";
    case SolveStatus::Infeasible: return "infeasible";
    case SolveStatus::LimitReached: return "unknown";
    case SolveStatus::ModelError: return "model-error";
    case SolveStatus::OptimalUnderRestriction: return "optimal-under-restriction";
    case SolveStatus::InfeasibleUnderRestriction: return "infeasible-under-restriction";
  }
  return "unknown";
}

SolveStatus exhaustedStatus(bool plan, const std::vector<cp::SearchRestriction>& restrictions) {
  switch (cp::exhaustedPlanStatus(plan, !restrictions.empty())) {
    case cp::PlanStatus::Optimal: return SolveStatus::Optimal;
    case cp::PlanStatus::OptimalUnderRestriction: return SolveStatus::OptimalUnderRestriction;
    case cp::PlanStatus::Infeasible: return SolveStatus::Infeasible;
    default: return SolveStatus::InfeasibleUnderRestriction;
  }
}

cp::PlanStatus toPlanStatus(SolveStatus s) {
  switch (s) {
    case SolveStatus::Optimal: return cp::PlanStatus::Optimal;
    case SolveStatus::Feasible: return cp::PlanStatus::Feasible;
    case SolveStatus::Infeasible: return cp::PlanStatus::Infeasible;
    case SolveStatus::OptimalUnderRestriction: return cp::PlanStatus::OptimalUnderRestriction;
    case SolveStatus::InfeasibleUnderRestriction: return cp::PlanStatus::InfeasibleUnderRestriction;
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
                  SolutionObserver* observer, const cp::Plan* warmStart) {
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
  // The warm-start hint (search/warm_start.hpp), and its exact cost when it is a valid plan.
  std::optional<cp::Plan> hintFromFile;
  if (warmStart == nullptr && !options.search.warmStartFile.empty()) {
    hintFromFile = loadWarmStart(options.search.warmStartFile, *mission, result.diagnostics);
    if (!hintFromFile) {
      result.status = SolveStatus::ModelError;
      return result;
    }
    warmStart = &*hintFromFile;
  }
  std::optional<cp::ScoreBreakdown> hintScore;  // the hint's score when it is a valid plan
  if (warmStart != nullptr) {
    result.stats.warmStartLevel = 0;
    const auto report = cp::verifyPlan(*mission, *warmStart, options.model.semantics);
    if (report.valid()) hintScore = report.score;
  }
  result.restrictions = cp::searchRestrictions(instance);
  result.stats.eMaxKwh = instance.eMaxKwh;
  result.stats.eMaxRule = instance.eMaxRule;
  const SourcePos where{mission->sourceFile(), 0, 0};
  if (!options.model.semantics.allowPartial) {
    // A requirement nothing can meet makes the search pointless; say why at once (search/explain.hpp).
    result.reasons = cp::reasonsBeforeSearch(*mission);
    if (!result.reasons.empty()) {
      result.stats.modelSeconds = std::chrono::duration<double>(Clock::now() - t0).count();
      result.restrictions.clear();  // these reasons hold for the mission, not only for the model
      result.status = SolveStatus::Infeasible;
      return result;
    }
  }
  if (instance.requirements.empty()) {
    // Nothing to decide: a plan would be empty and its SAT undefined (0 of 0), so say so.
    result.diagnostics.error(where, "the mission has no requirements: there is nothing to plan");
    result.status = SolveStatus::ModelError;
    return result;
  }
  const auto size = cp::estimateModelSize(instance);
  if (options.model.maxModelSize > 0 && size.total() > options.model.maxModelSize) {
    // Posting such a model alone takes minutes and gigabytes; refuse it as a limit, not an error.
    result.diagnostics.warning(where, fmt::format("not solved: the layered model would need {} (total {} above "
                                                  "model.max-size = {})",
                                                  cp::describe(size, instance), size.total(),
                                                  options.model.maxModelSize));
    result.stats.modelSeconds = std::chrono::duration<double>(Clock::now() - t0).count();
    result.status = SolveStatus::LimitReached;
    return result;
  }

  // Timepoint orders: one search per linear extension of the qualitative network when it allows
  // several (up to model.max-orders), sharing the incumbent; a totally ordered mission runs once.
  const cp::TimepointOrder order = cp::timepointOrderOf(instance);
  // The orders worth a search: those in which the requirements active together can share the
  // agents (cp::occupancyAdmits; the others have no plan).
  const cp::OrderSelection selected = cp::selectOrders(instance, options.model.maxOrders);
  const auto& admitted = selected.orders;
  std::vector<std::shared_ptr<const cp::ModelInstance>> instances;
  // Every order's model is posted before the search (the most promising first), so all of them
  // together must stay within model.max-size; otherwise one order, named as a restriction.
  const bool allFit = options.model.maxModelSize <= 0 ||
                      static_cast<double>(size.total()) * static_cast<double>(admitted.size()) <=
                          static_cast<double>(options.model.maxModelSize);
  if (selected.complete && admitted.empty()) {
    // No order of the timepoints lets the requirements share the agents: no plan exists.
    result.restrictions.clear();
    result.status = SolveStatus::Infeasible;
    result.stats.modelSeconds = std::chrono::duration<double>(Clock::now() - t0).count();
    return result;
  }
  if (selected.complete && allFit) {
    for (const auto& classOrder : admitted) {
      auto copy = std::make_shared<cp::ModelInstance>(instance);
      copy->layerOrder = order.layerOrder(classOrder);
      instances.push_back(std::move(copy));
    }
    result.stats.orders = static_cast<int>(admitted.size());
    result.stats.ordersMerged = static_cast<int>(selected.merged);
    cp::OrderCoverage all;
    all.allExtensions = true;
    all.orders = admitted;
    result.restrictions = cp::searchRestrictions(instance, all);
  } else {
    instances.push_back(built.instance);
  }
  // Waypoint layers (several legs per gap): model.waypoints fixes them per gap; by default
  // (-1) none, except where the lone-carrier lemma bounds the legs a better plan can need, and
  // then the search deepens until the bound is met (docs/design/model.md, "Several legs per gap").
  const bool autoWaypoints = options.model.waypoints < 0;
  bool loneCarrier = std::any_of(result.restrictions.begin(), result.restrictions.end(),
                                                  [](const cp::SearchRestriction& r) { return r.id == "one-leg-per-gap"; });
  for (const auto& inst : instances) loneCarrier = loneCarrier && cp::loneCarrierWaypoints(*inst, 0.0) >= 0;
  // Deepening starts with no waypoint layer: that round is quick, and if a deeper one is stopped by
  // a limit, the exhausted shallower round still proves its restricted answer (below).
  int waypoints = autoWaypoints ? 0 : options.model.waypoints;
  const int maxWaypoints = std::max(0, options.model.maxWaypoints);
  bool legsExact = false;  // the lone-carrier bound was met: no leg restriction remains
  int completeWaypoints = -1;  // waypoints of the last round whose search was exhausted

  struct OrderRun {
    std::unique_ptr<cp::MissionModel> root;
    double rootBound = 0;
  };
  EngineStats total;
  double offset = 0;  // seconds spent in earlier orders and rounds
  double rootBound = 0;
  bool anyRoot = false;
  auto onSolution = [&](const cp::MissionModel& s, const EngineStats& st) {
    if (observer == nullptr) return;
    cp::Plan plan = cp::extractPlan(s);
    Progress p;
    p.cost = s.realCost();
    p.bound = rootBound;
    p.gap = relativeGap(p.cost, rootBound);
    p.stats = st;
    p.stats.nodes += total.nodes;
    p.stats.fails += total.fails;
    p.stats.restarts += total.restarts;
    p.stats.elapsedSeconds += offset;
    plan.cost.bound = p.bound;
    plan.cost.gap = p.gap;
    plan.restrictions = result.restrictions;
    plan.caps = cp::RedundancyCaps{instance.options.psiMobile, instance.options.psiImmobile};
    fillStatistics(plan, p.stats);
    observer->onPlan(plan, p);
  };
  DecisionVars<cp::MissionModel> decisions = missionDecisions;
  std::unique_ptr<cp::MissionModel> best;
  bool complete = true;
  std::optional<double> openBound;  // smallest root bound of an order whose search did not finish
  bool warmTried = false;           // the hint's neighbourhood is searched once, in the first round
  const auto runStart = Clock::now();
  // One round: every order's model with `perGap` waypoint layers, sharing the incumbent `best`.
  std::vector<std::shared_ptr<const cp::ModelInstance>> searched;  // the last round's instances
  auto round = [&](int perGap) {
    complete = true;
    openBound.reset();
    searched.clear();
    std::vector<OrderRun> runs;
    for (const auto& base : instances) {
      const auto inst = cp::withWaypoints(base, perGap);
      searched.push_back(inst);
      OrderRun run;
      run.root = std::make_unique<cp::MissionModel>(inst);
      postMissionBranching(*run.root, options.search, options.seed);
      if (result.stats.variables == 0) {
        Gecode::IntVarArgs ints;
        Gecode::BoolVarArgs bools;
        missionDecisions(*run.root, ints, bools);
        result.stats.variables = ints.size() + bools.size();
      }
      if (run.root->status() == Gecode::SS_FAILED) continue;  // this order has no plan at all
      run.rootBound = run.root->cost().min() / res;
      runs.push_back(std::move(run));
    }
    if (runs.empty()) return;
    // The most promising order first: a good incumbent early prunes the others.
    std::stable_sort(runs.begin(), runs.end(), [](const OrderRun& a, const OrderRun& b) { return a.rootBound < b.rootBound; });
    if (!anyRoot) {
      rootBound = runs.front().rootBound;
      result.stats.rootBound = rootBound;
      anyRoot = true;
    }
    if (warmStart != nullptr && !warmTried) {
      warmTried = true;
      // Once: the hint's neighbourhood in the most promising orders gives the first incumbent.
      for (auto& run : runs) {
        auto w = searchNearHint(*run.root, *warmStart, options.search, options.seed, onSolution);
        total.nodes += w.stats.nodes;
        total.fails += w.stats.fails;
        total.propagations += w.stats.propagations;
        total.solutions += w.stats.solutions;
        total.depth = std::max(total.depth, w.stats.depth);
        if (w.stats.timeToFirstSeconds >= 0 && total.timeToFirstSeconds < 0) total.timeToFirstSeconds = w.stats.timeToFirstSeconds;
        if (w.best) {
          total.timeToBestSeconds = std::chrono::duration<double>(Clock::now() - runStart).count();
          best = std::move(w.best);
          result.stats.warmStartLevel = w.level;
          break;
        }
      }
    }
    for (std::size_t i = 0; i < runs.size(); ++i) {
      auto& run = runs[i];
      SearchOptions so = options.search;
      const double used = std::chrono::duration<double>(Clock::now() - runStart).count();
      // A fair share of what is left; time an order does not use passes to the next ones.
      if (so.timeLimitSeconds > 0) {
        const double left = so.timeLimitSeconds - used;
        if (left <= 0) {
          complete = false;
          openBound = std::min(openBound.value_or(run.rootBound), run.rootBound);
          continue;
        }
        so.timeLimitSeconds = left / static_cast<double>(runs.size() - i);
      }
      if (so.nodeLimit > 0) so.nodeLimit = std::max<std::int64_t>(1, so.nodeLimit - static_cast<std::int64_t>(total.nodes));
      if (so.failLimit > 0) so.failLimit = std::max<std::int64_t>(1, so.failLimit - static_cast<std::int64_t>(total.fails));
      if (best) {
        // Only plans better than the incumbent of the earlier orders and rounds are of interest.
        if (run.root->cost().min() >= best->cost().val()) continue;
        Gecode::rel(*run.root, run.root->cost(), Gecode::IRT_LE, best->cost().val());
        if (run.root->status() == Gecode::SS_FAILED) continue;
      }
      offset = used;
      FirstPlanStart<cp::MissionModel> start;  // search.constructive (search/constructive.hpp)
      if (options.search.constructive && !best) start = [](const cp::MissionModel& root) { return constructiveStart(root); };
      auto r = runEngine<cp::MissionModel>(*run.root, so, options.seed, onSolution, decisions, start,
                                           missionNeighbourhood(options.search));
      const auto flow = flowStats(*run.root);
      result.stats.flow.checks += flow.checks;
      result.stats.flow.lpChecks += flow.lpChecks;
      result.stats.flow.failures += flow.failures;
      result.stats.flow.suggestions += flow.suggestions;
      result.stats.flow.seconds += flow.seconds;
      result.stats.flow.nogoodsLearnt += flow.nogoodsLearnt;
      result.stats.flow.nogoodsUsed += flow.nogoodsUsed;
      if (r.stats.timeToFirstSeconds >= 0 && total.timeToFirstSeconds < 0) total.timeToFirstSeconds = offset + r.stats.timeToFirstSeconds;
      if (r.stats.timeToBestSeconds >= 0) total.timeToBestSeconds = offset + r.stats.timeToBestSeconds;
      total.nodes += r.stats.nodes;
      total.fails += r.stats.fails;
      total.restarts += r.stats.restarts;
      total.nogoods += r.stats.nogoods;
      total.propagations += r.stats.propagations;
      total.solutions += r.stats.solutions;
      total.depth = std::max(total.depth, r.stats.depth);
      total.lnsProofRuns += r.stats.lnsProofRuns;
      if (r.outcome != EngineOutcome::Complete) {
        complete = false;
        openBound = std::min(openBound.value_or(run.rootBound), run.rootBound);
      }
      if (r.best) best = std::move(r.best);
    }
  };
  for (;;) {
    round(waypoints);
    if (complete) completeWaypoints = waypoints;
    if (!loneCarrier || !complete) break;
    // A fixed model.waypoints is searched once; it is exact if it already meets the bound.
    // Deepen: the incumbent bounds every better plan's legs per gap (lemma "lone carrier").
    int need = maxWaypoints + 1;
    if (best) {
      need = 0;
      for (const auto& inst : instances) {
        const int w = cp::loneCarrierWaypoints(*inst, best->realCost());
        need = w < 0 ? maxWaypoints + 1 : std::max(need, w);
      }
    }
    if (best && need <= waypoints) {
      legsExact = true;
      break;
    }
    if (!autoWaypoints || waypoints >= maxWaypoints) break;
    waypoints = best ? std::min(need, maxWaypoints) : std::min(maxWaypoints, 2 * waypoints + 1);
  }
  if (!complete && completeWaypoints >= 0 && completeWaypoints < waypoints) {
    // A deeper round was stopped by a limit, a shallower one was exhausted: no plan with at most
    // completeWaypoints + 1 legs per gap beats the incumbent (which may itself use more), so the
    // answer is exact under that restriction.
    waypoints = completeWaypoints;
    complete = true;
    openBound.reset();
  }
  result.stats.waypoints = waypoints;
  result.stats.transitLegs = instance.transitLegs;
  // The leg restriction as it stands after the rounds; the horizon bound of the model searched.
  {
    auto& rs = result.restrictions;
    auto legs = std::find_if(rs.begin(), rs.end(), [](const cp::SearchRestriction& r) { return r.id == "one-leg-per-gap"; });
    if (legs != rs.end() && legsExact) {
      rs.erase(legs);
    } else if (legs != rs.end() && waypoints > 0) {
      legs->id = "legs-per-gap";
      legs->text = fmt::format("at most {} legs per agent between consecutive timepoints ({} waypoint layers per gap, "
                               "model.waypoints): legs start and end at shared layers, and the agents making the same "
                               "move between two layers are charged rho as one group",
                               waypoints + 1, waypoints);
    }
    // The waypoint models have more layers, so their horizon bound is checked on them.
    const bool horizonNamed = std::any_of(rs.begin(), rs.end(), [](const cp::SearchRestriction& r) { return r.id == "horizon-cap"; });
    if (waypoints > 0 && !horizonNamed)
      for (const auto& inst : searched)
        if (!cp::horizonLemmaHolds(*inst)) {
          rs.push_back(cp::horizonRestriction(*inst));
          break;
        }
  }
  // Proof by relaxation: the search ended under a leg restriction only; if the carry-free
  // relaxation (cp/model/relaxation.hpp) has no plan cheaper than the incumbent (none at all
  // without one), no plan of the mission has, and the answer is exact.
  if (options.search.relaxationProof && complete && onlyLegRestrictions(result.restrictions)) {
    SearchOptions so = options.search;
    const double used = std::chrono::duration<double>(Clock::now() - runStart).count();
    if (so.timeLimitSeconds <= 0 || used < so.timeLimitSeconds) {
      // A budget in proportion to the search it completes (at least 2 s), so that a proof the
      // relaxation cannot give quickly does not turn a fast answer into a run to the limit.
      const double budget = std::max(2.0, used);
      so.timeLimitSeconds = so.timeLimitSeconds > 0 ? std::min(so.timeLimitSeconds - used, budget) : budget;
      if (so.nodeLimit > 0) so.nodeLimit = std::max<std::int64_t>(1, so.nodeLimit - static_cast<std::int64_t>(total.nodes));
      if (so.failLimit > 0) so.failLimit = std::max<std::int64_t>(1, so.failLimit - static_cast<std::int64_t>(total.fails));
      std::optional<int> below;
      if (best) below = best->cost().val();
      const auto proof = proveByRelaxation(instances, below, so, options.seed);
      result.stats.relaxation = std::string(toString(proof.outcome));
      result.stats.relaxationDetail = proof.detail;
      result.stats.relaxationNodes = proof.stats.nodes;
      result.stats.relaxationSeconds = proof.stats.elapsedSeconds;
      if (proof.outcome == RelaxationOutcome::Proved) result.restrictions.clear();
    }
  }
  result.stats.modelSeconds = std::chrono::duration<double>(runStart - t0).count();
  auto keepHint = [&] {
    if (!hintScore || (result.best && result.best->cost.cost <= hintScore->cost + 1e-9)) return;
    // A valid hint the search did not match (it lies outside the model's restrictions, or the
    // budget ran out): return it, claiming nothing about optimality.
    cp::Plan plan = *warmStart;
    plan.options = options.model.semantics;
    const auto& score = *hintScore;  // verified above with these options
    plan.cost.cost = score.cost;
    plan.cost.sat = score.sat;
    plan.cost.saf = score.saf;
    plan.cost.energyKwh = score.energyKwh;
    plan.cost.eMaxKwh = score.eMaxKwh;
    result.status = SolveStatus::Feasible;
    // The bound stays what the search proved (none if no model was searched), capped by the hint.
    if (result.bound) result.bound = std::min(*result.bound, plan.cost.cost);
    else if (anyRoot) result.bound = std::min(openBound.value_or(rootBound), plan.cost.cost);
    result.gap.reset();
    if (result.bound) result.gap = relativeGap(plan.cost.cost, *result.bound);
    plan.status = cp::PlanStatus::Feasible;
    plan.restrictions = result.restrictions;
    plan.caps = cp::RedundancyCaps{instance.options.psiMobile, instance.options.psiImmobile};
    plan.cost.bound = result.bound;
    plan.cost.gap = result.gap;
    fillStatistics(plan, total);
    result.stats.warmStartKept = true;
    result.best = std::move(plan);
  };
  if (!anyRoot && !best) {
    result.status = exhaustedStatus(false, result.restrictions);
    keepHint();
    return result;
  }
  total.elapsedSeconds = std::chrono::duration<double>(Clock::now() - runStart).count();
  result.stats.engine = total;

  if (best) {
    result.status = complete ? exhaustedStatus(true, result.restrictions) : SolveStatus::Feasible;
    // Moves after an agent's last task do not change the cost; drop them (verified, cp/plan/tidy.hpp).
    cp::Plan plan = cp::tidyPlan(*mission, cp::extractPlan(*best), options.model.semantics).plan;
    plan.modelIri = mission->model()->iri;  // so that verify and analyse find the same model
    if (std::error_code ec; !mission->model()->source.empty())
      plan.modelFile = std::filesystem::absolute(mission->model()->source, ec).string();
    // The engine bounds the model's integer cost; the plan's cost is the exact score, equal to it
    // up to 1/costResolution. Report bound and gap against the exact score so that gap 0 means
    // optimal and bound <= cost always holds.
    const double cost = plan.cost.cost;
    result.bound = complete ? cost : std::min(openBound.value_or(rootBound), cost);
    result.gap = relativeGap(cost, *result.bound);
    plan.status = toPlanStatus(result.status);
    plan.restrictions = result.restrictions;
    plan.caps = cp::RedundancyCaps{instance.options.psiMobile, instance.options.psiImmobile};
    plan.cost.bound = result.bound;
    plan.cost.gap = result.gap;
    fillStatistics(plan, total);
    result.best = std::move(plan);
  } else {
    result.status = complete ? exhaustedStatus(false, result.restrictions) : SolveStatus::LimitReached;
    if (result.status == SolveStatus::LimitReached) result.bound = openBound.value_or(rootBound);
  }
  keepHint();
  return result;
}

}  // namespace redplan::search
