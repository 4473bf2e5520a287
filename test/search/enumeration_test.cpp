// SPDX-License-Identifier: BSD-3-Clause
// Issue 5: on generated tiny missions (fixed seeds) the optimum search::solve proves equals the
// optimum of an exhaustive enumeration that shares no code with the Gecode model
// (exhaustive_enumerator.hpp), under the restriction the solver documents (docs/design/model.md).
// Issue 6: the same optimum with every transport flow check (model.flow-check off, leaves, lp).
#include <doctest/doctest.h>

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

using namespace redplan;

namespace {

// Seeds of the generated missions. Excluded seeds (solver and enumerator disagree): none.
constexpr std::uint32_t kFirstSeed = 1;
constexpr std::uint32_t kMissions = 30;

std::string violations(const cp::VerificationReport& r) {
  std::string all;
  for (const auto& v : r.violations) all += std::string(cp::toString(v.kind)) + ": " + v.message + "\n";
  return all;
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
      // The enumerator covers one leg per slot only: the solver must not claim more than that.
      CHECK((solved.status == search::exhaustedStatus(false, solved.restrictions)));
      CHECK_FALSE(solved.best);
      for (const auto& [name, other] : others) {
        INFO("flow-check ", std::string(name));
        CHECK((other.status == search::exhaustedStatus(false, other.restrictions)));
      }
      continue;
    }
    ++feasible;
    // The enumerator's own plan is valid and scored as it says.
    REQUIRE(reference.best);
    CHECK(cp::verifyPlan(mission, *reference.best, reference.best->options).valid());
    REQUIRE((solved.status == search::exhaustedStatus(true, solved.restrictions)));
    REQUIRE(solved.best);
    // One leg per timepoint slot unless waypoint layers were searched (lone carrier).
    CHECK((solved.best->options.legPolicy ==
           (solved.stats.waypoints > 0 ? cp::LegPolicy::Free : cp::LegPolicy::OnePerTimepointSlot)));
    const auto report = cp::verifyPlan(mission, *solved.best, solved.best->options);
    INFO(violations(report));
    CHECK(report.valid());
    CHECK(std::abs(report.score.cost - *reference.optimum) <= 1e-4);
    CHECK(std::abs(solved.best->cost.cost - *reference.optimum) <= 1e-4);
    for (const auto& [name, other] : others) {
      INFO("flow-check ", std::string(name));
      REQUIRE((other.status == search::exhaustedStatus(true, other.restrictions)));
      REQUIRE(other.best);
      const auto otherReport = cp::verifyPlan(mission, *other.best, other.best->options);
      INFO(violations(otherReport));
      CHECK(otherReport.valid());
      CHECK(std::abs(otherReport.score.cost - *reference.optimum) <= 1e-4);
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  MESSAGE(kMissions, " generated missions (seeds ", kFirstSeed, "..", kFirstSeed + kMissions - 1, "): ", feasible,
          " feasible, ", infeasible, " infeasible; ", seconds, " s\n", summary);
  // The set must exercise both outcomes' main case: mostly feasible missions.
  CHECK(feasible >= 20);
}
}
