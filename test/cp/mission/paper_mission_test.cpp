// SPDX-License-Identifier: BSD-3-Clause
// The paper's evaluation mission (missions/paper/lunar-transterra.xml): the counts of the paper's
// table and the two distance metrics of corpus.md §1.5.3.
#include <doctest/doctest.h>

#include <algorithm>
#include <set>

#include "cp/mission/mission_reader.hpp"
#include "test_paths.hpp"

using namespace redplan;
using namespace redplan::cp;

namespace {
MissionResult loadPaper(DistanceMetric metric = DistanceMetric::Auto) {
  LoadOptions options;
  options.catalog = orgmodel::Catalog::fromEnvironment();
  options.mission.metric = metric;
  return loadMission(test::kMissionsDir / "paper" / "lunar-transterra.xml", options);
}
}  // namespace

TEST_SUITE("cp/mission") {
  TEST_CASE("paper mission: pool, agents, locations, timepoints and requirements match the paper") {
    const auto result = loadPaper();
    INFO(result.diagnostics.format());
    REQUIRE(result.mission);
    const Mission& m = *result.mission;
    CHECK(m.agents().size() == 29);
    CHECK(m.mobileAgentCount() == 8);
    CHECK(m.immobileAgentCount() == 21);
    CHECK(m.pool().size() == 5);
    CHECK(m.locations().size() == 10);
    std::set<std::string> used;
    for (auto l : m.usedLocations()) used.insert(m.location(l).name);
    CHECK(used == std::set<std::string>{"lander", "b1", "b2", "b4", "b6", "b7"});
    CHECK(m.timepoints().size() == 15);
    CHECK(m.requirements().size() == 10);
    // every agent starts at the lander (requirement 0 names the whole pool)
    const auto lander = m.findLocation("lander");
    CHECK(std::all_of(m.agents().begin(), m.agents().end(), [&](const Agent& a) { return a.start == lander; }));
    // b2 [t2,t3] asks for LogisticHubProvider, LocationImageProvider, EmiPowerProvider and 3 Payloads
    const auto& r4 = m.requirement(m.requirementOfFileId(4));
    CHECK(m.location(r4.location).name == "b2");
    CHECK(r4.functionalities.size() == 3);
    CHECK(r4.minCount[m.findType("http://www.rock-robotics.org/2014/01/om-schema#Payload").index()] == 3);
    CHECK(m.agent(AgentId(0)).name == "SherpaTT#0");
  }

  TEST_CASE("paper mission: lander to b1 is 10 950 m great-circle and 48 226 m swapped-Mercator") {
    const auto gc = loadPaper();
    REQUIRE(gc.mission);
    const auto& m = *gc.mission;
    CHECK(toString(m.metric()) == std::string("great-circle"));
    const auto lander = m.findLocation("lander"), b1 = m.findLocation("b1");
    CHECK(m.distance(lander, b1).value == doctest::Approx(10950).epsilon(1.0 / 10950));
    CHECK(m.distance(b1, lander).value == m.distance(lander, b1).value);
    const auto legacy = m.withMetric(DistanceMetric::LegacySwappedMercator);
    REQUIRE(legacy.mission);
    CHECK(legacy.mission->distance(lander, b1).value == doctest::Approx(48226).epsilon(1.0 / 48226));
    // the other legs of corpus.md §1.5.3, within 1 m
    const std::pair<const char*, std::pair<double, double>> legs[] = {
        {"b2", {5173, 480991}}, {"b4", {8448, 286476}}, {"b6", {9375, 1330642}}, {"b7", {17529, 1351940}}};
    for (const auto& [name, want] : legs) {
      const auto to = m.findLocation(name);
      CHECK(std::abs(m.distance(lander, to).value - want.first) < 1.0);
      CHECK(std::abs(legacy.mission->distance(lander, to).value - want.second) < 1.0);
    }
    // travel time = distance / nominal velocity; SherpaTT moves at 0.5 m/s, Payload not at all
    const auto sherpa = m.findType("http://www.rock-robotics.org/2014/01/om-schema#SherpaTT");
    const auto payload = m.findType("http://www.rock-robotics.org/2014/01/om-schema#Payload");
    CHECK(m.travelTime(sherpa, lander, b1).value == doctest::Approx(m.distance(lander, b1).value / m.velocity(sherpa)));
    CHECK(m.velocity(sherpa) == doctest::Approx(0.5));
    CHECK(std::isinf(m.travelTime(payload, lander, b1).value));
    CHECK(m.travelTime(payload, b1, b1).value == 0.0);
  }
}
