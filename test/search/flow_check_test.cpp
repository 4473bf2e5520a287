// SPDX-License-Identifier: BSD-3-Clause
// Issue 6, integration: with every transport flow check (model.flow-check off, leaves, lp) the
// tiny missions and the corpus missions that force payload transport give plans the verifier
// accepts, the infeasible ones are proved infeasible, and a run is deterministic for a seed.
// (The same optimum in every mode: enumeration_test.cpp.)
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cp/mission/mission_reader.hpp"
#include "cp/plan/verifier.hpp"
#include "search/solve.hpp"
#include "test/corpus.hpp"
#include "test/violations.hpp"
#include "test_paths.hpp"

using namespace redplan;

namespace {

constexpr std::pair<const char*, cp::FlowCheck> kModes[] = {
    {"off", cp::FlowCheck::Off}, {"leaves", cp::FlowCheck::Leaves}, {"lp", cp::FlowCheck::Lp}};

std::shared_ptr<const cp::Mission> load(const std::filesystem::path& file) {
  cp::LoadOptions options;
  options.catalog = orgmodel::Catalog::fromEnvironment();
  auto loaded = cp::loadMission(file, options);
  INFO(loaded.diagnostics.format());
  REQUIRE(loaded.mission);
  return loaded.mission;
}

/// Solvable: a verified plan (first plan, DFS); infeasible: proved.
void checkMission(const std::filesystem::path& file, bool solvable) {
  const auto mission = load(file);
  for (const auto& [name, mode] : kModes) {
    INFO(file.string(), " flow-check ", std::string(name));
    search::PlannerOptions o;
    o.search.strategy = search::Strategy::Dfs;
    o.search.timeLimitSeconds = 10;
    o.model.flowCheck = mode;
    const auto r = search::solve(mission, o);
    INFO(r.diagnostics.format());
    if (!solvable) {
      CHECK((r.status == search::exhaustedStatus(false, r.restrictions)));
      continue;
    }
    REQUIRE(r.best);
    const auto report = cp::verifyPlan(*mission, *r.best, r.best->options);
    INFO(test::violationText(report));
    CHECK(report.valid());
  }
}

}  // namespace

TEST_SUITE("search") {
TEST_CASE("flow check: tiny missions give verified plans or are proved infeasible in every mode") {
  const auto dir = test::kMissionsDir / "tiny";
  for (const char* m : {"one-rover-one-payload", "two-sites-two-payloads", "two-rovers-image", "relay-three-sites"})
    checkMission(dir / (std::string(m) + ".xml"), true);
  for (const char* m : {"carriers-too-few", "no-carrier", "infeasible-in-time"})
    checkMission(dir / (std::string(m) + ".xml"), false);
}

TEST_CASE("flow check: carriers-too-few has no plan within the model's restrictions with the flow check on") {
  const auto mission = load(test::kMissionsDir / "tiny" / "carriers-too-few.xml");
  for (cp::FlowCheck mode : {cp::FlowCheck::Leaves, cp::FlowCheck::Lp}) {
    search::PlannerOptions o;
    o.model.flowCheck = mode;
    o.search.timeLimitSeconds = 10;
    const auto r = search::solve(mission, o);
    CHECK((r.status == search::SolveStatus::InfeasibleUnderRestriction));
    CHECK_FALSE(r.best);
  }
}

TEST_CASE("flow check: corpus missions that force payload transport") {
  REDPLAN_SKIP_WITHOUT_CORPUS();
  const auto dir = test::kCorpusDir / "templ" / "test" / "data" / "scenarios";
  for (const char* m : {"3.xml", "3_test-immobile-10.xml", "3_test-one-immobile.xml", "3_test-one-immobile-complete.xml",
                        "4.xml", "5.xml"})
    checkMission(dir / "should_succeed" / m, true);
  checkMission(dir / "should_fail" / "3_test-immobile-10.xml", false);
}

TEST_CASE("flow check: where the check prunes, every mode and nogoods on or off prove the same optimum") {
  // 9 payloads, one carrier of capacity 4: three trips over free layers (benchmarks/).
  const auto mission = load(test::kSourceDir / "benchmarks" / "flow_search_ferry3.xml");
  std::optional<double> optimum;
  for (const auto& [name, mode] : kModes)
    for (bool nogoods : {false, true}) {
      INFO("flow-check ", std::string(name), " nogoods ", nogoods);
      search::PlannerOptions o;
      o.search.strategy = search::Strategy::Bab;
      o.search.timeLimitSeconds = 30;
      o.model.flowCheck = mode;
      o.model.flowNogoods = nogoods;
      o.model.transitLegs = 0;  // the layered model, whose search the flow check prunes (no deepening)
      const auto r = search::solve(mission, o);
      REQUIRE((r.status == search::exhaustedStatus(true, r.restrictions)));
      REQUIRE(r.best);
      CHECK(cp::verifyPlan(*mission, *r.best, r.best->options).valid());
      if (!optimum) optimum = r.best->cost.cost;
      CHECK(std::abs(r.best->cost.cost - *optimum) <= 1e-6);
      // The counters say what ran: nothing when the check is off, exact (and LP) solves when it
      // is on, and a nogood only from a flow failure.
      const auto& f = r.stats.flow;
      if (mode == cp::FlowCheck::Off) {
        CHECK(f.checks + f.lpChecks + f.failures + f.nogoodsLearnt == 0);
      } else {
        CHECK(f.checks > 0);
        CHECK((mode == cp::FlowCheck::Lp) == (f.lpChecks > 0));
        CHECK(f.seconds > 0);
      }
      CHECK(f.nogoodsLearnt <= f.failures);
      if (!nogoods) CHECK(f.nogoodsLearnt + f.nogoodsUsed == 0);
    }
}

TEST_CASE("flow check: a run is deterministic for a seed (nogoods and flow routes included)") {
  // ferry3: flow failures and nogoods happen within the node limit.
  const auto mission = load(test::kSourceDir / "benchmarks" / "flow_search_ferry3.xml");
  for (cp::FlowCheck mode : {cp::FlowCheck::Leaves, cp::FlowCheck::Lp}) {
    search::PlannerOptions o;
    o.model.flowCheck = mode;
    o.model.flowNogoods = true;
    o.search.timeLimitSeconds = 0;
    o.search.nodeLimit = 400;
    o.seed = 7;
    const auto a = search::solve(mission, o);
    const auto b = search::solve(mission, o);
    REQUIRE(a.best);
    REQUIRE(b.best);
    CHECK(a.best->cost.cost == b.best->cost.cost);
    CHECK(a.stats.engine.nodes == b.stats.engine.nodes);
    CHECK(a.stats.engine.fails == b.stats.engine.fails);
    CHECK(cp::verifyPlan(*mission, *a.best, a.best->options).valid());
  }
}
}
