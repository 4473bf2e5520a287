// SPDX-License-Identifier: BSD-3-Clause
// `redplan export-mzn MISSION -o MODEL.mzn [mission options] [--psi-mobile N] [--psi-immobile N]`:
// writes the mission's layered model as a self-contained MiniZinc model using redplan's globals
// (redplan/minizinc.hpp, docs/embedding.md). Exit 0 written, 2 bad input (the output path is
// checked before the mission is read; the file is written atomically, never half).
#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <unistd.h>

#include "app/command_registry.hpp"
#include "app/mission_options.hpp"
#include "cp/plan/plan_json.hpp"
#include "redplan/minizinc.hpp"

namespace redplan::app {
namespace {

struct ExportArgs {
  MissionCliOptions mission;
  std::string out;
  int psiMobile = 0;
  int psiImmobile = 0;
  int waypoints = -1;     ///< model.waypoints (-1: what solve's deepening ends with)
  int maxOrders = -1;     ///< model.max-orders (-1: solve's default)
  double timeLimit = -1;  ///< search.time-limit of the run that finds the waypoint count (-1: solve's default)
};

/// The directory of `out` exists and is writable (checked before any long work).
bool outputWritable(const std::string& out, Diagnostics& diags) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path dir = fs::absolute(fs::path(out), ec).parent_path();
  if (fs::is_directory(fs::path(out), ec)) {
    diags.error({out, 0, 0}, "the output path is a directory");
    return false;
  }
  if (!fs::is_directory(dir, ec)) {
    diags.error({out, 0, 0}, fmt::format("the output directory {} does not exist", dir.string()));
    return false;
  }
  const fs::path probe = dir / fmt::format(".redplan-export-probe-{}", ::getpid());
  std::ofstream test(probe);
  if (!test) {
    diags.error({out, 0, 0}, fmt::format("the output directory {} is not writable", dir.string()));
    return false;
  }
  test.close();
  fs::remove(probe, ec);
  return true;
}

ExitCode runExport(const ExportArgs& args) {
  Diagnostics diags;
  if (!outputWritable(args.out, diags)) {
    std::cerr << diags.format();
    return ExitCode::BadInput;
  }
  auto load = toLoadOptions(args.mission, diags);
  if (!load) {
    std::cerr << diags.format();
    return ExitCode::BadInput;
  }
  LoadRequest request;
  request.mission = args.mission.mission;
  request.om = args.mission.om;
  request.omPath.assign(args.mission.omPath.begin(), args.mission.omPath.end());
  request.options.model.psiMobile = args.psiMobile;
  request.options.model.psiImmobile = args.psiImmobile;
  if (args.mission.minActivity > 0) request.options.model.semantics.minActivitySeconds = args.mission.minActivity;
  if (args.mission.metric != "auto") request.options.model.semantics.distance = load->mission.metric;
  request.options.model.waypoints = args.waypoints;
  if (args.maxOrders >= 0) request.options.model.maxOrders = args.maxOrders;
  if (args.timeLimit >= 0) request.options.search.timeLimitSeconds = args.timeLimit;
  const Loaded loaded = loadMission(request);
  std::cerr << loaded.diagnostics.format();
  if (!loaded.ok()) return ExitCode::BadInput;
  Diagnostics exportDiags;
  const MiniZincExport model = exportModelOf(loaded, request.options, &std::cerr);
  const std::string text = exportMiniZinc(model, exportDiags);
  std::cerr << exportDiags.format();
  if (text.empty()) return ExitCode::BadInput;
  Diagnostics io;
  if (!cp::writeFileAtomically(args.out, text, io)) {
    std::cerr << io.format();
    return ExitCode::BadInput;
  }
  return ExitCode::Ok;
}

const CommandRegistration kRegistration(35, [](CLI::App& root, ExitCode& code) {
  auto args = std::make_shared<ExportArgs>();
  auto* cmd = root.add_subcommand("export-mzn", "write the mission as a self-contained MiniZinc model using redplan's "
                                                "globals (solve it with minizinc --solver redplan; exit 2 on bad input)");
  addMissionOptions(*cmd, args->mission);
  cmd->add_option("-o,--out", args->out, "MiniZinc model file to write")->required();
  cmd->add_option("--psi-mobile", args->psiMobile, "mobile agents beyond the minimal composition, per requirement")
      ->capture_default_str();
  cmd->add_option("--psi-immobile", args->psiImmobile, "immobile agents beyond the minimal composition, per requirement")
      ->capture_default_str();
  cmd->add_option("--waypoints", args->waypoints,
                  "waypoint layers per gap (-1: as many as redplan solve's lone-carrier deepening ends with, found by "
                  "running its search once where the lemma applies; else none)")
      ->capture_default_str()
      ->check(CLI::Range(-1, 64));
  cmd->add_option("--max-orders", args->maxOrders,
                  "cover every timepoint order when there are at most this many, as model.max-orders (default: solve's)")
      ->check(CLI::Range(0, 100000));
  cmd->add_option("--time-limit", args->timeLimit, "time limit [s] of that search (default: solve's)")->check(CLI::Range(0.0, 1e9));
  cmd->callback([args, &code] { code = runExport(*args); });
});

}  // namespace
}  // namespace redplan::app
