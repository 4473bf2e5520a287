// SPDX-License-Identifier: BSD-3-Clause
// `redplan solve MISSION [mission options] [--config FILE] [every option of the table]`:
// plans a mission. Options come from the one option table (search/planner_options.hpp): each row
// is a `--<dotted.name>` flag (plus its short alias: --time-limit, --strategy, --threads, --seed,
// --psi-mobile, --psi-immobile, --energy-max, --allow-partial, --out, --json, ...), applied after
// the config file (TOML or upstream TemPl XML), so the command line wins. `--weights a,b,e` sets
// the three cost weights at once.
// Progress (one line per improving plan) goes to stderr, the summary to stdout, the plan file
// (with its top-level status) is written atomically after each improvement and at the end.
// Exit codes: 0 plan found, 1 proved infeasible, 2 bad input, 3 limit reached without a plan,
// 130 / 143 stopped by SIGINT / SIGTERM (summary and plan file as of then; a second signal ends
// the process at once). The plan file's directory is checked before the mission is even loaded.
// Exit codes: 0 plan found (optimal or feasible), 1 proved infeasible, 2 bad input, 3 limit reached
// without a plan, 8 optimal only under the named restrictions, 9 infeasible only under them.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <csignal>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>

#include "app/command_registry.hpp"
#include "app/explanation_output.hpp"
#include "app/mission_options.hpp"
#include "app/output_file.hpp"
#include "search/interrupt.hpp"
#include "app/plan_viewer.hpp"
#include "common/version.hpp"
#include "cp/mission/mission_reader.hpp"
#include "cp/plan/mission_time.hpp"
#include "cp/plan/plan_json.hpp"
#include "search/solve.hpp"

namespace redplan::app {
namespace {

using nlohmann::json;

struct SolveArgs {
  MissionCliOptions mission;
  std::string config;
  std::string weights;
  bool printOptions = false;
  std::map<std::string, std::string> values;  // option name -> text given on the command line
  std::map<std::string, bool> flags;          // Bool options given on the command line
  std::map<std::string, CLI::Option*> given;  // to ask CLI11 whether a flag was used
  std::string view;                           // --view: HTML plan viewer written beside the plan
};

/// Names the shared mission options already use; the table's aliases must not collide.
const std::set<std::string> kMissionOptionNames = {"om", "om-path", "distance-metric", "min-activity"};

void addTableOptions(CLI::App& cmd, SolveArgs& args) {
  for (const auto& spec : search::optionTable()) {
    std::string names = "--" + spec.name;
    if (!spec.alias.empty() && spec.alias != spec.name && !kMissionOptionNames.count(spec.alias))
      names += ",--" + spec.alias;
    CLI::Option* opt = nullptr;
    if (spec.kind == search::OptionKind::Bool) {
      opt = cmd.add_flag(names, args.flags[spec.name], spec.help);
    } else {
      std::string help = spec.help;
      if (spec.kind == search::OptionKind::Choice)
        help += " (" + fmt::format("{}", fmt::join(spec.choices, "|")) + ")";
      opt = cmd.add_option(names, args.values[spec.name], help);
      opt->default_str(spec.get(search::PlannerOptions{}));
    }
    args.given[spec.name] = opt;
  }
}

/// Defaults <- config file <- command line; then range checks. False on bad input.
bool buildOptions(const SolveArgs& args, search::PlannerOptions& o, Diagnostics& diags) {
  if (!args.config.empty()) search::loadConfigFile(args.config, o, diags);
  for (const auto& spec : search::optionTable()) {
    const CLI::Option* opt = args.given.at(spec.name);
    if (opt->count() == 0) continue;
    SourcePos pos{"--" + spec.name, 0, 0};
    if (spec.kind == search::OptionKind::Bool)
      search::applyOption(o, spec.name, args.flags.at(spec.name) ? "true" : "false", pos, diags);
    else
      search::applyOption(o, spec.name, args.values.at(spec.name), pos, diags);
  }
  if (!args.weights.empty()) {
    std::vector<std::string> parts;
    std::string cur;
    for (char c : args.weights + ",") {
      if (c == ',') {
        parts.push_back(cur);
        cur.clear();
      } else {
        cur += c;
      }
    }
    if (parts.size() != 3) {
      diags.error({"--weights", 0, 0}, fmt::format("expected alpha,beta,epsilon, got '{}'", args.weights));
    } else {
      const char* names[] = {"model.alpha", "model.beta", "model.epsilon"};
      for (int i = 0; i < 3; ++i) search::applyOption(o, names[i], parts[static_cast<std::size_t>(i)], {"--weights", 0, 0}, diags);
    }
  }
  // The shared mission options feed the semantics so that solver and verifier agree.
  if (args.mission.minActivity > 0) o.model.semantics.minActivitySeconds = args.mission.minActivity;
  if (args.mission.metric != "auto") {
    if (auto m = cp::parseDistanceMetric(args.mission.metric)) o.model.semantics.distance = *m;
  }
  search::checkOptions(o, diags, args.config);
  return !diags.hasErrors();
}

std::string gapText(double gap) { return fmt::format("{:.2f}%", 100.0 * gap); }

/// Progress lines and the plan file after each improvement.
class CliObserver : public search::SolutionObserver {
 public:
  CliObserver(const search::PlannerOptions& o) : options_(o) {}
  void onPlan(const cp::Plan& plan, const search::Progress& p) override {
    ++count_;
    trace_.push_back({p.stats.elapsedSeconds, p.cost, p.bound});
    if (options_.output.progress)
      std::cerr << fmt::format("[{:8.2f}s] plan {}: cost {:.6f} bound {:.6f} gap {} nodes {} fails {} restarts {}\n",
                               p.stats.elapsedSeconds, count_, p.cost, p.bound, gapText(p.gap), p.stats.nodes,
                               p.stats.fails, p.stats.restarts);
    if (!options_.output.planFile.empty() && !writeFailed_) {
      Diagnostics d;
      // Checked before the search, so this is rare (disk full, directory removed): say it once.
      if (!cp::writePlanFile(options_.output.planFile, plan, d)) {
        std::cerr << d.format();
        writeFailed_ = true;
      }
    }
  }
  /// [seconds, cost, bound] of each improving plan, in order (the anytime trace of --json).
  [[nodiscard]] const std::vector<std::array<double, 3>>& trace() const { return trace_; }

 private:
  const search::PlannerOptions& options_;
  int count_ = 0;
  bool writeFailed_ = false;
  std::vector<std::array<double, 3>> trace_;
};

/// The signal that interrupted the search (0: none). The first SIGINT / SIGTERM asks the search
/// to stop (search::requestInterrupt, async-signal-safe); a second one ends the process at once.
volatile std::sig_atomic_t gSignal = 0;

extern "C" void onStopSignal(int sig) {
  if (gSignal != 0) ::_exit(128 + sig);
  gSignal = sig;
  search::requestInterrupt();
}

/// Installs the handlers for the duration of a solve.
class StopSignals {
 public:
  StopSignals() {
    gSignal = 0;
    search::clearInterrupt();
    struct sigaction sa {};
    sa.sa_handler = onStopSignal;
    sigemptyset(&sa.sa_mask);
    ::sigaction(SIGINT, &sa, &oldInt_);
    ::sigaction(SIGTERM, &sa, &oldTerm_);
  }
  ~StopSignals() {
    ::sigaction(SIGINT, &oldInt_, nullptr);
    ::sigaction(SIGTERM, &oldTerm_, nullptr);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  struct sigaction oldInt_ {};
  struct sigaction oldTerm_ {};
};

const char* signalName(int sig) { return sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : "a signal"; }

void printSummary(const search::SolveResult& r, const search::PlannerOptions& o, std::ostream& out) {
  out << fmt::format("status: {}\n", search::toString(r.status));
  if (gSignal != 0)
    out << fmt::format("interrupted: {} stopped the search; status, plan and bound are as of then\n",
                       signalName(gSignal));
  // What the status and bound cover: the caps always, and every restriction the search worked under.
  out << fmt::format("caps: psi_mobile {}, psi_immobile {} (optimal means optimal within these)\n", o.model.psiMobile,
                     o.model.psiImmobile);
  if (r.restrictions.empty()) {
    out << "restrictions: none (the status holds for the mission)\n";
  } else {
    out << "restrictions (status and bound hold only among the plans these leave):\n";
    for (const auto& x : r.restrictions) out << fmt::format("  {}: {}\n", x.id, x.text);
  }
  if (r.best) {
    const auto& c = r.best->cost;
    out << fmt::format("cost: {:.6f} (SAT {:.4f}, SAF {:.6f}, E {:.3f} kWh, E_max {:.3f} kWh)\n", c.cost, c.sat,
                       c.saf, c.energyKwh, c.eMaxKwh);
  }
  if (r.bound)
    out << fmt::format("bound: {:.6f}{}\n", *r.bound, r.restrictions.empty() ? "" : " (under the restrictions)");
  if (r.gap) out << fmt::format("gap: {}{}\n", gapText(*r.gap), r.restrictions.empty() ? "" : " (under the restrictions)");
  const auto& e = r.stats.engine;
  out << fmt::format("search: {} strategy, seed {}, {} thread(s); nodes {} fails {} restarts {} solutions {}\n",
                     search::toString(o.search.strategy), o.seed, o.search.threads, e.nodes, e.fails, e.restarts,
                     e.solutions);
  out << fmt::format("time: model {:.2f}s, first plan {}, best plan {}, total {:.2f}s\n", r.stats.modelSeconds,
                     e.timeToFirstSeconds < 0 ? std::string("-") : fmt::format("{:.2f}s", e.timeToFirstSeconds),
                     e.timeToBestSeconds < 0 ? std::string("-") : fmt::format("{:.2f}s", e.timeToBestSeconds),
                     e.elapsedSeconds);
  out << fmt::format("E_max: {:.3f} kWh ({})\n", r.stats.eMaxKwh, r.stats.eMaxRule);
  if (r.stats.warmStartLevel >= 0)  // search/warm_start.hpp
    out << "warm start: "
        << (r.stats.warmStartKept ? "the hint itself (the search found nothing better)"
            : r.stats.warmStartLevel == 0 ? "no plan near the hint"
            : r.stats.warmStartLevel == 1 ? "first incumbent with the hint's assignments and positions"
                                          : "first incumbent with the hint's assignments")
        << "\n";
  if (r.stats.orders != 1 || r.stats.ordersMerged > 0)
    out << fmt::format("timepoint orders: {} searched{}\n", r.stats.orders,
                       r.stats.ordersMerged > 0 ? fmt::format(", {} more equivalent to these (model.merge-orders)", r.stats.ordersMerged)
                                                : std::string());
  if (r.stats.relaxation != "not-tried")  // search/relaxation_proof.hpp
    out << fmt::format("proof by relaxation: {}{} ({} nodes, {:.2f}s)\n", r.stats.relaxation,
                       r.stats.relaxationDetail.empty() ? "" : ": " + r.stats.relaxationDetail, r.stats.relaxationNodes,
                       r.stats.relaxationSeconds);
  if (const auto& f = r.stats.flow; f.checks + f.lpChecks + f.suggestions > 0)
    out << fmt::format("flow: {} exact and {} LP checks failed {} nodes, {} brancher solves, {:.2f}s; "
                       "nogoods learnt {} used {}\n",
                       f.checks, f.lpChecks, f.failures, f.suggestions, f.seconds, f.nogoodsLearnt, f.nogoodsUsed);
  if (!r.best) return;
  const auto& p = *r.best;
  out << "SAT: share of requirements met; SAF: lowest probability that a requirement's agents keep working "
         "until its end; E: energy of the agents taking part; E_max: the reference energy E is divided by "
         "(docs/semantics.md, section 4)\n";
  auto byTime = p.times;
  std::stable_sort(byTime.begin(), byTime.end(), [](const auto& a, const auto& b) { return a.time < b.time; });
  out << "timepoints:";
  for (const auto& t : byTime) out << fmt::format(" {}={:.0f}s ({})", t.name, t.time, cp::missionTime(t.time));
  out << "\nrequirements:\n";
  for (const auto& q : p.requirements)
    out << fmt::format("  r{} {} [{}, {}]{}: {} (R = {:.4f})\n", q.id, q.location, q.from, q.to,
                       q.satisfied ? "" : " UNSATISFIED", fmt::join(q.agents, ", "), q.reliability);
  out << "routes:\n";
  for (const auto& a : p.agents) {
    out << "  " << a.agent << ":";
    for (std::size_t i = 0; i < a.stays.size(); ++i)
      out << (i == 0 ? " " : " -> ") << a.stays[i].location << " "
          << cp::intervalAndMissionTime(a.stays[i].arrival, a.stays[i].departure);
    out << "\n";
  }
  if (!p.legs.empty()) {
    out << "legs:\n";
    for (const auto& l : p.legs)
      out << fmt::format("  {} -> {} {} carriers {}{}\n", l.from, l.to,
                         cp::intervalAndMissionTime(l.departure, l.arrival), fmt::join(l.carriers, ","),
                         l.carried.empty() ? std::string() : fmt::format(" carrying {}", fmt::join(l.carried, ",")));
  }
}

json summaryJson(const search::SolveResult& r, const search::PlannerOptions& o,
                 const std::vector<std::array<double, 3>>& trace) {
  json j;
  j["status"] = search::toString(r.status);
  j["interrupted"] = gSignal != 0 ? json(signalName(gSignal)) : json(nullptr);
  json restrictions = json::array();
  for (const auto& x : r.restrictions) restrictions.push_back({{"id", x.id}, {"text", x.text}});
  j["restrictions"] = restrictions;
  j["caps"] = {{"psi_mobile", o.model.psiMobile}, {"psi_immobile", o.model.psiImmobile}};
  // A bound under restrictions bounds only the restricted plans, not the mission's optimum.
  j["bound_under_restriction"] = !r.restrictions.empty();
  j["bound"] = r.bound ? json(*r.bound) : json(nullptr);
  j["gap"] = r.gap ? json(*r.gap) : json(nullptr);
  const auto& e = r.stats.engine;
  j["search"] = {{"strategy", search::toString(o.search.strategy)}, {"seed", o.seed}, {"threads", o.search.threads},
                 {"nodes", e.nodes}, {"fails", e.fails}, {"restarts", e.restarts}, {"solutions", e.solutions},
                 {"time_to_first", e.timeToFirstSeconds < 0 ? json(nullptr) : json(e.timeToFirstSeconds)},
                 {"time_to_best", e.timeToBestSeconds < 0 ? json(nullptr) : json(e.timeToBestSeconds)},
                 {"elapsed", e.elapsedSeconds}, {"model_seconds", r.stats.modelSeconds}};
  j["e_max"] = {{"kwh", r.stats.eMaxKwh}, {"rule", r.stats.eMaxRule}};
  j["orders"] = {{"searched", r.stats.orders}, {"merged", r.stats.ordersMerged}};
  j["relaxation"] = {{"outcome", r.stats.relaxation}, {"detail", r.stats.relaxationDetail},
                     {"nodes", r.stats.relaxationNodes}, {"seconds", r.stats.relaxationSeconds}};
  if (r.stats.warmStartLevel >= 0) j["warm_start"] = {{"level", r.stats.warmStartLevel}, {"hint_kept", r.stats.warmStartKept}};
  const auto& f = r.stats.flow;
  j["flow"] = {{"checks", f.checks},           {"lp_checks", f.lpChecks},
               {"failures", f.failures},       {"suggestions", f.suggestions},
               {"seconds", f.seconds},         {"nogoods_learnt", f.nogoodsLearnt},
               {"nogoods_used", f.nogoodsUsed}};
  j["plan"] = r.best ? json::parse(cp::planToJson(*r.best)) : json(nullptr);
  j["trace"] = trace;  // read by `redplan bench` (docs/benchmarking.md)
  return j;
}

/// The plan file of a run without a plan: status, options and bound only.
cp::Plan emptyPlan(const search::SolveResult& r, const search::PlannerOptions& o, const std::string& missionFile) {
  cp::Plan p;
  p.generator = std::string("redplan ") + versionString();
  p.missionFile = missionFile;
  p.options = o.model.semantics;
  p.status = search::toPlanStatus(r.status);
  p.restrictions = r.restrictions;
  p.caps = cp::RedundancyCaps{o.model.psiMobile, o.model.psiImmobile};
  p.cost.bound = r.bound;
  p.statistics.nodes = r.stats.engine.nodes;
  p.statistics.fails = r.stats.engine.fails;
  p.statistics.restarts = r.stats.engine.restarts;
  p.statistics.timeSeconds = r.stats.engine.elapsedSeconds;
  return p;
}

ExitCode runSolve(const SolveArgs& args) {
  search::PlannerOptions o;
  Diagnostics diags;
  if (!buildOptions(args, o, diags)) {
    std::cerr << diags.format();
    return ExitCode::BadInput;
  }
  std::cerr << diags.format();  // warnings (e.g. TemPl keys without meaning)
  {
    // Before anything long: a run that cannot write its plan file must not search first.
    Diagnostics out;
    if (!checkOutputFile(o.output.planFile, out)) {
      std::cerr << out.format();
      return ExitCode::BadInput;
    }
  }
  if (args.printOptions) {  // print and stop: the output is meant to become a --config file
    std::cout << search::printOptions(o) << "\n";
    return ExitCode::Ok;
  }

  if (!args.view.empty() && !checkOutputPath(args.view, "--view", diags)) {
    std::cerr << diags.format();
    return ExitCode::BadInput;
  }
  Diagnostics loadDiags;
  auto load = toLoadOptions(args.mission, loadDiags);
  if (!load) {
    std::cerr << loadDiags.format();
    return ExitCode::BadInput;
  }
  if (args.mission.metric == "auto") load->mission.metric = o.model.semantics.distance;
  auto loaded = cp::loadMission(args.mission.mission, *load);
  std::cerr << loaded.diagnostics.format();
  if (!loaded.mission) return ExitCode::BadInput;
  if (o.search.threads > 1)
    std::cerr << "note: parallel search (--threads > 1) is not reproducible from the seed\n";

  CliObserver observer(o);
  StopSignals signals;
  auto result = search::solve(loaded.mission, o, &observer);
  std::cerr << result.diagnostics.format();  // model errors, and why a model was not attempted
  if (result.status == search::SolveStatus::ModelError) return ExitCode::BadInput;
  if (o.output.progress)
    std::cerr << fmt::format("E_max = {:.3f} kWh ({})\n", result.stats.eMaxKwh, result.stats.eMaxRule);
  if (!o.output.planFile.empty()) {
    Diagnostics d;
    const cp::Plan plan = result.best ? *result.best : emptyPlan(result, o, args.mission.mission);
    if (!cp::writePlanFile(o.output.planFile, plan, d)) std::cerr << d.format();
  }
  if (!args.view.empty()) {  // the viewer of the final plan (the empty one without a plan)
    Diagnostics d;
    const cp::Plan plan = result.best ? *result.best : emptyPlan(result, o, args.mission.mission);
    if (writePlanViewer(args.view, *loaded.mission, plan, plan.options, o.output.planFile, d))
      std::cerr << "plan viewer: " << args.view << "\n";
    else
      std::cerr << d.format();
  }
  std::optional<search::Explanation> why;
  if ((result.status == search::SolveStatus::Infeasible ||
       result.status == search::SolveStatus::InfeasibleUnderRestriction) && gSignal == 0)
    why = search::explainInfeasible(*loaded.mission, o, {}, [&](const std::string& line) {
      if (o.output.progress) std::cerr << line << "\n";
    });
  if (o.output.json) {
    auto j = summaryJson(result, o, observer.trace());
    if (why) j["explanation"] = explanationJson(why->items);
    std::cout << j.dump(2) << "\n";
  } else {
    printSummary(result, o, std::cout);
    if (why) printExplanation(*why, std::cout);
  }
  if (gSignal != 0) return gSignal == SIGTERM ? ExitCode::Terminated : ExitCode::Interrupted;
  switch (result.status) {
    case search::SolveStatus::Optimal:
    case search::SolveStatus::Feasible: return ExitCode::Ok;
    case search::SolveStatus::Infeasible: return ExitCode::NegativeResult;
    case search::SolveStatus::LimitReached: return ExitCode::LimitNoPlan;
    case search::SolveStatus::ModelError: return ExitCode::BadInput;
    case search::SolveStatus::OptimalUnderRestriction: return ExitCode::RestrictedOptimal;
    case search::SolveStatus::InfeasibleUnderRestriction: return ExitCode::RestrictedInfeasible;
  }
  return ExitCode::InternalError;
}

const CommandRegistration kRegistration(30, [](CLI::App& root, ExitCode& code) {
  auto args = std::make_shared<SolveArgs>();
  auto* cmd = root.add_subcommand("solve", "plan a mission: best plan, proved bound and gap (exit 0 plan, 1 infeasible, "
                                           "2 bad input, 3 limit without plan, 8 optimal and 9 infeasible only under "
                                           "the restrictions the summary names, 130/143 stopped by Ctrl-C/SIGTERM with "
                                           "the plan so far)");
  addMissionOptions(*cmd, args->mission);
  cmd->add_option("--config", args->config, "options file: TOML (see --print-options) or an upstream TemPl configuration XML");
  cmd->add_option("--weights", args->weights, "cost weights alpha,beta,epsilon (default 1,-100,-10)");
  cmd->add_option("--view", args->view, "also write the HTML plan viewer of the final plan to this file (see redplan view)");
  cmd->add_flag("--print-options", args->printOptions, "print the effective options (TOML, usable as --config FILE) on stdout and exit");
  addTableOptions(*cmd, *args);
  cmd->callback([args, &code] { code = runSolve(*args); });
});

}  // namespace
}  // namespace redplan::app
