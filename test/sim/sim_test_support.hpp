// SPDX-License-Identifier: BSD-3-Clause
// Loading bundled missions and plans for the simulation tests.
#pragma once

#include <doctest/doctest.h>

#include <memory>
#include <string>

#include "cp/mission/mission_reader.hpp"
#include "cp/plan/plan_json.hpp"
#include "cp/plan/verifier.hpp"
#include "test_paths.hpp"
#include "test/violations.hpp"

namespace redplan::test {

/// A mission file, loaded and validated.
inline std::shared_ptr<const cp::Mission> loadMissionFile(const std::filesystem::path& file) {
  cp::LoadOptions options;
  options.catalog = orgmodel::Catalog::fromEnvironment();
  auto result = cp::loadMission(file, options);
  INFO(result.diagnostics.format());
  REQUIRE(result.mission);
  return result.mission;
}

/// A plan file, which must verify against `mission`.
inline cp::Plan loadVerifiedPlan(const cp::Mission& mission, const std::filesystem::path& file) {
  Diagnostics diags;
  auto plan = cp::readPlanFile(file, diags);
  INFO(diags.format());
  REQUIRE(plan);
  const auto report = cp::verifyPlan(mission, *plan, plan->options);
  INFO(violationText(report));
  REQUIRE(report.valid());
  return *plan;
}

}  // namespace redplan::test
