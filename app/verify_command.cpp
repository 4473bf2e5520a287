// SPDX-License-Identifier: BSD-3-Clause
// `redplan verify MISSION PLAN.json`: re-checks a plan with the independent verifier (cp/plan)
// and prints one line per violation. Exit 0 valid, 1 violations, 2 bad input, 5 the plan file
// records no plan (what `solve --out` writes when it found none): nothing to verify.
#include "app/verify_command.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>

#include "app/command_registry.hpp"
#include "app/mission_options.hpp"
#include "cp/plan/plan_json.hpp"
#include "cp/plan/verifier.hpp"

namespace redplan::app {

void addMissionSourceOptions(CLI::App& cmd, cp::MissionSource& source) {
  addMissionSourceOptions(cmd, source.missionFile, source.om, source.omPath, source.catalogFiles);
}

std::optional<LoadedPlan> loadPlanAndMission(const std::string& command, const cp::MissionSource& source,
                                             const std::string& planFile, const cp::SemanticOverrides& overrides,
                                             bool showWarnings) {
  Diagnostics diags;
  auto plan = cp::readPlanFile(planFile, diags);
  if (!plan) {
    std::cerr << diags.format();
    return std::nullopt;
  }
  std::string error;
  auto options = overrides.apply(plan->options, error);
  if (!options) {
    std::cerr << "redplan " << command << ": error: " << error << "\n";
    return std::nullopt;
  }
  // Without --om, the model the plan was made with (recorded in the plan file) if its file exists.
  cp::MissionSource from = source;
  std::error_code ec;
  if (from.om.empty() && !plan->modelFile.empty() && std::filesystem::is_regular_file(plan->modelFile, ec))
    from.om = plan->modelFile;
  auto mission = cp::loadMissionFor(from, *options);
  for (const auto& d : mission.diagnostics.items()) {
    const bool shown = showWarnings ? d.severity != Severity::Note : d.severity == Severity::Error;
    if (shown) std::cerr << d.format() << "\n";
  }
  if (!mission.mission) return std::nullopt;
  return LoadedPlan{std::move(*plan), std::move(*options), mission.mission};
}

void addSemanticOverrideOptions(CLI::App& cmd, cp::SemanticOverrides& o) {
  cmd.add_flag("--upstream-compatible", o.upstreamCompatible,
               "upstream TemPl readings: legacy distance, 1800 s min-activity, upstream rho, templ-compat, "
               "one leg per timepoint slot");
  cmd.add_option("--min-activity", o.minActivitySeconds, "minimum duration of every requirement [s]");
  cmd.add_option("--rho", o.rho, "reconfiguration formula: paper|upstream");
  // Booleans as in solve: --x, --x=true|false, --x true|false (app/main.cpp joins the last form).
  cmd.add_flag_function("--templ-compat", [&o](std::int64_t n) { o.templCompat = n > 0; },
                        "upstream readings of min/max-card and min/max-distinct");
  cmd.add_flag_function("--allow-partial", [&o](std::int64_t n) { o.allowPartial = n > 0; },
                        "requirements may be left unsatisfied");
  cmd.add_option("--alpha", o.alpha, "weight of E/E_max (default 1)");
  cmd.add_option("--beta", o.beta, "weight of SAT (default -100)");
  cmd.add_option("--epsilon", o.epsilon, "weight of SAF (default -10)");
  cmd.add_option("--energy-max,--e-max", o.eMaxKwh, "E_max [kWh] (default: derived from the mission, docs/semantics.md)");
  // --distance-metric is the spelling of check and solve; both are accepted.
  cmd.add_option("--distance,--distance-metric", o.distance, "distance metric: auto|cartesian|great-circle|legacy-swapped-mercator (euclidean = cartesian)");
  cmd.add_option("--leg-policy", o.legPolicy, "free|one-per-timepoint-slot");
}

namespace {

struct VerifyArgs {
  cp::MissionSource source;
  std::string planFile;
  cp::SemanticOverrides overrides;
  bool quiet = false;
};

ExitCode runVerify(const VerifyArgs& args) {
  const auto loaded = loadPlanAndMission("verify", args.source, args.planFile, args.overrides, true);
  if (!loaded) return ExitCode::BadInput;
  const auto* plan = &loaded->plan;
  const auto* options = &loaded->options;
  if (plan->agents.empty() && plan->requirements.empty()) {
    // A file without agents and requirements is a solve's record of having no plan; "valid" would
    // let a script that trusts exit 0 count it as a plan, and infeasibility is not verifiable here.
    std::cerr << fmt::format("{}: nothing to verify: the file records no plan (status {}); a claim of "
                             "infeasibility or of a limit is not something the verifier checks\n",
                             args.planFile, cp::toString(plan->status));
    return ExitCode::NothingToVerify;
  }
  const auto report = cp::verifyPlan(*loaded->mission, *plan, *options);
  for (const auto& v : report.violations) std::cout << v.message << "\n";
  if (!args.quiet) {
    const auto& s = report.score;
    std::cout << fmt::format("{}: {} ({} violation{}); SAT {:.6g}, SAF {:.6g}, E {:.6g} kWh, E_max {:.6g} kWh ({}), "
                             "cost {:.6g}\n",
                             args.planFile, report.valid() ? "valid" : "INVALID", report.violations.size(),
                             report.violations.size() == 1 ? "" : "s", s.sat, s.saf, s.energyKwh, s.eMaxKwh,
                             s.eMaxDerived ? "derived" : "given", s.cost);
  }
  return report.valid() ? ExitCode::Ok : ExitCode::NegativeResult;
}

const CommandRegistration kRegistration{40, [](CLI::App& root, ExitCode& exitCode) {
  auto args = std::make_shared<VerifyArgs>();
  auto* cmd = root.add_subcommand("verify", "check a plan against its mission (docs/semantics.md, sections 3 and 4); exit 1 on violations, "
                                            "5 if the file records no plan");
  addMissionSourceOptions(*cmd, args->source);
  cmd->add_option("PLAN", args->planFile, "plan JSON file")->required();
  addSemanticOverrideOptions(*cmd, args->overrides);
  cmd->add_flag("-q,--quiet", args->quiet, "print only the violations");
  cmd->callback([args, &exitCode] { exitCode = runVerify(*args); });
}};

}  // namespace
}  // namespace redplan::app
