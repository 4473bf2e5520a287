// SPDX-License-Identifier: BSD-3-Clause
// LegTiming with layer times: a leg departs at max(tau_k, last member's arrival + rho), so the
// reconfiguration may overlap the time the group waits at its place before tau_k. Checked against
// a brute-force enumeration of every assignment (propagator_check.hpp).
#include <doctest/doctest.h>

#include <gecode/minimodel.hh>

#include "propagator_check.hpp"
#include "propagators/leg_timing.hpp"

using namespace redplan::propagators;
using redplan::test::CheckSpace;
using redplan::test::checkPropagator;

TEST_SUITE("propagators") {
  TEST_CASE("leg timing with layer times: departure after the last arrival plus rho, on every assignment") {
    for (const auto& startGroup : {std::vector<int>{}, std::vector<int>{0, -1, 0}, std::vector<int>{1, 1, 1}}) {
    CAPTURE(startGroup.size());
    LegTimingData data;
    data.startGroup = startGroup;
    data.locations = 2;
    data.layer = 1;
    data.type = {0, 0, 1};
    data.mobile = {true, true, false};
    data.travel = {{0, 2, 2, 0}, {0, 100, 100, 0}};
    data.coalitionSeconds = 1;
    data.agentSeconds = 1;
    // x: positions agent-major (layers 0..2; layer 0 is the start 0), then gap_1, tau_0, tau_1, tau_2.
    std::vector<std::pair<int, int>> dom;
    for (int a = 0; a < 3; ++a) {
      dom.push_back({0, 0});
      dom.push_back({0, 1});
      dom.push_back({0, 1});
    }
    dom.push_back({0, 7});  // gap
    dom.push_back({0, 0});  // tau_0
    dom.push_back({0, 3});  // tau_1
    dom.push_back({0, 7});  // tau_2
    auto posOf = [](const std::vector<int>& a) {
      return std::vector<std::vector<int>>{{a[0], a[1], a[2]}, {a[3], a[4], a[5]}, {a[6], a[7], a[8]}};
    };
    // Rho here: 2 coalitions of 2 agents = 1 * 2 + 1 * 2 = 4 s, 3 agents = 5 s; travel 2 s.
    checkPropagator(dom,
                    [&](CheckSpace& s) {
                      Gecode::IntVarArgs pos, tau;
                      for (int i = 0; i < 9; ++i) pos << s.x[i];
                      for (int i = 10; i < 13; ++i) tau << s.x[i];
                      Gecode::rel(s, s.x[9] == s.x[12] - s.x[11]);
                      legTiming(s, pos, s.x[9], tau, data);
                    },
                    [&](const std::vector<int>& a) {
                      return a[9] == a[12] - a[11] && legTimesHold(data, posOf(a), {a[10], a[11], a[12]});
                    },
                    400);
    }
  }

  TEST_CASE("leg timing with layer times: agents waiting since the start reconfigure before tau_k") {
    LegTimingData data;
    data.locations = 2;
    data.layer = 1;
    data.type = {0, 1};
    data.mobile = {true, false};
    data.travel = {{0, 10, 10, 0}, {0, 100, 100, 0}};
    data.coalitionSeconds = 600;
    data.agentSeconds = 100;
    // Both stay at 0 until layer 1 (tau_1 = 1000 s), then leave together: rho 1400 s from time 0.
    const std::vector<std::vector<int>> pos{{0, 0, 1}, {0, 0, 1}};
    CHECK(legTimesHold(data, pos, {0, 1000, 1410}));
    CHECK_FALSE(legTimesHold(data, pos, {0, 1000, 1409}));
    // Departing at tau_1 + rho would need tau_2 >= 2410: the gap-only form's reading.
    CHECK(requiredGap(data, pos) == 1410);
    // With tau_1 later than the reconfiguration the leg departs at tau_1.
    CHECK(legTimesHold(data, pos, {0, 2000, 2010}));
    CHECK_FALSE(legTimesHold(data, pos, {0, 2000, 2009}));
    // Started docked (<start-coalition/>), they leave at tau_1 with no reconfiguration at all.
    data.startGroup = {4, 4};
    CHECK(legTimesHold(data, pos, {0, 1000, 1010}));
    CHECK_FALSE(legTimesHold(data, pos, {0, 1000, 1009}));
    CHECK(requiredGap(data, pos) == 10);
    // Docked in different start groups they are two coalitions again.
    data.startGroup = {4, 5};
    CHECK(requiredGap(data, pos) == 1410);
  }
}
