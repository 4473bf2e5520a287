// SPDX-License-Identifier: BSD-3-Clause
// Mobility: supports MoveTo and is connectable (oracles 24-31).
#include <doctest/doctest.h>

#include "orgmodel/mobility.hpp"
#include "orgmodel/support.hpp"
#include "query_fixtures.hpp"

using namespace redplan;
using namespace redplan::orgmodel;
using redplan::test::pool;
using redplan::test::S;

TEST_SUITE("orgmodel") {
  TEST_CASE("mobility: TransTerrA types and composites, oracles 24-30") {
    const auto& m = *test::transterra();
    for (const char* t : {"Sherpa", "SherpaTT", "CoyoteIII", "CREX"}) {
      CAPTURE(t);
      CHECK(hasFunctionality(m, pool({{t, 1}}), S("MoveTo")));
      CHECK(isMobile(m, pool({{t, 1}})));
      CHECK(isMobileType(m, S(t)));
    }
    CHECK_FALSE(isMobile(m, pool({{"Payload", 1}})));
    CHECK_FALSE(isMobileType(m, S("Payload")));
    CHECK_FALSE(isMobileType(m, S("BaseCamp")));
    CHECK(isMobile(m, pool({{"BaseCamp", 1}, {"Payload", 3}, {"Sherpa", 3}})));
    // supports MoveTo but cannot be joined: two CREX have only passive interfaces
    CHECK(hasFunctionality(m, pool({{"CREX", 2}}), S("MoveTo")));
    CHECK_FALSE(isMobile(m, pool({{"CREX", 2}})));
    CHECK_FALSE(isMobile(m, {}));
  }

  TEST_CASE("mobility: two WalkingBots of om-robotpool are mobile (oracle 31)") {
    REDPLAN_REQUIRE_CORPUS();
    const auto mp = test::corpusModel("moreorg/test/data/om-robotpool.owl");
    const auto walking = test::iriOf(*mp, "WalkingBot");
    CHECK(isMobile(*mp, {{walking, 2}}));
  }
}
