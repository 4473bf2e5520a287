// SPDX-License-Identifier: BSD-3-Clause
// MissionVars::postTransportFlow: the transport flow check of the layered model (issue 6,
// docs/design/model.md "Transport flow in the search"). Maps carriers and payloads of the instance onto
// the plain tables of propagators/flow_feasibility.hpp and posts the check (and the nogood check
// when nogoods are on). One store and one set of counters per root space: every clone of the
// search shares them through the copied handles.
#include <algorithm>

#include "cp/model/mission_vars.hpp"

namespace redplan::cp {

using namespace Gecode;

void MissionVars::transportFlowVars(IntVarArgs& mobile, IntVarArgs& immobile, BoolVarArgs& bools) const {
  const auto& in = *instance_;
  mobile = IntVarArgs();
  immobile = IntVarArgs();
  bools = BoolVarArgs();
  for (int a = 0; a < in.agentCount(); ++a) (in.isMobile(a) ? mobile : immobile) << route(a);
  for (int r = 0; r < in.requirementCount(); ++r)
    for (int a = 0; a < in.agentCount(); ++a)
      if (!in.isMobile(a)) bools << assigned(r, a);
}

void MissionVars::postTransportFlow(Home home) {
  const auto& in = *instance_;
  if (in.options.flowCheck == FlowCheck::Off) return;
  auto data = std::make_shared<propagators::FlowCheckData>();
  data->locations = static_cast<int>(in.locations.size());
  data->layers = static_cast<int>(in.layerOrder.size());
  data->classes = static_cast<int>(in.limitClasses.size());
  data->mobileClassCapacity.assign(static_cast<std::size_t>(data->classes), {});
  data->flow = in.options.flow;
  std::vector<int> immobileIndex(in.agents.size(), -1);
  for (std::size_t a = 0; a < in.agents.size(); ++a) {
    const auto& ty = in.types[static_cast<std::size_t>(in.agents[a].type)];
    if (ty.mobile) {
      data->mobileCapacity.push_back(std::max(0, ty.capacity));
      for (int d = 0; d < data->classes; ++d)
        data->mobileClassCapacity[static_cast<std::size_t>(d)].push_back(
            static_cast<std::size_t>(d) < ty.limitCapacity.size() ? ty.limitCapacity[static_cast<std::size_t>(d)] : 0);
      continue;
    }
    immobileIndex[a] = data->immobileCount();
    data->immobileStart.push_back(in.agents[a].start);
    data->immobileSize.push_back(std::max(1, ty.demand));  // as propagators/transport_capacity
    // One class per item in the flow: the first class the type belongs to. An agent in several
    // classes (or counting more than once) is then under-constrained, never over-constrained.
    int cls = -1;
    for (std::size_t d = 0; d < ty.limitMember.size() && cls < 0; ++d)
      if (ty.limitMember[d] > 0) cls = static_cast<int>(d);
    data->immobileClass.push_back(cls);
  }
  if (data->immobileCount() == 0) return;  // nothing is ever carried
  for (const auto& req : in.requirements)
    for (std::size_t a = 0; a < in.agents.size(); ++a) {
      if (immobileIndex[a] < 0) continue;
      data->boolAgent.push_back(immobileIndex[a]);
      data->boolLocation.push_back(req.location);
      data->boolFirst.push_back(in.layerOf(req.from));
      data->boolLast.push_back(in.layerOf(req.to));
    }
  transportFlow_.data = data;
  transportFlow_.mode = in.options.flowCheck;
  transportFlow_.stats = std::make_shared<propagators::FlowCheckStats>();
  transportFlow_.cache = std::make_shared<propagators::FlowAnswerCache>();
  if (in.options.flowNogoods) transportFlow_.nogoods = std::make_shared<propagators::NogoodStore>();
  IntVarArgs mobile, immobile;
  BoolVarArgs bools;
  transportFlowVars(mobile, immobile, bools);
  propagators::flowFeasibility(home, mobile, immobile, bools, transportFlow_);
}

}  // namespace redplan::cp
