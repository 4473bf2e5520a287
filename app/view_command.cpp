// SPDX-License-Identifier: BSD-3-Clause
// `redplan view MISSION PLAN.json -o plan.html`: writes the self-contained HTML plan viewer (map,
// timeline, requirement table, cost breakdown; app/plan_viewer.hpp, docs/viewer.md). An invalid
// plan is drawn too, its violations listed and marked; the exit code is then still 0, because
// the page was written (`redplan verify` is the command whose answer is the verdict).
#include <iostream>
#include <memory>

#include "app/command_registry.hpp"
#include "app/plan_viewer.hpp"
#include "app/verify_command.hpp"

namespace redplan::app {
namespace {

struct ViewArgs {
  cp::MissionSource source;
  std::string planFile;
  std::string output;
  cp::SemanticOverrides overrides;
};

ExitCode runView(const ViewArgs& args) {
  Diagnostics diags;
  if (!checkOutputPath(args.output, "-o", diags)) {
    std::cerr << diags.format();
    return ExitCode::BadInput;
  }
  const auto loaded = loadPlanAndMission("view", args.source, args.planFile, args.overrides, false);
  if (!loaded) return ExitCode::BadInput;
  if (!writePlanViewer(args.output, *loaded->mission, loaded->plan, loaded->options, args.planFile, diags)) {
    std::cerr << diags.format();
    return ExitCode::BadInput;
  }
  std::cerr << "plan viewer: " << args.output << "\n";
  return ExitCode::Ok;
}

const CommandRegistration kRegistration{42, [](CLI::App& root, ExitCode& exitCode) {
  auto args = std::make_shared<ViewArgs>();
  auto* cmd = root.add_subcommand("view", "write a self-contained HTML page showing a plan: map, timeline, requirements, "
                                          "cost; violations marked");
  addMissionSourceOptions(*cmd, args->source);
  cmd->add_option("PLAN", args->planFile, "plan JSON file")->required();
  cmd->add_option("-o,--output", args->output, "HTML file to write")->required();
  addSemanticOverrideOptions(*cmd, args->overrides);
  cmd->callback([args, &exitCode] { exitCode = runView(*args); });
}};

}  // namespace
}  // namespace redplan::app
