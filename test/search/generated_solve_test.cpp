// SPDX-License-Identifier: BSD-3-Clause
// search.payload-affinity on a generated mission with payload units (cp/generator): within the
// same fail limit, bab with the affinity value orders finds a plan, which the verifier accepts,
// where the plain orders (assignment 1 first, stay where it was) find none.
#include <doctest/doctest.h>

#include "cp/generator/generator.hpp"
#include "cp/mission/mission_reader.hpp"
#include "cp/plan/verifier.hpp"
#include "orgmodel/loader.hpp"
#include "search/solve.hpp"

using namespace redplan;
using namespace redplan::search;

TEST_SUITE("search") {
TEST_CASE("solve: payload affinity finds a first plan on a generated (6,12,8,32) mission within 500 fails") {
  auto model = orgmodel::loadOrganizationModel(std::string(cp::kDefaultOrganizationModel), orgmodel::Catalog::fromEnvironment());
  REQUIRE(model.model);
  cp::GeneratorOptions g;
  g.mobile = 6;
  g.payloads = 12;
  g.sites = 8;
  g.requirements = 32;
  g.seed = 1;
  const auto generated = cp::generateMission(g, model.model);
  REQUIRE(generated.generated);
  const auto mission = generated.generated->mission;
  for (bool affinity : {true, false}) {
    CAPTURE(affinity);
    PlannerOptions o;
    o.search.strategy = Strategy::Bab;
    o.search.failLimit = 500;
    o.search.timeLimitSeconds = 120;  // a safety net only: the fail limit ends the run
    o.search.payloadAffinity = affinity;
    const auto r = solve(mission, o);
    if (affinity) {
      REQUIRE(r.best);
      CHECK(cp::verifyPlan(*mission, *r.best, r.best->options).valid());
    } else {
      CHECK_FALSE(r.best);
    }
  }
}
}
