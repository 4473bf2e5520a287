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

std::string_view toString(RhoVariant v) { return v == RhoVariant::Paper ? "paper" : "upstream"; }
std::string_view toString(LegPolicy p) {
  return p == LegPolicy::Free ? "free" : "one-per-timepoint-slot";
}
std::optional<RhoVariant> parseRhoVariant(std::string_view s) {
  if (s == "paper") return RhoVariant::Paper;
  if (s == "upstream") return RhoVariant::Upstream;
  return std::nullopt;
}
std::optional<LegPolicy> parseLegPolicy(std::string_view s) {
  if (s == "free") return LegPolicy::Free;
  if (s == "one-per-timepoint-slot") return LegPolicy::OnePerTimepointSlot;
  return std::nullopt;
}

}  // namespace redplan::cp
