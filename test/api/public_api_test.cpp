// SPDX-License-Identifier: BSD-3-Clause
// The public API (include/redplan/): a host space built only from it reaches the same first plan
// as `redplan solve --strategy dfs` (search::solve, the solve command's driver) with the same
// seed on the paper mission, and the plan verifies; a side constraint of the host changes the
// plan and is respected; loading bad input reports diagnostics instead of throwing.
#include <doctest/doctest.h>

#include <gecode/search.hh>

#include <memory>

#include <redplan/redplan.hpp>

#include "search/solve.hpp"
#include "test_paths.hpp"

namespace {

/// A host with no constraint of its own, or with one agent kept away from one location.
class Host : public redplan::MissionSpace {
 public:
  explicit Host(std::shared_ptr<const redplan::ModelInstance> in, int agent = -1, int location = -1)
      : redplan::MissionSpace(std::move(in)) {
    if (agent < 0) return;
    for (int k = 0; k < static_cast<int>(instance().layerOrder.size()); ++k)
      Gecode::rel(*this, position(agent, k), Gecode::IRT_NQ, location);
  }
  Host(Host& other) : redplan::MissionSpace(other) {}
  Gecode::Space* copy() override { return new Host(*this); }
};

/// The plan as JSON without what differs between producers of the same plan (statistics,
/// status, bound, gap, and the run's restrictions, caps and organisation model, which
/// search::solve records).
std::string comparable(redplan::Plan plan) {
  plan.statistics = {};
  plan.modelIri.clear();
  plan.modelFile.clear();
  plan.restrictions.clear();
  plan.caps.reset();
  plan.status = redplan::cp::PlanStatus::Feasible;
  plan.cost.bound.reset();
  plan.cost.gap.reset();
  return redplan::cp::planToJson(plan);
}

redplan::Loaded load(const std::string& relative, redplan::PlannerOptions options) {
  redplan::LoadRequest request;
  request.mission = redplan::test::kMissionsDir / relative;
  request.options = options;
  auto loaded = redplan::loadMission(request);
  INFO(loaded.diagnostics.format());
  REQUIRE(loaded.ok());
  return loaded;
}

}  // namespace

TEST_SUITE("api") {
  TEST_CASE("paper mission: the host's first DFS plan is redplan solve's --strategy dfs plan, same seed") {
    redplan::PlannerOptions options;
    options.search.strategy = redplan::search::Strategy::Dfs;
    options.search.timeLimitSeconds = 120;
    options.seed = 7;
    const auto loaded = load("paper/lunar-transterra.xml", options);

    Host root(loaded.instance);
    redplan::postBranching(root, options.search, options.seed);
    Gecode::DFS<Host> dfs(&root);
    std::unique_ptr<Host> first(dfs.next());
    REQUIRE(first);
    const redplan::Plan hostPlan = redplan::extractPlan(*first);
    const auto report = redplan::verify(*loaded.mission, hostPlan);
    CHECK(report.valid());

    const auto solved = redplan::search::solve(loaded.mission, options);
    REQUIRE(solved.best);
    CHECK(comparable(hostPlan) == comparable(*solved.best));
    CHECK(hostPlan.cost.cost == doctest::Approx(solved.best->cost.cost).epsilon(1e-12));
  }

  TEST_CASE("a host's side constraint changes the optimum and the plan respects it") {
    redplan::PlannerOptions options;
    const auto loaded = load("tiny/two-rovers-image.xml", options);
    const int coyote = redplan::agentIndex(*loaded.instance, "CoyoteIII#0");
    const int siteA = redplan::locationIndex(*loaded.instance, "siteA");
    REQUIRE(coyote >= 0);
    REQUIRE(siteA >= 0);
    auto best = [&](Host& root) {
      redplan::postBranching(root, options.search, options.seed);
      Gecode::BAB<Host> bab(&root);
      std::unique_ptr<Host> last;
      while (Host* s = bab.next()) last.reset(s);
      REQUIRE(last);
      return redplan::extractPlan(*last);
    };
    auto visits = [](const redplan::Plan& plan, const std::string& agent, const std::string& location) {
      for (const auto& route : plan.agents)
        if (route.agent == agent)
          for (const auto& stay : route.stays)
            if (stay.location == location) return true;
      return false;
    };
    Host free(loaded.instance);
    const auto freePlan = best(free);
    REQUIRE(visits(freePlan, "CoyoteIII#0", "siteA"));  // otherwise the constraint below is vacuous
    Host kept(loaded.instance, coyote, siteA);
    const auto keptPlan = best(kept);
    CHECK(redplan::verify(*loaded.mission, keptPlan).valid());
    CHECK_FALSE(visits(keptPlan, "CoyoteIII#0", "siteA"));
    CHECK(keptPlan.cost.cost >= freePlan.cost.cost - 1e-9);
  }

  TEST_CASE("bad input is a diagnostic, not an exception") {
    redplan::LoadRequest request;
    request.mission = redplan::test::kMissionsDir / "no-such-mission.xml";
    const auto loaded = redplan::loadMission(request);
    CHECK_FALSE(loaded.ok());
    CHECK(loaded.diagnostics.hasErrors());
    CHECK(loaded.diagnostics.format().find("no-such-mission.xml") != std::string::npos);
  }
}
