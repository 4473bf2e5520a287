// SPDX-License-Identifier: BSD-3-Clause
// The bundled missions/tiny/NAME.xml and NAME.plan.json, loaded as the commands load them, for
// the plan tests (a failed load fails the calling test with the diagnostics).
#pragma once

#include <doctest/doctest.h>

#include <memory>
#include <string>

#include "cp/plan/plan_json.hpp"
#include "cp/plan/plan_loading.hpp"
#include "test_paths.hpp"

namespace redplan::test {

inline std::shared_ptr<const cp::Mission> loadTinyMission(const std::string& name) {
  cp::MissionSource src;
  src.missionFile = (kMissionsDir / "tiny" / (name + ".xml")).string();
  auto r = cp::loadMissionFor(src, {});
  INFO(r.diagnostics.format());
  REQUIRE(r.mission);
  return r.mission;
}

inline cp::Plan loadTinyPlan(const std::string& name) {
  Diagnostics d;
  auto p = cp::readPlanFile(kMissionsDir / "tiny" / (name + ".plan.json"), d);
  INFO(d.format());
  REQUIRE(p);
  return *p;
}

}  // namespace redplan::test
