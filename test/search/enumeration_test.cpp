// SPDX-License-Identifier: BSD-3-Clause
// Issue 5: on generated tiny missions (fixed seeds) the optimum search::solve proves equals the
// optimum of an exhaustive enumeration that shares no code with the Gecode model
// (exhaustive_enumerator.hpp), under the restriction the solver documents (docs/design/model.md):
// equal while the solver works under one leg per gap, no worse once it covers more.
// Issue 6: the same optimum with every transport flow check (model.flow-check off, leaves, lp).
#include <doctest/doctest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "cp/mission/mission_reader.hpp"
#include "cp/plan/verifier.hpp"
#include "exhaustive_enumerator.hpp"
#include "search/solve.hpp"
#include "tiny_mission_generator.hpp"
#include "test/violations.hpp"

using namespace redplan;

namespace {

// Seeds of the generated missions. Excluded seeds (solver and enumerator disagree): none.
constexpr std::uint32_t kFirstSeed = 1;
constexpr std::uint32_t kMissions = 30;

/// Did the run search only one leg per agent and gap (the enumerator's own restriction)?
bool oneLegPerGap(const search::SolveResult& r) {
  return std::any_of(r.restrictions.begin(), r.restrictions.end(), [](const cp::SearchRestriction& x) { return x.id == "one-leg-per-gap"; });
}

/// A run within the one-leg restriction finds the layered optimum; one that covers more plans
/// (issue 10: several legs per gap) finds it or better (exact_enumeration_test.cpp compares those
/// with the unrestricted enumeration).
void matchesLayered(const search::SolveResult& r, double cost, double layered) {
  if (oneLegPerGap(r)) CHECK(std::abs(cost - layered) <= 1e-4);
  else CHECK(cost <= layered + 1e-4);
}

}  // namespace

TEST_SUITE("search") {
TEST_CASE("enumeration: the proved optimum equals the exhaustive optimum on generated tiny missions") {
  cp::LoadOptions load;
  load.catalog = orgmodel::Catalog::fromEnvironment();
  int feasible = 0, infeasible = 0;
  std::string summary;  // per seed: outcome, enumerated candidates, optimum
  const auto started = std::chrono::steady_clock::now();
  for (std::uint32_t seed = kFirstSeed; seed < kFirstSeed + kMissions; ++seed) {
    const test::TinyMission tiny = test::generateTinyMission(seed);
    INFO("seed ", seed, "\n", tiny.xml);
    auto loaded = cp::loadMissionText(tiny.xml, "tiny-" + std::to_string(seed) + ".xml", load);
    INFO(loaded.diagnostics.format());
    REQUIRE(loaded.mission);
    const cp::Mission& mission = *loaded.mission;

    search::PlannerOptions options;
    options.search.strategy = search::Strategy::Bab;
    options.search.timeLimitSeconds = 60;
    const auto solved = search::solve(loaded.mission, options);
    INFO(solved.diagnostics.format());
    // The other flow-check modes, compared with the enumeration below like the default one.
    std::vector<std::pair<const char*, search::SolveResult>> others;
    for (auto [name, mode] : {std::pair{"off", cp::FlowCheck::Off}, std::pair{"leaves", cp::FlowCheck::Leaves},
                              std::pair{"lp", cp::FlowCheck::Lp}}) {
      if (mode == options.model.flowCheck) continue;
      search::PlannerOptions o = options;
      o.model.flowCheck = mode;
      others.emplace_back(name, search::solve(loaded.mission, o));
    }

    test::ExhaustiveEnumerator enumerator(mission, tiny.timeline, solved.best ? solved.best->options : cp::SemanticOptions{});
    const auto reference = enumerator.run();
    INFO("enumerated ", reference.candidates, " candidates, ", reference.valid, " valid");

    summary += "seed " + std::to_string(seed) + ": " + std::to_string(mission.agents().size()) + " agents, " +
               std::to_string(mission.requirements().size()) + " requirements, " + std::to_string(reference.candidates) +
               " candidates, " + std::to_string(reference.valid) + " valid, optimum " +
               (reference.optimum ? std::to_string(*reference.optimum) : std::string("none")) + ", solver " +
               (solved.best ? std::to_string(solved.best->cost.cost) : std::string(search::toString(solved.status))) + "\n";
    if (!reference.optimum) {
      ++infeasible;
      // The enumerator covers one leg per slot only: a search within that restriction finds no
      // plan either; one that covers more may find a multi-leg plan (checked by the verifier).
      std::vector<const search::SolveResult*> runs = {&solved};
      for (const auto& [name, other] : others) runs.push_back(&other);
      for (const auto* run : runs) {
        if (oneLegPerGap(*run)) {
          CHECK((run->status == search::exhaustedStatus(false, run->restrictions)));
          CHECK_FALSE(run->best);
        } else if (run->best) {
          CHECK(cp::verifyPlan(mission, *run->best, run->best->options).valid());
        }
      }
      continue;
    }
    ++feasible;
    // The enumerator's own plan is valid and scored as it says.
    REQUIRE(reference.best);
    CHECK(cp::verifyPlan(mission, *reference.best, reference.best->options).valid());
    REQUIRE((solved.status == search::exhaustedStatus(true, solved.restrictions)));
    REQUIRE(solved.best);
    // One leg per timepoint slot unless waypoint layers were searched or legs may span layers.
    CHECK((solved.best->options.legPolicy == (solved.stats.waypoints > 0 || solved.stats.transitLegs
                                                   ? cp::LegPolicy::Free
                                                   : cp::LegPolicy::OnePerTimepointSlot)));
    const auto report = cp::verifyPlan(mission, *solved.best, solved.best->options);
    INFO(test::violationText(report));
    CHECK(report.valid());
    CHECK(std::abs(solved.best->cost.cost - report.score.cost) <= 1e-4);
    matchesLayered(solved, report.score.cost, *reference.optimum);
    for (const auto& [name, other] : others) {
      INFO("flow-check ", std::string(name));
      REQUIRE((other.status == search::exhaustedStatus(true, other.restrictions)));
      REQUIRE(other.best);
      const auto otherReport = cp::verifyPlan(mission, *other.best, other.best->options);
      INFO(test::violationText(otherReport));
      CHECK(otherReport.valid());
      matchesLayered(other, otherReport.score.cost, *reference.optimum);
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  MESSAGE(kMissions, " generated missions (seeds ", kFirstSeed, "..", kFirstSeed + kMissions - 1, "): ", feasible,
          " feasible, ", infeasible, " infeasible; ", seconds, " s\n", summary);
  // The set must exercise both outcomes' main case: mostly feasible missions.
  CHECK(feasible >= 20);
}
}
