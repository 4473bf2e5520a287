// SPDX-License-Identifier: BSD-3-Clause
// The energy bound with a power floor (propagators/energy_bound.hpp) against a brute-force checker:
// at a full assignment e = floor(scale * power * H) and the floor does not exceed the used power;
// before that the floor raises e's minimum and caps H and itself, and no solution is lost.
#include <doctest/doctest.h>

#include <cmath>

#include "propagator_check.hpp"
#include "propagators/energy_bound.hpp"
#include "spec_checkers.hpp"

using namespace redplan::propagators;
using redplan::test::CheckSpace;
using redplan::test::checkPropagator;

TEST_SUITE("propagators") {
  TEST_CASE("energy bound with floor: e is floor(scale * power * H) and floor <= power on every assignment") {
    const std::vector<double> power{2.0, 3.0, 1.5};
    const double scale = 0.5;
    checkPropagator({{0, 1}, {0, 1}, {0, 1}, {0, 4}, {0, 14}, {0, 6}},
                    [&](CheckSpace& s) {
                      energyBound(s, {s.boolOf(0), s.boolOf(1), s.boolOf(2)}, s.x[3], s.x[4], power, scale, s.x[5]);
                    },
                    [&](const std::vector<int>& a) {
                      const double w = power[0] * a[0] + power[1] * a[1] + power[2] * a[2];
                      return a[4] == redplan::test::spec::scaledEnergy(scale, power, {a[0], a[1], a[2]}, a[3]) &&
                             a[5] <= std::floor(w + 1e-9);
                    });
  }

  TEST_CASE("energy bound with floor: the floor bounds e before any agent is committed") {
    CheckSpace s({{0, 1}, {0, 1}, {10, 20}, {0, 1000}, {120, 150}});
    energyBound(s, {s.boolOf(0), s.boolOf(1)}, s.x[2], s.x[3], {100.0, 50.0}, 0.1, s.x[4]);
    REQUIRE(s.status() != Gecode::SS_FAILED);
    CHECK(s.x[3].min() == 120);  // 0.1 * 120 W * 10 s, with no agent committed
    Gecode::rel(s, s.x[3], Gecode::IRT_LQ, 180);
    REQUIRE(s.status() != Gecode::SS_FAILED);
    CHECK(s.x[2].max() == 15);   // 0.1 * 120 W * H <= 180
    Gecode::rel(s, s.x[2], Gecode::IRT_GQ, 14);
    REQUIRE(s.status() != Gecode::SS_FAILED);
    CHECK(s.x[4].max() == 129);  // floor(0.1 * f * 14) <= 180 (129 gives 180.6, floored)
    Gecode::rel(s, s.x[0], Gecode::IRT_EQ, 0);
    CHECK(s.status() == Gecode::SS_FAILED);  // 50 W cannot reach the floor of 120 W
  }
}
