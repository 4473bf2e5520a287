// SPDX-License-Identifier: BSD-3-Clause
// Reasons a mission has no plan that need no search (see infeasibility.hpp).
#include "cp/mission/infeasibility.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <set>

#include "orgmodel/agent_pool.hpp"
#include "orgmodel/agent_properties.hpp"
#include "orgmodel/support.hpp"
#include "orgmodel/vocabulary.hpp"

namespace redplan::cp {

const char* toString(MissionElement::Kind kind) {
  switch (kind) {
    case MissionElement::Kind::Requirement: return "requirement";
    case MissionElement::Kind::ModelConstraint: return "model-constraint";
    case MissionElement::Kind::Relation: return "temporal-constraint";
    case MissionElement::Kind::Duration: return "duration";
  }
  return "requirement";
}

std::size_t specIndexOfRequirement(const MissionSpec& spec, int fileId) {
  for (std::size_t i = 0; i < spec.requirements.size(); ++i)
    if (spec.requirements[i].id == fileId && spec.requirements[i].active) return i;
  return spec.requirements.size();
}

namespace {

std::string reqLabel(const Mission& m, const Requirement& r) {
  return fmt::format("requirement {} at {} over [{}, {}]", r.fileIds.front(), m.location(r.location).name,
                     m.timepoint(r.from).name, m.timepoint(r.to).name);
}

/// Agents of each type that take part (have a start location).
std::vector<std::uint32_t> availableByType(const Mission& m) {
  std::vector<std::uint32_t> n(m.pool().size(), 0);
  for (const auto& a : m.agents())
    if (a.available()) ++n[a.type.index()];
  return n;
}

/// Index in spec.modelConstraints of the constraint declared at mc.pos (the builder keeps the file's order).
std::size_t specIndexOfModelConstraint(const MissionSpec& spec, const ModelConstraint& mc) {
  for (std::size_t i = 0; i < spec.modelConstraints.size(); ++i) {
    const auto& p = spec.modelConstraints[i].pos;
    if (p.line == mc.pos.line && p.column == mc.pos.column && spec.modelConstraints[i].kind == mc.kind &&
        spec.modelConstraints[i].model == mc.model && spec.modelConstraints[i].value == mc.value)
      return i;
  }
  return spec.modelConstraints.size();
}

}  // namespace

std::vector<InfeasibilityReason> reasonsBeforeSearch(const Mission& m) {
  std::vector<InfeasibilityReason> out;
  const auto& model = *m.model();
  const auto available = availableByType(m);
  auto add = [&](const Requirement& r, std::string kind, std::string message) {
    InfeasibilityReason reason;
    reason.kind = std::move(kind);
    reason.message = std::move(message);
    reason.pos = r.pos;
    reason.element = {MissionElement::Kind::Requirement, specIndexOfRequirement(m.spec(), r.fileIds.front())};
    out.push_back(std::move(reason));
  };
  // Carrying capacity of the agents that can move: none at all makes every immobile agent stay put.
  double capacity = 0;
  bool anyMobile = false;
  for (const auto& a : m.agents()) {
    if (!a.available() || !a.mobile) continue;
    anyMobile = true;
    capacity += orgmodel::atomicProperty(model, m.poolEntry(a.type).type, orgmodel::vocab::kTransportCapacity, 0.0);
  }
  for (const auto& r : m.requirements()) {
    // The most a requirement can get: every available agent within its maxima. Support only grows
    // with more agents, so if this group lacks a functionality, every composition lacks it.
    orgmodel::ModelPool most;
    for (const auto& e : m.pool())
      if (auto n = std::min(available[e.id.index()], r.maxCount[e.id.index()]); n > 0) most[e.type] = n;
    std::vector<std::string> missing;
    for (const auto& f : r.functionalities)
      if (!orgmodel::hasFunctionality(model, most, f)) missing.push_back(model.shortName(f));
    const std::set<orgmodel::Iri> all(r.functionalities.begin(), r.functionalities.end());
    const std::string group = most.empty() ? std::string("none") : orgmodel::formatModelPool(most, model);
    if (!missing.empty())
      add(r, "unprovidable", fmt::format("{} asks for {}, which no composition of the available agents ({}) provides",
                                         reqLabel(m, r), fmt::join(missing, ", "), group));
    else if (!all.empty() && !orgmodel::efficacy(model, most, all)) {
      std::vector<std::string> names;
      for (const auto& f : r.functionalities) names.push_back(model.shortName(f));
      add(r, "unprovidable", fmt::format("{} asks for {} together, which no composition of the available agents ({}) "
                                         "provides", reqLabel(m, r), fmt::join(names, ", "), group));
    }
    for (const auto& e : m.pool()) {
      const auto want = r.minCount[e.id.index()], have = available[e.id.index()];
      if (want > have)
        add(r, "too-few-agents", fmt::format("{} needs {} {} agents, but only {} of the pool {} (an agent takes part "
                                             "only if a start requirement names it)", reqLabel(m, r), want, e.name,
                                             have, have == 1 ? "is available" : "are available"));
      if (r.start || e.mobile || want == 0 || capacity > 0) continue;
      std::uint32_t here = 0;
      for (const auto& a : m.agents())
        if (a.type == e.id && a.available() && a.start == r.location) ++here;
      if (want > here && want <= have)
        add(r, "no-carrier", fmt::format("{} needs {} {} there, {} of them must be carried from elsewhere, and no "
                                         "available agent can carry ({})", reqLabel(m, r), want, e.name, want - here,
                                         anyMobile ? "the mobile agents have no transport capacity"
                                                   : "no available agent is mobile"));
    }
  }
  // Max-access: every agent that serves a requirement at L without starting at L arrives at L at
  // least once (its route starts at its start location), whatever the timepoint order or the legs.
  for (const auto& mc : m.modelConstraints()) {
    if (mc.kind != ModelConstraintKind::MaxAccess) continue;
    std::vector<bool> ofType(m.pool().size(), false);
    for (const auto& e : m.pool()) ofType[e.id.index()] = model.isSubClassOf(e.type, mc.model);
    for (auto l : mc.locations) {
      std::uint32_t here = 0;  // agents of the type that start at l need not arrive there
      for (const auto& a : m.agents())
        if (a.available() && ofType[a.type.index()] && a.start == l) ++here;
      for (const auto& r : m.requirements()) {
        if (r.start || r.location != l) continue;
        std::uint32_t need = 0;
        for (const auto& e : m.pool())
          if (ofType[e.id.index()]) need += std::min(r.minCount[e.id.index()], available[e.id.index()]);
        if (need <= here || need - here <= static_cast<std::uint32_t>(mc.value)) continue;
        InfeasibilityReason reason;
        reason.kind = "too-many-arrivals";
        reason.message = fmt::format("{} needs {} {} agents there and {} of them start{} there, so at least {} "
                                     "arrive, but max-access allows {} arrival{} of {} at {}",
                                     reqLabel(m, r), need, model.shortName(mc.model), here, here == 1 ? "s" : "",
                                     need - here, mc.value, mc.value == 1 ? "" : "s", model.shortName(mc.model),
                                     m.location(l).name);
        reason.pos = mc.pos;
        reason.element = {MissionElement::Kind::ModelConstraint, specIndexOfModelConstraint(m.spec(), mc)};
        out.push_back(std::move(reason));
      }
    }
  }
  return out;
}

MissionSpec withoutElements(const MissionSpec& spec, const std::vector<MissionElement>& drop) {
  auto dropped = [&](MissionElement::Kind kind, std::size_t i) {
    return std::find(drop.begin(), drop.end(), MissionElement{kind, i}) != drop.end();
  };
  MissionSpec out = spec;
  out.requirements.clear();
  out.modelConstraints.clear();
  out.relations.clear();
  out.durations.clear();
  std::set<std::string> goneIds;
  for (std::size_t i = 0; i < spec.requirements.size(); ++i) {
    if (dropped(MissionElement::Kind::Requirement, i)) goneIds.insert(std::to_string(spec.requirements[i].id));
    else out.requirements.push_back(spec.requirements[i]);
  }
  for (std::size_t i = 0; i < spec.modelConstraints.size(); ++i) {
    if (dropped(MissionElement::Kind::ModelConstraint, i)) continue;
    auto c = spec.modelConstraints[i];
    std::erase_if(c.references, [&](const std::string& ref) { return goneIds.count(ref) > 0; });
    if (!c.references.empty()) out.modelConstraints.push_back(std::move(c));
  }
  for (std::size_t i = 0; i < spec.relations.size(); ++i)
    if (!dropped(MissionElement::Kind::Relation, i)) out.relations.push_back(spec.relations[i]);
  for (std::size_t i = 0; i < spec.durations.size(); ++i)
    if (!dropped(MissionElement::Kind::Duration, i)) out.durations.push_back(spec.durations[i]);
  return out;
}

std::string describe(const MissionSpec& spec, const MissionElement& e) {
  switch (e.kind) {
    case MissionElement::Kind::Requirement: {
      const auto& r = spec.requirements.at(e.index);
      std::vector<std::string> asks;
      for (const auto& res : r.resources) {
        const auto cut = res.model.find_last_of("#/");
        const std::string name = cut == std::string::npos ? res.model : res.model.substr(cut + 1);
        asks.push_back(res.maxCount ? fmt::format("{} {}..{}", name, res.minCount, *res.maxCount)
                                    : fmt::format("{} >= {}", name, res.minCount));
      }
      return fmt::format("requirement {} at {} over [{}, {}] ({})", r.id, r.location, r.from, r.to,
                         asks.empty() ? std::string("nothing") : fmt::format("{}", fmt::join(asks, ", ")));
    }
    case MissionElement::Kind::ModelConstraint: {
      const auto& c = spec.modelConstraints.at(e.index);
      const auto cut = c.model.find_last_of("#/");
      return fmt::format("model constraint {} on {}{} over {}", toString(c.kind),
                         cut == std::string::npos ? c.model : c.model.substr(cut + 1),
                         c.hasValue ? fmt::format(" = {}", c.value) : std::string(), fmt::join(c.references, ", "));
    }
    case MissionElement::Kind::Relation: {
      const auto& r = spec.relations.at(e.index);
      return fmt::format("temporal constraint {} {} {}", r.lhs, toString(r.kind), r.rhs);
    }
    case MissionElement::Kind::Duration: {
      const auto& d = spec.durations.at(e.index);
      return fmt::format("duration of [{}, {}] in [{}, {}] s", d.from, d.to, d.min ? fmt::format("{}", *d.min) : "0",
                         d.max ? fmt::format("{}", *d.max) : "inf");
    }
  }
  return "";
}

}  // namespace redplan::cp
