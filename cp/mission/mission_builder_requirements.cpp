// SPDX-License-Identifier: BSD-3-Clause
// MissionBuilder steps for requirements: timepoints, merged requirements and their resources,
// temporal relations and durations, and the model constraints of semantics §2
// (cp/mission/mission_builder.hpp).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "common/suggest.hpp"
#include "cp/mission/distances.hpp"
#include "cp/mission/mission_builder.hpp"
#include "cp/mission/mission_names.hpp"
#include "cp/mission/start_timepoints.hpp"
#include "orgmodel/agent_properties.hpp"
#include "orgmodel/mobility.hpp"
#include "orgmodel/vocabulary.hpp"

namespace redplan::cp {

TimepointIndex MissionBuilder::timepoint(const std::string& name, const SourcePos& p) {
  auto it = timepointIndex_.find(name);
  if (it != timepointIndex_.end()) return it->second;
  TimepointIndex id(static_cast<std::int32_t>(m_->timepoints_.size()));
  m_->timepoints_.push_back({id, name, p});
  timepointIndex_.emplace(name, id);
  return id;
}

void MissionBuilder::addResources(const MissionSpec::RequirementItem& r, Requirement& req, bool fresh) {
  const auto nTypes = m_->pool_.size();
  std::vector<std::uint32_t> mins(nTypes, 0), maxs(nTypes);
  for (std::size_t t = 0; t < nTypes; ++t) maxs[t] = m_->pool_[t].count;
  for (const auto& res : r.resources) {
    if (res.minCount < 0 || (res.maxCount && *res.maxCount < 0)) {
      diags_.error(res.pos, fmt::format("requirement {} has a negative cardinality for '{}'", r.id,
                                        shortNameOr(res.model)));
      continue;
    }
    if (res.maxCount && *res.maxCount < res.minCount) {
      diags_.error(res.pos, fmt::format("requirement {} has minCardinality {} above maxCardinality {} for '{}'",
                                        r.id, res.minCount, *res.maxCount, shortNameOr(res.model)));
      continue;
    }
    if (isFunctionality(res.model)) {
      req.functionalities.push_back(res.model);
      continue;
    }
    if (!isAgentType(res.model)) {
      diags_.error(res.pos, fmt::format("requirement {} refers to unknown agent type or functionality '{}'{}",
                                        r.id, res.model, hint(res.model)));
      continue;
    }
    const AgentTypeId t = m_->findType(res.model);
    if (!t.valid()) {
      if (res.minCount > 0)
        diags_.error(res.pos, fmt::format("requirement {} requires agent type {}, which has pool count 0 "
                                          "(it is not in the pool)", r.id, shortName(res.model)));
      continue;
    }
    const auto count = m_->pool_[t.index()].count;
    if (count == 0 && res.minCount > 0) {
      diags_.error(res.pos, fmt::format("requirement {} requires {} {} but the pool count of {} is 0", r.id,
                                        res.minCount, shortName(res.model), shortName(res.model)));
      continue;
    }
    if (res.minCount > static_cast<std::int64_t>(count))  // legal, but no plan can satisfy it
      diags_.warning(res.pos, fmt::format("requirement {} requires {} {} but the pool has only {}; it cannot be "
                                          "satisfied", r.id, res.minCount, shortName(res.model), count));
    mins[t.index()] = std::max<std::uint32_t>(mins[t.index()], static_cast<std::uint32_t>(res.minCount));
    if (res.maxCount)
      maxs[t.index()] = std::min<std::uint32_t>(maxs[t.index()], static_cast<std::uint32_t>(*res.maxCount));
  }
  if (fresh) {
    req.minCount = mins;
    req.maxCount = maxs;
    return;
  }
  for (std::size_t t = 0; t < nTypes; ++t) {
    req.minCount[t] = std::max(req.minCount[t], mins[t]);
    req.maxCount[t] = std::min(req.maxCount[t], maxs[t]);
    if (req.minCount[t] > req.maxCount[t])
      diags_.error(r.pos, fmt::format("requirement {} is merged with requirement {} (same location and interval) "
                                      "and together they ask for at least {} but at most {} {}",
                                      r.id, req.fileIds.front(), req.minCount[t], req.maxCount[t],
                                      m_->pool_[t].name));
  }
}

std::string MissionBuilder::shortNameOr(const std::string& iri) const {
  return (isAgentType(iri) || isFunctionality(iri)) ? shortName(iri) : iri;
}

void MissionBuilder::buildRequirements() {
  std::map<int, SourcePos> ids;
  std::map<std::tuple<int, int, int>, std::size_t> byKey;
  for (const auto& r : m_->spec_.requirements) {
    if (auto [it, fresh] = ids.emplace(r.id, r.pos); !fresh) {
      diags_.error(r.pos, fmt::format("requirement id {} is used twice (first at line {})", r.id, it->second.line));
      continue;
    }
    if (!r.active) continue;
    const LocationId loc = m_->findLocation(r.location);
    if (r.location.empty())
      diags_.error(r.pos, fmt::format("requirement {} names no location", r.id));
    else if (!loc.valid())
      diags_.error(r.locationPos, fmt::format("requirement {} refers to unknown location '{}'{}", r.id, r.location,
                                              locationHint(r.location)));
    if (r.from.empty() || r.to.empty()) {
      diags_.error(r.pos, fmt::format("requirement {} has no {} timepoint", r.id, r.from.empty() ? "start (<from>)"
                                                                                                : "end (<to>)"));
      continue;
    }
    const TimepointIndex from = timepoint(r.from, r.fromPos), to = timepoint(r.to, r.toPos);
    if (from == to) {
      diags_.error(r.toPos, fmt::format("requirement {} ends at its start timepoint '{}'", r.id, r.to));
      continue;
    }
    if (!loc.valid()) continue;
    m_->locations_[loc.index()].used = true;
    const auto key = std::make_tuple(loc.value, from.value, to.value);
    auto found = byKey.find(key);
    const bool fresh = found == byKey.end();
    if (fresh) {
      Requirement req;
      req.id = RequirementId(static_cast<std::int32_t>(m_->requirements_.size()));
      req.location = loc;
      req.from = from;
      req.to = to;
      req.pos = r.pos;
      m_->requirements_.push_back(req);
      found = byKey.emplace(key, m_->requirements_.size() - 1).first;
    }
    Requirement& req = m_->requirements_[found->second];
    addResources(r, req, fresh);
    req.startCoalition = req.startCoalition || r.startCoalition;
    req.fileIds.push_back(r.id);
    fileIdToReq_[r.id] = req.id;
  }
  for (auto& req : m_->requirements_) sortUnique(req.functionalities);
}

void MissionBuilder::buildRelations() {
  for (const auto& r : m_->spec_.relations) {
    if (r.lhs.empty() || r.rhs.empty()) {
      diags_.error(r.pos, fmt::format("temporal constraint {} names no {} timepoint", toString(r.kind),
                                      r.lhs.empty() ? "left (lval)" : "right (rval)"));
      continue;
    }
    const auto a = timepoint(r.lhs, r.pos), b = timepoint(r.rhs, r.pos);
    if (a == b && (r.kind == TemporalRelationKind::Less || r.kind == TemporalRelationKind::Greater ||
                   r.kind == TemporalRelationKind::Distinct)) {
      diags_.error(r.pos, fmt::format("temporal constraint {} relates timepoint '{}' to itself", toString(r.kind),
                                      r.lhs));
      continue;
    }
    m_->relations_.push_back({a, r.kind, b, false, r.pos});
  }
  for (const auto& d : m_->spec_.durations) {
    if (d.from.empty() || d.to.empty()) {
      diags_.error(d.pos, fmt::format("duration constraint names no {} timepoint", d.from.empty() ? "<from>" : "<to>"));
      continue;
    }
    const auto a = timepoint(d.from, d.pos), b = timepoint(d.to, d.pos);
    if (a == b) {
      diags_.error(d.pos, fmt::format("duration constraint starts and ends at timepoint '{}'", d.from));
      continue;
    }
    if ((d.min && *d.min < 0) || (d.max && *d.max < 0)) {
      diags_.error(d.pos, fmt::format("duration constraint {}..{} has a negative bound", d.from, d.to));
      continue;
    }
    if (d.min && d.max && *d.min > *d.max) {
      diags_.error(d.pos, fmt::format("duration constraint {}..{} has min {} above max {}", d.from, d.to, *d.min,
                                      *d.max));
      continue;
    }
    DurationBound b2{a, b, std::nullopt, std::nullopt, d.pos};
    if (d.min) b2.min = Duration(*d.min);
    if (d.max) b2.max = Duration(*d.max);
    m_->durations_.push_back(b2);
    m_->relations_.push_back({a, TemporalRelationKind::Less, b, true, d.pos});
  }
  for (const auto& req : m_->requirements_)
    m_->relations_.push_back({req.from, TemporalRelationKind::Less, req.to, true, req.pos});
}

void MissionBuilder::buildModelConstraints() {
  for (const auto& c : m_->spec_.modelConstraints) {
    const char* kind = toString(c.kind);
    const bool typeKind = c.kind != ModelConstraintKind::MinFunction && c.kind != ModelConstraintKind::MaxFunction &&
                          c.kind != ModelConstraintKind::MinProperty && c.kind != ModelConstraintKind::MaxProperty;
    const bool access = c.kind == ModelConstraintKind::MinAccess || c.kind == ModelConstraintKind::MaxAccess;
    const bool needsValue = c.kind != ModelConstraintKind::AllDistinct && c.kind != ModelConstraintKind::AllEqual;
    ModelConstraint mc;
    mc.kind = c.kind;
    mc.model = c.model;
    mc.value = c.value;
    mc.property = c.property;
    mc.pos = c.pos;
    bool ok = true;
    if (c.model.empty()) {
      diags_.error(c.pos, fmt::format("model constraint {} names no model", kind));
      ok = false;
    } else if (typeKind && !isAgentType(c.model)) {
      diags_.error(c.pos, fmt::format("model constraint {} refers to '{}', which is not an agent type{}", kind,
                                      c.model, hint(c.model)));
      ok = false;
    } else if (!typeKind && !isFunctionality(c.model)) {
      diags_.error(c.pos, fmt::format("model constraint {} refers to '{}', which is not a functionality{}", kind,
                                      c.model, hint(c.model)));
      ok = false;
    } else if (typeKind) {
      mc.type = m_->findType(c.model);
      if (!mc.type.valid())
        diags_.warning(c.pos, fmt::format("model constraint {} refers to agent type {}, which is not in the pool",
                                          kind, shortName(c.model)));
    }
    if (needsValue && !c.hasValue) {
      diags_.error(c.pos, fmt::format("model constraint {} has no value attribute", kind));
      ok = false;
    } else if (c.value < 0 || (typeKind && std::floor(c.value) != c.value)) {
      diags_.error(c.pos, fmt::format("model constraint {} has value {}, expected a non-negative integer", kind,
                                      c.value));
      ok = false;
    }
    if ((c.kind == ModelConstraintKind::MinProperty || c.kind == ModelConstraintKind::MaxProperty) &&
        c.property.empty()) {
      diags_.error(c.pos, fmt::format("model constraint {} names no <property>", kind));
      ok = false;
    }
    if (c.references.empty()) {
      diags_.error(c.pos, fmt::format("model constraint {} on {} references no requirement or location", kind,
                                      shortNameOr(c.model)));
      ok = false;
    }
    for (const auto& ref : c.references) {
      char* end = nullptr;
      const long id = std::strtol(ref.c_str(), &end, 10);
      if (!ref.empty() && end && *end == '\0') {
        auto it = fileIdToReq_.find(static_cast<int>(id));
        if (it == fileIdToReq_.end()) {
          diags_.error(c.pos, fmt::format("model constraint {} refers to unknown requirement {}", kind, ref));
          ok = false;
          continue;
        }
        mc.requirements.push_back(it->second);
        if (access) mc.locations.push_back(m_->requirements_[it->second.index()].location);
        continue;
      }
      const LocationId loc = m_->findLocation(ref);
      if (!loc.valid()) {
        diags_.error(c.pos, fmt::format("model constraint {} refers to unknown requirement or location '{}'{}", kind, ref,
                                        locationHint(ref)));
        ok = false;
        continue;
      }
      m_->locations_[loc.index()].used = m_->locations_[loc.index()].used || access;
      mc.locations.push_back(loc);
      // A location reference means every requirement at that location (whole horizon there).
      for (const auto& req : m_->requirements_)
        if (req.location == loc) mc.requirements.push_back(req.id);
    }
    sortUnique(mc.requirements);
    sortUnique(mc.locations);
    if (!ok) continue;
    if (c.kind == ModelConstraintKind::MaxFunction)
      diags_.warning(c.pos, "model constraint max-function is read but has no effect on plans (as upstream)");
    if (c.kind == ModelConstraintKind::MinFunction) {
      for (auto r : mc.requirements) {
        auto& f = m_->requirements_[r.index()].functionalities;
        f.push_back(c.model);
        sortUnique(f);
      }
    }
    if (c.kind == ModelConstraintKind::MinProperty || c.kind == ModelConstraintKind::MaxProperty) {
      for (auto r : mc.requirements)
        m_->requirements_[r.index()].propertyBounds.push_back(
            {c.model, c.property, c.kind == ModelConstraintKind::MinProperty, c.value, c.pos});
    }
    m_->modelConstraints_.push_back(std::move(mc));
  }
}

}  // namespace redplan::cp
