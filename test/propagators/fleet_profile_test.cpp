// SPDX-License-Identifier: BSD-3-Clause
// The fleet profile propagator (propagators/fleet_profile.hpp) against a brute-force checker: a
// full assignment (U_0, U_1, H, safety, z) is a solution iff some entry has used == U,
// horizon <= H, safety <= its ceiling and z >= floor(scale * watts * H) + coef * safety. Before
// that it raises z, H and lowers safety to what the possible entries allow, and drops used counts.
#include <doctest/doctest.h>

#include "propagator_check.hpp"
#include "propagators/energy_bound.hpp"
#include "propagators/fleet_profile.hpp"

using namespace redplan::propagators;
using redplan::test::CheckSpace;
using redplan::test::checkPropagator;

namespace {
FleetProfileData sample() {
  FleetProfileData d;
  d.scale = 0.5;
  d.safetyCoef = -2;
  d.entries = {{{0, 1}, 2.0, 4, 3}, {{1, 0}, 3.0, 2, 4}, {{1, 1}, 5.0, 1, 4}, {{2, 1}, 6.5, 0, 2}};
  return d;
}
}  // namespace

TEST_SUITE("propagators") {
  TEST_CASE("fleet profile: exactly the assignments some entry allows survive") {
    const auto d = sample();
    checkPropagator({{0, 2}, {0, 1}, {0, 5}, {0, 4}, {-8, 12}},
                    [&](CheckSpace& s) { fleetProfile(s, {s.x[0], s.x[1]}, s.x[2], s.x[3], s.x[4], d); },
                    [&](const std::vector<int>& a) {
                      for (const auto& e : d.entries)
                        if (e.used[0] == a[0] && e.used[1] == a[1] && e.horizon <= a[2] && a[3] <= e.safety &&
                            a[4] >= scaledEnergy(d.scale, e.watts, a[2]) + d.safetyCoef * a[3])
                          return true;
                      return false;
                    });
  }

  TEST_CASE("fleet profile: the root bound is the least entry, and a cut on z removes used counts") {
    const auto d = sample();
    CheckSpace s({{0, 2}, {0, 1}, {0, 100}, {0, 4}, {-1000, 1000}});
    fleetProfile(s, {s.x[0], s.x[1]}, s.x[2], s.x[3], s.x[4], d);
    REQUIRE(s.status() != Gecode::SS_FAILED);
    // Entries: 0.5*2*4 - 6 = -2; 0.5*3*2 - 8 = -5; 0.5*5*1 - 8 = -6 (floor 2.5 = 2); 0.5*6.5*0 - 4 = -4.
    CHECK(s.x[4].min() == -6);
    CHECK(s.x[2].min() == 0);
    CHECK(fleetProfileBound(d, {{0, 2}, {0, 1}}, 0, 100, 0, 4, 1000) == -6);
    Gecode::rel(s, s.x[4], Gecode::IRT_LQ, -5);  // only the entries (1,0) and (1,1) fit
    REQUIRE(s.status() != Gecode::SS_FAILED);
    CHECK(s.x[0].assigned());
    CHECK(s.x[0].val() == 1);
    CHECK(s.x[2].min() == 1);
    CHECK(s.x[3].min() == 0);
    Gecode::rel(s, s.x[2], Gecode::IRT_GQ, 3);  // (1,1): 0.5*5*3 - 8 = -1 > -5; (1,0): 4.5-8 = -3.5 -> -4 > -5
    CHECK(s.status() == Gecode::SS_FAILED);
  }
}
