// SPDX-License-Identifier: BSD-3-Clause
// The horizon and power lower bounds of the energy term (cp/model/cost_bounds.hpp) against plans
// that do not come from them: the exhaustive enumerator's optimal plan (no solver code) and the
// solver's verified plan, on the generated tiny missions and the relay mission. Every bound must
// hold on every such plan: each stay starts no earlier than the earliest arrival, each requirement
// no earlier than its start bound, an agent serving two requirements at different locations has
// at least its shortest travel time between them, and the used power is at least the power floor.
#include <doctest/doctest.h>

#include <algorithm>
#include <map>
#include <string>

#include "cp/mission/mission_reader.hpp"
#include "cp/model/cost_bounds.hpp"
#include "cp/model/mission_model.hpp"
#include "cp/model/model_instance.hpp"
#include "cp/plan/verifier.hpp"
#include "search/solve.hpp"
#include "test/search/exhaustive_enumerator.hpp"
#include "test/search/tiny_mission_generator.hpp"
#include "test_paths.hpp"

using namespace redplan;

namespace {

int indexOf(const std::vector<std::string>& names, const std::string& n) {
  const auto it = std::find(names.begin(), names.end(), n);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

int sequenced = 0;  // agent-sequencing facts checked by checkBoundsHold (all test cases)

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
  // Agent sequencing: an agent serving r1 and then r2 elsewhere needs the travel between them.
  const auto closure = cp::travelClosureSeconds(in);
  const int L = static_cast<int>(in.locations.size());
  for (const auto& q1 : plan.requirements)
    for (const auto& q2 : plan.requirements) {
      if (q1.id == q2.id || q1.location == q2.location) continue;
      const auto t1 = plan.timeOf(q1.to), t2 = plan.timeOf(q2.from);
      REQUIRE(t1);
      REQUIRE(t2);
      if (*t2 < *t1) continue;  // r2 does not follow r1
      for (const auto& name : q1.agents) {
        if (std::find(q2.agents.begin(), q2.agents.end(), name) == q2.agents.end()) continue;
        const int a = indexOf(agentNames, name);
        const auto& d = closure[static_cast<std::size_t>(in.agents[static_cast<std::size_t>(a)].type)];
        const int l1 = indexOf(in.locations, q1.location), l2 = indexOf(in.locations, q2.location);
        INFO(name, " from requirement ", q1.id, " to ", q2.id);
        CHECK(*t2 - *t1 + 1e-6 >= d[static_cast<std::size_t>(l1 * L + l2)]);
        ++sequenced;
        ++checked;
      }
    }
  const double watts = horizon > 0 ? report.score.energyKwh * 3.6e6 / horizon : 0.0;
  if (horizon > 0) {
    CHECK(watts + 1e-6 >= static_cast<double>(cp::missionPowerFloor(in)));
    ++checked;
  }
  return checked;
}

/// A mission of missions/ (path relative to it), loaded.
std::shared_ptr<const cp::Mission> loadBundled(const std::string& relative) {
  cp::LoadOptions load;
  load.catalog = orgmodel::Catalog::fromEnvironment();
  auto loaded = cp::loadMission(test::kMissionsDir / relative, load);
  REQUIRE(loaded.mission);
  return loaded.mission;
}

/// Fix the plan's assignments in a fresh root of `instance` and count the agent-sequencing facts
/// (agent a serves r1, then r2 elsewhere) whose bound tau(r2.from) >= tau(r1.to) + travel already
/// holds on the time minima after propagation: {established, all}.
std::pair<int, int> sequencingAfterAssignment(const std::shared_ptr<const cp::ModelInstance>& instance,
                                              const cp::Plan& plan) {
  const auto& in = *instance;
  cp::MissionModel root(instance);
  std::vector<std::string> agentNames;
  for (const auto& a : in.agents) agentNames.push_back(a.name);
  auto reqIndex = [&](int id) {
    for (std::size_t r = 0; r < in.requirements.size(); ++r)
      if (in.requirements[r].id == id) return static_cast<int>(r);
    return -1;
  };
  for (const auto& q : plan.requirements) {
    const int r = reqIndex(q.id);
    REQUIRE(r >= 0);
    for (int a = 0; a < static_cast<int>(agentNames.size()); ++a) {
      const bool serves = std::find(q.agents.begin(), q.agents.end(), agentNames[static_cast<std::size_t>(a)]) != q.agents.end();
      Gecode::rel(root, root.vars.assigned(r, a), Gecode::IRT_EQ, serves ? 1 : 0);
    }
  }
  REQUIRE(root.status() != Gecode::SS_FAILED);
  const auto closure = cp::travelClosureSeconds(in);
  const int L = static_cast<int>(in.locations.size());
  int established = 0, all = 0;
  for (int r1 = 0; r1 < static_cast<int>(in.requirements.size()); ++r1)
    for (int r2 = 0; r2 < static_cast<int>(in.requirements.size()); ++r2) {
      const auto& q1 = in.requirements[static_cast<std::size_t>(r1)];
      const auto& q2 = in.requirements[static_cast<std::size_t>(r2)];
      if (r1 == r2 || q1.location == q2.location || in.layerOf(q1.to) > in.layerOf(q2.from)) continue;
      for (int a = 0; a < static_cast<int>(in.agents.size()); ++a) {
        if (!root.vars.assigned(r1, a).one() || !root.vars.assigned(r2, a).one()) continue;
        const int travel = closure[static_cast<std::size_t>(in.agents[static_cast<std::size_t>(a)].type)]
                                  [static_cast<std::size_t>(q1.location * L + q2.location)];
        ++all;
        established += root.vars.times()[q2.from].min() >= root.vars.times()[q1.to].min() + travel;
      }
    }
  return {established, all};
}

}  // namespace

TEST_SUITE("cp/model") {
TEST_CASE("cost bounds: arrival, start and power bounds hold on enumerated and solved plans of tiny missions") {
  int plans = 0, facts = 0, positive = 0;
  for (std::uint32_t seed = 1; seed <= 30; ++seed) {
    const test::TinyMission tiny = test::generateTinyMission(seed);
    INFO("seed ", seed);
    cp::LoadOptions load;
    load.catalog = orgmodel::Catalog::fromEnvironment();
    auto loaded = cp::loadMissionText(tiny.xml, "tiny-" + std::to_string(seed) + ".xml", load);
    REQUIRE(loaded.mission);
    const auto& mission = loaded.mission;
    search::PlannerOptions options;
    options.search.strategy = search::Strategy::Bab;
    options.search.timeLimitSeconds = 30;
    auto built = cp::buildModelInstance(mission, options.model);
    REQUIRE(built.instance);
    const auto& in = *built.instance;
    for (const auto s : cp::requirementStartBounds(in, cp::earliestArrivalSeconds(in))) positive += s > 0;
    const auto solved = search::solve(mission, options);
    test::ExhaustiveEnumerator enumerator(*mission, tiny.timeline,
                                          solved.best ? solved.best->options : cp::SemanticOptions{});
    const auto reference = enumerator.run();
    if (reference.best) {
      facts += checkBoundsHold(in, *mission, *reference.best);
      ++plans;
    }
    if (solved.best) {
      facts += checkBoundsHold(in, *mission, *solved.best);
      ++plans;
      // The root bound (with these bounds in the energy term) never exceeds the optimum.
      CHECK(solved.stats.rootBound <= solved.best->cost.cost + 1e-4);
    }
  }
  MESSAGE(plans, " plans, ", facts, " bound facts checked; ", positive, " requirement start bounds > 0; ",
          sequenced, " agent-sequencing facts");
  CHECK(plans >= 40);
  CHECK(sequenced > 0);  // some agent serves two requirements at different locations
  CHECK(positive > 0);  // the start bounds are not all trivial on this set
}

TEST_CASE("cost bounds: on the paper mission agent sequencing establishes what the per-gap bounds do not") {
  // Payloads serve requirements several layers apart with free positions between them: leg
  // timing sees travel only between consecutive fixed positions, sequencing sees it at once.
  // (On the generated tiny missions the per-gap bounds already establish every such fact, so
  // they cannot show the difference.)
  const auto mission = loadBundled("paper/lunar-transterra.xml");
  search::PlannerOptions options;
  options.search.strategy = search::Strategy::Lns;
  options.search.timeLimitSeconds = 0;
  options.search.failLimit = 20000;
  const auto solved = search::solve(mission, options);
  REQUIRE(solved.best);
  int facts = 0, withOff = 0;
  for (bool sequencing : {true, false}) {
    cp::ModelOptions mo = options.model;
    mo.agentSequencing = sequencing;
    auto built = cp::buildModelInstance(mission, mo);
    REQUIRE(built.instance);
    const auto [established, all] = sequencingAfterAssignment(built.instance, *solved.best);
    if (sequencing) {
      CHECK(established == all);
      facts = all;
    } else {
      withOff = established;
    }
  }
  MESSAGE(facts, " sequencing facts on the paper plan; established without the constraint: ", withOff);
  CHECK(facts > 0);
  CHECK(withOff < facts);
}

TEST_CASE("cost bounds: the relay mission has a positive power floor and its verified plan respects every bound") {
  const auto mission = loadBundled("tiny/relay-three-sites.xml");
  search::PlannerOptions options;
  options.search.strategy = search::Strategy::Bab;
  options.search.timeLimitSeconds = 5;
  auto built = cp::buildModelInstance(mission, options.model);
  REQUIRE(built.instance);
  const auto& in = *built.instance;
  // Both payload sites are served at the same time by different agents: the floor counts both.
  CHECK(cp::missionPowerFloor(in) > 0);
  const auto solved = search::solve(mission, options);
  REQUIRE(solved.best);
  CHECK(checkBoundsHold(in, *mission, *solved.best) > 0);
}
}
