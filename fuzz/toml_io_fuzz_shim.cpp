// SPDX-License-Identifier: BSD-3-Clause
// Used only by the clang fuzz build, and only when orgmodel/toml_io.cpp does not compile with
// the available clang (clang 14 cannot capture structured bindings in lambdas). The fuzz targets
// read XML/OWL only; a TOML model path is reported as unsupported instead of being read.
#include "orgmodel/toml_io.hpp"

namespace redplan::orgmodel {

std::shared_ptr<const OrganizationModel> readOrganizationModelToml(const std::filesystem::path& file,
                                                                   Diagnostics& diags) {
  diags.error({file.string(), 0, 0}, "TOML models are not available in the fuzz build");
  return nullptr;
}

std::shared_ptr<const OrganizationModel> parseOrganizationModelToml(const std::string&, const std::string& sourceName,
                                                                    Diagnostics& diags) {
  diags.error({sourceName, 0, 0}, "TOML models are not available in the fuzz build");
  return nullptr;
}

std::string writeOrganizationModelToml(const OrganizationModel&) { return {}; }

}  // namespace redplan::orgmodel
