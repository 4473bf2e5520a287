// SPDX-License-Identifier: BSD-3-Clause
// The mission model's LNS neighbourhoods (search/neighbourhood.hpp) and LNS on generated missions:
// a neighbourhood always contains the incumbent and bounds the horizon near it; LNS's
// neighbourhoods fail without creeping through the time domain; its plan verifies and is the same
// for the same seed.
#include <doctest/doctest.h>

#include <cmath>
#include <memory>

#include "cp/model/mission_model.hpp"
#include "cp/plan/verifier.hpp"
#include "search/branching.hpp"
#include "search/constructive.hpp"
#include "search/neighbourhood.hpp"
#include "search/solve.hpp"
#include "test/search/generated_mission.hpp"

using namespace redplan;
using namespace redplan::search;

TEST_SUITE("search") {
TEST_CASE("lns neighbourhood: contains the incumbent, keeps its values where it fixes, bounds the horizon") {
  const auto mission = test::generatedMission(4, 16, 6, 16, 2);
  const auto instance = cp::buildModelInstance(mission, cp::ModelOptions{}).instance;
  REQUIRE(instance);
  cp::MissionModel root(instance);
  postMissionBranching(root, SearchOptions{}, 1);
  REQUIRE(root.status() != Gecode::SS_FAILED);
  auto start = constructiveStart(root);
  REQUIRE(start);
  Gecode::DFS<cp::MissionModel> dfs(start.get());
  std::unique_ptr<cp::MissionModel> best(dfs.next());
  REQUIRE(best);
  const int h = best->vars.horizon().val();
  for (const double slack : {0.25, 0.0, -1.0}) {
    SearchOptions o;
    o.lnsHorizonSlack = slack;
    const auto post = missionNeighbourhood(o);
    Gecode::Rnd rnd(7);
    for (std::uint64_t it = 0; it < 12; ++it) {
      CAPTURE(slack);
      CAPTURE(it);
      std::unique_ptr<cp::MissionModel> s(static_cast<cp::MissionModel*>(root.clone()));
      post(*s, *best, rnd, it);
      REQUIRE(s->status() != Gecode::SS_FAILED);
      if (slack >= 0)
        CHECK(s->vars.horizon().max() <= static_cast<int>(std::ceil((1 + slack) * h)));
      else
        CHECK(s->vars.horizon().max() == root.vars.horizon().max());
      Gecode::IntVarArgs xi, bi;
      Gecode::BoolVarArgs xb, bb;
      missionDecisions(*s, xi, xb);
      missionDecisions(*best, bi, bb);
      int fixed = 0, free = 0;
      for (int i = 0; i < xi.size(); ++i) (xi[i].assigned() ? fixed : free)++;
      for (int i = 0; i < xb.size(); ++i) (xb[i].assigned() ? fixed : free)++;
      CHECK(fixed > 0);
      CHECK(free > 0);
      // The incumbent lies in the neighbourhood: its decisions and times all fit at once.
      std::unique_ptr<cp::MissionModel> at(static_cast<cp::MissionModel*>(s->clone()));
      Gecode::IntVarArgs ai;
      Gecode::BoolVarArgs ab;
      missionDecisions(*at, ai, ab);
      for (int i = 0; i < ai.size(); ++i) Gecode::rel(*at, ai[i], Gecode::IRT_EQ, bi[i].val());
      for (int i = 0; i < ab.size(); ++i) Gecode::rel(*at, ab[i], Gecode::IRT_EQ, bb[i].val());
      for (int t = 0; t < best->vars.times().size(); ++t)
        Gecode::rel(*at, at->vars.times()[t], Gecode::IRT_EQ, best->vars.times()[t].val());
      CHECK(at->status() != Gecode::SS_FAILED);
    }
  }
}

TEST_CASE("lns on a generated (6,32,8,32) mission: neighbourhoods fail without creeping, the plan verifies, one seed one plan") {
  // Generated seed 3: before the requirement durations carried the mission's minimum durations,
  // the first neighbourhood alone took 868 M propagations (10 s), the bounds of two timepoints
  // creeping towards each other one second per round across the whole horizon.
  const auto mission = test::generatedMission(6, 32, 8, 32, 3);
  PlannerOptions o;
  o.search.strategy = Strategy::Lns;
  o.search.failLimit = 1500;
  o.search.timeLimitSeconds = 60;  // a safety net only: the fail limit ends the run
  o.seed = 1;
  const auto a = solve(mission, o);
  REQUIRE(a.best);
  CHECK(cp::verifyPlan(*mission, *a.best, a.best->options).valid());
  CHECK(a.stats.engine.restarts >= 2);
  CHECK(a.stats.engine.propagations < 50'000'000);
  const auto b = solve(mission, o);
  REQUIRE(b.best);
  CHECK(b.best->cost.cost == a.best->cost.cost);
  CHECK(b.stats.engine.nodes == a.stats.engine.nodes);
  CHECK(b.stats.engine.propagations == a.stats.engine.propagations);
}
}
