// SPDX-License-Identifier: BSD-3-Clause
// Name helpers shared by the mission reader and validation: the legacy functionality names of
// the 2015/16 schemas and their current equivalents, and a "did you mean" guess for unknown names.
#pragma once

#include <optional>
#include <string>

#include "orgmodel/organization_model.hpp"

namespace redplan::cp {

/// Current IRI for a legacy functionality IRI (TransportService -> TransportProvider,
/// LogisticHub -> LogisticHubProvider, same namespace); nullopt if `iri` is not a legacy name.
[[nodiscard]] std::optional<std::string> currentNameOfLegacy(const std::string& iri);
/// A known class IRI whose short name equals the local part of `name` (after '#', ':' or '/'),
/// or is close to it (common/suggest.hpp: case-insensitive, a small edit distance); nullopt if
/// there is none or several.
[[nodiscard]] std::optional<std::string> suggestModelName(const orgmodel::OrganizationModel& model,
                                                          const std::string& name);
/// Local part of an IRI or CURIE (after the last '#', ':' or '/').
[[nodiscard]] std::string localName(const std::string& name);

}  // namespace redplan::cp
