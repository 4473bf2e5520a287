// SPDX-License-Identifier: BSD-3-Clause
// Verifier checks of requirement assignments (semantics §3.2: cardinalities, functional support,
// property bounds, presence over the whole interval) and of model constraints (§2, paper
// readings by default, upstream readings with templ-compat).
#include <fmt/format.h>

#include <algorithm>
#include <set>

#include "cp/plan/verifier_context.hpp"
#include "orgmodel/agent_pool.hpp"
#include "orgmodel/agent_properties.hpp"
#include "orgmodel/support.hpp"

namespace redplan::cp::detail {
namespace {

orgmodel::ModelPool poolOf(const Mission& m, const std::vector<AgentId>& agents) {
  orgmodel::ModelPool pool;
  for (auto a : agents) pool[m.poolEntry(m.agent(a).type).type] += 1;
  return pool;
}

bool presentDuring(const AgentRoute* route, const std::string& location, double ts, double te) {
  if (route == nullptr) return false;
  for (const auto& s : route->stays) {
    if (s.location != location) continue;
    if (s.arrival <= ts + kTimeTolerance && (!s.departure || *s.departure >= te - kTimeTolerance)) return true;
  }
  return false;
}

std::string joinIds(const Mission& m, const std::vector<RequirementId>& rs) {
  std::string out;
  for (auto r : rs) {
    const auto& req = m.requirement(r);
    const int id = req.fileIds.empty() ? r.value : *std::min_element(req.fileIds.begin(), req.fileIds.end());
    if (!out.empty()) out += ',';
    out += std::to_string(id);
  }
  return out;
}

}  // namespace

void checkAssignments(const VerifyContext& ctx) {
  const auto& m = ctx.mission;
  const auto& model = *m.model();
  for (const auto& r : m.requirements()) {
    const auto* ra = ctx.index.assignment(r.id);
    const std::string what = describeRequirement(m, r);
    if (ra == nullptr) {
      if (!ctx.options.allowPartial) ctx.add(ViolationKind::Unsatisfied, what + ": missing from the plan");
      continue;
    }
    if (!ra->satisfied) {
      if (!ctx.options.allowPartial) {
        ctx.add(ViolationKind::Unsatisfied, what + ": marked unsatisfied, but allow-partial is off");
      }
      continue;
    }
    const auto agents = ctx.assigned(r.id);
    std::vector<std::uint32_t> counts(m.pool().size(), 0);
    for (auto a : agents) {
      counts[m.agent(a).type.index()] += 1;
      if (!m.agent(a).available()) {
        ctx.add(ViolationKind::UnavailableAgent,
                fmt::format("{}: {} is assigned but no start requirement names it", what, m.agent(a).name));
      }
    }
    for (const auto& pe : m.pool()) {
      const auto c = counts[pe.id.index()];
      const auto lo = pe.id.index() < r.minCount.size() ? r.minCount[pe.id.index()] : 0u;
      const auto hi = pe.id.index() < r.maxCount.size() ? r.maxCount[pe.id.index()] : pe.count;
      if (c < lo) ctx.add(ViolationKind::Cardinality, fmt::format("{}: {} {} assigned, at least {} required", what, c, pe.name, lo));
      if (c > hi) ctx.add(ViolationKind::Cardinality, fmt::format("{}: {} {} assigned, at most {} allowed", what, c, pe.name, hi));
    }
    const auto pool = poolOf(m, agents);
    for (const auto& f : r.functionalities) {
      if (!orgmodel::hasFunctionality(model, pool, f)) {
        ctx.add(ViolationKind::FunctionalSupport,
                fmt::format("{}: {} not supported by the assigned agents (support {:.3g}, 1 required)", what,
                            model.shortName(f), orgmodel::support(model, pool, f)));
      }
    }
    for (const auto& pb : r.propertyBounds) {
      double value = 0.0;
      for (auto a : agents) {
        const auto& type = m.poolEntry(m.agent(a).type).type;
        if (orgmodel::hasFunctionality(model, {{type, 1}}, pb.functionality)) {
          value += orgmodel::atomicProperty(model, type, pb.property, 0.0);
        }
      }
      const bool ok = pb.isMin ? value >= pb.value - 1e-9 : value <= pb.value + 1e-9;
      if (!ok) {
        ctx.add(ViolationKind::PropertyBound,
                fmt::format("{}: {} of the {} providers is {:g}, {} {:g} required", what, model.shortName(pb.property),
                            model.shortName(pb.functionality), value, pb.isMin ? "at least" : "at most", pb.value));
      }
    }
    const auto ts = ctx.index.time(r.from), te = ctx.index.time(r.to);
    if (!ts || !te) continue;
    const auto& loc = m.location(r.location).name;
    for (auto a : agents) {
      // an available agent without a route stays at its start location for the whole mission
      const auto* route = ctx.index.route(a);
      const bool present = route != nullptr ? presentDuring(route, loc, *ts, *te)
                                            : m.agent(a).available() && m.agent(a).start == r.location;
      if (!present) {
        ctx.add(ViolationKind::Presence, fmt::format("{}: {} is not at {} during the whole [{}, {}]", what,
                                                     m.agent(a).name, loc, seconds(*ts), seconds(*te)));
      }
    }
  }
}

void checkModelConstraints(const VerifyContext& ctx) {
  const auto& m = ctx.mission;
  const auto& model = *m.model();
  const bool compat = ctx.options.templCompat;
  for (const auto& mc : m.modelConstraints()) {
    const std::string head = fmt::format("model constraint {} {}{} over {} ({}:{})", toString(mc.kind),
                                         model.shortName(mc.model),
                                         mc.value != 0 ? fmt::format(" {:g}", mc.value) : std::string(),
                                         mc.locations.empty() ? "requirements " + joinIds(m, mc.requirements)
                                                              : std::string("locations"),
                                         mc.pos.file, mc.pos.line);
    auto ofType = [&](AgentId a) { return model.isSubClassOf(m.poolEntry(m.agent(a).type).type, mc.model); };
    // A_s^m per referenced, satisfied requirement (unsatisfied ones impose nothing).
    std::vector<std::pair<RequirementId, std::set<AgentId>>> sets;
    for (auto r : mc.requirements) {
      if (!ctx.satisfied(r)) continue;
      std::set<AgentId> s;
      for (auto a : ctx.assigned(r)) {
        if (ofType(a)) s.insert(a);
      }
      sets.emplace_back(r, std::move(s));
    }
    const auto n = static_cast<std::size_t>(mc.value);
    auto fail = [&](const std::string& detail) { ctx.add(ViolationKind::ModelConstraint, head + ": " + detail); };
    auto name = [&](RequirementId r) { return describeRequirement(m, m.requirement(r)); };
    std::set<AgentId> all;
    for (const auto& [r, s] : sets) all.insert(s.begin(), s.end());
    switch (mc.kind) {
      case ModelConstraintKind::MinCard:
      case ModelConstraintKind::MaxCard: {
        const bool isMin = mc.kind == ModelConstraintKind::MinCard;
        if (compat) {
          if (isMin ? all.size() < n : all.size() > n) fail(fmt::format("{} distinct agents over the union", all.size()));
        } else {
          for (const auto& [r, s] : sets) {
            if (isMin ? s.size() < n : s.size() > n) fail(fmt::format("{} has {}", name(r), s.size()));
          }
        }
        break;
      }
      case ModelConstraintKind::AllDistinct: {
        std::size_t total = 0;
        for (const auto& [r, s] : sets) total += s.size();
        if (total != all.size()) fail("an agent serves more than one of the requirements");
        break;
      }
      case ModelConstraintKind::MinDistinct:
      case ModelConstraintKind::MaxDistinct: {
        const bool isMin = mc.kind == ModelConstraintKind::MinDistinct;
        for (std::size_t i = 0; i < sets.size(); ++i) {
          for (std::size_t j = i + 1; j < sets.size(); ++j) {
            const auto& a = sets[i].second;
            const auto& b = sets[j].second;
            std::size_t d = 0;
            if (compat) {
              std::vector<AgentId> diff;
              std::set_symmetric_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(diff));
              d = diff.size();
            } else {
              d = a.size() > b.size() ? a.size() - b.size() : b.size() - a.size();
            }
            if (isMin ? d < n : d > n) {
              fail(fmt::format("{} and {} differ by {}", name(sets[i].first), name(sets[j].first), d));
            }
          }
        }
        break;
      }
      case ModelConstraintKind::AllEqual:
      case ModelConstraintKind::MinEqual:
      case ModelConstraintKind::MaxEqual: {
        if (sets.empty()) break;
        std::set<AgentId> common = sets.front().second;
        bool equal = true;
        for (const auto& [r, s] : sets) {
          std::set<AgentId> next;
          std::set_intersection(common.begin(), common.end(), s.begin(), s.end(), std::inserter(next, next.end()));
          common = std::move(next);
          equal = equal && s == sets.front().second;
        }
        if (mc.kind == ModelConstraintKind::AllEqual && !equal) fail("the requirements do not share the same agents");
        if (mc.kind == ModelConstraintKind::MinEqual && common.size() < n) fail(fmt::format("{} agents in all of them", common.size()));
        if (mc.kind == ModelConstraintKind::MaxEqual && common.size() > n) fail(fmt::format("{} agents in all of them", common.size()));
        break;
      }
      case ModelConstraintKind::MinAccess:
      case ModelConstraintKind::MaxAccess: {
        for (auto l : mc.locations) {
          const auto& loc = m.location(l).name;
          std::size_t arrivals = 0;
          for (const auto& route : ctx.plan.agents) {
            const auto a = ctx.index.agent(route.agent);
            if (!a.valid() || !ofType(a)) continue;
            for (std::size_t k = 1; k < route.stays.size(); ++k) arrivals += route.stays[k].location == loc ? 1 : 0;
          }
          const bool isMin = mc.kind == ModelConstraintKind::MinAccess;
          if (isMin ? arrivals < n : arrivals > n) fail(fmt::format("{} arrivals at {}", arrivals, loc));
        }
        break;
      }
      case ModelConstraintKind::MinFunction:
      case ModelConstraintKind::MinProperty:
      case ModelConstraintKind::MaxProperty:
        break;  // folded into the requirements by the mission (F_s, property bounds), checked there
      case ModelConstraintKind::MaxFunction:
        break;  // undefined by the semantics (ignored upstream too); the mission reader warns
    }
  }
}

}  // namespace redplan::cp::detail
