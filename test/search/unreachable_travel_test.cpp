// SPDX-License-Identifier: BSD-3-Clause
// A crossing too long for the model's clamp (velocity 1e-7 m/s: ~5e9 s for a few hundred metres)
// must not come back as a plan whose leg is shorter than the verifier's travel time: the horizon
// bound stays below the clamp, so no gap holds a clamped leg, and the bound is named.
#include <doctest/doctest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "cp/mission/mission_reader.hpp"
#include "cp/plan/verifier.hpp"
#include "search/solve.hpp"
#include "test_paths.hpp"

using namespace redplan;

TEST_SUITE("search") {
TEST_CASE("solve: a crossing beyond the model's travel clamp gives no plan the verifier rejects") {
  std::ifstream in(test::kMissionsDir / "invalid" / "zero_velocity_override.xml");
  std::stringstream buffer;
  buffer << in.rdbuf();
  std::string xml = buffer.str();
  const std::string zero = "<value>0</value>";
  const auto at = xml.find(zero);
  REQUIRE(at != std::string::npos);
  xml.replace(at, zero.size(), "<value>0.0000001</value>");
  cp::LoadOptions load;
  load.catalog = orgmodel::Catalog::fromEnvironment();
  auto loaded = cp::loadMissionText(xml, "slow-rover.xml", load);
  INFO(loaded.diagnostics.format());
  REQUIRE(loaded.mission);
  search::PlannerOptions options;
  options.search.strategy = search::Strategy::Bab;
  options.search.timeLimitSeconds = 20;
  const auto r = search::solve(loaded.mission, options);
  if (r.best) CHECK(cp::verifyPlan(*loaded.mission, *r.best, r.best->options).valid());
  // Whatever the answer, it may not be an unrestricted proof: the horizon is capped.
  CHECK((r.status != search::SolveStatus::Optimal));
  CHECK((r.status != search::SolveStatus::Infeasible));
}
}
