// SPDX-License-Identifier: BSD-3-Clause
// Mission accessors, variants (with...()) and the printable names of its enums. Construction and
// validation live in mission_builder.cpp.
#include "cp/mission/mission.hpp"

#include <algorithm>

namespace redplan::cp {

AgentTypeId Mission::findType(const orgmodel::Iri& iri) const {
  for (const auto& e : pool_)
    if (e.type == iri) return e.id;
  return {};
}

std::size_t Mission::mobileAgentCount() const {
  return static_cast<std::size_t>(std::count_if(agents_.begin(), agents_.end(), [](const Agent& a) { return a.mobile; }));
}

std::size_t Mission::immobileAgentCount() const { return agents_.size() - mobileAgentCount(); }

LocationId Mission::findLocation(const std::string& name) const {
  for (const auto& l : locations_)
    if (l.name == name) return l.id;
  return {};
}

std::vector<LocationId> Mission::usedLocations() const {
  std::vector<LocationId> out;
  for (const auto& l : locations_)
    if (l.used) out.push_back(l.id);
  return out;
}

TimepointIndex Mission::findTimepoint(const std::string& name) const {
  for (const auto& t : timepoints_)
    if (t.name == name) return t.id;
  return {};
}

RequirementId Mission::requirementOfFileId(int fileId) const {
  for (const auto& r : requirements_)
    if (std::find(r.fileIds.begin(), r.fileIds.end(), fileId) != r.fileIds.end()) return r.id;
  return {};
}

MissionResult Mission::withPoolCount(const orgmodel::Iri& type, std::uint32_t count) const {
  MissionSpec spec = spec_;
  bool found = false;
  for (auto& p : spec.pool)
    if (p.model == type) p.count = count, found = true;
  if (!found) spec.pool.push_back({type, count, {}});
  return create(spec, baseModel_, options_);
}

MissionResult Mission::withMetric(DistanceMetric metric) const {
  MissionOptions options = options_;
  options.metric = metric;
  return create(spec_, baseModel_, options);
}

bool Mission::sameContent(const Mission& other) const {
  return spec_.sameContent(other.spec_) && options_.metric == other.options_.metric &&
         (model_ && other.model_ ? model_->iri == other.model_->iri : model_ == other.model_);
}

const char* toString(ModelConstraintKind kind) {
  switch (kind) {
    case ModelConstraintKind::MinCard: return "min";
    case ModelConstraintKind::MaxCard: return "max";
    case ModelConstraintKind::AllDistinct: return "all-distinct";
    case ModelConstraintKind::MinDistinct: return "min-distinct";
    case ModelConstraintKind::MaxDistinct: return "max-distinct";
    case ModelConstraintKind::AllEqual: return "all-equal";
    case ModelConstraintKind::MinEqual: return "min-equal";
    case ModelConstraintKind::MaxEqual: return "max-equal";
    case ModelConstraintKind::MinFunction: return "min-function";
    case ModelConstraintKind::MaxFunction: return "max-function";
    case ModelConstraintKind::MinProperty: return "min-property";
    case ModelConstraintKind::MaxProperty: return "max-property";
    case ModelConstraintKind::MinAccess: return "min-access";
    case ModelConstraintKind::MaxAccess: return "max-access";
  }
  return "?";
}

const char* toString(TemporalRelationKind kind) {
  switch (kind) {
    case TemporalRelationKind::Less: return "lessThan";
    case TemporalRelationKind::LessOrEqual: return "lessOrEqual";
    case TemporalRelationKind::Equal: return "equals";
    case TemporalRelationKind::GreaterOrEqual: return "greaterOrEqual";
    case TemporalRelationKind::Greater: return "greaterThan";
    case TemporalRelationKind::Distinct: return "distinct";
    case TemporalRelationKind::Universal: return "universal";
  }
  return "?";
}

const char* toString(DistanceMetric metric) {
  switch (metric) {
    case DistanceMetric::Auto: return "auto";
    case DistanceMetric::Euclidean: return "cartesian";
    case DistanceMetric::GreatCircle: return "great-circle";
    case DistanceMetric::LegacySwappedMercator: return "legacy-swapped-mercator";
  }
  return "?";
}

std::optional<DistanceMetric> parseDistanceMetric(const std::string& name) {
  for (auto m : {DistanceMetric::Auto, DistanceMetric::Euclidean, DistanceMetric::GreatCircle,
                 DistanceMetric::LegacySwappedMercator})
    if (name == toString(m)) return m;
  if (name == "euclidean") return DistanceMetric::Euclidean;
  return std::nullopt;
}

}  // namespace redplan::cp
