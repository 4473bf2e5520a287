// SPDX-License-Identifier: BSD-3-Clause
// Warm start (search/warm_start.hpp, option search.warm-start): a valid hint gives the first
// incumbent and the result is never worse than it, also when the model cannot represent it; a
// hint that names agents the mission lacks still guides; a bad hint file is one clear error.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "cp/mission/mission_reader.hpp"
#include "cp/plan/plan_json.hpp"
#include "cp/plan/verifier.hpp"
#include "search/solve.hpp"
#include "test/cp/plan/tiny_plans.hpp"
#include "test/violations.hpp"
#include "test_paths.hpp"

using namespace redplan;
using namespace redplan::search;

namespace {

std::shared_ptr<const cp::Mission> tinyMission(const std::string& name) { return test::loadTinyMission(name); }
cp::Plan tinyPlan(const std::string& name) { return test::loadTinyPlan(name); }

PlannerOptions bab() {
  PlannerOptions o;
  o.search.strategy = Strategy::Bab;
  o.search.timeLimitSeconds = 30;
  return o;
}

/// The hint's exact cost (it must be a valid plan of the mission).
double validCost(const cp::Mission& mission, const cp::Plan& plan, const PlannerOptions& o) {
  const auto report = cp::verifyPlan(mission, plan, o.model.semantics);
  INFO(test::violationText(report));
  REQUIRE(report.valid());
  return report.score.cost;
}

void checkVerified(const cp::Mission& mission, const SolveResult& r) {
  REQUIRE(r.best);
  const auto report = cp::verifyPlan(mission, *r.best, r.best->options);
  INFO(test::violationText(report));
  CHECK(report.valid());
}

}  // namespace

TEST_SUITE("search") {
TEST_CASE("warm start: a valid hint is the first incumbent and the optimum is no worse") {
  for (const std::string name : {"one-rover-one-payload", "two-rovers-image", "relay-three-sites"}) {
    CAPTURE(name);
    const auto mission = tinyMission(name);
    const cp::Plan hint = tinyPlan(name);
    const auto o = bab();
    const double hintCost = validCost(*mission, hint, o);
    const auto cold = solve(mission, o);
    const auto warm = solve(mission, o, nullptr, &hint);
    checkVerified(*mission, warm);
    CHECK(warm.best->cost.cost <= hintCost + 1e-9);
    CHECK(warm.stats.warmStartLevel >= 1);  // the hint's neighbourhood held a plan
    CHECK(cold.stats.warmStartLevel == -1);
    // The same exhausted search: the same status and optimum as without the hint.
    CHECK((warm.status == cold.status));
    REQUIRE(cold.best);
    CHECK(warm.best->cost.cost == doctest::Approx(cold.best->cost.cost).epsilon(1e-9));
  }
}

TEST_CASE("warm start: a valid hint the restricted model cannot represent is returned, claiming nothing") {
  // The hand-written ferry plan makes three legs between t1 and t2; with model.waypoints = 0 the
  // model allows one leg per gap and has no plan at all (infeasible-under-restriction).
  const auto mission = tinyMission("ferry-three-basecamps");
  const cp::Plan hint = tinyPlan("ferry-three-basecamps");
  auto o = bab();
  o.model.waypoints = 0;
  const double hintCost = validCost(*mission, hint, o);
  const auto cold = solve(mission, o);
  CHECK((cold.status == SolveStatus::InfeasibleUnderRestriction));
  const auto warm = solve(mission, o, nullptr, &hint);
  CHECK((warm.status == SolveStatus::Feasible));
  CHECK(warm.stats.warmStartKept);
  checkVerified(*mission, warm);
  CHECK(warm.best->cost.cost == doctest::Approx(hintCost).epsilon(1e-12));
  CHECK((warm.best->status == cp::PlanStatus::Feasible));
}

TEST_CASE("warm start: a hint naming an agent the mission lacks still guides, and the plan verifies") {
  // Rename one rover of the hint: its assignments cannot be fixed, the other agents' can.
  const auto mission = tinyMission("two-rovers-image");
  cp::Plan hint = tinyPlan("two-rovers-image");
  REQUIRE_FALSE(hint.agents.empty());
  const std::string gone = hint.agents.front().agent;
  auto rename = [&](std::string& n) {
    if (n == gone) n = "Withdrawn#9";
  };
  for (auto& a : hint.agents) rename(a.agent);
  for (auto& r : hint.requirements)
    for (auto& n : r.agents) rename(n);
  for (auto& l : hint.legs) {
    for (auto& n : l.carriers) rename(n);
    for (auto& n : l.carried) rename(n);
  }
  const auto o = bab();
  CHECK_FALSE(cp::verifyPlan(*mission, hint, o.model.semantics).valid());
  const auto cold = solve(mission, o);
  const auto warm = solve(mission, o, nullptr, &hint);
  checkVerified(*mission, warm);
  CHECK(warm.stats.warmStartLevel >= 1);
  CHECK_FALSE(warm.stats.warmStartKept);
  REQUIRE(cold.best);
  CHECK((warm.status == cold.status));
  CHECK(warm.best->cost.cost == doctest::Approx(cold.best->cost.cost).epsilon(1e-9));
}

TEST_CASE("warm start: a bad hint file is one clear error") {
  const auto mission = tinyMission("one-rover-one-payload");
  auto o = bab();
  const auto dir = std::filesystem::temp_directory_path();
  // Missing file.
  o.search.warmStartFile = (dir / ("redplan_warm_missing_" + std::to_string(getpid()) + ".json")).string();
  auto r = solve(mission, o);
  CHECK((r.status == SolveStatus::ModelError));
  CHECK(r.diagnostics.errorCount() == 1);
  CHECK(r.diagnostics.format().find("cannot open plan file") != std::string::npos);
  CHECK_FALSE(r.best);
  // Not JSON.
  const auto garbage = dir / ("redplan_warm_garbage_" + std::to_string(getpid()) + ".json");
  std::ofstream(garbage) << "{ \"format\": \"redplan-plan\", \n  oops }\n";
  o.search.warmStartFile = garbage.string();
  r = solve(mission, o);
  CHECK((r.status == SolveStatus::ModelError));
  CHECK(r.diagnostics.errorCount() == 1);
  CHECK(r.diagnostics.format().find(garbage.string() + ":") != std::string::npos);
  std::filesystem::remove(garbage);
  // A plan of another mission: it names none of this mission's requirements and agents.
  cp::Plan other = tinyPlan("one-rover-one-payload");
  for (auto& q : other.requirements) {
    q.id += 90;
    q.agents = {"Ghost#0"};
  }
  for (auto& a : other.agents) a.agent = "Ghost#" + a.agent;
  for (auto& l : other.legs) {
    l.carriers = {"Ghost#0"};
    l.carried.clear();
  }
  const auto foreign = dir / ("redplan_warm_foreign_" + std::to_string(getpid()) + ".json");
  std::ofstream(foreign) << cp::planToJson(other);
  o.search.warmStartFile = foreign.string();
  r = solve(mission, o);
  CHECK((r.status == SolveStatus::ModelError));
  CHECK(r.diagnostics.errorCount() == 1);
  CHECK(r.diagnostics.format().find("not a plan of this mission") != std::string::npos);
  std::filesystem::remove(foreign);
}
}
