// SPDX-License-Identifier: BSD-3-Clause
// Writing a mission back as TemPl mission XML in the current format (ids on every requirement,
// functionalities as <resource>, full IRIs). read -> write -> read gives the same Mission.
#pragma once

#include <filesystem>
#include <string>

#include "common/diagnostic.hpp"
#include "cp/mission/mission.hpp"
#include "cp/mission/mission_spec.hpp"

namespace redplan::cp {

/// The XML text of a spec (current upstream format, readable by upstream TemPl).
[[nodiscard]] std::string writeMissionXml(const MissionSpec& spec);
/// The XML text of a mission (its normalised spec).
[[nodiscard]] inline std::string writeMissionXml(const Mission& mission) {
  return writeMissionXml(mission.spec());
}
/// Write to a file; false plus an error if the file cannot be written (nothing partial is left).
bool writeMissionFile(const MissionSpec& spec, const std::filesystem::path& file, Diagnostics& diags);

}  // namespace redplan::cp
