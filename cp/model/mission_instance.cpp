// SPDX-License-Identifier: BSD-3-Clause
// buildModelInstance: the solver view of a Mission (docs/design/model.md, "Instance"). All
// organisation-model queries the search needs are made here, once: support rows per component
// class, property rows, reliability factors with their failure models, carrying limits and docking,
// the timepoint layer order, and E_max by the rule shared with the verifier (cp/plan/scoring.hpp).
#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <numeric>
#include <set>

#include "cp/mission/mission.hpp"
#include "cp/model/model_instance.hpp"
#include "cp/model/timepoint_order.hpp"
#include "cp/plan/scoring.hpp"
#include "orgmodel/agent_properties.hpp"
#include "orgmodel/connectivity.hpp"
#include "orgmodel/reliability.hpp"
#include "orgmodel/support.hpp"

namespace redplan::cp {

namespace {

constexpr double kPropertyScale = 1000.0;  // property rows are integers in 1/1000 of the unit

}  // namespace

ModelInstanceResult buildModelInstance(std::shared_ptr<const Mission> mission, const ModelOptions& options) {
  ModelInstanceResult result;
  const Mission& m = *mission;
  const auto& model = *m.model();
  ModelInstance in;
  in.options = options;
  in.mission = mission;
  in.missionFile = m.sourceFile();
  // Types.
  std::vector<bool> limited;
  for (const auto& pe : m.pool()) {
    ModelAgentType t;
    t.iri = pe.type;
    t.name = pe.name;
    t.mobile = pe.mobile;
    t.velocity = m.velocity(pe.id);
    const auto props = orgmodel::atomicProperties(model, pe.type);
    t.capacity = static_cast<int>(std::floor(props.transportCapacity + 1e-9));
    t.demand = std::max(1, static_cast<int>(std::ceil(props.transportDemand - 1e-9)));
    t.powerWatts = props.powerConsumption;
    in.types.push_back(std::move(t));
  }
  // Carrying limits: every class some mobile type limits is one capacity dimension.
  std::set<orgmodel::Iri> classes;
  for (const auto& pe : m.pool())
    if (pe.mobile)
      if (auto it = model.agentTypes.find(pe.type); it != model.agentTypes.end())
        for (const auto& [cls, k] : it->second.transportLimits) classes.insert(cls);
  for (const auto& cls : classes) in.limitClasses.push_back(cls);
  // Docking: immobile types that only some carriers can take get a dimension "at least one
  // compatible carrier" (demand 1 per such agent, a large capacity per compatible carrier).
  std::vector<std::vector<bool>> docks;  // [immobile type][carrier type]
  std::vector<int> dockingTypes;
  if (!model.compatible.empty()) {
    for (std::size_t t = 0; t < in.types.size(); ++t) {
      if (in.types[t].mobile) continue;
      std::vector<bool> ok(in.types.size(), false);
      bool all = true;
      const auto mine = orgmodel::interfaceSlots(model, in.types[t].iri);
      for (std::size_t c = 0; c < in.types.size(); ++c) {
        if (!in.types[c].mobile) continue;
        for (const auto& [a, na] : orgmodel::interfaceSlots(model, in.types[c].iri))
          for (const auto& [b, nb] : mine)
            if (na > 0 && nb > 0 && orgmodel::interfacesCompatible(model, a, b)) ok[c] = true;
        all = all && ok[c];
      }
      if (!all) {
        dockingTypes.push_back(static_cast<int>(t));
        docks.push_back(ok);
        in.limitClasses.push_back("docking:" + in.types[t].iri);
      }
    }
  }
  constexpr int kBig = 1 << 20;
  for (std::size_t t = 0; t < in.types.size(); ++t) {
    auto& ty = in.types[t];
    const auto* at = model.agentTypes.count(ty.iri) ? &model.agentTypes.at(ty.iri) : nullptr;
    for (const auto& cls : classes) {
      int cap = 0;
      if (ty.mobile) {
        cap = ty.capacity;  // a carrier without a limit for the class adds its capacity (verifier's rule)
        if (at != nullptr)
          if (auto it = at->transportLimits.find(cls); it != at->transportLimits.end()) cap = static_cast<int>(it->second);
      }
      ty.limitCapacity.push_back(cap);
      ty.limitMember.push_back(!ty.mobile && model.isSubClassOf(ty.iri, cls) ? 1 : 0);
    }
    for (std::size_t d = 0; d < dockingTypes.size(); ++d) {
      ty.limitCapacity.push_back(ty.mobile && docks[d][t] ? kBig : 0);
      ty.limitMember.push_back(static_cast<int>(t) == dockingTypes[d] ? 1 : 0);
    }
  }
  // Locations: the used ones and every start location.
  std::map<int, int> locIndex;
  auto locOf = [&](LocationId l) {
    auto [it, fresh] = locIndex.emplace(l.value, static_cast<int>(in.locations.size()));
    if (fresh) in.locations.push_back(m.location(l).name);
    return it->second;
  };
  for (const auto& r : m.requirements()) (void)locOf(r.location);
  for (const auto& a : m.agents())
    if (a.available()) (void)locOf(a.start);
  for (const auto& mc : m.modelConstraints())
    for (auto l : mc.locations) (void)locOf(l);
  std::vector<LocationId> back(in.locations.size());
  for (const auto& [id, idx] : locIndex) back[static_cast<std::size_t>(idx)] = LocationId(id);
  in.distance.assign(in.locations.size(), std::vector<double>(in.locations.size(), 0.0));
  for (std::size_t a = 0; a < back.size(); ++a)
    for (std::size_t b = 0; b < back.size(); ++b) in.distance[a][b] = m.distance(back[a], back[b]).value;
  // Agents (available only).
  for (const auto& a : m.agents()) {
    if (!a.available()) continue;
    const bool docked = a.startRequirement.valid() && m.requirement(a.startRequirement).startCoalition;
    in.agents.push_back({a.name, static_cast<int>(a.type.index()), locOf(a.start),
                         docked ? static_cast<int>(a.startRequirement.index()) : -1});
  }
  // Time.
  for (const auto& t : m.timepoints()) in.timepoints.push_back(t.name);
  for (const auto& r : m.temporalRelations()) {
    using K = ModelRelation::Kind;
    switch (r.kind) {
      case TemporalRelationKind::Less: in.relations.push_back({r.lhs.value, K::Less, r.rhs.value}); break;
      case TemporalRelationKind::LessOrEqual: in.relations.push_back({r.lhs.value, K::LessEqual, r.rhs.value}); break;
      case TemporalRelationKind::Equal: in.relations.push_back({r.lhs.value, K::Equal, r.rhs.value}); break;
      case TemporalRelationKind::GreaterOrEqual: in.relations.push_back({r.rhs.value, K::LessEqual, r.lhs.value}); break;
      case TemporalRelationKind::Greater: in.relations.push_back({r.rhs.value, K::Less, r.lhs.value}); break;
      case TemporalRelationKind::Distinct: in.relations.push_back({r.lhs.value, K::Distinct, r.rhs.value}); break;
      case TemporalRelationKind::Universal: break;
    }
  }
  for (const auto& d : m.durations()) {
    ModelDuration md;
    md.from = d.from.value;
    md.to = d.to.value;
    if (d.min) md.min = static_cast<long long>(std::ceil(d.min->value - 1e-9));
    if (d.max) md.max = static_cast<long long>(std::floor(d.max->value + 1e-9));
    in.durations.push_back(md);
  }
  // Requirements.
  const auto T = in.types.size();
  const orgmodel::FailureModel fallback = orgmodel::ReliabilityOptions{}.defaultModel;
  for (const auto& r : m.requirements()) {
    ModelRequirement mr;
    mr.id = r.fileIds.empty() ? static_cast<int>(r.id.value) : *std::min_element(r.fileIds.begin(), r.fileIds.end());
    mr.location = locOf(r.location);
    mr.from = r.from.value;
    mr.to = r.to.value;
    mr.start = r.start;
    for (std::size_t t = 0; t < T; ++t) {
      mr.minCount.push_back(t < r.minCount.size() ? static_cast<int>(r.minCount[t]) : 0);
      mr.maxCount.push_back(t < r.maxCount.size() ? static_cast<int>(std::min<std::uint32_t>(r.maxCount[t], 1u << 20))
                                                  : (1 << 20));
    }
    const std::set<orgmodel::Iri> fs(r.functionalities.begin(), r.functionalities.end());
    for (const auto& [cls, need] : orgmodel::requirementOf(model, fs)) {
      LinearRow row;
      row.what = cls;
      row.bound = static_cast<int>(need);
      row.atLeast = true;
      for (std::size_t t = 0; t < T; ++t)
        row.coef.push_back(static_cast<int>(orgmodel::availability(model, {{in.types[t].iri, 1}}, cls)));
      mr.rows.push_back(std::move(row));
    }
    for (const auto& pb : r.propertyBounds) {
      LinearRow row;
      row.what = pb.property;
      row.atLeast = pb.isMin;
      row.bound = static_cast<int>(pb.isMin ? std::ceil(pb.value * kPropertyScale - 1e-6)
                                            : std::floor(pb.value * kPropertyScale + 1e-6));
      for (std::size_t t = 0; t < T; ++t) {
        const bool provides = orgmodel::hasFunctionality(model, {{in.types[t].iri, 1}}, pb.functionality);
        row.coef.push_back(provides ? static_cast<int>(std::lround(
                                          orgmodel::atomicProperty(model, in.types[t].iri, pb.property, 0.0) * kPropertyScale))
                                    : 0);
      }
      mr.rows.push_back(std::move(row));
    }
    orgmodel::ModelPool named;
    for (std::size_t t = 0; t < T; ++t)
      if (mr.minCount[t] > 0) named[in.types[t].iri] = static_cast<std::uint32_t>(mr.minCount[t]);
    for (const auto& [cls, need] : orgmodel::requirementOf(model, fs, named)) {
      if (need == 0) continue;
      ReliabilityTerm f;
      f.component = cls;
      f.required = static_cast<int>(need);
      for (std::size_t t = 0; t < T; ++t)
        f.perType.push_back(static_cast<int>(orgmodel::availability(model, {{in.types[t].iri, 1}}, cls)));
      const auto* fm = orgmodel::failureModelOf(model, cls);
      const auto& use = fm ? *fm : fallback;
      f.failureKind = static_cast<int>(use.kind);
      f.p = use.p;
      f.lambda = use.lambda;
      f.eta = use.eta;
      f.beta = use.beta;
      mr.reliability.push_back(std::move(f));
    }
    in.requirements.push_back(std::move(mr));
  }
  // Model constraints (min/max-function and -property are folded into the requirements already).
  for (const auto& mc : m.modelConstraints()) {
    using K = ModelCardinalityConstraint::Kind;
    ModelCardinalityConstraint c;
    c.type = mc.type.valid() ? static_cast<int>(mc.type.index()) : -1;
    c.value = static_cast<int>(std::lround(mc.value));
    for (auto r : mc.requirements) c.requirements.push_back(static_cast<int>(r.index()));
    bool keep = true;
    switch (mc.kind) {
      case ModelConstraintKind::MinCard: c.kind = K::MinCard; break;
      case ModelConstraintKind::MaxCard: c.kind = K::MaxCard; break;
      case ModelConstraintKind::AllDistinct: c.kind = K::AllDistinct; break;
      case ModelConstraintKind::MinDistinct: c.kind = K::MinDistinct; break;
      case ModelConstraintKind::MaxDistinct: c.kind = K::MaxDistinct; break;
      case ModelConstraintKind::AllEqual: c.kind = K::AllEqual; break;
      case ModelConstraintKind::MinEqual: c.kind = K::MinEqual; break;
      case ModelConstraintKind::MaxEqual: c.kind = K::MaxEqual; break;
      case ModelConstraintKind::MinAccess: c.kind = K::MinAccess; break;
      case ModelConstraintKind::MaxAccess: c.kind = K::MaxAccess; break;
      default: keep = false; break;
    }
    if (!keep || c.type < 0) continue;
    if (c.kind == K::MinAccess || c.kind == K::MaxAccess) {
      for (auto l : mc.locations) {
        auto cl = c;
        cl.location = locOf(l);
        in.constraints.push_back(cl);
      }
    } else {
      in.constraints.push_back(std::move(c));
    }
  }
  // Layer order: the first linear extension of the qualitative network (equal classes merged,
  // ties by index); a cycle of `<=` makes its timepoints one class, only a strict one is an error.
  const TimepointOrder order = timepointOrderOf(in);
  if (order.strictCycle) {
    result.diagnostics.error({m.sourceFile(), 0, 0}, "the qualitative temporal network has a cycle through a strict relation");
    return result;
  }
  in.layerOrder = order.layerOrder(order.firstExtension());
  in.eMaxKwh = eMaxKwh(m, options.semantics);
  in.eMaxRule = options.semantics.eMaxKwh ? "given by the user" : "derived from the mission: the power of every available agent over a reference horizon in which each gap between timepoints holds one crossing of the mission area by the slowest mobile agent (docs/semantics.md, E_max)";
  result.instance = finalizeInstance(std::move(in));
  return result;
}

}  // namespace redplan::cp
