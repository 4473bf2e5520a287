// SPDX-License-Identifier: BSD-3-Clause
// Reconfiguration time rho: paper formula and upstream variant (oracles 118-119).
#include <doctest/doctest.h>

#include "orgmodel/reconfiguration.hpp"

using namespace redplan;
using namespace redplan::orgmodel;

TEST_SUITE("orgmodel") {
  TEST_CASE("reconfiguration: identical structures cost nothing (oracle 118)") {
    const CoalitionStructure cs{{"A#0", "A#1"}, {"B#0"}};
    CHECK(reconfigurationTime(cs, cs)->value == 0.0);
    CHECK(reconfigurationTime(cs, {{"B#0"}, {"A#0", "A#1"}}, ReconfigurationParams::upstream())->value == 0.0);
  }

  TEST_CASE("reconfiguration: merging {A(2), B(1)} costs 1500 s (paper) and 1740 s (upstream, oracle 119)") {
    const CoalitionStructure from{{"A#0", "A#1"}, {"B#0"}};
    const CoalitionStructure to{{"A#0", "A#1", "B#0"}};
    CHECK(reconfigurationTime(from, to)->value == doctest::Approx(600.0 * 2 + 100.0 * 3));
    CHECK(reconfigurationTime(from, to, ReconfigurationParams::upstream())->value == doctest::Approx(1740.0));
    // the paper formula with upstream's t_b gives the same 1740 here
    ReconfigurationParams tb180;
    tb180.perAgentTime = Duration{180.0};
    CHECK(reconfigurationTime(from, to, tb180)->value == doctest::Approx(1740.0));
  }

  TEST_CASE("reconfiguration: splitting and the upstream over-count") {
    const CoalitionStructure from{{"A#0", "B#0", "C#0"}};
    const CoalitionStructure to{{"A#0"}, {"B#0", "C#0"}};
    // paper: each new coalition is formed from the one source coalition
    CHECK(reconfigurationTime(from, to)->value == doctest::Approx((600.0 + 100.0) + (600.0 + 200.0)));
    CHECK(formationTime({"A#0"}, from).value == doctest::Approx(700.0));
    // three sources into one target; the upstream sum charges t_a for every source, even one
    // that contributes nothing, when the target is built from several structures
    const CoalitionStructure three{{"A#0"}, {"B#0"}, {"C#0"}, {"D#0"}};
    CHECK(formationTime({"A#0", "B#0"}, three).value == doctest::Approx(2 * 600.0 + 2 * 100.0));
    CHECK(formationTime({"A#0", "B#0"}, three, ReconfigurationParams::upstream()).value ==
          doctest::Approx(4 * 600.0 + 2 * 180.0));
    // upstream requires the same atomic agents on both sides
    CHECK_FALSE(reconfigurationTime(from, {{"A#0"}}, ReconfigurationParams::upstream()).has_value());
  }
}
