// SPDX-License-Identifier: BSD-3-Clause
// Equivalent-order merging (model.merge-orders, cp/model/order_symmetry.hpp) loses nothing: on
// generated partial-order missions with twin requirements (test/search/twin_mission_generator.hpp)
// and on the partial-order family of the enumeration test, the proved optimum with merging equals
// the one without (1e-6), both runs are exhausted, and the orders searched plus the orders merged
// are the orders searched without merging; where the twins are symmetric and several orders are
// admitted, fewer are searched.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include <fmt/format.h>

#include "cp/mission/mission_reader.hpp"
#include "cp/plan/verifier.hpp"
#include "search/solve.hpp"
#include "tiny_mission_generator.hpp"
#include "twin_mission_generator.hpp"

using namespace redplan;

namespace {

search::SolveResult solveWith(const std::shared_ptr<const cp::Mission>& mission, bool merge) {
  search::PlannerOptions o;
  o.search.strategy = search::Strategy::Bab;
  o.search.timeLimitSeconds = 60;
  o.model.mergeOrders = merge;
  return search::solve(mission, o);
}

/// Solves `xml` with and without merging and checks they agree; returns the orders merged.
int compareMerging(const std::string& xml, const std::string& label) {
  cp::LoadOptions load;
  load.catalog = orgmodel::Catalog::fromEnvironment();
  auto loaded = cp::loadMissionText(xml, label + ".xml", load);
  INFO(loaded.diagnostics.format());
  REQUIRE(loaded.mission);
  const auto merged = solveWith(loaded.mission, true);
  const auto all = solveWith(loaded.mission, false);
  CHECK((merged.status == search::exhaustedStatus(merged.best.has_value(), merged.restrictions)));
  CHECK((all.status == search::exhaustedStatus(all.best.has_value(), all.restrictions)));
  CHECK((merged.status == all.status));
  CHECK(merged.stats.orders + merged.stats.ordersMerged == all.stats.orders);
  CHECK(all.stats.ordersMerged == 0);
  REQUIRE(merged.best.has_value() == all.best.has_value());
  if (merged.best) {
    CHECK(cp::verifyPlan(*loaded.mission, *merged.best, merged.best->options).valid());
    CHECK(std::abs(merged.best->cost.cost - all.best->cost.cost) <= 1e-6);
  }
  return merged.stats.ordersMerged;
}

}  // namespace

TEST_SUITE("search") {
TEST_CASE("order merging: twin missions keep their proved optimum with fewer orders searched") {
  int symmetricWithOrders = 0, mergedSomewhere = 0;
  for (std::uint32_t seed = 1; seed <= 14; ++seed) {
    const auto twin = test::generateTwinMission(seed);
    CAPTURE(seed);
    INFO(twin.xml);
    const int merged = compareMerging(twin.xml, fmt::format("twins-{}", seed));
    if (twin.symmetric) ++symmetricWithOrders;
    if (merged > 0) ++mergedSomewhere;
    if (!twin.symmetric) CHECK(merged == 0);  // a constraint names one twin only
  }
  // Most symmetric missions admit several orders, and then merging must act.
  CHECK(symmetricWithOrders >= 8);
  CHECK(mergedSomewhere >= 6);
}

TEST_CASE("order merging: the partial-order family (no twins) is searched as before") {
  for (std::uint32_t seed = 1; seed <= 6; ++seed) {
    CAPTURE(seed);
    const auto tiny = test::generatePartialOrderMission(seed);
    INFO(tiny.xml);
    CHECK(compareMerging(tiny.xml, fmt::format("partial-order-{}", seed)) == 0);
  }
}
}
