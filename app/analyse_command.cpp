// SPDX-License-Identifier: BSD-3-Clause
// `redplan analyse MISSION PLAN.json [--format text|markdown|json|dot] [-o FILE]`: the plan's
// report (cp/plan/analysis.hpp); `--format dot` writes the space-time graph for GraphViz
// (the DOT export of issue 4 lives here rather than in a separate command).
#include <iostream>
#include <memory>

#include "app/command_registry.hpp"
#include "app/verify_command.hpp"
#include "cp/plan/analysis.hpp"
#include "cp/plan/plan_json.hpp"

namespace redplan::app {
namespace {

struct AnalyseArgs {
  cp::MissionSource source;
  std::string planFile;
  std::string format = "text";
  std::string output;
  cp::SemanticOverrides overrides;
};

ExitCode runAnalyse(const AnalyseArgs& args) {
  const auto format = cp::parseAnalysisFormat(args.format);
  if (!format) {
    std::cerr << "redplan analyse: error: --format: expected text, markdown, json or dot, got '" << args.format << "'\n";
    return ExitCode::BadInput;
  }
  const auto loaded = loadPlanAndMission("analyse", args.source, args.planFile, args.overrides, false);
  if (!loaded) return ExitCode::BadInput;
  const auto* plan = &loaded->plan;
  const auto* options = &loaded->options;
  Diagnostics diags;
  const std::string text = cp::analysePlan(*loaded->mission, *plan, *options, *format);
  if (args.output.empty()) {
    std::cout << text;
  } else if (!cp::writeFileAtomically(args.output, text, diags)) {
    std::cerr << diags.format();
    return ExitCode::BadInput;
  }
  return ExitCode::Ok;
}

const CommandRegistration kRegistration{41, [](CLI::App& root, ExitCode& exitCode) {
  auto args = std::make_shared<AnalyseArgs>();
  auto* cmd = root.add_subcommand("analyse", "report a plan: cost breakdown, requirements, routes, legs, reconfigurations, "
                                             "energy (--format dot: space-time graph)");
  addMissionSourceOptions(*cmd, args->source);
  cmd->add_option("PLAN", args->planFile, "plan JSON file")->required();
  cmd->add_option("--format", args->format, "text|markdown|json|dot (default text)");
  cmd->add_option("-o,--output", args->output, "write to this file instead of stdout");
  addSemanticOverrideOptions(*cmd, args->overrides);
  cmd->callback([args, &exitCode] { exitCode = runAnalyse(*args); });
}};

}  // namespace
}  // namespace redplan::app
