// SPDX-License-Identifier: BSD-3-Clause
// Content equality of MissionSpec (positions and file name ignored): the check behind
// "read -> write -> read gives the same mission".
#include "cp/mission/mission_spec.hpp"

#include <tuple>

namespace redplan::cp {

namespace {
auto key(const MissionSpec::PoolItem& p) { return std::tie(p.model, p.count); }
auto key(const MissionSpec::Override& o) { return std::tie(o.subject, o.property, o.value); }
auto key(const MissionSpec::LocationItem& l) {
  return std::tie(l.name, l.kind, l.x, l.y, l.z, l.latitude, l.longitude, l.radiusName);
}
auto key(const MissionSpec::ResourceItem& r) { return std::tie(r.model, r.minCount, r.maxCount); }
auto key(const MissionSpec::RelationItem& r) { return std::tie(r.lhs, r.kind, r.rhs); }
auto key(const MissionSpec::DurationItem& d) { return std::tie(d.from, d.to, d.min, d.max); }
auto key(const MissionSpec::ModelConstraintItem& m) {
  return std::tie(m.kind, m.model, m.value, m.hasValue, m.property, m.references);
}

template <class T>
bool sameList(const std::vector<T>& a, const std::vector<T>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (key(a[i]) != key(b[i])) return false;
  return true;
}

bool sameRequirement(const MissionSpec::RequirementItem& a, const MissionSpec::RequirementItem& b) {
  return a.id == b.id && a.active == b.active && a.location == b.location && a.from == b.from &&
         a.to == b.to && a.startCoalition == b.startCoalition && sameList(a.resources, b.resources);
}
}  // namespace

bool MissionSpec::sameContent(const MissionSpec& o) const {
  if (name != o.name || organizationModel != o.organizationModel) return false;
  if (!sameList(pool, o.pool) || !sameList(overrides, o.overrides) ||
      !sameList(locations, o.locations) || !sameList(relations, o.relations) ||
      !sameList(durations, o.durations) || !sameList(modelConstraints, o.modelConstraints))
    return false;
  if (requirements.size() != o.requirements.size()) return false;
  for (std::size_t i = 0; i < requirements.size(); ++i)
    if (!sameRequirement(requirements[i], o.requirements[i])) return false;
  return true;
}

}  // namespace redplan::cp
