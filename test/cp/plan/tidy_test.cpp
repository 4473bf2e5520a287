// SPDX-License-Identifier: BSD-3-Clause
// The verified tidy-up (cp/plan/tidy.hpp): a plan with a move after the rover's last task loses
// that move, still verifies and costs the same; a move that carries a payload to its task stays.
#include <doctest/doctest.h>

#include <fmt/format.h>

#include "cp/mission/mission_reader.hpp"
#include "cp/plan/plan_json.hpp"
#include "cp/plan/plan_loading.hpp"
#include "cp/plan/tidy.hpp"
#include "cp/plan/verifier.hpp"
#include "test/cp/plan/tiny_plans.hpp"
#include "test/search/tiny_mission_generator.hpp"
#include "test/violations.hpp"

using namespace redplan;
using namespace redplan::cp;

namespace {
std::shared_ptr<const Mission> loadRoverMission() { return test::loadTinyMission("one-rover-one-payload"); }
Plan loadRoverPlan() { return test::loadTinyPlan("one-rover-one-payload"); }

/// `sherpas` SherpaTT at a depot; an image is asked for at a site 1 km away on [t2, t3] and, with
/// `depotImage`, one at the depot at the same time.
std::shared_ptr<const Mission> imagingMission(int sherpas, bool depotImage) {
  std::string xml = test::tinyMissionHead("imaging", sherpas, 0, 0);
  xml += "  <constants>\n    <location><id>depot</id><x>0</x><y>0</y><z>0</z></location>\n"
         "    <location><id>site</id><x>1000</x><y>0</y><z>0</z></location>\n  </constants>\n  <requirements>\n";
  xml += test::tinyRequirement(0, "depot", "t0", "t1", {{"SherpaTT", sherpas}});
  xml += test::tinyRequirement(1, "site", "t2", "t3", {{"LocationImageProvider", 1}});
  if (depotImage) xml += test::tinyRequirement(2, "depot", "t2", "t3", {{"LocationImageProvider", 1}});
  xml += "  </requirements>\n  <constraints>\n    <temporal-constraints>\n"
         "      <lessThan lval=\"t0\" rval=\"t1\"/>\n      <lessThan lval=\"t1\" rval=\"t2\"/>\n"
         "      <lessThan lval=\"t2\" rval=\"t3\"/>\n    </temporal-constraints>\n  </constraints>\n</mission>\n";
  LoadOptions load;
  load.catalog = orgmodel::Catalog::fromEnvironment();
  auto loaded = loadMissionText(xml, "imaging.xml", load);
  INFO(loaded.diagnostics.format());
  REQUIRE(loaded.mission);
  return loaded.mission;
}

/// A plan of imagingMission: SherpaTT#0 and #1 drive to the site and are both assigned there;
/// a third rover, if any, images the depot. Its cost block is the verifier's.
Plan imagingPlan(const Mission& mission, int sherpas) {
  Plan plan;
  plan.missionFile = "imaging.xml";
  plan.costReported = false;
  plan.times = {{"t0", 0}, {"t1", 1}, {"t2", 3001}, {"t3", 3002}};
  std::vector<std::string> all;
  for (int i = 0; i < sherpas; ++i) all.push_back(fmt::format("SherpaTT#{}", i));
  plan.requirements = {{0, "depot", "t0", "t1", all, 0.0, true, false},
                       {1, "site", "t2", "t3", {"SherpaTT#0", "SherpaTT#1"}, 0.0, true, false}};
  if (sherpas > 2) plan.requirements.push_back({2, "depot", "t2", "t3", {"SherpaTT#2"}, 0.0, true, false});
  const std::string type = "http://www.rock-robotics.org/2014/01/om-schema#SherpaTT";
  for (int i = 0; i < sherpas; ++i) {
    if (i < 2) plan.agents.push_back({all[static_cast<std::size_t>(i)], type, {{"depot", 0.0, 1.0}, {"site", 3001.0, std::nullopt}}});
    else plan.agents.push_back({all[static_cast<std::size_t>(i)], type, {{"depot", 0.0, std::nullopt}}});
  }
  plan.legs = {{"depot", "site", 1.0, 3001.0, {"SherpaTT#0"}, {}}, {"depot", "site", 1.0, 3001.0, {"SherpaTT#1"}, {}}};
  const auto report = verifyPlan(mission, plan, plan.options);
  INFO(test::violationText(report));
  REQUIRE(report.valid());
  plan.cost.cost = report.score.cost;
  plan.cost.sat = report.score.sat;
  plan.cost.saf = report.score.saf;
  return plan;
}
}  // namespace

TEST_SUITE("cp/plan") {
  TEST_CASE("tidy-up: a move that serves nothing is removed, the plan still verifies and costs the same") {
    const auto mission = loadRoverMission();
    Plan plan = loadRoverPlan();
    // After delivering the payload the rover drives back to the depot, which nothing asks for.
    auto& rover = plan.agents.at(0);
    REQUIRE(rover.agent == "SherpaTT#0");
    rover.stays.back().departure = 3500.0;
    rover.stays.push_back({"depot", 5500.0, std::nullopt});
    plan.legs.push_back({"site", "depot", 3500.0, 5500.0, {"SherpaTT#0"}, {}});
    const auto before = verifyPlan(*mission, plan, plan.options);
    REQUIRE(before.valid());

    const auto tidied = tidyPlan(*mission, plan, plan.options);
    CHECK(tidied.removedStays == 1);
    CHECK(tidied.removedLegs == 1);
    CHECK(tidied.plan.legs.size() == 1);
    CHECK(tidied.plan.agents.at(0).stays.size() == 2);
    CHECK_FALSE(tidied.plan.agents.at(0).stays.back().departure.has_value());
    const auto after = verifyPlan(*mission, tidied.plan, plan.options);
    CHECK(after.valid());
    CHECK(after.score.cost == doctest::Approx(before.score.cost).epsilon(1e-12));
  }

  TEST_CASE("tidy-up: a rover that no requirement needs goes back to its start, the one needed stays") {
    // Three SherpaTT: two drive 1 km to image a site, the third images the depot meanwhile. Both
    // at the site are assigned (valid, beyond the need); SAF is the lowest R, a single rover's,
    // either way. E counts all three; sending the first home verifies, keeps SAT and SAF and
    // costs less; the second then serves alone and is needed; the third never moves.
    const auto mission = imagingMission(3, true);
    const Plan plan = imagingPlan(*mission, 3);
    const auto before = verifyPlan(*mission, plan, plan.options);
    const auto tidied = tidyPlan(*mission, plan, plan.options);
    CHECK(tidied.idleAgents == 1);
    const auto after = verifyPlan(*mission, tidied.plan, plan.options);
    CHECK(after.valid());
    CHECK(after.score.cost < before.score.cost - 1e-6);
    CHECK(after.score.saf == doctest::Approx(before.score.saf).epsilon(1e-12));
    CHECK(after.score.energyKwh == doctest::Approx(before.score.energyKwh * 2 / 3).epsilon(1e-9));
    CHECK(tidied.plan.cost.cost == doctest::Approx(after.score.cost).epsilon(1e-12));
    REQUIRE(tidied.plan.agents.size() == 3);
    CHECK(tidied.plan.agents[0].stays.size() == 1);  // SherpaTT#0 at the depot throughout
    CHECK(tidied.plan.agents[1].stays.size() == 2);  // SherpaTT#1 still images the site
    CHECK(tidied.plan.legs.size() == 1);
  }

  TEST_CASE("tidy-up: a redundant rover that raises SAF stays") {
    // One image at the site, two rovers assigned: the second one's redundancy is SAF itself.
    const auto mission = imagingMission(2, false);
    const Plan plan = imagingPlan(*mission, 2);
    const auto tidied = tidyPlan(*mission, plan, plan.options);
    CHECK(tidied.idleAgents == 0);
    CHECK(tidied.plan.legs.size() == 2);
  }

  TEST_CASE("tidy-up: a move that carries an agent to its task is kept") {
    const auto mission = loadRoverMission();
    const Plan plan = loadRoverPlan();
    const auto tidied = tidyPlan(*mission, plan, plan.options);
    CHECK(tidied.removedStays == 0);
    CHECK(tidied.plan.legs.size() == plan.legs.size());
  }
}
