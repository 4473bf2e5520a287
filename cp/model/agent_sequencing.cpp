// SPDX-License-Identifier: BSD-3-Clause
// MissionVars::postAgentSequencing (docs/design/model.md "Cost bounds", agent sequencing): an agent
// serving r1 and then r2 (at another location, r2 starting at or after r1's last layer) travels
// between them, so tau(r2.from) - tau(r1.to) >= its shortest travel l1 -> l2. Once assignments are
// fixed this bounds the horizon before any route is branched; the per-gap leg timing only sees
// travel between consecutive fixed positions. The same facts bound the durations that contain them
// (propagators/layer_distance.hpp), which the reliability bound reads. The shared-travel facts
// (cp/model/fleet_bounds.hpp: requirements that must share an agent) join them there.
#include <gecode/minimodel.hh>

#include <algorithm>

#include "cp/model/cost_bounds.hpp"
#include "cp/model/fleet_bounds.hpp"
#include "cp/model/mission_vars.hpp"
#include "propagators/layer_distance.hpp"

namespace redplan::cp {

using namespace Gecode;

void MissionVars::postAgentSequencing(Home home, const IntVarArgs& durations) {
  const auto& in = *instance_;
  const int R = in.requirementCount(), L = in.locationCount();
  const int cap = std::max(0, in.horizonMax) + 1;  // "unreachable" clipped: times >= cap fails
  const auto closure = travelClosureSeconds(in);
  propagators::LayerDistanceData facts;
  BoolVarArgs factBools;
  postSharedTravel(home, *this, facts.facts, factBools);
  // The per-agent facts are a redundant bound: above model.agent-sequencing-limit of them they cost
  // more (posting, memory, every clone) than they prune, so they are left out (model_options.hpp).
  bool perAgent = in.options.agentSequencing;
  if (const long long limit = in.options.agentSequencingLimit; perAgent && limit > 0) {
    long long n = 0;
    for (int r1 = 0; r1 < R; ++r1)
      for (int r2 = 0; r2 < R; ++r2) {
        const auto& q1 = in.requirement(r1);
        const auto& q2 = in.requirement(r2);
        if (r1 != r2 && q1.location != q2.location && in.layerOf(q1.to) <= in.layerOf(q2.from)) n += in.agentCount();
      }
    perAgent = n <= limit;
  }
  for (int a = 0; a < in.agentCount() && perAgent; ++a) {
    const auto& d = closure[static_cast<std::size_t>(in.agent(a).type)];
    for (int r1 = 0; r1 < R; ++r1)
      for (int r2 = 0; r2 < R; ++r2) {
        const auto& q1 = in.requirement(r1);
        const auto& q2 = in.requirement(r2);
        if (r1 == r2 || q1.location == q2.location || in.layerOf(q1.to) > in.layerOf(q2.from)) continue;
        const int travel = std::min(cap, d[static_cast<std::size_t>(q1.location * L + q2.location)]);
        if (travel <= 0) continue;
        BoolVar both = expr(home, assigned(r1, a) && assigned(r2, a));
        linear(home, IntArgs({1, -1}), IntVarArgs({times_[q2.from], times_[q1.to]}), IRT_GQ, travel,
               Reify(both, RM_IMP));
        facts.facts.push_back({in.layerOf(q1.to), in.layerOf(q2.from), travel});
        factBools << both;
      }
  }
  if (factBools.size() > 0 && durations.size() == R) {
    for (const auto& q : in.requirements) facts.intervals.emplace_back(in.layerOf(q.from), in.layerOf(q.to));
    propagators::layerDistance(home, gaps_, factBools, durations, std::move(facts));
  }
}

}  // namespace redplan::cp
