// SPDX-License-Identifier: BSD-3-Clause
// The verified tidy-up (cp/plan/tidy.hpp): a plan with a move after the rover's last task loses
// that move, still verifies and costs the same; a move that carries a payload to its task stays.
#include <doctest/doctest.h>

#include "cp/plan/plan_json.hpp"
#include "cp/plan/plan_loading.hpp"
#include "cp/plan/tidy.hpp"
#include "cp/plan/verifier.hpp"
#include "test/cp/plan/tiny_plans.hpp"

using namespace redplan;
using namespace redplan::cp;

namespace {
std::shared_ptr<const Mission> loadRoverMission() { return test::loadTinyMission("one-rover-one-payload"); }
Plan loadRoverPlan() { return test::loadTinyPlan("one-rover-one-payload"); }
}  // namespace

TEST_SUITE("cp/plan") {
  TEST_CASE("tidy-up: a move that serves nothing is removed, the plan still verifies and costs the same") {
    const auto mission = loadRoverMission();
    Plan plan = loadRoverPlan();
    // After delivering the payload the rover drives back to the depot, which nothing asks for.
    auto& rover = plan.agents.at(0);
    REQUIRE(rover.agent == "SherpaTT#0");
    rover.stays.back().departure = 3500.0;
    rover.stays.push_back({"depot", 5500.0, std::nullopt});
    plan.legs.push_back({"site", "depot", 3500.0, 5500.0, {"SherpaTT#0"}, {}});
    const auto before = verifyPlan(*mission, plan, plan.options);
    REQUIRE(before.valid());

    const auto tidied = tidyPlan(*mission, plan, plan.options);
    CHECK(tidied.removedStays == 1);
    CHECK(tidied.removedLegs == 1);
    CHECK(tidied.plan.legs.size() == 1);
    CHECK(tidied.plan.agents.at(0).stays.size() == 2);
    CHECK_FALSE(tidied.plan.agents.at(0).stays.back().departure.has_value());
    const auto after = verifyPlan(*mission, tidied.plan, plan.options);
    CHECK(after.valid());
    CHECK(after.score.cost == doctest::Approx(before.score.cost).epsilon(1e-12));
  }

  TEST_CASE("tidy-up: a move that carries an agent to its task is kept") {
    const auto mission = loadRoverMission();
    const Plan plan = loadRoverPlan();
    const auto tidied = tidyPlan(*mission, plan, plan.options);
    CHECK(tidied.removedStays == 0);
    CHECK(tidied.plan.legs.size() == plan.legs.size());
  }
}
