// SPDX-License-Identifier: BSD-3-Clause
// Mission loading for plan tools and semantic-option overrides (plan_loading.hpp).
#include "cp/plan/plan_loading.hpp"

#include <algorithm>
#include <set>
#include <string>

#include "cp/mission/mission_reader.hpp"

namespace redplan::cp {

MissionResult loadMissionFor(const MissionSource& source, const SemanticOptions& options) {
  LoadOptions lo;
  lo.om = source.om;
  lo.catalog = orgmodel::Catalog::fromEnvironment();
  std::vector<std::filesystem::path> dirs(source.omPath.begin(), source.omPath.end());
  lo.catalog.searchPath.insert(lo.catalog.searchPath.begin(), dirs.begin(), dirs.end());
  Diagnostics catalogDiags;
  for (const auto& file : source.catalogFiles) lo.catalog.addCatalogFile(file, catalogDiags);
  if (catalogDiags.hasErrors()) {
    MissionResult failed;
    failed.diagnostics = catalogDiags;
    return failed;
  }
  // Load with the mission's own metric first: the lat/long metrics do not apply to cartesian
  // missions (plans made under upstream-compatible options name the legacy metric whatever the
  // mission), so the requested metric is applied only where it means something.
  lo.mission.metric = DistanceMetric::Auto;
  auto result = loadMission(source.missionFile, lo);
  if (!result.mission || options.distance == DistanceMetric::Auto) return result;
  const auto& locs = result.mission->locations();
  const bool latLong = std::any_of(locs.begin(), locs.end(), [](const Location& l) { return l.kind == CoordinateKind::LatLong; });
  const bool wantsLatLong = options.distance != DistanceMetric::Euclidean;
  if (latLong != wantsLatLong) return result;
  auto changed = result.mission->withMetric(options.distance);
  // The copy re-validates and so repeats the reader's warnings: keep each message once.
  std::set<std::string> seen;
  for (const auto& d : changed.diagnostics.items()) seen.insert(d.format());
  for (const auto& d : result.diagnostics.items()) {
    if (d.severity != Severity::Error && seen.insert(d.format()).second) changed.diagnostics.add(d);
  }
  return changed;
}

std::optional<SemanticOptions> SemanticOverrides::apply(SemanticOptions o, std::string& error) const {
  if (upstreamCompatible) {
    const auto u = SemanticOptions::upstreamCompatible();
    o.minActivitySeconds = u.minActivitySeconds;
    o.rho = u.rho;
    o.templCompat = u.templCompat;
    o.distance = u.distance;
    o.legPolicy = u.legPolicy;
  }
  if (minActivitySeconds) o.minActivitySeconds = *minActivitySeconds;
  if (rho) {
    auto v = parseRhoVariant(*rho);
    if (!v) {
      error = "--rho: expected paper or upstream, got '" + *rho + "'";
      return std::nullopt;
    }
    o.rho = *v;
  }
  if (templCompat) o.templCompat = *templCompat;
  if (allowPartial) o.allowPartial = *allowPartial;
  if (alpha) o.alpha = *alpha;
  if (beta) o.beta = *beta;
  if (epsilon) o.epsilon = *epsilon;
  if (eMaxKwh) o.eMaxKwh = *eMaxKwh;
  if (distance) {
    auto v = parseDistanceMetric(*distance);
    if (!v) {
      error = "--distance: unknown metric '" + *distance + "'";
      return std::nullopt;
    }
    o.distance = *v;
  }
  if (legPolicy) {
    auto v = parseLegPolicy(*legPolicy);
    if (!v) {
      error = "--leg-policy: expected free or one-per-timepoint-slot, got '" + *legPolicy + "'";
      return std::nullopt;
    }
    o.legPolicy = *v;
  }
  return o;
}

}  // namespace redplan::cp
