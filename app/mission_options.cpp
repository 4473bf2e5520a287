// SPDX-License-Identifier: BSD-3-Clause
// Shared mission options (see mission_options.hpp).
#include "app/mission_options.hpp"

#include <fmt/format.h>

#include <ostream>

namespace redplan::app {

void addMissionSourceOptions(CLI::App& cmd, std::string& mission, std::string& om, std::vector<std::string>& omPath,
                             std::vector<std::string>& catalogFiles) {
  cmd.add_option("MISSION", mission, "mission XML file (TemPl format)")->required();
  cmd.add_option("--om", om, "organisation model file or IRI (overrides the mission's <organization_model>)");
  cmd.add_option("--om-path", omPath, "directory searched first for ontology files (repeatable)");
  cmd.add_option("--catalog", catalogFiles, "catalog file with `\"IRI\" = \"path\"` entries (repeatable), as for `om`");
}

void addMissionOptions(CLI::App& cmd, MissionCliOptions& o) {
  addMissionSourceOptions(cmd, o.mission, o.om, o.omPath, o.catalogFiles);
  cmd.add_option("--distance-metric", o.metric,
                 "distance for lat/long locations: auto, great-circle, legacy-swapped-mercator (cartesian: auto)")
      ->capture_default_str();
  cmd.add_option("--min-activity", o.minActivity, "every requirement lasts at least this many seconds")
      ->capture_default_str();
}

std::optional<cp::LoadOptions> toLoadOptions(const MissionCliOptions& o, Diagnostics& diags) {
  cp::LoadOptions load;
  load.om = o.om;
  load.catalog = orgmodel::Catalog::fromEnvironment();
  load.catalog.searchPath.insert(load.catalog.searchPath.begin(), o.omPath.begin(), o.omPath.end());
  for (const auto& file : o.catalogFiles) load.catalog.addCatalogFile(file, diags);
  if (diags.hasErrors()) return std::nullopt;
  const auto metric = cp::parseDistanceMetric(o.metric);
  if (!metric) {
    diags.error({"--distance-metric", 0, 0},
                fmt::format("unknown distance metric '{}' (expected auto, cartesian, great-circle or "
                            "legacy-swapped-mercator)", o.metric));
    return std::nullopt;
  }
  load.mission.metric = *metric;
  if (o.minActivity < 0) {
    diags.error({"--min-activity", 0, 0}, fmt::format("min-activity {} is negative", o.minActivity));
    return std::nullopt;
  }
  return load;
}

cp::InstanceOptions toInstanceOptions(const MissionCliOptions& o) {
  cp::InstanceOptions options;
  options.temporal.minActivity = Duration(o.minActivity);
  return options;
}

std::shared_ptr<const cp::Instance> loadInstanceOrReport(const MissionCliOptions& o, std::ostream& err) {
  Diagnostics diags;
  const auto load = toLoadOptions(o, diags);
  if (!load) {
    err << diags.format();
    return nullptr;
  }
  auto result = cp::loadInstance(o.mission, *load, toInstanceOptions(o));
  err << result.diagnostics.format();
  return result.instance;
}

}  // namespace redplan::app
