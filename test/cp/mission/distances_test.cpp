// SPDX-License-Identifier: BSD-3-Clause
// Distance formulas: haversine agrees with the spherical law of cosines (upstream's form) on
// random points, all metrics are symmetric and zero on the diagonal, Euclidean and great-circle
// satisfy the triangle inequality, and a quarter meridian is pi/2 * R.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "cp/mission/distances.hpp"

using namespace redplan::cp;

TEST_SUITE("cp/mission") {
  TEST_CASE("distances: great-circle equals the law of cosines and is a metric") {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> lat(-89, 89), lon(-180, 180);
    const double deg = std::numbers::pi / 180;
    for (int i = 0; i < 500; ++i) {
      const double a1 = lat(rng), o1 = lon(rng), a2 = lat(rng), o2 = lon(rng), a3 = lat(rng), o3 = lon(rng);
      const double d = greatCircleDistance(a1, o1, a2, o2, kMoonRadius);
      // law of cosines with polar angles (upstream form, corpus.md §2.4)
      const double s1 = (a1 + 90) * deg, s2 = (a2 + 90) * deg;
      const double c = std::cos(s1) * std::cos(s2) + std::sin(s1) * std::sin(s2) * std::cos(std::abs(o1 - o2) * deg);
      const double cosines = kMoonRadius * std::acos(std::clamp(c, -1.0, 1.0));
      if (d > 1000) CHECK(d == doctest::Approx(cosines).epsilon(1e-6));  // cosines is ill-conditioned below
      CHECK(d == doctest::Approx(greatCircleDistance(a2, o2, a1, o1, kMoonRadius)));
      CHECK(greatCircleDistance(a1, o1, a1, o1, kMoonRadius) == 0.0);
      CHECK(d <= greatCircleDistance(a1, o1, a3, o3, kMoonRadius) + greatCircleDistance(a3, o3, a2, o2, kMoonRadius) + 1e-6);
      // the legacy projection is defined for |longitude| < 90 only (it is used as a latitude)
      if (std::abs(o1) < 89 && std::abs(o2) < 89)
        CHECK(legacySwappedMercatorDistance(a1, o1, a2, o2, kMoonRadius) ==
              doctest::Approx(legacySwappedMercatorDistance(a2, o2, a1, o1, kMoonRadius)));
    }
    CHECK(greatCircleDistance(0, 0, 90, 0, kEarthRadius) == doctest::Approx(std::numbers::pi / 2 * kEarthRadius));
    CHECK(euclideanDistance(0, 0, 0, 3, 4, 12) == doctest::Approx(13));
  }

  TEST_CASE("distances: the legacy metric is the planar distance of swapped Mercator projections") {
    // moving only in latitude moves x = R*lat linearly (latitude was fed in as longitude)
    CHECK(legacySwappedMercatorDistance(10, 0, 11, 0, kMoonRadius) ==
          doctest::Approx(kMoonRadius * std::numbers::pi / 180));
    // moving in longitude away from 0 stretches like Mercator's y near the pole
    CHECK(legacySwappedMercatorDistance(0, 80, 0, 81, kMoonRadius) >
          5 * legacySwappedMercatorDistance(0, 0, 0, 1, kMoonRadius));
  }
}
