// SPDX-License-Identifier: BSD-3-Clause
// `redplan simulate MISSION PLAN.json --runs N --seed S [--semantics formula|physical] [--json]
// [--threads T] [--replan [--replan-time-limit S] [--max-replans K] [--replan-cold]]`: Monte-Carlo execution of
// a plan against the organisation model's failure models (sim/, docs/simulation.md). The plan
// must pass the verifier first. Exit 0 done, 2 bad input or invalid plan.
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <iostream>
#include <memory>

#include "app/command_registry.hpp"
#include "app/verify_command.hpp"
#include "cp/plan/verifier.hpp"
#include "sim/monte_carlo.hpp"

namespace redplan::app {
namespace {

struct SimulateArgs {
  cp::MissionSource source;
  std::string planFile;
  std::size_t runs = 1000;
  std::uint64_t seed = 1;
  std::string semantics = "physical";
  bool json = false;
  unsigned threads = 1;
  bool replan = false;
  double replanTimeLimit = 10.0;
  bool replanCold = false;
  int maxReplans = 4;
};

std::string percent(std::size_t n, std::size_t of) { return of ? fmt::format("{:.1f} %", 100.0 * n / of) : "-"; }

void printText(const sim::SimulationReport& r) {
  std::cout << fmt::format("simulate: {} runs, seed {}, {} semantics, {} thread{}: {:.3f} s ({:.0f} runs/s)\n", r.runs,
                           r.seed, sim::toString(r.semantics), r.threads, r.threads == 1 ? "" : "s", r.seconds,
                           r.runsPerSecond);
  std::size_t width = 11;
  for (const auto& q : r.requirements) width = std::max(width, q.label.size());
  std::cout << fmt::format("{:<{}}  {:>9} {:>9}  {:>9} {:>9}  {:>19}{}\n", "requirement", width, "ts [s]", "te [s]",
                           "predicted", "observed", "95 % interval", r.replan ? "   replanned" : "");
  for (const auto& q : r.requirements) {
    std::cout << fmt::format("{:<{}}  {:>9.0f} {:>9.0f}  {:>9.4f} {:>9.4f}  [{:.4f}, {:.4f}]", q.label, width, q.ts,
                             q.te, q.predicted, q.observed, q.ciLow, q.ciHigh);
    if (r.replan) std::cout << fmt::format("   {:>9.4f}", double(q.heldReplanned) / double(std::max<std::size_t>(1, r.runs)));
    std::cout << "\n";
  }
  std::cout << fmt::format("mission success: {:.4f} [{:.4f}, {:.4f}] ({} of {}); predicted: product {:.4f}, SAF {:.4f}\n",
                           r.missionRate, r.missionCiLow, r.missionCiHigh, r.missionSuccess, r.runs, r.predictedMission,
                           r.predictedSaf);
  const auto& f = r.firstFailure;
  std::cout << fmt::format("first breaking failure: {} runs ({})", f.runs, percent(f.runs, r.runs));
  if (f.runs > 0)
    std::cout << fmt::format("; time [s] at 10/25/50/75/90 %: {:.0f} / {:.0f} / {:.0f} / {:.0f} / {:.0f}", f.quantiles[0],
                             f.quantiles[1], f.quantiles[2], f.quantiles[3], f.quantiles[4]);
  std::cout << "\n";
  if (f.runs > 0) {
    std::cout << "  time histogram:";
    for (const auto& [t, n] : f.histogram) std::cout << fmt::format(" {:.0f}s:{}", t, n);
    std::cout << "\n  causes:";
    for (const auto& [c, n] : f.causes) std::cout << fmt::format(" {} {} ({});", c, n, percent(n, f.runs));
    std::cout << "\n";
  }
  if (r.replan) {
    const auto& p = *r.replan;
    std::cout << fmt::format("with re-planning: mission success {:.4f} ({} of {}) against {:.4f} unrepaired\n",
                             double(p.missionSuccess) / double(std::max<std::size_t>(1, r.runs)), p.missionSuccess,
                             r.runs, r.missionRate);
    std::cout << fmt::format("  {} re-plannings in {} runs: {} with a plan, {} verified, {} remainders invalid, {} "
                             "stopped by the limit, {} warm-started; {:.3f} s mean, {:.3f} s max; first plan after "
                             "{:.3f} s, cost {:.4f} (means over those with a plan)\n",
                             p.replans, p.runsWithReplan, p.solved, p.verified, p.invalidRemainders, p.limitReached,
                             p.warmStarted, p.meanSeconds, p.maxSeconds, p.meanFirstPlanSeconds, p.meanCost);
  }
}

nlohmann::json toJson(const sim::SimulationReport& r) {
  nlohmann::json j;
  j["runs"] = r.runs;
  j["seed"] = r.seed;
  j["semantics"] = sim::toString(r.semantics);
  j["threads"] = r.threads;
  j["mission_success"] = r.missionRate;
  j["mission_success_ci"] = {r.missionCiLow, r.missionCiHigh};
  j["predicted_mission"] = r.predictedMission;
  j["predicted_saf"] = r.predictedSaf;
  j["seconds"] = r.seconds;
  j["runs_per_second"] = r.runsPerSecond;
  auto& reqs = j["requirements"] = nlohmann::json::array();
  for (const auto& q : r.requirements) {
    nlohmann::json e{{"id", q.id},         {"label", q.label},     {"ts", q.ts},         {"te", q.te},
                     {"predicted", q.predicted}, {"observed", q.observed}, {"held", q.held},
                     {"ci_low", q.ciLow},   {"ci_high", q.ciHigh}, {"ci99_low", q.ci99Low}, {"ci99_high", q.ci99High}};
    if (r.replan) e["observed_replanned"] = double(q.heldReplanned) / double(std::max<std::size_t>(1, r.runs));
    reqs.push_back(e);
  }
  const auto& f = r.firstFailure;
  auto& ff = j["first_failure"];
  ff["runs"] = f.runs;
  ff["quantiles"] = f.quantiles;
  ff["histogram"] = nlohmann::json::array();
  for (const auto& [t, n] : f.histogram) ff["histogram"].push_back({{"from", t}, {"runs", n}});
  ff["causes"] = nlohmann::json::array();
  for (const auto& [c, n] : f.causes) ff["causes"].push_back({{"cause", c}, {"runs", n}});
  if (r.replan) {
    const auto& p = *r.replan;
    j["recovered_success"] = double(p.missionSuccess) / double(std::max<std::size_t>(1, r.runs));
    j["replan"] = {{"runs_with_replan", p.runsWithReplan}, {"replans", p.replans},       {"solved", p.solved},
                   {"verified", p.verified},             {"invalid_remainders", p.invalidRemainders},
                   {"limit_reached", p.limitReached},    {"mean_seconds", p.meanSeconds}, {"max_seconds", p.maxSeconds},
                   {"warm_started", p.warmStarted},      {"mean_first_plan_seconds", p.meanFirstPlanSeconds},
                   {"mean_cost", p.meanCost}};
  }
  return j;
}

ExitCode runSimulate(const SimulateArgs& args) {
  const auto semantics = sim::parseSemantics(args.semantics);
  if (!semantics) {
    std::cerr << "redplan simulate: error: --semantics: expected formula or physical, got '" << args.semantics << "'\n";
    return ExitCode::BadInput;
  }
  if (args.replan && *semantics != sim::Semantics::Physical) {
    std::cerr << "redplan simulate: error: --replan needs --semantics physical (the formula semantics draws every "
                 "requirement afresh and has no state to re-plan from)\n";
    return ExitCode::BadInput;
  }
  const auto loaded = loadPlanAndMission("simulate", args.source, args.planFile, cp::SemanticOverrides{}, false);
  if (!loaded) return ExitCode::BadInput;
  if (cp::carriesNoPlan(loaded->plan.status)) {
    std::cerr << fmt::format("{}: error: the plan has status {} and assigns nothing: nothing to simulate\n",
                             args.planFile, cp::toString(loaded->plan.status));
    return ExitCode::BadInput;
  }
  const auto report = cp::verifyPlan(*loaded->mission, loaded->plan, loaded->options);
  if (!report.valid()) {
    std::cerr << fmt::format("{}: error: not a valid plan of {} ({} violation{}; `redplan verify` lists them)\n",
                             args.planFile, args.source.missionFile, report.violations.size(),
                             report.violations.size() == 1 ? "" : "s");
    return ExitCode::BadInput;
  }
  sim::SimulationOptions options;
  options.runs = args.runs;
  options.seed = args.seed;
  options.semantics = *semantics;
  options.threads = args.threads;
  if (args.replan) {
    sim::ReplanOptions ro;
    ro.planner = sim::defaultReplanPlannerOptions(args.replanTimeLimit);
    ro.planner.seed = args.seed;
    ro.maxReplans = args.maxReplans;
    ro.warmStart = !args.replanCold;
    options.replan = ro;
  }
  const auto result = sim::simulate(loaded->mission, loaded->plan, options, [](std::size_t done, std::size_t total) {
    std::cerr << fmt::format("simulate: {} / {} runs\n", done, total);
  });
  if (args.json) {
    std::cout << toJson(result).dump(2) << "\n";
  } else {
    printText(result);
  }
  return ExitCode::Ok;
}

const CommandRegistration kRegistration{45, [](CLI::App& root, ExitCode& exitCode) {
  auto args = std::make_shared<SimulateArgs>();
  auto* cmd = root.add_subcommand("simulate", "Monte-Carlo execution of a plan against the failure models: predicted "
                                              "against observed reliability, mission success, first failures; "
                                              "--replan re-solves after a failure");
  addMissionSourceOptions(*cmd, args->source);
  cmd->add_option("PLAN", args->planFile, "plan JSON file")->required();
  cmd->add_option("--runs", args->runs, "number of simulated runs (default 1000)")->check(CLI::Range(1, 10000000));
  cmd->add_option("--seed", args->seed, "master seed (default 1); run i draws from a stream of (seed, i)");
  cmd->add_option("--semantics", args->semantics,
                  "formula: the structure the reliability formula describes, requirement by requirement; physical "
                  "(default): components age from the mission start and stay lost");
  cmd->add_option("--threads", args->threads, "worker threads (default 1); results do not depend on it")
      ->check(CLI::Range(1, 256));
  cmd->add_flag("--json", args->json, "print the report as JSON");
  cmd->add_flag("--replan", args->replan, "re-plan at the first failure that breaks a requirement (physical semantics)");
  cmd->add_option("--replan-time-limit", args->replanTimeLimit, "time limit of each re-planning solve [s] (default 10)")
      ->check(CLI::Range(0.01, 86400.0));
  cmd->add_option("--max-replans", args->maxReplans, "re-plannings per run at most (default 4)")->check(CLI::Range(1, 100));
  cmd->add_flag("--replan-cold", args->replanCold,
                "re-plan without the warm start from the rest of the plan in force (for comparisons)");
  cmd->callback([args, &exitCode] { exitCode = runSimulate(*args); });
}};

}  // namespace
}  // namespace redplan::app
