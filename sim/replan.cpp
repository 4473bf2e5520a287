// SPDX-License-Identifier: BSD-3-Clause
// The re-planning loop (replan.hpp).
#include "sim/replan.hpp"

#include <chrono>
#include <cmath>
#include <map>

#include "cp/plan/plan_index.hpp"
#include "cp/plan/verifier.hpp"
#include "sim/remaining_mission.hpp"
#include "sim/semantics.hpp"

namespace redplan::sim {

search::PlannerOptions defaultReplanPlannerOptions(double timeLimitSeconds) {
  search::PlannerOptions o;
  o.search.strategy = search::Strategy::Bab;
  o.search.timeLimitSeconds = timeLimitSeconds;
  o.search.threads = 1;
  o.output.progress = false;
  o.output.json = false;
  return o;
}

ReplannedRun replanRun(const std::shared_ptr<const cp::Mission>& original, const cp::Plan& plan,
                       const CompiledPlan& compiled, const ComponentTable& table, const std::vector<double>& failures,
                       const ReplanOptions& options) {
  ReplannedRun run;
  constexpr std::uint8_t kUndecided = 2;
  run.held.assign(compiled.requirements.size(), kUndecided);
  std::map<int, std::size_t> byFileId;  // file id -> index in the original compiled plan
  for (std::size_t i = 0; i < compiled.requirements.size(); ++i)
    for (int f : compiled.requirements[i].fileIds) byFileId[f] = i;

  std::shared_ptr<const cp::Mission> mission = original;
  cp::Plan current = plan;
  double origin = 0.0;
  std::map<std::string, std::string> toOriginal;  // current plan's agent name -> original name
  std::map<std::string, AgentId> originalId;
  for (const auto& a : original->agents()) {
    toOriginal[a.name] = a.name;
    originalId[a.name] = a.id;
  }
  auto idOf = [&](const std::string& originalName) {
    auto it = originalId.find(originalName);
    return it == originalId.end() ? AgentId{} : it->second;
  };

  // Each round plays the plan in force (its times shifted by `origin`) up to its first break,
  // decides what that settles, and re-plans the rest; a round without a break ends the run.
  for (int round = 0;; ++round) {
    const CompiledPlan active = round == 0 ? compiled
                                       : compilePlan(*mission, current, table, *original,
                                                     [&](const std::string& n) {
                                                       auto it = toOriginal.find(n);
                                                       return it == toOriginal.end() ? AgentId{} : idOf(it->second);
                                                     },
                                                     origin);
    std::vector<Breakdown> br;
    std::vector<std::size_t> target;  // index in the original compiled plan
    std::size_t first = active.requirements.size();
    for (std::size_t i = 0; i < active.requirements.size(); ++i) {
      const auto& r = active.requirements[i];
      br.push_back(physicalBreakdown(r, table, failures));
      auto it = byFileId.find(r.fileIds.front());
      target.push_back(it == byFileId.end() ? compiled.requirements.size() : it->second);
      if (!holds(r, br[i]) && (first == active.requirements.size() || br[i].time < br[first].time)) first = i;
    }
    auto decide = [&](std::size_t i, bool ok) {
      if (target[i] < run.held.size() && run.held[target[i]] == kUndecided) run.held[target[i]] = ok ? 1 : 0;
    };
    if (first == active.requirements.size() || round >= options.maxReplans) {
      for (std::size_t i = 0; i < active.requirements.size(); ++i) decide(i, holds(active.requirements[i], br[i]));
      break;
    }
    // The team re-plans at the first whole second after the break: the solver's times are whole
    // seconds (docs/design/model.md "Resolution"), and a remainder whose clock started at a
    // fractional moment would turn the plan's whole-second durations (an exact duration in
    // particular) into fractional ones no integer time meets.
    const double tb = std::ceil(std::max(origin, br[first].time));
    ExecutionState state;
    state.time = tb - origin;
    for (std::size_t i = 0; i < active.requirements.size(); ++i) {
      const auto& r = active.requirements[i];
      if (r.te <= tb) decide(i, holds(r, br[i]));
      if (!holds(r, br[i]) && br[i].time <= tb) {
        state.broken.insert(r.id);
        if (r.ts <= tb) decide(i, false);  // interrupted while in progress: cannot be covered any more
      }
    }
    for (const auto& [name, orig] : toOriginal) {
      const auto a = idOf(orig);
      if (!a.valid()) continue;
      for (std::size_t k = table.offset[a.index()]; k < table.offset[a.index() + 1]; ++k)
        if (failures[k] <= tb) state.damaged.insert(name);
    }

    ReplanEvent ev;
    ev.time = tb;
    const auto start = std::chrono::steady_clock::now();
    const auto rem = remainingMission(*mission, current, state);
    ev.remainderValid = rem.mission != nullptr;
    std::optional<cp::Plan> next;
    if (rem.mission) {
      // The rest of the plan in force names withdrawn agents and no longer verifies, but the
      // assignments and routes of everyone else are a good first descent (warm_start.hpp).
      auto result = search::solve(rem.mission, options.planner, nullptr, options.warmStart ? &rem.rest : nullptr);
      ev.status = result.status;
      ev.warmStartLevel = result.stats.warmStartLevel;
      if (result.stats.engine.timeToFirstSeconds >= 0)
        ev.firstPlanSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() -
                              (result.stats.engine.elapsedSeconds - result.stats.engine.timeToFirstSeconds);
      if (result.best) {
        const auto report = cp::verifyPlan(*rem.mission, *result.best, result.best->options);
        ev.violations = report.violations.size();
        ev.planVerified = report.valid();
        ev.cost = result.best->cost.cost;
        next = std::move(result.best);
      }
    }
    ev.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    run.events.push_back(ev);
    if (!next) break;  // nothing left to try: undecided requirements fail
    std::map<std::string, std::string> nextOriginal;
    for (const auto& [name, old] : rem.agentOrigin) nextOriginal[name] = toOriginal.at(old);
    toOriginal = std::move(nextOriginal);
    mission = rem.mission;
    current = std::move(*next);
    origin = tb;
  }
  run.success = true;
  for (auto& h : run.held) {
    if (h == kUndecided) h = 0;
    run.success = run.success && h == 1;
  }
  return run;
}

}  // namespace redplan::sim
