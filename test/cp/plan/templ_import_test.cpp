// SPDX-License-Identifier: BSD-3-Clause
// Upstream reference runs (corpus sample_mission/*) import into plans whose structure matches
// the solution network, and the verifier and analyser report them; plan JSON round-trips.
#include <doctest/doctest.h>

#include <filesystem>

#include "cp/plan/analysis.hpp"
#include "cp/plan/plan_json.hpp"
#include "cp/plan/plan_loading.hpp"
#include "cp/plan/templ_import.hpp"
#include "cp/plan/verifier.hpp"
#include "test/corpus.hpp"
#include "test_paths.hpp"

using namespace redplan;
using namespace redplan::cp;

namespace {
const std::filesystem::path kRuns = redplan::test::kCorpusDir / "templ/test/data/solution_simulation/sample_mission";

std::filesystem::path missionOf(const std::string& run) {
  for (const auto& e : std::filesystem::directory_iterator(kRuns / run / "specs")) {
    if (e.path().extension() == ".xml" && e.path().filename() != "configuration.xml") return e.path();
  }
  return {};
}
}  // namespace

TEST_SUITE("cp/plan") {
  TEST_CASE("import-templ: every upstream reference run imports, verifies and is analysed") {
    REDPLAN_SKIP_WITHOUT_CORPUS();
    const SemanticOptions options = SemanticOptions::upstreamCompatible();
    std::size_t imported = 0;
    for (const char* run : {"test1/0", "test2/4", "test4/0", "test4/1", "test5/0", "test5/1", "test5/2", "test5/3",
                            "test5/4", "actualTest/0", "actualTest/1"}) {
      CAPTURE(run);
      const std::string r = run;
      const auto dir = r.substr(0, r.find('/'));
      MissionSource src;
      src.missionFile = missionOf(dir).string();
      auto mission = loadMissionFor(src, options);
      INFO(mission.diagnostics.format());
      REQUIRE(mission.mission);
      Diagnostics d;
      const auto sol = readTemplSolution(kRuns / r / "final_solution_network.gexf", d);
      INFO(d.format());
      REQUIRE(sol);
      CHECK(!sol->tuples.empty());
      const auto plan = importTemplSolution(*mission.mission, *sol, options, d);
      REQUIRE(plan);
      // every moving space-time edge of the network is a leg with the same members
      std::size_t moving = 0;
      for (const auto& e : sol->edges) {
        if (sol->tuples[e.source].location != sol->tuples[e.target].location && !e.assigned.empty()) ++moving;
      }
      CHECK(plan->legs.size() == moving);
      // times are consistent with the mission's relations and the 1800 s minimum activity
      const auto report = verifyPlan(*mission.mission, *plan, options);
      CHECK(report.count(ViolationKind::TemporalRelation) == 0);
      CHECK(report.count(ViolationKind::MinActivity) == 0);
      CHECK(report.count(ViolationKind::TravelTime) == 0);
      CHECK(report.count(ViolationKind::Reconfiguration) == 0);
      CHECK(report.count(ViolationKind::ScoreMismatch) == 0);  // the importer writes the recomputed score
      // round trip through the file format keeps the verdict
      Diagnostics rd;
      const auto again = planFromJson(planToJson(*plan), "memory", rd);
      REQUIRE(again);
      CHECK(verifyPlan(*mission.mission, *again, options).violations.size() == report.violations.size());
      const auto json = analysePlan(*mission.mission, *plan, options, AnalysisFormat::Json);
      for (const char* key : {"\"efficacy\"", "\"safety\"", "\"energy_kwh\"", "\"cost\""}) CHECK(json.find(key) != std::string::npos);
      ++imported;
    }
    CHECK(imported == 11);
  }

  TEST_CASE("plan json: malformed files are diagnosed with a position, never thrown") {
    Diagnostics d;
    CHECK_FALSE(planFromJson("{\n  \"format_version\": 1,\n  \"status\": }", "bad.json", d));
    REQUIRE(d.hasErrors());
    CHECK(d.items().front().pos.line == 3);
    Diagnostics d2;
    CHECK_FALSE(planFromJson(R"({"format_version": 1, "status": "maybe", "times": []})", "bad2.json", d2));
    CHECK(d2.format().find("/status") != std::string::npos);
    Diagnostics d3;
    CHECK_FALSE(planFromJson(R"({"format_version": 9, "status": "optimal", "times": []})", "bad3.json", d3));
  }

  TEST_CASE("plan json: write is atomic and reads back equal") {
    Plan p;
    p.generator = "test";
    p.status = PlanStatus::Optimal;
    p.cost.bound = -110.0;
    p.times = {{"t0", 0.0}, {"t1", 12.5}};
    p.requirements = {{3, "b1", "t0", "t1", {"SherpaTT#0"}, 0.8125, true, true}};
    p.agents = {{"SherpaTT#0", "x#SherpaTT", {{"b1", 0.0, std::nullopt}}}};
    p.statistics.nodes = 42;
    const auto dir = std::filesystem::temp_directory_path() / "redplan-plan-json-test";
    std::filesystem::create_directories(dir);
    Diagnostics d;
    REQUIRE(writePlanFile(dir / "p.json", p, d));
    std::size_t files = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++files;
    CHECK(files == 1);  // no temporary left behind
    const auto q = readPlanFile(dir / "p.json", d);
    REQUIRE(q);
    CHECK(planToJson(*q) == planToJson(p));
    CHECK(q->cost.bound.value() == doctest::Approx(-110.0));
    CHECK(q->statistics.nodes == 42);
    CHECK_FALSE(writePlanFile(dir / "missing-dir" / "p.json", p, d));
    std::filesystem::remove_all(dir);
  }
}
