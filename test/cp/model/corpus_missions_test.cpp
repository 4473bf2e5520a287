// SPDX-License-Identifier: BSD-3-Clause
// The model on the corpus missions marked solvable (`../shared/corpus/README.md`): the first plan
// of DFS with the default branching passes the verifier; the mission marked infeasible and the
// fixture whose model constraints contradict each other are proved infeasible.
#include <doctest/doctest.h>
#include <gecode/search.hh>

#include <string>
#include <vector>

#include "cp/mission/mission_reader.hpp"
#include "cp/model/mission_model.hpp"
#include "cp/plan/verifier.hpp"
#include "first_plan.hpp"
#include "test/corpus.hpp"
#include "test_paths.hpp"

using namespace redplan;
using namespace redplan::cp;

namespace {

enum class Expect { Plan, Infeasible };

void check(const std::filesystem::path& file, Expect expect) {
  INFO(file.string());
  const auto r = test::firstPlan(file, 60000);
  if (expect == Expect::Infeasible) {
    CHECK_FALSE(r.plan);
    CHECK_FALSE(r.stopped);
    return;
  }
  REQUIRE(r.plan);
  const auto report = verifyPlan(*r.mission, *r.plan, r.plan->options);
  INFO(test::violationText(report));
  CHECK(report.valid());
}

}  // namespace

TEST_SUITE("cp/model") {
  TEST_CASE("mission model: corpus missions marked solvable give verified plans") {
    REDPLAN_SKIP_WITHOUT_CORPUS();
    const auto dir = test::kCorpusDir / "templ/test/data/scenarios/should_succeed";
    for (const char* f : {"0.xml", "0_deviation-0.xml", "1.xml", "2.xml", "3.xml", "3_test-immobile-10.xml", "4.xml",
                          "5.xml", "5-cartesian.xml", "6.xml", "7.xml", "0_test-simple-mission-0.xml",
                          "3_test-one-immobile.xml", "3_test-one-immobile-complete.xml", "4_icaps2016-mission-mod.xml",
                          "4_test-complex-mission-0.xml"})
      check(dir / f, Expect::Plan);
  }

  TEST_CASE("mission model: the paper mission gives a verified plan") {
    check(test::kMissionsDir / "paper" / "lunar-transterra.xml", Expect::Plan);
  }

  TEST_CASE("mission model: infeasible corpus missions are proved infeasible") {
    REDPLAN_SKIP_WITHOUT_CORPUS();
    // 1 Sherpa and 1 Payload cannot serve overlapping Payload requirements at b3 and b5.
    check(test::kCorpusDir / "templ/test/data/scenarios/should_fail/3_test-immobile-10.xml", Expect::Infeasible);
    // Filed as solvable upstream, but all-distinct and all-equal over requirements 0,1 leave no
    // CoyoteIII for requirement 0, which needs exactly 10 (contradictory under both readings).
    check(test::kCorpusDir / "templ/test/data/scenarios/should_succeed/9-constraints.xml", Expect::Infeasible);
  }
}
