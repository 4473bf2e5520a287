// SPDX-License-Identifier: BSD-3-Clause
// Every custom propagator against a brute-force checker on tiny domains (propagator_check.hpp).
#include <doctest/doctest.h>

#include <cmath>

#include <gecode/minimodel.hh>

#include "propagator_check.hpp"
#include "spec_checkers.hpp"
#include "propagators/argument_error.hpp"
#include "propagators/composition_support.hpp"
#include "propagators/energy_bound.hpp"
#include "propagators/leg_timing.hpp"
#include "propagators/reliability_bound.hpp"
#include "propagators/route_presence.hpp"
#include "propagators/transport_capacity.hpp"

using namespace redplan;
using namespace redplan::propagators;
using redplan::test::CheckSpace;
using redplan::test::checkPropagator;
namespace spec = redplan::test::spec;

namespace {
std::vector<LinearRow> sampleRows() {
  return {LinearRow{{2, 1, 0}, 3, true, "Camera"}, LinearRow{{0, 1, 1}, 2, true, "PowerSource"},
          LinearRow{{1, 0, 1}, 4, false, "mass"}};
}
std::vector<ReliabilityFactor> sampleFactors() {
  ReliabilityFactor a;
  a.perType = {1, 2};
  a.required = 2;
  a.failureKind = 2;  // Weibull: time-dependent
  a.eta = 3.0;
  a.beta = 2.0;
  ReliabilityFactor b;
  b.perType = {1, 0};
  b.required = 1;
  b.failureKind = 0;
  b.p = 0.1;
  return {a, b};
}

}  // namespace

TEST_SUITE("propagators") {
  TEST_CASE("composition support: matches the linear rows on every assignment") {
    const auto rows = sampleRows();
    checkPropagator({{0, 3}, {0, 3}, {0, 3}},
                    [&](CheckSpace& s) { compositionSupport(s, Gecode::IntVarArgs(s.x), rows); },
                    [&](const std::vector<int>& a) { return spec::rowsHold(rows, a); });
  }

  TEST_CASE("composition support: bounds follow from one row") {
    CheckSpace s({{0, 5}, {0, 5}});
    compositionSupport(s, Gecode::IntVarArgs(s.x), {LinearRow{{2, 0}, 5, true, "c"}, LinearRow{{1, 1}, 4, false, "p"}});
    REQUIRE(s.status() != Gecode::SS_FAILED);
    CHECK(s.x[0].min() == 3);  // 2 n0 >= 5
    CHECK(s.x[1].max() == 1);  // n0 + n1 <= 4 with n0 >= 3
  }

  TEST_CASE("composition support: misuse is an ArgumentError") {
    CheckSpace s({{0, 1}});
    CHECK_THROWS_AS(compositionSupport(s, Gecode::IntVarArgs(s.x), {LinearRow{{1, 1}, 1, true, ""}}), ArgumentError);
  }

  TEST_CASE("reliability bound: r is floor(K R) for counts and a time-dependent interval") {
    const auto factors = sampleFactors();
    constexpr int kRes = 40;
    // x = n0, n1, ts, te, r; ts <= te as in every model (semantics §2: ts < te, and ts = te here
    // for a zero-length interval)
    checkPropagator({{0, 2}, {0, 2}, {0, 2}, {1, 3}, {0, kRes}},
                    [&](CheckSpace& s) {
                      Gecode::rel(s, s.x[2], Gecode::IRT_LQ, s.x[3]);
                      reliabilityBound(s, {s.x[0], s.x[1]}, s.x[2], s.x[3], s.x[4], factors, kRes);
                    },
                    [&](const std::vector<int>& a) {
                      return a[2] <= a[3] && a[4] == spec::scaledReliability(factors, {a[0], a[1]}, a[2], a[3], kRes);
                    },
                    400);
  }

  TEST_CASE("reliability bound: with a separate duration variable kept equal to te - ts") {
    const auto factors = sampleFactors();
    constexpr int kRes = 40;
    // x = n0, ts, te, dur, r (one count: the first factor's type)
    std::vector<ReliabilityFactor> one{factors[0]};
    one[0].perType = {2};
    one[0].beta = 1.0;  // duration-only survival: the tightened bound applies
    checkPropagator({{0, 2}, {0, 2}, {0, 4}, {0, 4}, {0, kRes}},
                    [&](CheckSpace& s) {
                      Gecode::rel(s, s.x[3] == s.x[2] - s.x[1]);
                      reliabilityBound(s, {s.x[0]}, s.x[1], s.x[2], s.x[3], s.x[4], one, kRes);
                    },
                    [&](const std::vector<int>& a) {
                      return a[3] == a[2] - a[1] && a[4] == spec::scaledReliability(one, {a[0]}, a[1], a[2], kRes);
                    },
                    400);
  }

  TEST_CASE("reliability bound: a required reliability caps the duration") {
    // One instance with a half-life of 10 s: R(d) = 2^(-d/10) >= 0.5 exactly when d <= 10.
    ReliabilityFactor f;
    f.perType = {1};
    f.failureKind = 1;
    f.lambda = std::log(2.0) / 10.0;
    constexpr int kRes = 1000;
    // x = n, ts, te, dur, r
    CheckSpace s({{1, 1}, {0, 100}, {0, 200}, {1, 200}, {500, kRes}});
    Gecode::rel(s, s.x[3] == s.x[2] - s.x[1]);
    reliabilityBound(s, {s.x[0]}, s.x[1], s.x[2], s.x[3], s.x[4], {f}, kRes);
    REQUIRE(s.status() != Gecode::SS_FAILED);
    CHECK(s.x[3].max() == 10);
    CHECK(s.x[2].max() == 110);  // through dur = te - ts
    // A constant model does not depend on the duration: nothing is cut.
    ReliabilityFactor c;
    c.perType = {1};
    c.p = 0.1;
    CheckSpace t({{1, 1}, {0, 100}, {0, 200}, {1, 200}, {500, kRes}});
    reliabilityBound(t, {t.x[0]}, t.x[1], t.x[2], t.x[3], t.x[4], {c}, kRes);
    REQUIRE(t.status() != Gecode::SS_FAILED);
    CHECK(t.x[3].max() == 200);
  }

  TEST_CASE("reliability bound: the paper's SherpaTT example gives 0.8125") {
    // Localization, Locomotion, Mapping, PowerSource 1/1 and Camera 1 of 2, all p = 0.95.
    std::vector<ReliabilityFactor> f;
    for (int i = 0; i < 4; ++i) f.push_back(ReliabilityFactor{{1}, 1, 0, 0.05, 0, 0, 1, ""});
    f.push_back(ReliabilityFactor{{2}, 1, 0, 0.05, 0, 0, 1, "Camera"});
    CHECK(reliabilityOf(f, {1}, 0, 1) == doctest::Approx(0.81247).epsilon(1e-4));
    CHECK(spec::reliability(f, {1}, 0, 1) == doctest::Approx(0.81247).epsilon(1e-4));  // the checker too
    CHECK(rsub(2, 1, 0.9) == 0.0);
  }

  TEST_CASE("transport capacity: legs within capacity on every assignment") {
    TransportData data;
    data.locations = 3;
    // agents: carrier cap 1, carrier cap 2, payload 1, payload 2; dimension 1: a class limit
    data.demand = {{0, 0, 1, 2}, {0, 0, 1, 0}};
    data.capacity = {{1, 2, 0, 0}, {0, 1, 0, 0}};
    checkPropagator({{0, 2}, {0, 2}, {0, 2}, {0, 2}, {0, 2}, {0, 2}, {0, 2}, {0, 2}},
                    [&](CheckSpace& s) {
                      transportCapacity(s, {s.x[0], s.x[1], s.x[2], s.x[3]}, {s.x[4], s.x[5], s.x[6], s.x[7]}, data);
                    },
                    [&](const std::vector<int>& a) {
                      return spec::capacityHolds(data, {a[0], a[1], a[2], a[3]}, {a[4], a[5], a[6], a[7]});
                    });
  }

  TEST_CASE("transport capacity: an indispensable carrier is forced onto the leg") {
    TransportData data;
    data.locations = 2;
    data.demand = {{0, 0, 2}};
    data.capacity = {{1, 2, 0}};
    CheckSpace s({{0, 0}, {0, 1}, {0, 0}, {0, 1}, {0, 1}, {1, 1}});
    transportCapacity(s, {s.x[0], s.x[1], s.x[2]}, {s.x[3], s.x[4], s.x[5]}, data);
    REQUIRE(s.status() != Gecode::SS_FAILED);
    CHECK(s.x[1].assigned());
    CHECK(s.x[4].val() == 1);  // the capacity-2 carrier goes 0 -> 1
  }

  TEST_CASE("route presence: served requirements fix the route over their layers") {
    PresenceData data{{0, 1, 1}, {0, 1, 2}, {1, 2, 2}};
    checkPropagator({{0, 1}, {0, 1}, {0, 1}, {0, 2}, {0, 2}, {0, 2}},
                    [&](CheckSpace& s) {
                      routePresence(s, {s.boolOf(0), s.boolOf(1), s.boolOf(2)}, {s.x[3], s.x[4], s.x[5]}, data);
                    },
                    [&](const std::vector<int>& a) { return spec::presentWhereServing(data, {a[0], a[1], a[2]}, {a[3], a[4], a[5]}); });
  }

  TEST_CASE("leg timing: the gap holds travel plus reconfiguration on every assignment") {
    // Paper and upstream rho, t_a = 2 s and t_b = 1 s (different, so that counting coalitions and
    // counting agents are told apart; two merging singletons then need 2*2 + 2*1 = 6 s).
    // Also with agents 0 and 2 starting docked (<start-coalition/>): while neither has moved they
    // are one coalition, so leaving together costs nothing and joining agent 1 costs two coalitions.
    for (const auto& startGroup : {std::vector<int>{}, std::vector<int>{0, -1, 0}})
    for (bool upstream : {false, true}) {
      CAPTURE(upstream);
      CAPTURE(startGroup.size());
      LegTimingData data;
      data.startGroup = startGroup;
      data.locations = 2;
      data.layer = 1;
      data.type = {0, 0, 1};
      data.mobile = {true, true, false};
      data.travel = {{0, 2, 2, 0}, {0, 100, 100, 0}};
      data.coalitionSeconds = 2;
      data.agentSeconds = 1;
      data.upstreamFormula = upstream;
      // pos agent-major: agent a layers 0..2 at x[3a..3a+2]; then the gap between layers 1 and 2
      std::vector<std::pair<int, int>> dom(9, {0, 1});
      dom.push_back({0, 11});
      auto posOf = [](const std::vector<int>& a) {
        return std::vector<std::vector<int>>{{a[0], a[1], a[2]}, {a[3], a[4], a[5]}, {a[6], a[7], a[8]}};
      };
      checkPropagator(dom,
                      [&](CheckSpace& s) {
                        Gecode::IntVarArgs pos;
                        for (int i = 0; i < 9; ++i) pos << s.x[i];
                        legTiming(s, pos, s.x[9], data);
                      },
                      [&](const std::vector<int>& a) { return a[9] >= spec::neededGap(data, posOf(a)); }, 400);
    }
  }

  TEST_CASE("leg timing: rho of the paper formula and of the upstream sum") {
    LegTimingData d;
    CHECK(reconfigurationSeconds({-1, -2}, d) == 600 * 2 + 100 * 2);
    CHECK(reconfigurationSeconds({5, 5, 5}, d) == 0);
    d.upstreamFormula = true;
    d.agentSeconds = 180;
    CHECK(reconfigurationSeconds({5, 5, -3}, d) == (600 + 180 * 2) + (600 + 180));
  }

  TEST_CASE("energy bound: e is floor(scale * power * H) on every assignment") {
    const std::vector<double> power{2.0, 3.0, 0.5};
    const double scale = 0.5;
    checkPropagator({{0, 1}, {0, 1}, {0, 1}, {0, 5}, {0, 16}},
                    [&](CheckSpace& s) {
                      energyBound(s, {s.boolOf(0), s.boolOf(1), s.boolOf(2)}, s.x[3], s.x[4], power, scale);
                    },
                    [&](const std::vector<int>& a) {
                      return a[4] == spec::scaledEnergy(scale, power, {a[0], a[1], a[2]}, a[3]);
                    });
  }

  TEST_CASE("energy bound: a committed agent and the horizon's minimum bound the energy") {
    CheckSpace s({{1, 1}, {0, 1}, {10, 20}, {0, 1000}});
    energyBound(s, {s.boolOf(0), s.boolOf(1)}, s.x[2], s.x[3], {100.0, 50.0}, 0.1);
    REQUIRE(s.status() != Gecode::SS_FAILED);
    CHECK(s.x[3].min() == 100);  // 0.1 * 100 W * 10 s
    CHECK(s.x[3].max() == 300);  // 0.1 * 150 W * 20 s
    Gecode::rel(s, s.x[3], Gecode::IRT_LQ, 140);
    REQUIRE(s.status() != Gecode::SS_FAILED);
    CHECK(s.x[1].val() == 0);   // the second agent no longer fits
    CHECK(s.x[2].max() == 14);  // and the horizon is capped
  }
}
