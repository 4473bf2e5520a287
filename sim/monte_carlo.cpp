// SPDX-License-Identifier: BSD-3-Clause
// The Monte-Carlo driver (monte_carlo.hpp): runs are independent and deterministic given
// (seed, run index); workers take run indices of a block from a shared counter and write each
// outcome into its slot; aggregation then walks the slots in run order.
#include "sim/monte_carlo.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "orgmodel/reliability.hpp"
#include "sim/lifetime.hpp"
#include "sim/statistics.hpp"

namespace redplan::sim {
namespace {

struct RunOutcome {
  std::vector<std::uint8_t> held;  // without re-planning
  double firstTime = kNever;       // first breaking failure
  std::string cause;
  std::optional<ReplannedRun> replanned;
};

RunOutcome runOnce(const std::shared_ptr<const cp::Mission>& mission, const cp::Plan& plan,
                   const CompiledPlan& compiled, const ComponentTable& table, const SimulationOptions& options,
                   std::size_t run) {
  RandomStream rng(options.seed, run);
  RunOutcome out;
  out.held.resize(compiled.requirements.size());
  std::vector<double> failures;
  if (options.semantics == Semantics::Physical) failures = sampleComponentFailures(table, compiled.horizon, rng);
  for (std::size_t i = 0; i < compiled.requirements.size(); ++i) {
    const auto& r = compiled.requirements[i];
    const Breakdown b = options.semantics == Semantics::Formula ? formulaBreakdown(r, rng)
                                                                : physicalBreakdown(r, table, failures);
    const bool ok = holds(r, b);
    out.held[i] = ok ? 1 : 0;
    if (!ok && b.time < out.firstTime) {
      out.firstTime = std::max(0.0, b.time);
      out.cause = b.cause;
    }
  }
  if (options.replan) out.replanned = replanRun(mission, plan, compiled, table, failures, *options.replan);
  return out;
}

double quantile(std::vector<double> sorted, double q) {
  if (sorted.empty()) return 0.0;
  const double pos = q * double(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const auto hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (pos - double(lo)) * (sorted[hi] - sorted[lo]);
}

}  // namespace

SimulationReport simulate(const std::shared_ptr<const cp::Mission>& mission, const cp::Plan& plan,
                          const SimulationOptions& options, const ProgressCallback& progress) {
  if (options.replan && options.semantics != Semantics::Physical)
    throw std::invalid_argument("re-planning needs the physical semantics (the formula has no state to continue from)");
  const auto table = ComponentTable::build(*mission, orgmodel::ReliabilityOptions{}.defaultModel);
  const auto compiled = compilePlan(*mission, plan, table);

  // Runs go in blocks: the workers fill one block's slots, then the block is folded into the
  // report in run order, so memory stays bounded and the result is independent of the threads.
  constexpr std::size_t kBlock = 1 << 14;
  std::vector<RunOutcome> outcomes;
  std::atomic<std::size_t> done{0};
  std::mutex progressMutex;
  const std::size_t step = std::max<std::size_t>(1, options.runs / 10);
  const unsigned threads = std::max(1u, std::min<unsigned>(options.threads, static_cast<unsigned>(std::min<std::size_t>(
                                                                                 kBlock, std::max<std::size_t>(1, options.runs)))));
  SimulationReport rep;
  rep.runs = options.runs;
  rep.seed = options.seed;
  rep.semantics = options.semantics;
  rep.threads = threads;
  for (const auto& r : compiled.requirements) {
    RequirementStats s;
    s.label = r.label;
    s.id = r.fileIds.front();
    s.ts = r.ts;
    s.te = r.te;
    s.predicted = r.predicted;
    rep.predictedMission *= r.predicted;
    rep.predictedSaf = std::min(rep.predictedSaf, r.predicted);
    rep.requirements.push_back(s);
  }
  std::vector<double> firstTimes;
  std::map<std::string, std::size_t> causes;
  if (options.replan) rep.replan = ReplanStats{};
  double replanSeconds = 0.0;
  double firstSeconds = 0.0, costs = 0.0;  // over the re-plannings with a plan
  std::size_t withPlan = 0;
  auto fold = [&](const RunOutcome& o) {
    bool all = true;
    for (std::size_t i = 0; i < o.held.size(); ++i) {
      rep.requirements[i].held += o.held[i];
      all = all && o.held[i];
    }
    rep.missionSuccess += all ? 1 : 0;
    if (o.firstTime < kNever) {
      firstTimes.push_back(o.firstTime);
      ++causes[o.cause];
    }
    if (o.replanned) {
      auto& st = *rep.replan;
      const auto& rr = *o.replanned;
      st.missionSuccess += rr.success ? 1 : 0;
      for (std::size_t i = 0; i < rr.held.size(); ++i) rep.requirements[i].heldReplanned += rr.held[i];
      st.runsWithReplan += rr.events.empty() ? 0 : 1;
      for (const auto& ev : rr.events) {
        ++st.replans;
        st.invalidRemainders += ev.remainderValid ? 0 : 1;
        st.solved += ev.status == search::SolveStatus::Optimal || ev.status == search::SolveStatus::Feasible ||
                             ev.status == search::SolveStatus::OptimalUnderRestriction
                         ? 1
                         : 0;
        st.verified += ev.planVerified ? 1 : 0;
        st.warmStarted += ev.warmStartLevel > 0 ? 1 : 0;
        if (ev.firstPlanSeconds >= 0) {
          firstSeconds += ev.firstPlanSeconds;
          costs += ev.cost;
          ++withPlan;
        }
        st.limitReached +=
            ev.status == search::SolveStatus::Feasible || ev.status == search::SolveStatus::LimitReached ? 1 : 0;
        replanSeconds += ev.seconds;
        st.maxSeconds = std::max(st.maxSeconds, ev.seconds);
      }
    }
  };
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t first = 0; first < options.runs; first += kBlock) {
    const std::size_t count = std::min(kBlock, options.runs - first);
    outcomes.assign(count, RunOutcome{});
    std::atomic<std::size_t> next{0};
    auto worker = [&] {
      for (std::size_t i = next++; i < count; i = next++) {
        outcomes[i] = runOnce(mission, plan, compiled, table, options, first + i);
        const auto d = ++done;
        if (progress && (d % step == 0 || d == options.runs)) {
          std::lock_guard lock(progressMutex);
          progress(d, options.runs);
        }
      }
    };
    std::vector<std::thread> pool;
    for (unsigned k = 1; k < threads; ++k) pool.emplace_back(worker);
    worker();
    for (auto& th : pool) th.join();
    for (const auto& o : outcomes) fold(o);
  }
  rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  rep.runsPerSecond = rep.seconds > 0.0 ? double(options.runs) / rep.seconds : 0.0;
  if (rep.replan && rep.replan->replans > 0) rep.replan->meanSeconds = replanSeconds / double(rep.replan->replans);
  if (rep.replan && withPlan > 0) {
    rep.replan->meanFirstPlanSeconds = firstSeconds / double(withPlan);
    rep.replan->meanCost = costs / double(withPlan);
  }
  for (auto& s : rep.requirements) {
    s.observed = options.runs ? double(s.held) / double(options.runs) : 0.0;
    std::tie(s.ciLow, s.ciHigh) = wilsonInterval(s.held, options.runs, kZ95);
    std::tie(s.ci99Low, s.ci99High) = wilsonInterval(s.held, options.runs, kZ99);
  }
  rep.missionRate = options.runs ? double(rep.missionSuccess) / double(options.runs) : 0.0;
  std::tie(rep.missionCiLow, rep.missionCiHigh) = wilsonInterval(rep.missionSuccess, options.runs, kZ95);

  auto& ff = rep.firstFailure;
  ff.runs = firstTimes.size();
  std::sort(firstTimes.begin(), firstTimes.end());
  for (double q : {0.1, 0.25, 0.5, 0.75, 0.9}) ff.quantiles.push_back(quantile(firstTimes, q));
  const double horizon = std::max(compiled.horizon, 1.0);
  std::vector<std::size_t> bins(10, 0);
  for (double t : firstTimes) bins[std::min<std::size_t>(9, static_cast<std::size_t>(t / horizon * 10.0))] += 1;
  for (std::size_t b = 0; b < bins.size(); ++b) ff.histogram.emplace_back(horizon * double(b) / 10.0, bins[b]);
  for (const auto& [c, n] : causes) ff.causes.emplace_back(c, n);
  std::stable_sort(ff.causes.begin(), ff.causes.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  return rep;
}

}  // namespace redplan::sim
