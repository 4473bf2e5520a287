// SPDX-License-Identifier: BSD-3-Clause
// Mission::create: turns a MissionSpec into the immutable Mission, validating every element and
// collecting all errors (up to the cap) instead of stopping at the first. The order of the steps
// is the order of dependence: model (overrides) -> pool -> locations -> timepoints ->
// requirements (merged) -> constraints -> agent placement -> distances.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "cp/mission/distances.hpp"
#include "cp/mission/mission.hpp"
#include "cp/mission/mission_names.hpp"
#include "cp/mission/start_timepoints.hpp"
#include "orgmodel/agent_properties.hpp"
#include "orgmodel/mobility.hpp"
#include "orgmodel/vocabulary.hpp"

namespace redplan::cp {

class MissionBuilder {
 public:
  MissionBuilder(const MissionSpec& spec, std::shared_ptr<const orgmodel::OrganizationModel> model,
                 const MissionOptions& options)
      : m_(new Mission()), base_(std::move(model)) {
    m_->spec_ = spec;
    m_->options_ = options;
    m_->name_ = spec.name;
    m_->baseModel_ = base_;
  }

  MissionResult build() {
    if (!base_) {
      diags_.error(m_->spec_.organizationModelPos, "no organisation model is available for the mission");
      return {nullptr, std::move(diags_)};
    }
    m_->model_ = base_;
    normaliseLegacyNames();
    applyOverrides();
    buildPool();
    buildLocations();
    buildRequirements();
    buildRelations();
    buildModelConstraints();
    placeAgents();
    computeDistances();
    warnUnused();
    if (diags_.hasErrors()) return {nullptr, std::move(diags_)};
    return {std::shared_ptr<const Mission>(m_.release()), std::move(diags_)};
  }

 private:
  const orgmodel::OrganizationModel& om() const { return *m_->model_; }
  SourcePos pos(const SourcePos& p) const { return p; }

  bool isAgentType(const std::string& iri) const { return om().agentTypes.count(iri) > 0; }
  bool isFunctionality(const std::string& iri) const { return om().functionalities.count(iri) > 0; }
  std::string shortName(const std::string& iri) const { return om().shortName(iri); }
  std::string hint(const std::string& name) const {
    const auto guess = suggestModelName(om(), name);
    return guess ? fmt::format(" (did you mean '{}'?)", *guess) : std::string();
  }

  // Old functionality names (TransportService, LogisticHub) -> current ones, when the model
  // only knows the current name.
  void normaliseLegacyNames() {
    auto fix = [&](std::string& iri, const SourcePos& p) {
      if (isAgentType(iri) || isFunctionality(iri)) return;
      if (auto current = currentNameOfLegacy(iri); current && isFunctionality(*current)) {
        diags_.warning(p, fmt::format("legacy functionality name '{}' read as '{}'", shortName(iri),
                                      shortName(*current)));
        iri = *current;
      }
    };
    for (auto& r : m_->spec_.requirements)
      for (auto& res : r.resources) fix(res.model, res.pos);
    for (auto& c : m_->spec_.modelConstraints) fix(c.model, c.pos);
  }

  void applyOverrides() {
    auto copy = std::make_shared<orgmodel::OrganizationModel>(*base_);
    for (const auto& o : m_->spec_.overrides) {
      auto it = copy->agentTypes.find(o.subject);
      if (it == copy->agentTypes.end()) {
        diags_.error(o.pos, fmt::format("override subject '{}' is not an agent type of the organisation model{}",
                                        o.subject, hint(o.subject)));
        continue;
      }
      if (o.property.empty()) {
        diags_.error(o.pos, fmt::format("override of '{}' names no property", base_->shortName(o.subject)));
        continue;
      }
      it->second.properties[o.property] = o.value;
      m_->overrides_.push_back({o.subject, o.property, o.value, o.pos});
    }
    m_->model_ = copy;
  }

  void buildPool() {
    std::map<std::string, SourcePos> seen;
    for (const auto& p : m_->spec_.pool) {
      if (!isAgentType(p.model)) {
        diags_.error(p.pos, fmt::format("pool entry '{}' is not an agent type of the organisation model{}",
                                        p.model, hint(p.model)));
        continue;
      }
      if (auto [it, fresh] = seen.emplace(p.model, p.pos); !fresh) {
        diags_.error(p.pos, fmt::format("agent type {} appears twice in the pool (first at line {})",
                                        shortName(p.model), it->second.line));
        continue;
      }
      if (p.count < 0) {
        diags_.error(p.pos, fmt::format("agent type {} has a negative pool count {}", shortName(p.model), p.count));
        continue;
      }
      PoolEntry e;
      e.id = AgentTypeId(static_cast<std::int32_t>(m_->pool_.size()));
      e.type = p.model;
      e.name = shortName(p.model);
      e.count = static_cast<std::uint32_t>(p.count);
      e.mobile = orgmodel::isMobileType(om(), p.model);
      e.pos = p.pos;
      m_->pool_.push_back(e);
    }
    if (!m_->spec_.pool.empty() && std::all_of(m_->pool_.begin(), m_->pool_.end(),
                                               [](const PoolEntry& e) { return e.count == 0; }) &&
        !diags_.hasErrors())
      diags_.error(m_->spec_.pool.front().pos, "the agent pool is empty: every pool count is 0");
    if (m_->spec_.pool.empty()) diags_.error({m_->spec_.file, 0, 0}, "the mission declares no agent pool (<resources>)");
  }

  void buildLocations() {
    std::map<std::string, SourcePos> seen;
    const MissionSpec::LocationItem* first = nullptr;
    for (const auto& l : m_->spec_.locations) {
      if (auto [it, fresh] = seen.emplace(l.name, l.pos); !fresh) {
        diags_.error(l.pos, fmt::format("location '{}' is declared twice (first at line {})", l.name, it->second.line));
        continue;
      }
      Location loc;
      loc.id = LocationId(static_cast<std::int32_t>(m_->locations_.size()));
      loc.name = l.name;
      loc.kind = l.kind;
      loc.x = l.x, loc.y = l.y, loc.z = l.z;
      loc.latitude = l.latitude, loc.longitude = l.longitude;
      loc.pos = l.pos;
      if (l.kind == CoordinateKind::LatLong) {
        if (l.radiusName == "moon") loc.radius = kMoonRadius;
        else if (l.radiusName == "earth") loc.radius = kEarthRadius;
        else diags_.error(l.pos, fmt::format("location '{}' has unknown body radius '{}' (expected moon or earth)",
                                             l.name, l.radiusName));
        if (std::abs(l.latitude) > 90 || std::abs(l.longitude) > 360)
          diags_.error(l.pos, fmt::format("location '{}' has latitude/longitude ({}, {}) out of range", l.name,
                                          l.latitude, l.longitude));
      }
      if (!first) {
        first = &l;
      } else if (first->kind != l.kind) {
        diags_.error(l.pos, fmt::format("location '{}' uses {} coordinates but location '{}' uses {} ones", l.name,
                                        l.kind == CoordinateKind::LatLong ? "latitude/longitude" : "cartesian",
                                        first->name,
                                        first->kind == CoordinateKind::LatLong ? "latitude/longitude" : "cartesian"));
      } else if (l.kind == CoordinateKind::LatLong && l.radiusName != first->radiusName) {
        diags_.error(l.pos, fmt::format("location '{}' lies on body '{}' but location '{}' on '{}'", l.name,
                                        l.radiusName, first->name, first->radiusName));
      }
      m_->locations_.push_back(loc);
    }
  }

  TimepointIndex timepoint(const std::string& name, const SourcePos& p) {
    auto it = timepointIndex_.find(name);
    if (it != timepointIndex_.end()) return it->second;
    TimepointIndex id(static_cast<std::int32_t>(m_->timepoints_.size()));
    m_->timepoints_.push_back({id, name, p});
    timepointIndex_.emplace(name, id);
    return id;
  }

  // The resources of one file requirement applied to a (possibly shared) merged requirement.
  void addResources(const MissionSpec::RequirementItem& r, Requirement& req, bool fresh) {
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

  std::string shortNameOr(const std::string& iri) const {
    return (isAgentType(iri) || isFunctionality(iri)) ? shortName(iri) : iri;
  }

  void buildRequirements() {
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
        diags_.error(r.locationPos, fmt::format("requirement {} refers to unknown location '{}'", r.id, r.location));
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
      req.fileIds.push_back(r.id);
      fileIdToReq_[r.id] = req.id;
    }
    for (auto& req : m_->requirements_) sortUnique(req.functionalities);
  }

  template <class T>
  static void sortUnique(std::vector<T>& v) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
  }

  void buildRelations() {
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

  void buildModelConstraints();
  void placeAgents();
  void computeDistances();
  void warnUnused();

  std::unique_ptr<Mission> m_;
  std::shared_ptr<const orgmodel::OrganizationModel> base_;
  Diagnostics diags_;
  std::map<std::string, TimepointIndex> timepointIndex_;
  std::map<int, RequirementId> fileIdToReq_;
};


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
        diags_.error(c.pos, fmt::format("model constraint {} refers to unknown requirement or location '{}'", kind, ref));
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

// Start timepoints are the minimal ones of the <=/< order (file relations plus implied
// from < to); requirements starting there name where agents start (semantics §2). Agents of a
// type are handed out in requirement order: Type#0.. to the first start requirement, and so on.
void MissionBuilder::placeAgents() {
  const auto minimal = minimalTimepoints(m_->timepoints_.size(), m_->relations_);
  for (auto& req : m_->requirements_) req.start = minimal[req.from.index()] != 0;

  for (const auto& e : m_->pool_) {
    std::uint32_t next = 0;
    std::vector<LocationId> startOf(e.count);
    // Start requirements that name more agents of this type come first (a depot naming the whole
    // fleet before a customer whose interval merely is not ordered after it); ties in file order.
    std::vector<const Requirement*> starts;
    for (const auto& req : m_->requirements_)
      if (req.start && req.minCount[e.id.index()] > 0) starts.push_back(&req);
    std::stable_sort(starts.begin(), starts.end(), [&](const Requirement* a, const Requirement* b) {
      return a->minCount[e.id.index()] > b->minCount[e.id.index()];
    });
    bool warned = false;
    for (const Requirement* rp : starts) {
      const Requirement& req = *rp;
      const auto want = req.minCount[e.id.index()];
      if (next + want > e.count && !warned && next < e.count) {
        warned = true;
        diags_.warning(req.pos, fmt::format("start requirements name more {} agents than the pool has ({})", e.name,
                                            e.count));
      }
      for (std::uint32_t k = 0; k < want && next < e.count; ++k) startOf[next++] = req.location;
    }
    for (std::uint32_t i = 0; i < e.count; ++i) {
      Agent a;
      a.id = AgentId(static_cast<std::int32_t>(m_->agents_.size()));
      a.type = e.id;
      a.instance = i;
      a.name = fmt::format("{}#{}", e.name, i);
      a.mobile = e.mobile;
      a.start = startOf[i];
      m_->agents_.push_back(a);
    }
    if (next < e.count)
      diags_.warning(e.pos, fmt::format("{} of {} {} agents are in no start requirement and are not available to the "
                                        "plan", e.count - next, e.count, e.name));
  }
}

void MissionBuilder::computeDistances() {
  const auto& locs = m_->locations_;
  const std::size_t n = locs.size();
  const bool latlong = n > 0 && locs.front().kind == CoordinateKind::LatLong;
  DistanceMetric metric = m_->options_.metric;
  if (metric == DistanceMetric::Auto) metric = latlong ? DistanceMetric::GreatCircle : DistanceMetric::Euclidean;
  if (n > 0 && latlong == (metric == DistanceMetric::Euclidean))
    diags_.error(locs.front().pos, fmt::format("distance metric {} does not apply to {} locations", toString(metric),
                                               latlong ? "latitude/longitude" : "cartesian"));
  if (metric == DistanceMetric::LegacySwappedMercator)
    for (const auto& l : locs)
      if (std::abs(l.longitude) >= 90)  // it is projected as a latitude
        diags_.error(l.pos, fmt::format("distance metric legacy-swapped-mercator is undefined for location '{}': "
                                        "its longitude {} is not within (-90, 90)", l.name, l.longitude));
  m_->metric_ = metric;
  if (diags_.hasErrors()) {
    m_->distances_ = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
    return;
  }
  m_->distances_ = distanceMatrix(locs, metric);
  for (const auto& e : m_->pool_) {
    const double v = orgmodel::atomicProperty(om(), e.type, orgmodel::vocab::kNominalVelocity, 0.0);
    m_->velocities_.push_back(v);
    Eigen::MatrixXd t = m_->distances_;
    if (v > 0) t /= v;
    else t.setConstant(std::numeric_limits<double>::infinity());
    t.diagonal().setZero();
    m_->travelTimes_.push_back(std::move(t));
  }
}

void MissionBuilder::warnUnused() {
  for (const auto& l : m_->locations_)
    if (!l.used) diags_.warning(l.pos, fmt::format("location '{}' is used by no requirement", l.name));
}

MissionResult Mission::create(const MissionSpec& spec, std::shared_ptr<const orgmodel::OrganizationModel> model,
                              const MissionOptions& options) {
  return MissionBuilder(spec, std::move(model), options).build();
}

}  // namespace redplan::cp
