// SPDX-License-Identifier: BSD-3-Clause
// Names of the semantic options, as written on the command line and in plan files.
#include "cp/plan/semantic_options.hpp"

namespace redplan::cp {

SemanticOptions SemanticOptions::upstreamCompatible() {
  SemanticOptions o;
  o.minActivitySeconds = 1800.0;
  o.rho = RhoVariant::Upstream;
  o.templCompat = true;
  o.distance = DistanceMetric::LegacySwappedMercator;
  o.legPolicy = LegPolicy::OnePerTimepointSlot;
  return o;
}

std::string_view toString(RhoVariant v) { return nameOf(kRhoVariantNames, v); }
std::string_view toString(LegPolicy p) { return nameOf(kLegPolicyNames, p); }
std::optional<RhoVariant> parseRhoVariant(std::string_view s) { return valueOf(kRhoVariantNames, s); }
std::optional<LegPolicy> parseLegPolicy(std::string_view s) { return valueOf(kLegPolicyNames, s); }

}  // namespace redplan::cp
