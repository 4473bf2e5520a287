// SPDX-License-Identifier: BSD-3-Clause
// The paper mission's derived structure, checked against facts read off the paper's table:
// t0 < t1 < ... < t14 is the only order, t0 is at time 0, requirements at b1 and b2 over
// [t2,t3] exclude each other, the lander start [t0,t1] overlaps nothing else, and equal
// timepoints shared by two intervals (b1 [t2,t3] and b1 [t3,t14]) count as overlap.
#include <doctest/doctest.h>

#include "cp/temporal/instance.hpp"
#include "test_paths.hpp"

using namespace redplan;
using namespace redplan::cp;

TEST_SUITE("cp/temporal") {
  TEST_CASE("paper instance: total order of the 15 timepoints, overlap and mutual exclusion") {
    LoadOptions options;
    options.catalog = orgmodel::Catalog::fromEnvironment();
    const auto r = loadInstance(test::kMissionsDir / "paper" / "lunar-transterra.xml", options);
    INFO(r.diagnostics.format());
    REQUIRE(r.instance);
    const auto& m = r.instance->mission();
    const auto& net = r.instance->temporal();
    REQUIRE(net.labelsMinimal());
    CHECK(net.fixedPairs() == 15 * 14);
    REQUIRE(net.first().valid());
    CHECK(m.timepoint(net.first()).name == "t0");
    for (int k = 0; k + 1 < 15; ++k) {
      const auto a = m.findTimepoint("t" + std::to_string(k)), b = m.findTimepoint("t" + std::to_string(k + 1));
      CHECK(net.mustPrecede(a, b));
      CHECK(net.rank(a) < net.rank(b));
      CHECK(net.earliest(b).value >= net.earliest(a).value + 1);  // "<" is at least 1 s
    }
    CHECK(net.earliest(net.first()).value == 0.0);
    const auto& ov = r.instance->overlap();
    auto req = [&](int id) { return m.requirementOfFileId(id); };
    CHECK(ov.mutuallyExclusive(req(2), req(4)));   // b1 and b2 over [t2,t3]
    CHECK_FALSE(ov.mutuallyExclusive(req(2), req(3)));  // same location b1
    CHECK(ov.canOverlap(req(2), req(3)));          // they share t3
    for (int id = 1; id < 10; ++id) CHECK_FALSE(ov.canOverlap(req(0), req(id)));  // start [t0,t1]
    CHECK_FALSE(ov.canOverlap(req(2), req(9)));    // [t2,t3] vs [t12,t14]
    CHECK(ov.mutuallyExclusive(req(8), req(9)));   // b6 [t10,t14] and b7 [t12,t14]
    // every pair inside a clique overlaps
    for (const auto& c : ov.cliques())
      for (auto a : c)
        for (auto b : c) CHECK(ov.canOverlap(a, b));
  }
}
