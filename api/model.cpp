// SPDX-License-Identifier: BSD-3-Clause
// The model, branching and plan parts of the public API: thin forwards to cp/model, search/ and
// cp/plan, so that hosts and `redplan solve` run the same code.
#include "redplan/model.hpp"

#include "redplan/plan.hpp"
#include "search/branching.hpp"

namespace redplan {

MissionVars post(Gecode::Home home, std::shared_ptr<const ModelInstance> instance) {
  return MissionVars::post(home, std::move(instance));
}

void postBranching(Gecode::Home home, const MissionVars& vars, const VarsLocator& locate,
                   const search::SearchOptions& options, std::uint64_t seed) {
  search::postMissionBranching(home, vars, locate, options, seed);
}

void postBranching(MissionSpace& space, const search::SearchOptions& options, std::uint64_t seed) {
  search::postMissionBranching(space, options, seed);
}

int agentIndex(const ModelInstance& instance, const std::string& name) {
  for (std::size_t a = 0; a < instance.agents.size(); ++a)
    if (instance.agents[a].name == name) return static_cast<int>(a);
  return -1;
}

int locationIndex(const ModelInstance& instance, const std::string& name) {
  for (std::size_t l = 0; l < instance.locations.size(); ++l)
    if (instance.locations[l] == name) return static_cast<int>(l);
  return -1;
}

Plan extractPlan(const MissionVars& solved) { return cp::extractPlan(solved); }

Plan extractPlan(const MissionSpace& solved) { return cp::extractPlan(solved.vars); }

VerificationReport verify(const cp::Mission& mission, const Plan& plan) {
  return cp::verifyPlan(mission, plan, plan.options);
}

}  // namespace redplan
