// SPDX-License-Identifier: BSD-3-Clause
// The options every mission-taking subcommand accepts (issue 3 item 6): `--om MODEL` (file or
// IRI, overriding the mission's <organization_model>), repeatable `--om-path DIR` (searched
// before REDPLAN_ONTOLOGY_PATH and the bundled models) and `--distance-metric`. One helper so that
// check, solve and verify agree on names, defaults and diagnostics.
#pragma once

#include <CLI/CLI.hpp>

#include <iosfwd>
#include <string>
#include <vector>

#include "common/diagnostic.hpp"
#include "cp/mission/mission_reader.hpp"
#include "cp/temporal/instance.hpp"

namespace redplan::app {

/// Parsed values of the shared mission options.
struct MissionCliOptions {
  std::string mission;              ///< MISSION positional argument
  std::string om;                   ///< --om
  std::vector<std::string> omPath;  ///< --om-path (repeatable)
  std::vector<std::string> catalogFiles;  ///< --catalog (repeatable)
  std::string metric = "auto";      ///< --distance-metric
  double minActivity = 0;           ///< --min-activity seconds (0: none; upstream used 1800)
};

/// Add MISSION, --om and --om-path to a subcommand, bound to the given fields. Every command that
/// reads a mission (check, solve, verify, analyse, import-templ) registers them through this one
/// function, so names and help texts cannot drift apart.
void addMissionSourceOptions(CLI::App& cmd, std::string& mission, std::string& om, std::vector<std::string>& omPath,
                             std::vector<std::string>& catalogFiles);

/// Add MISSION, --om, --om-path, --distance-metric and --min-activity to a subcommand.
void addMissionOptions(CLI::App& cmd, MissionCliOptions& options);

/// Load options for cp::loadMission / cp::loadInstance; a bad metric name is an error in `diags`.
[[nodiscard]] std::optional<cp::LoadOptions> toLoadOptions(const MissionCliOptions& options, Diagnostics& diags);
/// Instance options (min-activity) from the command line.
[[nodiscard]] cp::InstanceOptions toInstanceOptions(const MissionCliOptions& options);

/// Read, validate and derive the instance; prints every diagnostic to `err` (errors and
/// warnings, `file:line:col: severity: message`). Null on bad input (the caller exits with 2).
[[nodiscard]] std::shared_ptr<const cp::Instance> loadInstanceOrReport(const MissionCliOptions& options,
                                                                        std::ostream& err);

}  // namespace redplan::app
