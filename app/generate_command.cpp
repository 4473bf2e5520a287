// SPDX-License-Identifier: BSD-3-Clause
// `redplan generate --mobile N --payloads P --sites L --requirements R --seed S [--coords
// cartesian|moon] [--functionalities] [--concurrency K] -o MISSION.xml [--plan WITNESS.json]`:
// writes a mission that is solvable by construction (cp/generator, docs/generator.md) and,
// with --plan, the witness plan that proves it (`redplan verify MISSION.xml WITNESS.json` accepts
// it). Output paths are checked before anything is generated; both files are written atomically.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <unistd.h>

#include "app/command_registry.hpp"
#include "cp/generator/generator.hpp"
#include "cp/mission/mission_reader.hpp"
#include "cp/mission/mission_writer.hpp"
#include "cp/plan/plan_json.hpp"
#include "orgmodel/loader.hpp"

namespace redplan::app {
namespace {

struct GenerateArgs {
  cp::GeneratorOptions options;
  std::string coords = "cartesian";
  std::string output;
  std::string planFile;
  std::string om = std::string(cp::kDefaultOrganizationModel);
  std::vector<std::string> omPath;
};

/// An output file can be created: its directory exists and is writable, and it is not a directory.
bool writable(const std::string& file, const char* option) {
  namespace fs = std::filesystem;
  const fs::path p(file);
  const fs::path dir = p.parent_path().empty() ? fs::path(".") : p.parent_path();
  std::string why;
  if (fs::is_directory(p)) why = "is a directory";
  else if (!fs::is_directory(dir)) why = fmt::format("directory '{}' does not exist", dir.string());
  else if (access(dir.c_str(), W_OK) != 0) why = fmt::format("directory '{}' is not writable", dir.string());
  if (why.empty()) return true;
  std::cerr << fmt::format("{}: error: cannot write {} file: {}\n", file, option, why);
  return false;
}

ExitCode runGenerate(GenerateArgs args) {
  if (args.coords == "cartesian") args.options.coordinates = cp::GeneratorCoordinates::Cartesian;
  else if (args.coords == "moon") args.options.coordinates = cp::GeneratorCoordinates::Moon;
  else {
    std::cerr << fmt::format("--coords: error: unknown coordinates '{}' (expected cartesian or moon)\n", args.coords);
    return ExitCode::BadInput;
  }
  if (!writable(args.output, "mission") || (!args.planFile.empty() && !writable(args.planFile, "plan")))
    return ExitCode::BadInput;
  if (!args.planFile.empty() && std::filesystem::absolute(args.planFile) == std::filesystem::absolute(args.output)) {
    std::cerr << fmt::format("{}: error: --plan and -o name the same file\n", args.planFile);
    return ExitCode::BadInput;
  }
  auto catalog = orgmodel::Catalog::fromEnvironment();
  catalog.searchPath.insert(catalog.searchPath.begin(), args.omPath.begin(), args.omPath.end());
  auto model = orgmodel::loadOrganizationModel(args.om, catalog);
  if (!model.model) {
    std::cerr << model.diagnostics.format();
    return ExitCode::BadInput;
  }
  args.options.missionFile = args.output;
  auto result = cp::generateMission(args.options, model.model);
  if (!result.generated) {
    std::cerr << result.diagnostics.format();
    const bool internal = result.diagnostics.format().find("internal:") != std::string::npos;
    return internal ? ExitCode::InternalError : ExitCode::BadInput;
  }
  const auto& g = *result.generated;
  Diagnostics diags;
  if (!cp::writeMissionFile(g.spec, args.output, diags) ||
      (!args.planFile.empty() && !cp::writePlanFile(args.planFile, g.witness, diags))) {
    std::cerr << diags.format();
    std::error_code ec;
    std::filesystem::remove(args.output, ec);  // no half of the pair is left behind
    return ExitCode::BadInput;
  }
  const auto& m = *g.mission;
  std::cerr << fmt::format("{}: {} agents ({} mobile), {} locations, {} timepoints, {} requirements; witness cost "
                           "{:.4f} (SAT {:.3f}, SAF {:.4f}, E {:.3f} kWh)\n",
                           args.output, m.agents().size(), m.mobileAgentCount(), m.locations().size(),
                           m.timepoints().size(), m.requirements().size(), g.witness.cost.cost, g.witness.cost.sat,
                           g.witness.cost.saf, g.witness.cost.energyKwh);
  return ExitCode::Ok;
}

const CommandRegistration kRegistration(70, [](CLI::App& root, ExitCode& code) {
  auto args = std::make_shared<GenerateArgs>();
  auto* cmd = root.add_subcommand("generate", "write a mission that is solvable by construction, and its witness plan "
                                              "(docs/generator.md)");
  auto& o = args->options;
  cmd->add_option("--mobile", o.mobile, "N: mobile agents (SherpaTT, CoyoteIII, CREX)")->capture_default_str();
  cmd->add_option("--payloads", o.payloads, "P: Payload agents, carried by the mobile ones")->capture_default_str();
  cmd->add_option("--sites", o.sites, "L: task sites besides the depot")->capture_default_str();
  cmd->add_option("--requirements", o.requirements, "R: task requirements besides the start one")->capture_default_str();
  cmd->add_option("--seed", o.seed, "seed (the same seed gives the same mission)")->capture_default_str();
  cmd->add_option("--coords", args->coords, "cartesian (metres) or moon (latitude/longitude)")->capture_default_str();
  cmd->add_flag("--functionalities", o.functionalities, "tasks ask for functionalities instead of mobile agent types");
  cmd->add_option("--concurrency", o.concurrency, "K: tasks sharing one interval (0: min(L, max(1, N/2)))")
      ->capture_default_str();
  cmd->add_option("-o,--output", args->output, "mission XML to write")->required();
  cmd->add_option("--plan", args->planFile, "witness plan (JSON) to write");
  cmd->add_option("--om", args->om, "organisation model file or IRI")->capture_default_str();
  cmd->add_option("--om-path", args->omPath, "directory searched first for ontology files (repeatable)");
  cmd->callback([args, &code] { code = runGenerate(*args); });
});

}  // namespace
}  // namespace redplan::app
