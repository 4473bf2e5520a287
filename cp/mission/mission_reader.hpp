// SPDX-License-Identifier: BSD-3-Clause
// Reading TemPl mission XML (templ-solver.md §7.1/7.2) into a MissionSpec, and the one-call
// `loadMission` that also resolves the organisation model and validates (Mission::create).
// The reader is tolerant of the 2015/16 legacy format (missing requirement ids, <service-requirement>,
// old functionality names, no <organization_model>) and says so in a warning each time.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "common/diagnostic.hpp"
#include "cp/mission/mission.hpp"
#include "cp/mission/mission_spec.hpp"
#include "orgmodel/loader.hpp"

namespace redplan::cp {

/// The IRI assumed when a (legacy) mission names no organisation model.
inline constexpr std::string_view kDefaultOrganizationModel =
    "http://www.rock-robotics.org/2015/12/projects/TransTerrA";

/// A spec, or none plus the errors (XML syntax, missing mandatory elements, bad numbers).
struct SpecResult {
  std::optional<MissionSpec> spec;  ///< empty iff diagnostics has errors
  Diagnostics diagnostics;          ///< errors and warnings (legacy constructs, ignored elements)
};

/// Parse mission XML text; `fileName` is used in diagnostics only.
[[nodiscard]] SpecResult parseMissionSpec(std::string_view text, const std::string& fileName);
/// Read and parse a mission file.
[[nodiscard]] SpecResult readMissionSpec(const std::filesystem::path& file);

/// How loadMission finds the organisation model.
struct LoadOptions {
  /// Model to use as is (tests); takes precedence over everything else.
  std::shared_ptr<const orgmodel::OrganizationModel> model;
  std::string om;              ///< --om: file or IRI overriding the mission's <organization_model>
  orgmodel::Catalog catalog;   ///< where IRIs are resolved (--om-path dirs first)
  MissionOptions mission;      ///< metric etc.
};

/// Read, resolve the model (options.model, else options.om, else the file's IRI, else TransTerrA
/// with a warning), apply overrides and validate. Diagnostics of all stages, in order.
[[nodiscard]] MissionResult loadMission(const std::filesystem::path& file, const LoadOptions& options);
/// Same, from text already in memory (fuzzing, tests).
[[nodiscard]] MissionResult loadMissionText(std::string_view text, const std::string& fileName,
                                            const LoadOptions& options);

}  // namespace redplan::cp
