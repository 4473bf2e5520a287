// SPDX-License-Identifier: BSD-3-Clause
// AgentClocks (legs across layers): every agent arrives where it is needed, its legs may span
// layers. Checked against the pure checker on every assignment (propagator_check.hpp), and on
// hand-computed cases where the layered rule and the clocks differ.
#include <doctest/doctest.h>

#include <gecode/minimodel.hh>

#include "propagator_check.hpp"
#include "propagators/agent_clocks.hpp"

using namespace redplan::propagators;
using redplan::test::CheckSpace;
using redplan::test::checkPropagator;

namespace {
/// Two mobile agents (2 s and 3 s per crossing), one immobile; two locations; rho 1 s per
/// coalition and 1 s per agent.
AgentClocksData smallData(std::vector<int> firstLayer) {
  AgentClocksData d;
  d.timing.locations = 2;
  d.timing.type = {0, 1, 2};
  d.timing.mobile = {true, true, false};
  d.timing.travel = {{0, 2, 2, 0}, {0, 3, 3, 0}, {0, 100, 100, 0}};
  d.timing.coalitionSeconds = 1;
  d.timing.agentSeconds = 1;
  d.layers = 3;
  d.firstLayer = std::move(firstLayer);
  return d;
}

/// Every assignment of three agents on two locations over three layers (layer 0 at location 0),
/// tau_1 <= tau1Max, tau_2 <= tau2Max, and who serves the two requirements: the propagator
/// against the checker.
void checkAllAssignments(const AgentClocksData& data, int tau1Max, int tau2Max) {
  std::vector<std::pair<int, int>> dom;
  for (int a = 0; a < 3; ++a) {
    dom.push_back({0, 0});
    dom.push_back({0, 1});
    dom.push_back({0, 1});
  }
  dom.push_back({0, 0});
  dom.push_back({0, tau1Max});
  dom.push_back({0, tau2Max});
  for (int i = 0; i < 6; ++i) dom.push_back({0, 1});
  auto posOf = [](const std::vector<int>& a) {
    return std::vector<std::vector<int>>{{a[0], a[1], a[2]}, {a[3], a[4], a[5]}, {a[6], a[7], a[8]}};
  };
  auto servesOf = [](const std::vector<int>& a) {
    return std::vector<std::vector<int>>{{a[12], a[13], a[14]}, {a[15], a[16], a[17]}};
  };
  checkPropagator(dom,
                  [&](CheckSpace& s) {
                    Gecode::IntVarArgs pos, tau;
                    Gecode::BoolVarArgs serves;
                    for (int i = 0; i < 9; ++i) pos << s.x[i];
                    for (int i = 9; i < 12; ++i) tau << s.x[i];
                    for (int i = 12; i < 18; ++i) serves << s.boolOf(i);
                    agentClocks(s, pos, tau, serves, data);
                  },
                  [&](const std::vector<int>& a) {
                    return agentClocksHold(data, posOf(a), servesOf(a), {a[9], a[10], a[11]});
                  },
                  300);
}
}  // namespace

TEST_SUITE("propagators") {
  TEST_CASE("agent clocks: arrival by the layers where an agent is needed, on every assignment") {
    const AgentClocksData data = smallData({1, 2});
    checkAllAssignments(data, 3, 6);
  }

  TEST_CASE("agent clocks: release times delay every departure, on every assignment") {
    // The carry-free relaxation's release (cp/model/relaxation.hpp): agent 1 leaves no earlier
    // than 2 s, the immobile agent 2 no earlier than 1 s.
    AgentClocksData data = smallData({2, 1});
    data.release = {0, 2, 1};
    const std::vector<std::vector<int>> pos{{0, 0, 0}, {0, 1, 1}, {0, 0, 0}};
    CHECK(agentClockTimes(data, pos, {0, 1, 5})[1][1] == doctest::Approx(5));  // max(0, 0, 2) + 3
    CHECK(agentClocksHold(data, pos, {{0, 1, 0}, {0, 0, 0}}, {0, 1, 5}));
    CHECK_FALSE(agentClocksHold(data, pos, {{0, 1, 0}, {0, 0, 0}}, {0, 1, 4}));
    checkAllAssignments(data, 4, 8);
  }

  TEST_CASE("agent clocks: a leg may span a layer where the agent is not needed") {
    const AgentClocksData data = smallData({2});
    // Agent 1 (3 s) leaves at tau_0 = 0 and is needed at layer 2 only: tau_1 = 1 passes on the way.
    const std::vector<std::vector<int>> pos{{0, 0, 0}, {0, 1, 1}, {0, 0, 0}};
    CHECK(agentClocksHold(data, pos, {{0, 1, 0}}, {0, 1, 3}));
    CHECK_FALSE(agentClocksHold(data, pos, {{0, 1, 0}}, {0, 1, 2}));
    // The per-gap rule would need tau_1 >= 3; here only the last layer waits for the arrival.
    const auto ready = agentClockTimes(data, pos, {0, 1, 3});
    CHECK(ready[1][1] == doctest::Approx(3));
    CHECK(ready[1][2] == doctest::Approx(3));
    // Two mobile agents making the same move travel alone: no rho, each at its own speed.
    const std::vector<std::vector<int>> both{{0, 1, 1}, {0, 1, 1}, {0, 0, 0}};
    CHECK(agentClocksHold(data, both, {{1, 1, 0}}, {0, 0, 3}));
    CHECK(agentClockTimes(data, both, {0, 0, 3})[0][2] == doctest::Approx(2));
    // With the immobile agent on board the group pays rho (3 start coalitions, 3 agents: 6 s) and the slowest speed.
    const std::vector<std::vector<int>> group{{0, 1, 1}, {0, 1, 1}, {0, 1, 1}};
    CHECK(agentClockTimes(data, group, {0, 0, 9})[2][1] == doctest::Approx(9));
    CHECK(agentClocksHold(data, group, {{1, 1, 1}}, {0, 0, 9}));
    CHECK_FALSE(agentClocksHold(data, group, {{1, 1, 1}}, {0, 0, 8}));
  }
}
