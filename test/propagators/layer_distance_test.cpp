// SPDX-License-Identifier: BSD-3-Clause
// The layer-distance propagator (propagators/layer_distance.hpp) against a brute-force checker:
// active facts bound sums of gaps, durations are at least the sum of their gaps; before a full
// assignment a duration's minimum is the longest path through gap minima and active facts, and
// no solution is lost.
#include <doctest/doctest.h>

#include <gecode/minimodel.hh>

#include "propagator_check.hpp"
#include "propagators/argument_error.hpp"
#include "propagators/layer_distance.hpp"

using namespace redplan::propagators;
using redplan::test::CheckSpace;
using redplan::test::checkPropagator;

namespace {

/// Four layers (three gaps): fact 0 spans gaps 0-1 (weight 3), fact 1 spans gaps 1-2 (weight 2);
/// intervals [0, 3] and [1, 2].
LayerDistanceData sample() {
  LayerDistanceData d;
  d.facts = {{0, 2, 3}, {1, 3, 2}};
  d.intervals = {{0, 3}, {1, 2}};
  return d;
}

}  // namespace

TEST_SUITE("propagators") {
  TEST_CASE("layer distance: facts and durations on every assignment") {
    const auto data = sample();
    // x = g0, g1, g2, b0, b1, d0, d1
    checkPropagator({{0, 2}, {0, 2}, {0, 2}, {0, 1}, {0, 1}, {0, 6}, {0, 3}},
                    [&](CheckSpace& s) {
                      layerDistance(s, {s.x[0], s.x[1], s.x[2]}, {s.boolOf(3), s.boolOf(4)}, {s.x[5], s.x[6]}, data);
                    },
                    [&](const std::vector<int>& a) {
                      return layerDistanceHolds(data, {a[0], a[1], a[2]}, {a[3], a[4]}, {a[5], a[6]});
                    },
                    400);
  }

  TEST_CASE("layer distance: an active fact raises the duration that contains it, not the single gaps") {
    LayerDistanceData data;
    data.facts = {{1, 3, 50}};         // gaps 1 and 2 together hold 50
    data.intervals = {{0, 4}, {2, 3}};  // the whole span, and gap 2 alone
    CheckSpace s({{1, 100}, {0, 100}, {0, 100}, {5, 100}, {0, 1}, {0, 1000}, {0, 1000}});
    layerDistance(s, {s.x[0], s.x[1], s.x[2], s.x[3]}, {s.boolOf(4)}, {s.x[5], s.x[6]}, data);
    REQUIRE(s.status() != Gecode::SS_FAILED);
    CHECK(s.x[5].min() == 6);  // 1 + 0 + 0 + 5 before the fact is active
    Gecode::rel(s, s.x[4], Gecode::IRT_EQ, 1);
    REQUIRE(s.status() != Gecode::SS_FAILED);
    CHECK(s.x[5].min() == 56);  // 1 + 50 + 5
    CHECK(s.x[6].min() == 0);   // gap 2 alone is not bounded by the fact
    CHECK(s.x[1].min() == 0);
    // A fact whose gaps cannot reach its weight is switched off.
    CheckSpace t({{0, 10}, {0, 10}, {0, 1}, {0, 10}});
    LayerDistanceData tight;
    tight.facts = {{0, 2, 25}};
    tight.intervals = {{0, 2}};
    layerDistance(t, {t.x[0], t.x[1]}, {t.boolOf(2)}, {t.x[3]}, tight);
    REQUIRE(t.status() != Gecode::SS_FAILED);
    CHECK(t.x[2].val() == 0);
  }

  TEST_CASE("layer distance: misuse is an ArgumentError") {
    CheckSpace s({{0, 1}, {0, 1}, {0, 1}});
    LayerDistanceData bad;
    bad.facts = {{0, 3, 1}};  // beyond the single gap
    bad.intervals = {{0, 1}};
    CHECK_THROWS_AS(layerDistance(s, {s.x[0]}, {s.boolOf(1)}, {s.x[2]}, bad), ArgumentError);
    LayerDistanceData sizes = sample();
    CHECK_THROWS_AS(layerDistance(s, {s.x[0]}, {s.boolOf(1)}, {s.x[2]}, sizes), ArgumentError);
  }
}
