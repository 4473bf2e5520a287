// SPDX-License-Identifier: BSD-3-Clause
// <start-coalition/> (docs/mission-format.md): the agents a start requirement names start docked
// as one coalition, so leaving together costs them no reconfiguration. On the bundled
// one-rover-one-payload plan moved 1399 s earlier (the rover leaves with the payload at 1 s):
// without the mark the verifier wants rho = 1400 s first, with it the plan is valid. The mark
// reads back from XML, and on a requirement that is not a start requirement it is an error.
#include <doctest/doctest.h>

#include <string>

#include "cp/mission/mission_reader.hpp"
#include "cp/mission/mission_writer.hpp"
#include "cp/plan/verifier.hpp"
#include "test/cp/plan/tiny_plans.hpp"

using namespace redplan;
using namespace redplan::cp;

namespace {

std::shared_ptr<const Mission> withMark(const Mission& base, int fileId) {
  MissionSpec spec = base.spec();
  for (auto& r : spec.requirements)
    if (r.id == fileId) r.startCoalition = true;
  auto built = Mission::create(spec, base.model(), base.options());
  INFO(built.diagnostics.format());
  return built.mission;
}

/// Every time from 1400 s on, 1399 s earlier: the group leaves at 1 s, right after it starts.
Plan leavingAtOnce(Plan p) {
  auto shift = [](double& t) {
    if (t >= 1400.0) t -= 1399.0;
  };
  for (auto& t : p.times) shift(t.time);
  for (auto& a : p.agents)
    for (auto& s : a.stays) {
      shift(s.arrival);
      if (s.departure) shift(*s.departure);
    }
  for (auto& l : p.legs) {
    shift(l.departure);
    shift(l.arrival);
  }
  return p;
}

}  // namespace

TEST_SUITE("cp/plan") {
TEST_CASE("start coalition: a group that starts docked leaves together without reconfiguration") {
  const auto base = test::loadTinyMission("one-rover-one-payload");
  const Plan plan = leavingAtOnce(test::loadTinyPlan("one-rover-one-payload"));
  const auto loose = verifyPlan(*base, plan, {});
  CHECK(loose.count(ViolationKind::Reconfiguration) == 1);
  CHECK(loose.violations.size() == 1);
  const auto docked = withMark(*base, 0);
  REQUIRE(docked);
  CHECK(docked->requirement(docked->requirementOfFileId(0)).startCoalition);
  CHECK(verifyPlan(*docked, plan, {}).valid());
  // The untouched plan stays valid either way (the mark only removes a wait).
  CHECK(verifyPlan(*docked, test::loadTinyPlan("one-rover-one-payload"), {}).valid());

  // Written and read back, the mark is kept (and a mission without it differs).
  const std::string xml = writeMissionXml(docked->spec());
  CHECK(xml.find("<start-coalition") != std::string::npos);
  LoadOptions lo;
  lo.model = base->model();
  lo.mission = base->options();
  auto back = loadMissionText(xml, "docked.xml", lo);
  INFO(back.diagnostics.format());
  REQUIRE(back.mission);
  CHECK(back.mission->sameContent(*docked));
  CHECK_FALSE(back.mission->sameContent(*base));

  // Only start requirements can start docked.
  MissionSpec spec = base->spec();
  for (auto& r : spec.requirements)
    if (r.id == 1) r.startCoalition = true;
  auto bad = Mission::create(spec, base->model(), base->options());
  CHECK_FALSE(bad.mission);
  CHECK(bad.diagnostics.format().find("requirement 1 has <start-coalition/> but is not a start requirement") !=
        std::string::npos);
}
}
