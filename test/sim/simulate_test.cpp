// SPDX-License-Identifier: BSD-3-Clause
// Monte-Carlo simulation of plans (sim/monte_carlo.hpp):
//  - formula semantics: every requirement's predicted reliability lies in the 99 % interval of
//    its observed frequency, on the bundled sim-spread plan (predictions ~0.2 .. 0.99, exponential,
//    Weibull and constant models, a stereo requirement with n/r = 2) and on corpus
//    should_succeed/3_test-immobile-10 (skipped loudly without the corpus);
//  - the report does not depend on the number of threads and repeats for a seed;
//  - physical semantics: the redundant plan of sim-stereo (two rovers, n/r = 2) succeeds more
//    often than the non-redundant one (one rover), as their SAF predicts;
//  - re-planning on sim-spare (spare rovers): recovered success strictly above the unrepaired
//    one, every re-planned remainder verifies.
#include <doctest/doctest.h>

#include <set>
#include <nlohmann/json.hpp>

#include "orgmodel/reliability.hpp"
#include "search/solve.hpp"
#include "sim/monte_carlo.hpp"
#include "test/corpus.hpp"
#include "test/redplan_process.hpp"
#include "sim_test_support.hpp"

using namespace redplan;
using namespace redplan::sim;

namespace {

std::shared_ptr<const cp::Mission> simMission(const std::string& name) {
  return test::loadMissionFile(test::kMissionsDir / "sim" / (name + ".xml"));
}
cp::Plan simPlan(const cp::Mission& m, const std::string& file) {
  return test::loadVerifiedPlan(m, test::kMissionsDir / "sim" / file);
}

void checkPredictionsInside99(const SimulationReport& rep) {
  for (const auto& r : rep.requirements) {
    INFO(r.label << ": predicted " << r.predicted << ", observed " << r.observed << " [" << r.ci99Low << ", "
                 << r.ci99High << "]");
    CHECK(r.ci99Low <= r.predicted);
    CHECK(r.predicted <= r.ci99High);
  }
}

SimulationOptions options(Semantics s, std::size_t runs, std::uint64_t seed, unsigned threads) {
  SimulationOptions o;
  o.semantics = s;
  o.runs = runs;
  o.seed = seed;
  o.threads = threads;
  return o;
}

}  // namespace

TEST_CASE("formula semantics agrees with the predictions: bundled sim-spread") {
  const auto mission = simMission("sim-spread");
  const auto plan = simPlan(*mission, "sim-spread.plan.json");
  // the plan exercises what the check is about
  const auto table = ComponentTable::build(*mission, orgmodel::ReliabilityOptions{}.defaultModel);
  const auto compiled = compilePlan(*mission, plan, table);
  bool twoGroups = false;
  std::set<orgmodel::FailureModel::Kind> kinds;
  for (const auto& r : compiled.requirements)
    for (const auto& n : r.needs) {
      twoGroups = twoGroups || (n.required >= 2 && n.available == 2 * n.required);
      kinds.insert(n.model.kind);
    }
  CHECK(twoGroups);
  CHECK(kinds.size() >= 2);
  const auto rep = simulate(mission, plan, options(Semantics::Formula, 6000, 1, 2));
  REQUIRE(rep.requirements.size() == 3);
  double lo = 1, hi = 0;
  for (const auto& r : rep.requirements) {
    lo = std::min(lo, r.predicted);
    hi = std::max(hi, r.predicted);
  }
  CHECK(lo < 0.35);
  CHECK(hi > 0.95);
  checkPredictionsInside99(rep);
  // the formula treats requirements as independent: the mission rate is their product
  CHECK(rep.missionCiLow - 0.01 <= rep.predictedMission);
  CHECK(rep.predictedMission <= rep.missionCiHigh + 0.01);
}

TEST_CASE("formula semantics agrees with the predictions: corpus 3_test-immobile-10") {
  REDPLAN_SKIP_WITHOUT_CORPUS();
  const auto file = test::kCorpusDir / "templ" / "test" / "data" / "scenarios" / "should_succeed" / "3_test-immobile-10.xml";
  const auto mission = test::loadMissionFile(file);
  search::PlannerOptions po;
  po.search.timeLimitSeconds = 5;
  po.output.progress = false;
  const auto result = search::solve(mission, po);
  REQUIRE(result.best);
  const auto report = cp::verifyPlan(*mission, *result.best, result.best->options);
  INFO(test::violationText(report));
  REQUIRE(report.valid());
  const auto rep = simulate(mission, *result.best, options(Semantics::Formula, 6000, 2, 2));
  REQUIRE(!rep.requirements.empty());
  checkPredictionsInside99(rep);
}

TEST_CASE("the report repeats for a seed and does not depend on the number of threads") {
  const auto mission = simMission("sim-spread");
  const auto plan = simPlan(*mission, "sim-spread.plan.json");
  for (auto semantics : {Semantics::Formula, Semantics::Physical}) {
    const auto one = simulate(mission, plan, options(semantics, 1500, 9, 1));
    const auto three = simulate(mission, plan, options(semantics, 1500, 9, 3));
    const auto other = simulate(mission, plan, options(semantics, 1500, 10, 1));
    CHECK(one.missionSuccess == three.missionSuccess);
    CHECK(one.firstFailure.quantiles == three.firstFailure.quantiles);
    CHECK(one.firstFailure.causes == three.firstFailure.causes);
    bool differs = false;
    for (std::size_t i = 0; i < one.requirements.size(); ++i) {
      CHECK(one.requirements[i].held == three.requirements[i].held);
      differs = differs || one.requirements[i].held != other.requirements[i].held;
    }
    CHECK(differs);
  }
}

TEST_CASE("physical semantics: the redundant plan succeeds more often, as its SAF predicts") {
  const auto mission = simMission("sim-stereo");
  const auto redundant = simPlan(*mission, "sim-stereo.redundant.plan.json");
  const auto single = simPlan(*mission, "sim-stereo.single.plan.json");
  const auto r = simulate(mission, redundant, options(Semantics::Physical, 4000, 5, 2));
  const auto s = simulate(mission, single, options(Semantics::Physical, 4000, 5, 2));
  INFO("redundant: SAF " << r.predictedSaf << " success " << r.missionRate << "; single: SAF " << s.predictedSaf
                         << " success " << s.missionRate);
  CHECK(r.predictedSaf > s.predictedSaf);
  CHECK(r.missionCiLow > s.missionCiHigh);
}

TEST_CASE("re-planning with spare rovers recovers runs, and every re-planned remainder verifies") {
  const auto mission = simMission("sim-spare");
  const auto plan = simPlan(*mission, "sim-spare.plan.json");
  auto o = options(Semantics::Physical, 120, 4, 2);
  ReplanOptions ro;
  ro.planner = defaultReplanPlannerOptions(20.0);
  o.replan = ro;
  const auto rep = simulate(mission, plan, o);
  REQUIRE(rep.replan);
  const auto& p = *rep.replan;
  INFO("unrepaired " << rep.missionSuccess << ", recovered " << p.missionSuccess << ", replans " << p.replans);
  CHECK(p.replans > 0);
  CHECK(p.invalidRemainders == 0);
  CHECK(p.solved > 0);
  CHECK(p.verified == p.solved);
  CHECK(p.limitReached == 0);
  CHECK(p.missionSuccess > rep.missionSuccess);
  // the same with one thread: re-planning is deterministic too
  o.threads = 1;
  const auto again = simulate(mission, plan, o);
  CHECK(again.replan->missionSuccess == p.missionSuccess);
  CHECK(again.replan->replans == p.replans);
}

TEST_CASE("re-planning needs the physical semantics") {
  const auto mission = simMission("sim-spare");
  const auto plan = simPlan(*mission, "sim-spare.plan.json");
  auto o = options(Semantics::Formula, 10, 1, 1);
  o.replan = ReplanOptions{};
  CHECK_THROWS_AS((void)simulate(mission, plan, o), std::invalid_argument);
}

namespace {
test::ProcessRun runRedplan(const std::string& args) { return test::runRedplanQuiet("simulate " + args); }
}  // namespace

TEST_CASE("redplan simulate: --json keys, thread-independent output, bad input exits 2") {
  const auto dir = test::kMissionsDir / "sim";
  const std::string args = (dir / "sim-spread.xml").string() + " " + (dir / "sim-spread.plan.json").string() +
                           " --runs 300 --seed 3 --semantics formula --json";
  const auto a = runRedplan(args + " --threads 1");
  const auto b = runRedplan(args + " --threads 2");
  REQUIRE(a.code == 0);
  REQUIRE(b.code == 0);
  auto ja = nlohmann::json::parse(a.out), jb = nlohmann::json::parse(b.out);
  for (const char* key : {"runs", "seed", "semantics", "mission_success", "requirements"}) CHECK(ja.contains(key));
  CHECK(ja["runs"] == 300);
  CHECK(ja["seed"] == 3);
  CHECK(ja["semantics"] == "formula");
  REQUIRE(ja["requirements"].size() == 3);
  for (const auto& r : ja["requirements"])
    for (const char* key : {"id", "predicted", "observed", "ci_low", "ci_high"}) CHECK(r.contains(key));
  for (auto* j : {&ja, &jb})
    for (const char* volatileKey : {"seconds", "runs_per_second", "threads"}) j->erase(volatileKey);
  CHECK(ja == jb);
  const std::string files = (dir / "sim-spread.xml").string() + " " + (dir / "sim-spread.plan.json").string();
  CHECK(runRedplan(files + " --runs 5 --semantics nonsense").code == 2);
  CHECK(runRedplan((dir / "sim-spread.xml").string() + " " + (dir / "sim-spare.plan.json").string() + " --runs 5").code ==
        2);  // a plan of another mission
  CHECK(runRedplan(files + " --runs 5 --semantics formula --replan").code == 2);  // the formula cannot re-plan
  const auto tiny = test::kMissionsDir / "tiny";
  CHECK(runRedplan((tiny / "infeasible-in-time.xml").string() + " " + (tiny / "infeasible-in-time.plan.json").string() +
                   " --runs 5")
            .code == 2);  // an infeasible plan assigns nothing
}
