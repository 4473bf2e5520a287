// SPDX-License-Identifier: BSD-3-Clause
// Atomic and composite numeric properties (oracles 97-116), operation cost and motion (117).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "orgmodel/agent_properties.hpp"
#include "orgmodel/operation_cost.hpp"
#include "orgmodel/vocabulary.hpp"
#include "query_fixtures.hpp"

using namespace redplan;
using namespace redplan::orgmodel;
using redplan::test::pool;
using redplan::test::S;

TEST_SUITE("orgmodel") {
  TEST_CASE("agent properties: atomic transport values and per-class limits, oracles 97-104") {
    const auto& m = *test::transterra();
    for (const char* t : {"Sherpa", "BaseCamp", "Payload"}) CHECK(atomicProperties(m, S(t)).transportDemand == 1.0);
    CHECK(atomicProperties(m, S("Sherpa")).transportCapacity == 10.0);
    CHECK(transportLimit(m, S("Sherpa"), S("CREX")) == 2);
    CHECK(transportLimit(m, S("Sherpa"), S("CoyoteIII")) == 2);
    CHECK(transportLimit(m, S("Sherpa"), S("BaseCamp")) == 2);
    CHECK(transportLimit(m, S("Sherpa"), S("Payload")) == 10);
    CHECK(transportLimit(m, S("CREX"), S("Payload")) == 2);
    CHECK(transportLimit(m, S("CREX"), S("BaseCamp")) == 0);
  }

  TEST_CASE("agent properties: composite inference rules, oracles 105-112") {
    const auto& m = *test::transterra();
    CHECK(compositeProperties(m, pool({{"Sherpa", 1}, {"Payload", 1}})).transportCapacity == 9.0);
    CHECK(compositeProperties(m, pool({{"Sherpa", 2}, {"Payload", 2}})).transportCapacity == 18.0);
    CHECK(compositeProperties(m, pool({{"CREX", 1}, {"Payload", 1}})).transportCapacity == 1.0);
    CHECK(compositeProperties(m, pool({{"Sherpa", 1}})).energyCapacity == doctest::Approx(480.0));
    CHECK(compositeProperties(m, pool({{"Payload", 1}})).energyCapacity == 0.0);
    CHECK(compositeProperties(m, pool({{"Payload", 1}, {"Sherpa", 1}})).energyCapacity == doctest::Approx(480.0));
    const double e3 = compositeProperties(m, pool({{"Sherpa", 1}, {"Payload", 1}, {"CREX", 1}})).energyCapacity;
    CHECK(e3 > 480.0);
    CHECK(e3 == doctest::Approx(595.2));
    CHECK(propertyValue(m, pool({{"Sherpa", 1}}), vocab::kNominalVelocity) == 0.5);
    CHECK(propertyValue(m, pool({{"Payload", 1}}), vocab::kNominalVelocity) == 0.0);
    CHECK(propertyValue(m, pool({{"Payload", 1}, {"Sherpa", 1}}), vocab::kNominalVelocity) == 0.5);
    // paper rule: the transport provider with max tcap sets the pace (not a sum, not the fastest)
    CHECK(compositeProperties(m, pool({{"Sherpa", 2}})).velocity == 0.5);
    CHECK(compositeProperties(m, pool({{"CREX", 1}, {"Sherpa", 1}})).velocity == 0.5);  // Sherpa: tcap 10 > 2
    CHECK(compositeProperties(m, pool({{"CREX", 1}, {"CoyoteIII", 1}})).velocity == doctest::Approx(0.2));  // CoyoteIII tcap 4
    CHECK(compositeProperties(m, pool({{"Sherpa", 1}, {"Payload", 1}})).mass == doctest::Approx(163.0));
    CHECK(atomicProperties(m, S("PayloadBattery")).energyCapacity == doctest::Approx(115.2));
    // PayloadCamera inherits Payload's velocity 0 through the ancestor fallback
    CHECK(atomicProperties(m, S("PayloadCamera")).velocity == 0.0);
  }

  TEST_CASE("agent properties: energy shares, oracles 113-116") {
    const auto& m = *test::transterra();
    const auto p = pool({{"Sherpa", 1}, {"Payload", 1}, {"CREX", 1}});
    CHECK(energyShare(m, p, S("Sherpa")) == doctest::Approx(0.806452).epsilon(1e-5));
    CHECK(energyShare(m, p, S("Payload")) == 0.0);
    CHECK(energyShare(m, p, S("CREX")) == doctest::Approx(0.193548).epsilon(1e-5));
    CHECK(energyShare(m, pool({{"Sherpa", 1}}), S("Sherpa")) == 1.0);
  }

  TEST_CASE("operation cost: P x t, travel time and linear position (oracle 117)") {
    const auto& m = *test::transterra();
    const auto pos = linearPosition(m, pool({{"Sherpa", 1}}), {0, 0, 0}, {100, 0, 0}, Duration{60.0});
    CHECK(pos[0] == doctest::Approx(30.0));
    CHECK(pos[1] == 0.0);
    CHECK(pos[2] == 0.0);
    CHECK(linearPosition(m, pool({{"Sherpa", 1}}), {0, 0, 0}, {100, 0, 0}, Duration{1000.0})[0] == doctest::Approx(100.0));
    // Sherpa 120 W for one hour = 0.12 kWh; zero interval costs nothing
    CHECK(operationCost(m, S("Sherpa"), Duration{3600.0}).value == doctest::Approx(0.12));
    CHECK(operationCost(m, pool({{"Sherpa", 1}, {"Payload", 2}}), Duration{3600.0}).value == doctest::Approx(0.17));
    CHECK(operationCost(m, pool({{"Sherpa", 1}}), Duration{0.0}).value == 0.0);
    CHECK(travelTime(m, pool({{"Sherpa", 1}}), Distance{100.0}).value == doctest::Approx(200.0));
    CHECK(std::isinf(travelTime(m, pool({{"Payload", 1}}), Distance{100.0}).value));
  }
}
