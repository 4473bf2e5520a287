// SPDX-License-Identifier: BSD-3-Clause
// Mission::create and the MissionBuilder steps that set up the model, the agent pool and the
// locations, then place agents at their start locations and compute distances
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

MissionResult MissionBuilder::build() {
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
  warnTimepoints();
  if (diags_.hasErrors()) return {nullptr, std::move(diags_)};
  return {std::shared_ptr<const Mission>(m_.release()), std::move(diags_)};
}

std::string MissionBuilder::hint(const std::string& name) const {
  const auto guess = suggestModelName(om(), name);
  return guess ? fmt::format(" (did you mean '{}'?)", *guess) : std::string();
}

std::string MissionBuilder::locationHint(const std::string& name) const {
  std::vector<std::string> names;
  for (const auto& l : m_->spec_.locations) names.push_back(l.name);
  return didYouMean(name, names);
}

void MissionBuilder::normaliseLegacyNames() {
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

void MissionBuilder::applyOverrides() {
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

void MissionBuilder::buildPool() {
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

void MissionBuilder::buildLocations() {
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

// Start timepoints are the minimal ones of the <=/< order (file relations plus implied
// from < to); requirements starting there name where agents start (semantics §2). Agents of a
// type are handed out in requirement order: Type#0.. to the first start requirement, and so on.
void MissionBuilder::placeAgents() {
  const auto minimal = minimalTimepoints(m_->timepoints_.size(), m_->relations_);
  for (auto& req : m_->requirements_) {
    req.start = minimal[req.from.index()] != 0;
    if (req.startCoalition && !req.start)
      diags_.error(req.pos, fmt::format("requirement {} has <start-coalition/> but is not a start requirement (its start "
                                        "is ordered after the mission start): only agents that start can start docked",
                                        req.fileIds.front()));
  }

  for (const auto& e : m_->pool_) {
    std::uint32_t next = 0;
    std::vector<LocationId> startOf(e.count);
    std::vector<RequirementId> startReqOf(e.count);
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
      if (next + want > e.count && !warned) {
        warned = true;
        diags_.warning(req.pos, fmt::format("start requirements name more {} agents than the pool has ({}): this "
                                            "requirement gets {} of the {} it names", e.name, e.count,
                                            e.count - std::min(next, e.count), want));
      }
      for (std::uint32_t k = 0; k < want && next < e.count; ++k) {
        startReqOf[next] = req.id;
        startOf[next++] = req.location;
      }
    }
    for (std::uint32_t i = 0; i < e.count; ++i) {
      Agent a;
      a.id = AgentId(static_cast<std::int32_t>(m_->agents_.size()));
      a.type = e.id;
      a.instance = i;
      a.name = fmt::format("{}#{}", e.name, i);
      a.mobile = e.mobile;
      a.start = startOf[i];
      a.startRequirement = startReqOf[i];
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
    if (e.mobile && !(v > 0)) checkVelocity(e, v);
    m_->velocities_.push_back(v);
    Eigen::MatrixXd t = m_->distances_;
    if (v > 0) t /= v;
    else t.setConstant(std::numeric_limits<double>::infinity());
    t.diagonal().setZero();
    m_->travelTimes_.push_back(std::move(t));
  }
}

// A mobile type that cannot move would make every leg infinitely long; the model would then clamp
// it to its time horizon and report a "plan" with a leg of years. Say where the value came from.
void MissionBuilder::checkVelocity(const PoolEntry& e, double v) {
  const PropertyOverride* set = nullptr;
  for (const auto& o : m_->overrides_)
    if (o.subject == e.type && o.property == orgmodel::vocab::kNominalVelocity) set = &o;
  if (set) {
    diags_.error(set->pos, fmt::format("mobile agent type {} gets nominalVelocity = {} from this override; a mobile "
                                       "type needs a velocity above 0 m/s", e.name, v));
    return;
  }
  const bool given = orgmodel::atomicProperty(om(), e.type, orgmodel::vocab::kNominalVelocity, -1.0) != -1.0;
  diags_.error(e.pos, fmt::format("mobile agent type {} has {} in the organisation model {}; a mobile type needs a "
                                  "velocity above 0 m/s (set nominalVelocity in the model or override it in the mission)",
                                  e.name, given ? fmt::format("nominalVelocity = {}", v) : std::string("no nominalVelocity"),
                                  om().source.empty() ? om().iri : om().source));
}

void MissionBuilder::warnTimepoints() {
  if (diags_.hasErrors()) return;  // requirements that failed to build would look like missing uses
  std::vector<char> byRequirement(m_->timepoints_.size(), 0);
  std::vector<std::string> requirementNames;
  for (const auto& r : m_->requirements_) byRequirement[r.from.index()] = byRequirement[r.to.index()] = 1;
  for (const auto& t : m_->timepoints_)
    if (byRequirement[t.id.index()]) requirementNames.push_back(t.name);
  for (const auto& t : m_->timepoints_)
    if (!byRequirement[t.id.index()])
      diags_.warning(t.pos, fmt::format("timepoint '{}' is used only in temporal constraints, by no requirement{}",
                                        t.name, didYouMean(t.name, requirementNames)));
  // Start requirements name where agents start and are not scored in SAF; a requirement whose start
  // no constraint orders after the mission start becomes one silently unless we say so. The
  // mission start is the start timepoint of the first start requirement in the file.
  const Requirement* first = nullptr;
  for (const auto& r : m_->requirements_)
    if (r.start && (!first || r.pos.line < first->pos.line)) first = &r;
  if (!first) return;
  std::vector<std::string> allNames;
  for (const auto& t : m_->timepoints_) allNames.push_back(t.name);
  for (const auto& r : m_->requirements_)
    if (r.start && r.from != first->from)
      // A misspelt timepoint (T2 for t2) is unordered and lands here: suggest the one meant.
      diags_.warning(r.pos, fmt::format("requirement {} starts at timepoint '{}'{}, which no temporal constraint orders "
                                        "after the mission start '{}': it is read as a start requirement (it says "
                                        "where agents start and is not scored in SAF); add '{} < {}' if it is a task",
                                        r.fileIds.front(), m_->timepoints_[r.from.index()].name,
                                        didYouMean(m_->timepoints_[r.from.index()].name, allNames),
                                        m_->timepoints_[first->from.index()].name,
                                        m_->timepoints_[first->from.index()].name,
                                        m_->timepoints_[r.from.index()].name));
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
