// SPDX-License-Identifier: BSD-3-Clause
// Walks the mission table of ../shared/corpus/README.md: every public mission either loads (with
// the table's counts: locations declared/used, timepoints, requirements, agents = sum of the
// pool) or fails with the diagnostic the table expects. Read through loadInstance, so temporal
// validation is part of "loads". Skips loudly when the corpus is absent.
#include <doctest/doctest.h>

#include <numeric>

#include "cp/temporal/instance.hpp"
#include "test/corpus.hpp"
#include "test_paths.hpp"

using namespace redplan;
using namespace redplan::cp;

namespace {
struct Row {
  const char* file;  // under corpus/templ/
  int declared, used, timepoints, requirements, agents;
  const char* failure;  // nullptr: must load; else a substring of the expected error
  int failureLine;      // 0: any line
};

constexpr const char* kSc = "test/data/scenarios/";
constexpr const char* kSim = "test/data/solution_simulation/sample_mission/";
constexpr const char* kBm = "test/data/benchmarks/";

// Rows of the README table (# column in the comment). Pools summed from the table's pool column.
// The four VRP benchmarks without a velocity override load upstream but are rejected here: their
// Vehicle type is mobile and has no nominalVelocity (docs/semantics-notes.md, C2).
const std::vector<std::pair<std::string, Row>> kTable = {
    {"doc/examples/", {"0_intro.xml", 0, 0, 0, 0, 0, "XML syntax error", 13}},                          // 1
    {kSc, {"0_test-negative-cardinalities.xml", 0, 1, 2, 1, 0, "negative pool count", 0}},             // 2
    {kSc, {"1_test-no-resources.xml", 0, 0, 0, 0, 0, "agent pool is empty", 0}},                      // 3
    {kSc, {"2016-retreat-mission-0.xml", 10, 3, 15, 3, 9, nullptr, 0}},                               // 4
    {kSc, {"2_test-constants.xml", 2, 1, 2, 1, 1, nullptr, 0}},                                       // 5
    {kSc, {"example-mission.xml", 0, 1, 6, 1, 0, "unknown location 'l0'", 0}},                         // 6
    {kSc, {"test-mission-0.xml", 2, 2, 4, 2, 0, "the pool count of CREX is 0", 0}},                   // 7
    {kSc, {"test-mission-1.xml", 5, 5, 4, 5, 106, nullptr, 0}},                                       // 8
    {kSc, {"test-mission-4.xml", 1, 1, 2, 1, 101, nullptr, 0}},                                       // 9
    {kSc, {"test-mission-5.xml", 10, 5, 15, 9, 38, nullptr, 0}},                                      // 10
    {kSc, {"test-mission-constraints-1.xml", 4, 4, 8, 4, 5, nullptr, 0}},                             // 11
    {kSc, {"test-mission-constraints-base.xml", 4, 4, 8, 4, 4, nullptr, 0}},                          // 12
    {kSc, {"test-mission-constraints.xml", 3, 3, 6, 4, 30, nullptr, 0}},                              // 13
    {kSc, {"test-mission-ftrs-0.xml", 3, 3, 7, 5, 3, nullptr, 0}},                                    // 14
    {kSc, {"test-mission-ftrs-1.xml", 3, 1, 7, 4, 3, nullptr, 0}},                                    // 15
    {kSc, {"test-mission-max.xml", 0, 5, 4, 5, 0, "unknown location 'l0'", 0}},                        // 16
    {kSc, {"timepoint-network.xml", 1, 0, 14, 0, 1, nullptr, 0}},                                     // 17
    {kSc, {"transterra-mission-0.1.xml", 10, 2, 4, 2, 1, nullptr, 0}},                                // 18
    {kSc, {"transterra-mission-0.2.xml", 10, 3, 4, 3, 23, nullptr, 0}},                               // 19
    {kSc, {"transterra-mission-0.3.xml", 10, 3, 4, 3, 23, nullptr, 0}},                               // 20
    {kSc, {"transterra-mission-0.7.xml", 10, 6, 15, 8, 40, nullptr, 0}},                              // 21
    {kSc, {"should_fail/3_test-immobile-10.xml", 10, 6, 15, 6, 2, nullptr, 0}},                       // 22 (infeasible: solver)
    {kSc, {"should_succeed/0.xml", 3, 3, 6, 3, 2, nullptr, 0}},                                       // 23
    {kSc, {"should_succeed/0_deviation-0.xml", 10, 3, 6, 3, 2, nullptr, 0}},                          // 24
    {kSc, {"should_succeed/0_duration-constraint.xml", 3, 3, 6, 3, 0, "agent type Sherpa, which has pool count 0", 0}},  // 25
    {kSc, {"should_succeed/0_resource-constraint.xml", 7, 3, 6, 3, 0, "'om:Sherpa' is not an agent type", 0}},        // 26
    {kSc, {"should_succeed/0_test-simple-mission-0.xml", 10, 3, 7, 3, 2, nullptr, 0}},               // 27
    {kSc, {"should_succeed/1.xml", 3, 3, 6, 3, 3, nullptr, 0}},                                       // 28
    {kSc, {"should_succeed/12.xml", 2, 2, 6, 3, 0, "unknown agent type or functionality 'http://www.rock-robotics.org/2014/01/om-schema#TranportProvider'", 0}},  // 29
    {kSc, {"should_succeed/2.xml", 3, 3, 6, 3, 5, nullptr, 0}},                                       // 30
    {kSc, {"should_succeed/3.xml", 3, 3, 6, 3, 6, nullptr, 0}},                                       // 31
    {kSc, {"should_succeed/3_test-immobile-10.xml", 10, 6, 15, 6, 6, nullptr, 0}},                    // 32
    {kSc, {"should_succeed/3_test-one-immobile-complete.xml", 10, 3, 15, 3, 2, nullptr, 0}},          // 33
    {kSc, {"should_succeed/3_test-one-immobile.xml", 10, 3, 15, 3, 2, nullptr, 0}},                   // 34
    {kSc, {"should_succeed/4.xml", 4, 4, 6, 4, 14, nullptr, 0}},                                      // 35
    {kSc, {"should_succeed/4_icaps2016-mission-mod.xml", 10, 3, 15, 5, 38, nullptr, 0}},              // 36
    {kSc, {"should_succeed/4_test-complex-mission-0.xml", 10, 5, 15, 8, 15, nullptr, 0}},             // 37
    {kSc, {"should_succeed/5-cartesian.xml", 3, 3, 6, 3, 4, nullptr, 0}},                             // 38
    {kSc, {"should_succeed/5.xml", 3, 3, 6, 3, 4, nullptr, 0}},                                       // 39
    {kSc, {"should_succeed/6.xml", 3, 2, 6, 2, 8, nullptr, 0}},                                       // 40
    {kSc, {"should_succeed/7.xml", 3, 2, 6, 2, 8, nullptr, 0}},                                       // 41
    {kSc, {"should_succeed/9-constraints.xml", 3, 3, 6, 4, 30, nullptr, 0}},                          // 42
    {kSc, {"test-solution/narrow_mission.xml", 10, 5, 10, 5, 6, nullptr, 0}},                         // 43
    {kSim, {"actualTest/specs/mission.xml", 4, 4, 7, 7, 5, nullptr, 0}},                              // 44
    {kSim, {"test1/specs/solution_analysis_test_mission.xml", 4, 4, 7, 4, 3, nullptr, 0}},           // 45
    {kSim, {"test2/specs/4_mission.xml", 10, 6, 15, 10, 29, nullptr, 0}},                            // 46
    {kSim, {"test4/specs/mission.xml", 4, 4, 7, 7, 5, nullptr, 0}},                                   // 47
    {kSim, {"test5/specs/mission.xml", 4, 4, 7, 6, 4, nullptr, 0}},                                   // 48
    {kBm, {"golden/Golden_1.xml", 241, 241, 484, 242, 4810, "mobile agent type Vehicle has no nominalVelocity", 0}},                             // 49
    {kBm, {"golden/Golden_te.xml", 241, 241, 482, 241, 4810, "mobile agent type Vehicle has no nominalVelocity", 0}},                            // 50
    {kBm, {"test-0.xml", 11, 11, 24, 12, 12, "mobile agent type Vehicle has no nominalVelocity", 0}},                                            // 51
    {kBm, {"test-golden1.xml", 41, 41, 84, 42, 810, "mobile agent type Vehicle has no nominalVelocity", 0}},                                     // 52
};
}  // namespace

TEST_SUITE("cp/temporal") {
  TEST_CASE("corpus table: every public mission loads with the table's counts or fails as the table expects") {
    REDPLAN_SKIP_WITHOUT_CORPUS();
    REQUIRE(kTable.size() == 52);
    LoadOptions options;
    options.catalog = orgmodel::Catalog::fromEnvironment();
    for (const auto& [dir, row] : kTable) {
      const auto path = test::kCorpusDir / "templ" / (dir + row.file);
      CAPTURE(path.string());
      const auto result = loadInstance(path, options);
      INFO(result.diagnostics.format());
      if (row.failure) {
        CHECK_FALSE(result.instance);
        const auto& items = result.diagnostics.items();
        CHECK(std::any_of(items.begin(), items.end(), [&](const Diagnostic& d) {
          return d.severity == Severity::Error && d.message.find(row.failure) != std::string::npos &&
                 (row.failureLine == 0 || d.pos.line == row.failureLine);
        }));
        continue;
      }
      REQUIRE(result.instance);
      const Mission& m = result.instance->mission();
      CHECK(static_cast<int>(m.locations().size()) == row.declared);
      CHECK(static_cast<int>(m.usedLocations().size()) == row.used);
      CHECK(static_cast<int>(m.timepoints().size()) == row.timepoints);
      const auto fileReqs = std::accumulate(m.requirements().begin(), m.requirements().end(), std::size_t{0},
                                            [](std::size_t s, const Requirement& r) { return s + r.fileIds.size(); });
      CHECK(static_cast<int>(fileReqs) == row.requirements);
      CHECK(m.requirements().size() <= fileReqs);
      CHECK(static_cast<int>(m.agents().size()) == row.agents);
    }
  }
}
