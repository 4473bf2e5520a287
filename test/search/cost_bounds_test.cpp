// SPDX-License-Identifier: BSD-3-Clause
// The horizon and power lower bounds of the energy term (cp/model/cost_bounds.hpp) against plans
// that do not come from them: the exhaustive enumerator's optimal plan (no solver code) and the
// solver's verified plan, on the generated tiny missions and the relay mission. Every bound must
// hold on every such plan: each stay starts no earlier than the earliest arrival, each requirement
// no earlier than its start bound, and the used power is at least the power floor.
#include <doctest/doctest.h>

#include <algorithm>
#include <map>
#include <string>

#include "cp/mission/mission_reader.hpp"
#include "cp/model/cost_bounds.hpp"
#include "cp/model/model_instance.hpp"
#include "cp/plan/verifier.hpp"
#include "exhaustive_enumerator.hpp"
#include "search/solve.hpp"
#include "test_paths.hpp"
#include "tiny_mission_generator.hpp"

using namespace redplan;

namespace {

int indexOf(const std::vector<std::string>& names, const std::string& n) {
  const auto it = std::find(names.begin(), names.end(), n);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

/// Checks every bound of the instance on one valid plan (E and H as the verifier scores them);
/// returns the number of facts checked.
int checkBoundsHold(const cp::ModelInstance& in, const cp::Mission& mission, const cp::Plan& plan) {
  const auto report = cp::verifyPlan(mission, plan, plan.options);
  REQUIRE(report.valid());
  const auto arrival = cp::earliestArrivalSeconds(in);
  const auto startLb = cp::requirementStartBounds(in, arrival);
  int checked = 0;
  std::vector<std::string> agentNames;
  for (const auto& a : in.agents) agentNames.push_back(a.name);
  for (const auto& route : plan.agents) {
    const int a = indexOf(agentNames, route.agent);
    REQUIRE(a >= 0);
    for (const auto& stay : route.stays) {
      const int l = indexOf(in.locations, stay.location);
      REQUIRE(l >= 0);
      INFO(route.agent, " at ", stay.location);
      CHECK(stay.arrival + 1e-6 >= arrival[static_cast<std::size_t>(a)][static_cast<std::size_t>(l)]);
      ++checked;
    }
  }
  const double horizon = report.score.horizonSeconds;
  for (std::size_t r = 0; r < in.requirements.size(); ++r) {
    const auto& req = in.requirements[r];
    const auto ts = plan.timeOf(in.timepoints[static_cast<std::size_t>(req.from)]);
    REQUIRE(ts);
    INFO("requirement ", req.id);
    CHECK(*ts + 1e-6 >= startLb[r]);
    ++checked;
  }
  const double watts = horizon > 0 ? report.score.energyKwh * 3.6e6 / horizon : 0.0;
  if (horizon > 0) {
    CHECK(watts + 1e-6 >= static_cast<double>(cp::missionPowerFloor(in)));
    ++checked;
  }
  return checked;
}

}  // namespace

TEST_SUITE("search") {
TEST_CASE("cost bounds: arrival, start and power bounds hold on enumerated and solved plans of tiny missions") {
  cp::LoadOptions load;
  load.catalog = orgmodel::Catalog::fromEnvironment();
  int plans = 0, facts = 0, positive = 0;
  for (std::uint32_t seed = 1; seed <= 30; ++seed) {
    const test::TinyMission tiny = test::generateTinyMission(seed);
    INFO("seed ", seed);
    auto loaded = cp::loadMissionText(tiny.xml, "tiny-" + std::to_string(seed) + ".xml", load);
    REQUIRE(loaded.mission);
    search::PlannerOptions options;
    options.search.strategy = search::Strategy::Bab;
    options.search.timeLimitSeconds = 30;
    auto built = cp::buildModelInstance(loaded.mission, options.model);
    REQUIRE(built.instance);
    const auto& in = *built.instance;
    for (const auto s : cp::requirementStartBounds(in, cp::earliestArrivalSeconds(in))) positive += s > 0;
    const auto solved = search::solve(loaded.mission, options);
    test::ExhaustiveEnumerator enumerator(*loaded.mission, tiny.timeline,
                                          solved.best ? solved.best->options : cp::SemanticOptions{});
    const auto reference = enumerator.run();
    if (reference.best) {
      facts += checkBoundsHold(in, *loaded.mission, *reference.best);
      ++plans;
    }
    if (solved.best) {
      facts += checkBoundsHold(in, *loaded.mission, *solved.best);
      ++plans;
      // The root bound (with these bounds in the energy term) never exceeds the optimum.
      CHECK(solved.stats.rootBound <= solved.best->cost.cost + 1e-4);
    }
  }
  MESSAGE(plans, " plans, ", facts, " bound facts checked; ", positive, " requirement start bounds > 0");
  CHECK(plans >= 40);
  CHECK(positive > 0);  // the start bounds are not all trivial on this set
}

TEST_CASE("cost bounds: the relay mission has a positive power floor and its verified plan respects every bound") {
  cp::LoadOptions load;
  load.catalog = orgmodel::Catalog::fromEnvironment();
  auto loaded = cp::loadMission(test::kMissionsDir / "tiny" / "relay-three-sites.xml", load);
  REQUIRE(loaded.mission);
  search::PlannerOptions options;
  options.search.strategy = search::Strategy::Bab;
  options.search.timeLimitSeconds = 5;
  auto built = cp::buildModelInstance(loaded.mission, options.model);
  REQUIRE(built.instance);
  const auto& in = *built.instance;
  // Both payload sites are served at the same time by different agents: the floor counts both.
  CHECK(cp::missionPowerFloor(in) > 0);
  const auto solved = search::solve(loaded.mission, options);
  REQUIRE(solved.best);
  CHECK(checkBoundsHold(in, *loaded.mission, *solved.best) > 0);
}
}
