// SPDX-License-Identifier: BSD-3-Clause
// The TOML form of an organisation model: the inferred OrganizationModel value written so a
// person can read and edit it (docs/orgmodel-toml.md describes the format).
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "common/diagnostic.hpp"
#include "orgmodel/organization_model.hpp"

namespace redplan::orgmodel {

/// Read a model in TOML form; on bad input returns null and fills `diags` (file:line:col).
std::shared_ptr<const OrganizationModel> readOrganizationModelToml(const std::filesystem::path& file,
                                                                   Diagnostics& diags);
/// Same, from text already in memory (`sourceName` is used in diagnostics).
std::shared_ptr<const OrganizationModel> parseOrganizationModelToml(const std::string& text,
                                                                    const std::string& sourceName,
                                                                    Diagnostics& diags);
/// The TOML text of a model; reading it back yields an equal model.
std::string writeOrganizationModelToml(const OrganizationModel& model);

}  // namespace redplan::orgmodel
