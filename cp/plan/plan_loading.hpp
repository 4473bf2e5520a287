// SPDX-License-Identifier: BSD-3-Clause
// Loading the mission a plan refers to, under the plan's semantic options (the distance metric
// changes the mission's distance matrix), and command-line overrides of semantic options.
// Kept free of CLI code so tests and benchmarks use the same path as the commands.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "cp/mission/mission.hpp"
#include "cp/plan/semantic_options.hpp"

namespace redplan::cp {

/// Where the mission and its organisation model come from.
struct MissionSource {
  std::string missionFile;          ///< mission XML
  std::string om;                   ///< --om: model file or IRI overriding the mission's
  std::vector<std::string> omPath;  ///< --om-path directories, searched first
  std::vector<std::string> catalogFiles;  ///< --catalog files (IRI = path entries), before the search path
};

/// Load and validate the mission with `options.distance` as its metric.
[[nodiscard]] MissionResult loadMissionFor(const MissionSource& source, const SemanticOptions& options);

/// Semantic options given on a command line; each one set replaces the plan's value.
struct SemanticOverrides {
  bool upstreamCompatible = false;          ///< start from SemanticOptions::upstreamCompatible()
  std::optional<double> minActivitySeconds; ///< --min-activity
  std::optional<std::string> rho;           ///< --rho paper|upstream
  std::optional<bool> templCompat;          ///< --templ-compat
  std::optional<bool> allowPartial;         ///< --allow-partial
  std::optional<double> alpha, beta, epsilon;  ///< --alpha/--beta/--epsilon
  std::optional<double> eMaxKwh;            ///< --e-max
  std::optional<std::string> distance;      ///< --distance auto|euclidean|great-circle|legacy-swapped-mercator
  std::optional<std::string> legPolicy;     ///< --leg-policy free|one-per-timepoint-slot

  /// `base` with the overrides applied; an unknown name gives nullopt and sets `error`.
  [[nodiscard]] std::optional<SemanticOptions> apply(SemanticOptions base, std::string& error) const;
};

}  // namespace redplan::cp
