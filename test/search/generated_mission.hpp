// SPDX-License-Identifier: BSD-3-Clause
// A generated TransTerrA mission (redplan generate's generator, cp/generator) for the search tests.
#pragma once

#include <doctest/doctest.h>

#include <cstdint>
#include <memory>
#include <string>

#include "cp/generator/generator.hpp"
#include "cp/mission/mission_reader.hpp"
#include "orgmodel/loader.hpp"

namespace redplan::test {

/// The generated mission of (mobile, payloads, sites, requirements) and seed (solvable by construction).
inline std::shared_ptr<const cp::Mission> generatedMission(int mobile, int payloads, int sites, int requirements,
                                                           std::uint64_t seed) {
  static const auto model =
      orgmodel::loadOrganizationModel(std::string(cp::kDefaultOrganizationModel), orgmodel::Catalog::fromEnvironment());
  REQUIRE(model.model);
  cp::GeneratorOptions g;
  g.mobile = mobile;
  g.payloads = payloads;
  g.sites = sites;
  g.requirements = requirements;
  g.seed = seed;
  const auto out = cp::generateMission(g, model.model);
  REQUIRE(out.generated);
  return out.generated->mission;
}

}  // namespace redplan::test
