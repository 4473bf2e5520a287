// SPDX-License-Identifier: BSD-3-Clause
// Functional saturation bounds (oracles 1-11, 59) and property-constraint merging (60-62).
#include <doctest/doctest.h>

#include "orgmodel/saturation_bound.hpp"
#include "orgmodel/vocabulary.hpp"
#include "query_fixtures.hpp"

using namespace redplan;
using namespace redplan::orgmodel;
using redplan::test::pool;
using redplan::test::S;

TEST_SUITE("orgmodel") {
  TEST_CASE("saturation bound: FSB(f, m) on TransTerrA, oracles 1-10") {
    const auto& m = *test::transterra();
    struct Row { const char* f; const char* type; std::uint32_t expected; };
    const Row rows[] = {
        {"LocationImageProvider", "Sherpa", 1}, {"LocationImageProvider", "BaseCamp", 0},
        {"StereoImageProvider", "Sherpa", 1},   {"StereoImageProvider", "Payload", 0},
        {"StereoImageProvider", "PayloadCamera", 2}, {"LocationImageProvider", "Sherpa", 1},
        {"EmiPowerProvider", "Sherpa", 1},      {"EmiPowerProvider", "CREX", 1},
        {"TransportProvider", "CREX", 1},       {"StereoImageProvider", "CREX", 2},
        // from moreorg.md §3.4: Payload contributes one EMI, PayloadBattery one power source
        {"TransportProvider", "Payload", 1},    {"MoveTo", "PayloadBattery", 1},
        {"LogisticHubProvider", "BaseCamp", 1},
    };
    for (const auto& r : rows) {
      CAPTURE(r.f);
      CAPTURE(r.type);
      CHECK(saturationBound(m, S(r.f), S(r.type)) == r.expected);
    }
  }

  TEST_CASE("saturation bound: of a set over a pool is the max per type, capped by the pool (oracle 11)") {
    const auto& m = *test::transterra();
    const auto b = saturationBound(m, {S("StereoImageProvider"), S("ImageProvider"), S("EmiPowerProvider")},
                                   pool({{"Sherpa", 3}, {"CREX", 2}, {"Payload", 10}}));
    CHECK(b == pool({{"CREX", 2}, {"Payload", 1}, {"Sherpa", 1}}));
    // capped: one CREX in the pool
    CHECK(saturationBound(m, {S("StereoImageProvider")}, pool({{"CREX", 1}})) == pool({{"CREX", 1}}));
  }

  TEST_CASE("saturation bound: with transportCapacity >= 30 the bound scales (oracle 59)") {
    const auto& m = *test::transterra();
    const ConstrainedFunctionality tp{S("TransportProvider"), {{vocab::kTransportCapacity, PropertyConstraint::Op::GreaterEqual, 30.0}}};
    const ConstrainedFunctionality stereo{S("StereoImageProvider"), {}};
    const auto b = saturationBound(m, std::vector<ConstrainedFunctionality>{tp, stereo}, pool({{"Sherpa", 30}, {"CREX", 30}}));
    CHECK(b == pool({{"CREX", 15}, {"Sherpa", 3}}));
    CHECK(scalingFactor(m, pool({{"Sherpa", 1}}), tp) == 3);
    CHECK(scalingFactor(m, pool({{"CREX", 1}}), tp) == 15);
    CHECK(scalingFactor(m, pool({{"Payload", 1}}), tp) == 0);  // tcap 0: no number of copies helps
    const ConstrainedFunctionality capped{S("TransportProvider"),
                                          {{vocab::kTransportCapacity, PropertyConstraint::Op::GreaterEqual, 15.0},
                                           {vocab::kTransportCapacity, PropertyConstraint::Op::LessEqual, 15.0}}};
    CHECK(scalingFactor(m, pool({{"Sherpa", 1}}), capped) == 0);  // 10 < 15, 20 > 15
  }

  TEST_CASE("saturation bound: merging constraints on one property, oracles 60-62") {
    using Op = PropertyConstraint::Op;
    const auto& p = vocab::kTransportCapacity;
    auto a = mergeConstraints({{p, Op::GreaterEqual, 0.0}, {p, Op::LessEqual, 10.0}});
    REQUIRE(a);
    CHECK(a->lo == 0.0);
    CHECK(a->hi == 10.0);
    CHECK_FALSE(mergeConstraints({{p, Op::GreaterEqual, 15.0}, {p, Op::LessEqual, 10.0}}));
    auto c = mergeConstraints({{p, Op::GreaterEqual, 15.0}, {p, Op::LessEqual, 20.0}, {p, Op::Equal, 17.5}});
    REQUIRE(c);
    CHECK(c->lo == 17.5);
    CHECK(c->hi == 17.5);
    auto neg = mergeConstraints({{p, Op::GreaterEqual, -5.0}});
    REQUIRE(neg);
    CHECK(neg->lo == 0.0);  // clamped
  }
}
