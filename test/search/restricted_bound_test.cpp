// SPDX-License-Identifier: BSD-3-Clause
// The fleet bound must not cut a plan of the model it bounds: with one leg per gap
// (model.transit-legs 0, no proof by relaxation) the restricted optimum is the same with the
// fleet bound on and off, on every tiny mission (two-sites-two-payloads once lost its optimum to
// a restricted carrier-visit floor, cp/model/fleet_bounds.cpp).
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "cp/mission/mission_reader.hpp"
#include "search/solve.hpp"
#include "test_paths.hpp"

using namespace redplan;

TEST_CASE("restricted bound: the fleet bound keeps the one-leg-per-gap optimum of every tiny mission") {
  for (const char* name : {"one-rover-one-payload", "two-sites-two-payloads", "two-rovers-image", "relay-three-sites"}) {
    CAPTURE(name);
    cp::LoadOptions load;
    load.catalog = orgmodel::Catalog::fromEnvironment();
    auto loaded = cp::loadMission(test::kMissionsDir / "tiny" / (std::string(name) + ".xml"), load);
    REQUIRE(loaded.mission);
    search::PlannerOptions o;
    o.search.strategy = search::Strategy::Bab;
    o.search.timeLimitSeconds = 30;
    o.search.relaxationProof = false;
    o.model.transitLegs = 0;
    o.model.waypoints = 0;
    const auto with = search::solve(loaded.mission, o);
    o.model.fleetBound = false;
    const auto without = search::solve(loaded.mission, o);
    REQUIRE(with.best);
    REQUIRE(without.best);
    REQUIRE((with.status == search::exhaustedStatus(true, with.restrictions)));
    REQUIRE((without.status == search::exhaustedStatus(true, without.restrictions)));
    CHECK(std::abs(with.best->cost.cost - without.best->cost.cost) <= 1e-6);
  }
}
