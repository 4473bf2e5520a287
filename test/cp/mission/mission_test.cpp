// SPDX-License-Identifier: BSD-3-Clause
// Mission::create on specs built in code: merging of requirements (union of functionalities, max
// of minima, min of maxima), start locations, warnings for suspicious input, with...() variants.
#include <doctest/doctest.h>

#include "cp/mission/mission.hpp"
#include "orgmodel/vocabulary.hpp"
#include "rover_box_model.hpp"

using namespace redplan;
using namespace redplan::cp;

namespace {
using test::kBox;
using test::kCam;
using test::kDrill;
using test::kRover;
std::shared_ptr<const orgmodel::OrganizationModel> model() { return test::roverBoxModel(); }

MissionSpec spec() {
  MissionSpec s;
  s.file = "code.xml";
  s.pool = {{kRover, 2, {}}, {kBox, 3, {}}};
  s.locations = {{"depot", CoordinateKind::Cartesian, 0, 0, 0, 0, 0, "", {}},
                 {"site", CoordinateKind::Cartesian, 30, 40, 0, 0, 0, "", {}},
                 {"spare", CoordinateKind::Cartesian, 1, 1, 0, 0, 0, "", {}}};
  const auto req = test::requirementItem;
  s.requirements = {req(0, "depot", "t0", "t1", {{kRover, 2, std::nullopt, {}}, {kBox, 2, std::nullopt, {}}}),
                    req(1, "site", "t2", "t3", {{kBox, 1, 3, {}}, {kCam, 1, std::nullopt, {}}}),
                    req(2, "site", "t2", "t3", {{kBox, 2, 2, {}}, {kDrill, 1, std::nullopt, {}}})};
  s.relations = {{"t1", "t2", TemporalRelationKind::Less, {}}};
  return s;
}

bool hasWarning(const Diagnostics& d, const std::string& text) {
  for (const auto& i : d.items())
    if (i.severity == Severity::Warning && i.message.find(text) != std::string::npos) return true;
  return false;
}
}  // namespace

TEST_SUITE("cp/mission") {
  TEST_CASE("mission: requirements with equal location and interval are merged") {
    const auto r = Mission::create(spec(), model());
    INFO(r.diagnostics.format());
    REQUIRE(r.mission);
    const Mission& m = *r.mission;
    REQUIRE(m.requirements().size() == 2);
    const auto& merged = m.requirement(m.requirementOfFileId(2));
    CHECK(merged.id == m.requirementOfFileId(1));
    CHECK(merged.fileIds == std::vector<int>{1, 2});
    CHECK(merged.functionalities == std::vector<std::string>{kCam, kDrill});
    const auto box = m.findType(kBox);
    CHECK(merged.minCount[box.index()] == 2);  // max of minima
    CHECK(merged.maxCount[box.index()] == 2);  // min of maxima
    CHECK(merged.maxCount[m.findType(kRover).index()] == 2);  // default: the pool count
    CHECK(m.distance(m.findLocation("depot"), m.findLocation("site")).value == doctest::Approx(50));
    CHECK(m.travelTime(m.findType(kRover), m.findLocation("depot"), m.findLocation("site")).value == doctest::Approx(25));
  }

  TEST_CASE("mission: start locations and warnings for unused locations and unplaced agents") {
    const auto r = Mission::create(spec(), model());
    REQUIRE(r.mission);
    const Mission& m = *r.mission;
    CHECK(m.requirement(m.requirementOfFileId(0)).start);
    CHECK_FALSE(m.requirement(m.requirementOfFileId(1)).start);
    const auto depot = m.findLocation("depot");
    int placed = 0;
    for (const auto& a : m.agents()) placed += a.start == depot;
    CHECK(placed == 4);  // 2 rovers + 2 of 3 boxes
    CHECK_FALSE(m.agents().back().available());  // Box#2
    CHECK(hasWarning(r.diagnostics, "location 'spare' is used by no requirement"));
    CHECK(hasWarning(r.diagnostics, "1 of 3 Box agents are in no start requirement"));
  }

  TEST_CASE("mission: with...() variants are new validated missions, the original is unchanged") {
    const auto r = Mission::create(spec(), model());
    REQUIRE(r.mission);
    const auto more = r.mission->withPoolCount(kBox, 5);
    REQUIRE(more.mission);
    CHECK(more.mission->agents().size() == 7);
    CHECK(r.mission->agents().size() == 5);
    const auto none = r.mission->withPoolCount(kRover, 0);  // rovers are required: bad input
    CHECK_FALSE(none.mission);
    CHECK(none.diagnostics.hasErrors());
    CHECK(r.mission->sameContent(*Mission::create(spec(), model()).mission));
    CHECK_FALSE(r.mission->sameContent(*more.mission));
  }
}
