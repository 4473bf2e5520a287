// SPDX-License-Identifier: BSD-3-Clause
// search.constructive (search/constructive.hpp) on generated missions: the greedy's plan
// propagates without a single fail, leads to a plan the independent verifier accepts within a few
// nodes, and is the same for the same mission.
#include <doctest/doctest.h>

#include "cp/mission/mission_reader.hpp"
#include "cp/model/mission_model.hpp"
#include "cp/plan/verifier.hpp"
#include "search/branching.hpp"
#include "search/constructive.hpp"
#include "search/solve.hpp"
#include "test/search/generated_mission.hpp"

using namespace redplan;
using namespace redplan::search;

namespace {

std::shared_ptr<const cp::Mission> generated(int mobile, int payloads, int sites, int requirements, std::uint64_t seed) {
  return test::generatedMission(mobile, payloads, sites, requirements, seed);
}

/// The first plan's progress (nodes and fails up to it).
struct FirstPlan : SolutionObserver {
  std::optional<Progress> first;
  void onPlan(const cp::Plan&, const Progress& p) override {
    if (!first) first = p;
  }
};

}  // namespace

TEST_SUITE("search") {
TEST_CASE("constructive: the first plan comes from the greedy without a fail and verifies (generated, 3 sizes x 4 seeds)") {
  struct Size {
    int n, p, l, r;
  };
  for (const Size z : {Size{2, 4, 3, 4}, Size{3, 8, 4, 8}, Size{4, 16, 6, 16}}) {
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      CAPTURE(z.n);
      CAPTURE(seed);
      const auto mission = generated(z.n, z.p, z.l, z.r, seed);
      PlannerOptions o;
      o.search.strategy = Strategy::Lns;
      o.search.failLimit = 1;  // the first plan only: the greedy's start needs no fail
      o.search.timeLimitSeconds = 120;  // a safety net only
      FirstPlan seen;
      const auto r = solve(mission, o, &seen);
      REQUIRE(r.best);
      REQUIRE(seen.first);
      CHECK(seen.first->stats.fails == 0);
      // Every decision was posted at once: only the start requirement and the times are branched.
      const auto instance = cp::buildModelInstance(mission, o.model).instance;
      REQUIRE(instance);
      CHECK(seen.first->stats.nodes <= static_cast<std::uint64_t>(instance->agentCount() + instance->layerCount() + 2));
      CHECK(cp::verifyPlan(*mission, *r.best, r.best->options).valid());
    }
  }
}

TEST_CASE("constructive: the greedy plan is deterministic and fixes every non-start requirement") {
  const auto mission = generated(4, 16, 6, 16, 7);
  const auto instance = cp::buildModelInstance(mission, cp::ModelOptions{}).instance;
  REQUIRE(instance);
  cp::MissionModel root(instance);
  postMissionBranching(root, SearchOptions{}, 1);
  REQUIRE(root.status() != Gecode::SS_FAILED);
  const auto a = constructFirstPlan(root.vars);
  const auto b = constructFirstPlan(root.vars);
  REQUIRE(a);
  REQUIRE(b);
  CHECK(a->composition == b->composition);
  CHECK(a->assignment == b->assignment);
  CHECK(a->positions == b->positions);
  const int A = instance->agentCount(), T = instance->typeCount();
  for (int r = 0; r < instance->requirementCount(); ++r) {
    if (instance->requirement(r).start) continue;
    int assigned = 0, needed = 0;
    for (int x = 0; x < A; ++x) assigned += a->assignment[static_cast<std::size_t>(r * A + x)];
    for (int t = 0; t < T; ++t) needed += a->composition[static_cast<std::size_t>(r * T + t)];
    CHECK(assigned == needed);  // psi = 0: exactly the chosen composition
  }
  for (int v : a->positions) CHECK(v >= 0);
  // Posting it leaves a space that propagates.
  std::unique_ptr<cp::MissionModel> s(static_cast<cp::MissionModel*>(root.clone()));
  CHECK(postConstructivePlan(*s, s->vars, *a));
}

TEST_CASE("constructive: the same seed gives the same plan, with and without the greedy a verified plan") {
  const auto mission = generated(3, 8, 4, 8, 2);
  PlannerOptions o;
  o.search.failLimit = 300;
  o.search.timeLimitSeconds = 120;
  const auto x = solve(mission, o);
  const auto y = solve(mission, o);
  REQUIRE(x.best);
  REQUIRE(y.best);
  CHECK(x.best->cost.cost == y.best->cost.cost);
  CHECK(x.stats.engine.nodes == y.stats.engine.nodes);
  o.search.constructive = false;
  const auto z = solve(mission, o);
  REQUIRE(z.best);
  CHECK(cp::verifyPlan(*mission, *x.best, x.best->options).valid());
  CHECK(cp::verifyPlan(*mission, *z.best, z.best->options).valid());
}
}
