// SPDX-License-Identifier: BSD-3-Clause
// search::solve over the corpus missions of benchmarks/solve_missions.txt: those marked solvable
// give a plan the independent verifier accepts (3 s each), those marked infeasible are proved
// infeasible. Skips loudly without the corpus.
#include <doctest/doctest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cp/mission/mission_reader.hpp"
#include "cp/plan/verifier.hpp"
#include "search/solve.hpp"
#include "test/corpus.hpp"
#include "test/violations.hpp"
#include "test_paths.hpp"

using namespace redplan;

TEST_SUITE("search") {
TEST_CASE("solve corpus: solvable missions give verified plans, infeasible ones are proved infeasible") {
  REDPLAN_SKIP_WITHOUT_CORPUS();
  std::ifstream list(test::kSourceDir / "benchmarks" / "solve_missions.txt");
  REQUIRE(list);
  std::string line;
  int solvable = 0, infeasible = 0;
  while (std::getline(list, line)) {
    std::stringstream ss(line);
    std::string path, expected;
    if (!(ss >> path >> expected) || path[0] == '#' || path.rfind("../shared/corpus/", 0) != 0) continue;
    const auto file = test::kCorpusDir / path.substr(std::string("../shared/corpus/").size());
    INFO(file.string());
    cp::LoadOptions load;
    load.catalog = orgmodel::Catalog::fromEnvironment();
    auto loaded = cp::loadMission(file, load);
    INFO(loaded.diagnostics.format());
    REQUIRE(loaded.mission);
    search::PlannerOptions o;
    o.search.timeLimitSeconds = expected == "infeasible" ? 30 : 3;
    auto r = search::solve(loaded.mission, o);
    INFO(r.diagnostics.format());
    if (expected == "disputed") {  // README and model disagree; measured in the benchmark, not asserted
      MESSAGE("not asserted (disputed expectation): " << file.string() << " -> " << search::toString(r.status));
      continue;
    }
    if (expected == "infeasible") {
      ++infeasible;
      // Infeasible as the corpus README says, and never claimed beyond the model's restrictions.
      CHECK((r.status == search::exhaustedStatus(false, r.restrictions)));
      continue;
    }
    ++solvable;
    REQUIRE(r.best);
    CHECK((r.status == search::exhaustedStatus(true, r.restrictions) || r.status == search::SolveStatus::Feasible));
    auto report = cp::verifyPlan(*loaded.mission, *r.best, r.best->options);
    INFO(test::violationText(report));
    CHECK(report.valid());
    // The root bound against the plan's cost: the proved optimum where the run proves it (r.bound
    // itself is min(root bound, cost) by construction and could not fail this).
    CHECK(r.stats.rootBound <= r.best->cost.cost + 2e-4);  // integer cost resolution, docs/design/model.md
  }
  CHECK(solvable >= 15);
  CHECK(infeasible >= 1);
}
}
