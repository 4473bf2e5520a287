// SPDX-License-Identifier: BSD-3-Clause
// The fleet bounds (cp/model/fleet_bounds.hpp) against plans that do not come from them: the
// exhaustive enumerator's optimal plans of the generated tiny missions, the generator's witness
// plans (cp/generator: its own routes, several legs per gap where it makes them), the bundled
// tiny missions' solved plans and the corpus'. On every verified plan: each shared-travel fact
// holds on its times, and for the plan's own used counts u the profile has an entry whose horizon,
// power and SAF bounds hold. The root bound never exceeds a proved optimum, and it is strictly
// stronger than without the fleet bounds on generated missions (the issue-11 gap).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "cp/generator/generator.hpp"
#include "cp/mission/mission_reader.hpp"
#include "cp/model/fleet_bounds.hpp"
#include "cp/model/model_instance.hpp"
#include "cp/plan/verifier.hpp"
#include "orgmodel/loader.hpp"
#include "search/solve.hpp"
#include "test/corpus.hpp"
#include "test/search/exhaustive_enumerator.hpp"
#include "test/search/tiny_mission_generator.hpp"
#include "test_paths.hpp"

using namespace redplan;

namespace {

int indexOf(const std::vector<std::string>& names, const std::string& n) {
  const auto it = std::find(names.begin(), names.end(), n);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

struct Checked {
  int facts = 0;    // shared-travel facts checked
  int entries = 0;  // plans whose profile entry was checked
  int otherOrder = 0;  // plans in another timepoint order than the instance's (not checked)
};

/// Whether the plan's times follow the instance's layer order (the bounds are per order: a
/// partially ordered mission gets one model per order, docs/design/model.md).
bool followsLayers(const cp::ModelInstance& in, const cp::Plan& plan) {
  double last = 0;
  for (int k = 0; k < in.layerCount(); ++k) {
    const int tp = in.layerOrder[static_cast<std::size_t>(k)];
    if (tp >= in.missionTimepointCount()) continue;  // waypoint layers are not in the plan
    const auto t = plan.timeOf(in.timepoints[static_cast<std::size_t>(tp)]);
    REQUIRE(t);
    if (*t + 1e-9 < last) return false;
    last = *t;
  }
  return true;
}

/// Every fleet bound on one valid plan (E, H and SAF as the verifier scores them).
void checkFleetBoundsHold(const cp::ModelInstance& in, const cp::Mission& mission, const cp::Plan& plan, Checked& c) {
  const auto report = cp::verifyPlan(mission, plan, plan.options);
  REQUIRE(report.valid());
  if (!followsLayers(in, plan)) {
    ++c.otherOrder;
    return;
  }
  long long budget = 1'000'000'000;
  for (const auto& f : cp::sharedTravel(in, in.agentsPerType(), budget)) {
    const auto& q1 = in.requirement(f.first);
    const auto& q2 = in.requirement(f.second);
    const auto t1 = plan.timeOf(in.timepoints[static_cast<std::size_t>(q1.to)]);
    const auto t2 = plan.timeOf(in.timepoints[static_cast<std::size_t>(q2.from)]);
    REQUIRE(t1);
    REQUIRE(t2);
    INFO("shared travel from requirement ", q1.id, " to ", q2.id, ": ", f.seconds, " s");
    CHECK(*t2 - *t1 + 1e-6 >= f.seconds);
    ++c.facts;
  }
  const auto table = cp::fleetProfileTable(in);
  if (table.types.empty()) return;
  // The plan's used counts: agents serving a non-start requirement or moving.
  std::vector<std::string> agentNames;
  for (const auto& a : in.agents) agentNames.push_back(a.name);
  std::set<int> used;
  for (const auto& q : plan.requirements) {
    bool start = false;
    for (const auto& mr : in.requirements) start = start || (mr.id == q.id && mr.start);
    if (start || !q.satisfied) continue;
    for (const auto& n : q.agents) used.insert(indexOf(agentNames, n));
  }
  for (const auto& route : plan.agents)
    for (const auto& stay : route.stays)
      if (stay.location != route.stays.front().location) used.insert(indexOf(agentNames, route.agent));
  std::vector<int> u;
  for (int t : table.types)
    u.push_back(static_cast<int>(std::count_if(used.begin(), used.end(), [&](int a) { return a >= 0 && in.agent(a).type == t; })));
  const auto entry = std::find_if(table.data.entries.begin(), table.data.entries.end(),
                                  [&](const auto& e) { return e.used == u; });
  REQUIRE_MESSAGE(entry != table.data.entries.end(), "the profile has no entry for the plan's used counts");
  const double horizon = report.score.horizonSeconds;
  CHECK(horizon + 1e-6 >= entry->horizon);
  const double watts = horizon > 0 ? report.score.energyKwh * 3.6e6 / horizon : 0.0;
  if (horizon > 0) CHECK(watts + 1e-6 >= entry->watts);
  CHECK(std::floor(report.score.saf * in.options.safetyResolution + 1e-9) <= entry->safety);
  ++c.entries;
}

std::shared_ptr<const cp::Mission> loadFile(const std::filesystem::path& file) {
  cp::LoadOptions load;
  load.catalog = orgmodel::Catalog::fromEnvironment();
  auto loaded = cp::loadMission(file, load);
  INFO(loaded.diagnostics.format());
  REQUIRE(loaded.mission);
  return loaded.mission;
}

}  // namespace

TEST_SUITE("cp/model") {
TEST_CASE("fleet bounds: hold on the enumerated optimal plans of tiny missions, root bound below the optimum") {
  Checked c;
  int optima = 0;
  for (std::uint32_t seed = 1; seed <= 30; ++seed) {
    const test::TinyMission tiny = test::generateTinyMission(seed);
    INFO("seed ", seed);
    cp::LoadOptions load;
    load.catalog = orgmodel::Catalog::fromEnvironment();
    auto loaded = cp::loadMissionText(tiny.xml, "tiny-" + std::to_string(seed) + ".xml", load);
    REQUIRE(loaded.mission);
    search::PlannerOptions options;
    options.search.strategy = search::Strategy::Bab;
    options.search.timeLimitSeconds = 30;
    auto built = cp::buildModelInstance(loaded.mission, options.model);
    REQUIRE(built.instance);
    const auto solved = search::solve(loaded.mission, options);
    test::ExhaustiveEnumerator enumerator(*loaded.mission, tiny.timeline,
                                          solved.best ? solved.best->options : cp::SemanticOptions{});
    const auto reference = enumerator.run();
    if (reference.best) {
      checkFleetBoundsHold(*built.instance, *loaded.mission, *reference.best, c);
      CHECK(solved.stats.rootBound <= *reference.optimum + 1e-4);
      ++optima;
    }
    if (solved.best) checkFleetBoundsHold(*built.instance, *loaded.mission, *solved.best, c);
  }
  MESSAGE(optima, " enumerated optima; ", c.facts, " shared-travel facts and ", c.entries, " profile entries checked");
  CHECK(optima >= 20);
  CHECK(c.entries >= 40);
}

TEST_CASE("fleet bounds: hold on the bundled tiny missions' plans") {
  Checked c;
  for (const auto& f : std::filesystem::directory_iterator(test::kMissionsDir / "tiny")) {
    if (f.path().extension() != ".xml") continue;
    INFO(f.path().string());
    const auto mission = loadFile(f.path());
    search::PlannerOptions options;
    options.search.timeLimitSeconds = 2;
    auto built = cp::buildModelInstance(mission, options.model);
    REQUIRE(built.instance);
    const auto solved = search::solve(mission, options);
    if (!solved.best) continue;
    checkFleetBoundsHold(*built.instance, *mission, *solved.best, c);
    CHECK(solved.stats.rootBound <= solved.best->cost.cost + 2e-4);
  }
  CHECK(c.entries >= 5);
}

TEST_CASE("fleet bounds: generated missions: hold on the witness plans and beat the old root bound") {
  auto model = orgmodel::loadOrganizationModel(std::string(cp::kDefaultOrganizationModel), orgmodel::Catalog::fromEnvironment());
  REQUIRE(model.model);
  Checked c;
  int stronger = 0, proved = 0;
  for (auto [n, p, l, r] : {std::tuple{2, 4, 3, 4}, std::tuple{3, 8, 4, 8}})
    for (std::uint32_t seed = 1; seed <= 4; ++seed) {
      cp::GeneratorOptions g;
      g.mobile = n;
      g.payloads = p;
      g.sites = l;
      g.requirements = r;
      g.seed = seed;
      const auto generated = cp::generateMission(g, model.model);
      REQUIRE(generated.generated);
      const auto& mission = generated.generated->mission;
      const auto& witness = generated.generated->witness;
      INFO("size ", n, ",", p, ",", l, ",", r, " seed ", seed);
      double root[2] = {0, 0};
      for (bool fleet : {true, false}) {
        search::PlannerOptions o;
        o.search.strategy = search::Strategy::Bab;
        o.search.timeLimitSeconds = 1;  // the root bound is what is compared; the plan is a bonus
        o.search.failLimit = fleet ? 500 : 1;
        o.model.fleetBound = fleet;
        auto built = cp::buildModelInstance(mission, o.model);
        REQUIRE(built.instance);
        if (fleet) checkFleetBoundsHold(*built.instance, *mission, witness, c);
        const auto solved = search::solve(mission, o);
        root[fleet ? 0 : 1] = solved.stats.rootBound;
        CHECK(solved.stats.rootBound <= witness.cost.cost + 2e-4);
        if (solved.best) {
          if (fleet) checkFleetBoundsHold(*built.instance, *mission, *solved.best, c);
          CHECK(solved.stats.rootBound <= solved.best->cost.cost + 2e-4);
          proved += fleet && solved.status == search::SolveStatus::OptimalUnderRestriction;
        }
      }
      stronger += root[0] > root[1] + 1e-3;
    }
  MESSAGE(stronger, " of 8 root bounds stronger with the fleet bounds; ", proved, " proved; ", c.facts,
          " shared-travel facts, ", c.entries, " profile entries checked");
  CHECK(stronger >= 4);
  CHECK(c.entries >= 8);
}

TEST_CASE("fleet bounds: hold on the corpus' solved plans") {
  REDPLAN_SKIP_WITHOUT_CORPUS();
  std::ifstream list(test::kSourceDir / "benchmarks" / "solve_missions.txt");
  REQUIRE(list);
  std::string line;
  Checked c;
  int plans = 0;
  while (std::getline(list, line)) {
    std::stringstream ss(line);
    std::string path, expected;
    if (!(ss >> path >> expected) || path[0] == '#' || path.rfind("../shared/corpus/", 0) != 0) continue;
    if (expected != "solvable") continue;
    const auto file = test::kCorpusDir / path.substr(std::string("../shared/corpus/").size());
    INFO(file.string());
    const auto mission = loadFile(file);
    search::PlannerOptions o;
    o.search.timeLimitSeconds = 0.5;
    auto built = cp::buildModelInstance(mission, o.model);
    REQUIRE(built.instance);
    const auto solved = search::solve(mission, o);
    if (!solved.best) continue;
    ++plans;
    checkFleetBoundsHold(*built.instance, *mission, *solved.best, c);
  }
  MESSAGE(plans, " corpus plans; ", c.facts, " shared-travel facts and ", c.entries, " profile entries checked");
  CHECK(plans >= 15);
}
}
