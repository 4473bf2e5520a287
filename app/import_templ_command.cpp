// SPDX-License-Identifier: BSD-3-Clause
// `redplan import-templ MISSION SOLUTION.gexf -o PLAN.json`: an upstream TemPl solution as a
// plan file (cp/plan/templ_import.hpp), under upstream-compatible semantic options unless
// overridden, so that `verify` and `analyse` can score it side by side with ours.
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "app/command_registry.hpp"
#include "app/verify_command.hpp"
#include "cp/plan/plan_json.hpp"
#include "cp/plan/templ_import.hpp"

namespace redplan::app {
namespace {

struct ImportArgs {
  cp::MissionSource source;
  std::string solutionFile;
  std::string output;
  cp::SemanticOverrides overrides;
  bool paper = false;
};

ExitCode runImport(const ImportArgs& args) {
  std::string error;
  const auto base = args.paper ? cp::SemanticOptions{} : cp::SemanticOptions::upstreamCompatible();
  const auto options = args.overrides.apply(base, error);
  if (!options) {
    std::cerr << "redplan import-templ: error: " << error << "\n";
    return ExitCode::BadInput;
  }
  const auto mission = cp::loadMissionFor(args.source, *options);
  for (const auto& d : mission.diagnostics.items()) {
    if (d.severity != Severity::Note) std::cerr << d.format() << "\n";
  }
  if (!mission.mission) return ExitCode::BadInput;
  Diagnostics diags;
  const auto solution = cp::readTemplSolution(args.solutionFile, diags);
  std::optional<cp::Plan> plan;
  if (solution) plan = cp::importTemplSolution(*mission.mission, *solution, *options, diags);
  for (const auto& d : diags.items()) std::cerr << d.format() << "\n";
  if (!plan) return ExitCode::BadInput;
  cp::Plan out = *plan;
  out.missionFile = args.source.missionFile;
  out.generator = "import-templ " + args.solutionFile;
  Diagnostics writeDiags;
  if (!cp::writePlanFile(args.output, out, writeDiags)) {
    std::cerr << writeDiags.format();
    return ExitCode::BadInput;
  }
  std::cout << fmt::format("{}: {} legs, {} routes; SAT {:.6g}, SAF {:.6g}, E {:.6g} kWh, horizon {:g} s\n", args.output,
                           out.legs.size(), out.agents.size(), out.cost.sat, out.cost.saf, out.cost.energyKwh,
                           out.times.empty() ? 0.0 : std::max_element(out.times.begin(), out.times.end(), [](auto& a, auto& b) {
                             return a.time < b.time; })->time);
  return ExitCode::Ok;
}

const CommandRegistration kRegistration{42, [](CLI::App& root, ExitCode& exitCode) {
  auto args = std::make_shared<ImportArgs>();
  auto* cmd = root.add_subcommand("import-templ", "convert an upstream TemPl final_solution_network.gexf into a plan file");
  addMissionSourceOptions(*cmd, args->source);
  cmd->add_option("SOLUTION", args->solutionFile, "upstream final_solution_network.gexf")->required();
  cmd->add_option("-o,--output", args->output, "plan JSON to write")->required();
  cmd->add_flag("--paper", args->paper, "start from the paper's semantic options instead of the upstream-compatible ones");
  addSemanticOverrideOptions(*cmd, args->overrides);
  cmd->callback([args, &exitCode] { exitCode = runImport(*args); });
}};

}  // namespace
}  // namespace redplan::app
