// SPDX-License-Identifier: BSD-3-Clause
// Component table and compiled requirements (plan_structure.hpp). The required classes come from
// the organisation model's flattened requirement (the support semantics of orgmodel/); which
// instances count for a class is recomputed here from the agent types' resources.
#include "sim/plan_structure.hpp"

#include <fmt/format.h>

#include <set>

#include "cp/plan/plan_index.hpp"
#include "cp/plan/scoring.hpp"
#include "cp/plan/verifier.hpp"
#include "orgmodel/reliability.hpp"
#include "orgmodel/support.hpp"

namespace redplan::sim {
namespace {

std::string shortName(const orgmodel::Iri& iri) {
  const auto cut = iri.find_last_of("#/");
  return cut == std::string::npos ? iri : iri.substr(cut + 1);
}

orgmodel::FailureModel modelOf(const orgmodel::OrganizationModel& om, const orgmodel::Iri& cls,
                               const orgmodel::FailureModel& fallback) {
  const auto* fm = orgmodel::failureModelOf(om, cls);
  return fm ? *fm : fallback;
}

}  // namespace

ComponentTable ComponentTable::build(const cp::Mission& mission, const orgmodel::FailureModel& defaultModel) {
  const auto& om = *mission.model();
  ComponentTable table;
  for (const auto& agent : mission.agents()) {
    table.offset.push_back(table.components.size());
    const auto& typeIri = mission.poolEntry(agent.type).type;
    const auto& typeName = mission.poolEntry(agent.type).name;
    auto it = om.agentTypes.find(typeIri);
    if (it == om.agentTypes.end()) continue;
    for (const auto& [cls, count] : it->second.resources) {
      const auto model = modelOf(om, cls, defaultModel);
      for (std::uint32_t k = 0; k < count; ++k) {
        table.components.push_back(Component{cls, model,
                                             fmt::format("{} of {}", shortName(cls), agent.name),
                                             fmt::format("{} ({})", shortName(cls), typeName)});
      }
    }
  }
  table.offset.push_back(table.components.size());
  return table;
}

CompiledPlan compilePlan(const cp::Mission& mission, const cp::Plan& plan, const ComponentTable& table,
                         const cp::Mission& original, const AgentResolver& resolve, double origin) {
  const auto& om = *mission.model();
  const orgmodel::FailureModel fallback = orgmodel::ReliabilityOptions{}.defaultModel;
  cp::PlanIndex index(mission, plan);
  CompiledPlan out;
  out.horizon = index.horizon();
  for (const auto& r : mission.requirements()) {
    if (r.start) continue;  // start requirements only place agents (docs/semantics-notes.md)
    const auto* ra = index.assignment(r.id);
    if (ra == nullptr || !ra->satisfied) continue;
    SimRequirement s;
    s.id = r.id;
    s.fileIds = r.fileIds;
    s.label = cp::describeRequirement(mission, r);
    const double ts = index.time(r.from).value_or(0.0);
    const double te = std::max(ts, index.time(r.to).value_or(ts));
    s.ts = ts + origin;
    s.te = te + origin;
    std::vector<AgentId> local;
    orgmodel::ModelPool pool;
    for (const auto& name : ra->agents) {
      const auto a = index.agent(name);
      const auto o = resolve(name);
      if (!a.valid() || !o.valid()) continue;
      local.push_back(a);
      s.agents.push_back(o);
      pool[mission.poolEntry(mission.agent(a).type).type] += 1;
    }
    s.predicted = cp::requirementReliability(mission, r, local, ts, te);
    orgmodel::ModelPool named;
    for (std::size_t t = 0; t < r.minCount.size(); ++t)
      if (r.minCount[t] > 0) named[mission.pool()[t].type] = r.minCount[t];
    const std::set<orgmodel::Iri> fs(r.functionalities.begin(), r.functionalities.end());
    for (const auto& [cls, req] : orgmodel::requirementOf(om, fs, named)) {
      if (req == 0) continue;
      ClassNeed need;
      need.cls = cls;
      need.required = req;
      need.model = modelOf(om, cls, fallback);
      for (auto o : s.agents) {
        const auto& type = original.poolEntry(original.agent(o).type).type;
        if (om.isSubClassOf(type, cls)) ++need.bodies;
        for (std::size_t k = table.offset[o.index()]; k < table.offset[o.index() + 1]; ++k)
          if (om.isSubClassOf(table.components[k].cls, cls)) need.instances.push_back(k);
      }
      need.available = static_cast<std::uint32_t>(need.instances.size()) + need.bodies;
      s.needs.push_back(std::move(need));
    }
    out.requirements.push_back(std::move(s));
  }
  return out;
}

CompiledPlan compilePlan(const cp::Mission& mission, const cp::Plan& plan, const ComponentTable& table) {
  cp::PlanIndex index(mission, plan);
  return compilePlan(mission, plan, table, mission, [&](const std::string& n) { return index.agent(n); }, 0.0);
}

}  // namespace redplan::sim
