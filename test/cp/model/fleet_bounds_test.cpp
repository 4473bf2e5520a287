// SPDX-License-Identifier: BSD-3-Clause
// The fleet bounds (cp/model/fleet_bounds.hpp) against plans that do not come from them: the
// exhaustive enumerator's optimal plans of the generated tiny missions, the generator's witness
// plans (cp/generator: its own routes, several legs per gap where it makes them), the bundled
// tiny missions' solved plans and the corpus'. On every verified plan: each shared-travel fact
// holds on its times, and for the plan's own used counts u the profile has an entry whose horizon,
// power and SAF bounds hold. The root bound never exceeds a proved optimum, and it is strictly
// stronger than without the fleet bounds on generated missions (the issue-11 gap). The carrier-visit
// routing floor (cp/model/visit_bounds.hpp) on the same plans and on exact small cases.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <string>

#include <fmt/format.h>

#include "cp/generator/generator.hpp"
#include "cp/mission/mission_reader.hpp"
#include "cp/model/cost_bounds.hpp"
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

/// Agents serving a non-start requirement or moving, per type (the plan's own used counts).
std::vector<int> usedCounts(const cp::ModelInstance& in, const cp::Plan& plan) {
  std::set<std::string> used;
  for (const auto& q : plan.requirements) {
    bool start = false;
    for (const auto& mr : in.requirements) start = start || (mr.id == q.id && mr.start);
    if (start || !q.satisfied) continue;
    used.insert(q.agents.begin(), q.agents.end());
  }
  for (const auto& route : plan.agents)
    for (const auto& stay : route.stays)
      if (stay.location != route.stays.front().location) used.insert(route.agent);
  std::vector<int> out(static_cast<std::size_t>(in.typeCount()), 0);
  for (const auto& a : in.agents)
    if (used.count(a.name)) ++out[static_cast<std::size_t>(a.type)];
  return out;
}

/// A generated mission (TransTerrA model) with its witness plan.
cp::GeneratedMission generated(int n, int p, int l, int r, std::uint32_t seed) {
  static const auto model =
      orgmodel::loadOrganizationModel(std::string(cp::kDefaultOrganizationModel), orgmodel::Catalog::fromEnvironment());
  REQUIRE(model.model);
  cp::GeneratorOptions g;
  g.mobile = n;
  g.payloads = p;
  g.sites = l;
  g.requirements = r;
  g.seed = seed;
  auto out = cp::generateMission(g, model.model);
  REQUIRE(out.generated);
  return std::move(*out.generated);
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
  const auto perType = usedCounts(in, plan);
  std::vector<int> u;
  for (int t : table.types) u.push_back(perType[static_cast<std::size_t>(t)]);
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

// Carrier-visit routing floor (cp/model/visit_bounds.hpp): exact values where the best route is
// known; for the plan's own used counts never above the horizon of plans that do not come from
// it, and strictly stronger than the time floors alone on some.
std::shared_ptr<const cp::Mission> loadText(const std::string& xml) {
  cp::LoadOptions load;
  load.catalog = orgmodel::Catalog::fromEnvironment();
  auto loaded = cp::loadMissionText(xml, "visits.xml", load);
  INFO(loaded.diagnostics.format());
  REQUIRE(loaded.mission);
  return loaded.mission;
}

std::shared_ptr<const cp::ModelInstance> instanceOf(const std::shared_ptr<const cp::Mission>& mission) {
  search::PlannerOptions options;
  auto built = cp::buildModelInstance(mission, options.model);
  REQUIRE(built.instance);
  return built.instance;
}

/// Pool per type of the instance, by type name.
std::vector<int> poolOf(const cp::ModelInstance& in, const std::vector<std::pair<std::string, int>>& counts) {
  std::vector<int> pool(static_cast<std::size_t>(in.typeCount()), 0);
  for (const auto& [name, n] : counts)
    for (int t = 0; t < in.typeCount(); ++t)
      if (in.types[static_cast<std::size_t>(t)].name == name) pool[static_cast<std::size_t>(t)] = n;
  return pool;
}

/// One CoyoteIII (0.2 m/s) and two payloads at the depot; a payload is asked at A (1 km east) on
/// [t2, t3] and at B (1 km west) on [t4, t5], t1 < t2 < ... < t5. One carrier: depot -> A -> B, B
/// reached 5000 + 10000 s after it leaves (t1 >= 1 s), then t5 >= t4 + 1 s (B first is later: A
/// at 15000 s, three 1 s gaps after t2). Two carriers: A at 5000 s, then t3, t4, t5.
std::string twoSitesInTurn(int coyotes) {
  std::string xml = test::tinyMissionHead("two-sites-in-turn", 0, coyotes, 2);
  xml += R"(  <constants>
    <location><id>depot</id><x>0</x><y>0</y><z>0</z></location>
    <location><id>A</id><x>1000</x><y>0</y><z>0</z></location>
    <location><id>B</id><x>-1000</x><y>0</y><z>0</z></location>
  </constants>
  <requirements>
)";
  const std::string schema = "http://www.rock-robotics.org/2014/01/om-schema#";
  xml += fmt::format(R"(    <requirement id="0"><spatial-requirement><location><id>depot</id></location></spatial-requirement>
      <temporal-requirement><from>t0</from><to>t1</to></temporal-requirement><resource-requirement>
      <resource><model>{0}CoyoteIII</model><minCardinality>{1}</minCardinality></resource>
      <resource><model>{0}Payload</model><minCardinality>2</minCardinality></resource></resource-requirement></requirement>
)", schema, coyotes);
  for (const auto& [id, site, from, to] : {std::tuple{1, "A", "t2", "t3"}, std::tuple{2, "B", "t4", "t5"}})
    xml += fmt::format(R"(    <requirement id="{}"><spatial-requirement><location><id>{}</id></location></spatial-requirement>
      <temporal-requirement><from>{}</from><to>{}</to></temporal-requirement><resource-requirement>
      <resource><model>{}Payload</model><minCardinality>1</minCardinality></resource></resource-requirement></requirement>
)", id, site, from, to, schema);
  xml += "  </requirements>\n  <constraints><temporal-constraints>\n";
  for (int k = 1; k < 5; ++k) xml += fmt::format("    <lessThan lval=\"t{}\" rval=\"t{}\"/>\n", k, k + 1);
  xml += "  </temporal-constraints></constraints>\n</mission>\n";
  return xml;
}

struct Tally {
  int plans = 0;           // plans checked
  int stronger = 0;        // where the routing floor beats the time floors
  int transportFacts = 0;  // transport-travel facts checked on plan times
};

/// The routing floor for the plan's used counts is at most its horizon (as the verifier scores it).
void checkFloorHolds(const cp::ModelInstance& in, const cp::Mission& mission, const cp::Plan& plan, Tally& tally) {
  const auto report = cp::verifyPlan(mission, plan, plan.options);
  REQUIRE(report.valid());
  if (!followsLayers(in, plan)) return;
  const auto pool = usedCounts(in, plan);
  const long long routed = cp::poolHorizonFloor(in, pool, true);
  const long long plain = cp::poolHorizonFloor(in, pool, false);
  INFO("horizon ", report.score.horizonSeconds, ", routing floor ", routed, ", time floors ", plain);
  CHECK(routed >= plain);
  CHECK(report.score.horizonSeconds + 1e-6 >= static_cast<double>(routed));
  ++tally.plans;
  tally.stronger += routed > plain;
  // Every transport-travel fact of the plan's own used counts holds on its times.
  long long budget = 1'000'000'000;
  auto timeOfLayer = [&](int k) -> std::optional<double> {
    const int tp = in.layerOrder[static_cast<std::size_t>(k)];
    if (tp >= in.missionTimepointCount()) return std::nullopt;  // a waypoint layer: not in the plan
    return plan.timeOf(in.timepoints[static_cast<std::size_t>(tp)]);
  };
  for (const auto& f : cp::transportTravel(in, pool, budget)) {
    const auto t1 = timeOfLayer(f.from);
    const auto t2 = timeOfLayer(f.to);
    if (!t1 || !t2) continue;
    INFO("transport travel from layer ", f.from, " to ", f.to, ": ", f.seconds, " s");
    CHECK(*t2 - *t1 + 1e-6 >= f.seconds);
    ++tally.transportFacts;
  }
}

}  // namespace

TEST_SUITE("cp/model") {
TEST_CASE("fleet bounds: hold on the enumerated optimal plans of tiny missions, root bound below the optimum") {
  Checked c;
  Tally tally;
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
      checkFloorHolds(*built.instance, *loaded.mission, *reference.best, tally);
      CHECK(solved.stats.rootBound <= *reference.optimum + 1e-4);
      ++optima;
    }
    if (solved.best) checkFleetBoundsHold(*built.instance, *loaded.mission, *solved.best, c);
  }
  MESSAGE(optima, " enumerated optima; ", c.facts, " shared-travel facts and ", c.entries, " profile entries checked; ",
          tally.plans, " routing floors, ", tally.stronger, " above the time floors, ", tally.transportFacts,
          " transport-travel facts");
  CHECK(tally.plans >= 20);
  CHECK(optima >= 20);
  CHECK(c.entries >= 40);
}

TEST_CASE("fleet bounds: hold on the bundled tiny missions' plans") {
  Checked c;
  Tally tally;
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
    checkFloorHolds(*built.instance, *mission, *solved.best, tally);
    CHECK(solved.stats.rootBound <= solved.best->cost.cost + 2e-4);
  }
  CHECK(c.entries >= 5);
  CHECK(tally.plans >= 5);
  MESSAGE(tally.plans, " tiny-mission plans checked");
}

TEST_CASE("fleet bounds: generated missions: hold on the witness plans and beat the old root bound") {
  Checked c;
  int stronger = 0, proved = 0;
  for (auto [n, p, l, r] : {std::tuple{2, 4, 3, 4}, std::tuple{3, 8, 4, 8}})
    for (std::uint32_t seed = 1; seed <= 4; ++seed) {
      const auto made = generated(n, p, l, r, seed);
      const auto& mission = made.mission;
      const auto& witness = made.witness;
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
TEST_CASE("visit routing: one carrier visits two sites in turn, two carriers in parallel (exact floors)") {
  const auto one = loadText(twoSitesInTurn(1));
  const auto in1 = instanceOf(one);
  const auto index = [&](const std::string& n) {
    return static_cast<int>(std::find(in1->locations.begin(), in1->locations.end(), n) - in1->locations.begin());
  };
  int coyote = -1;
  for (int t = 0; t < in1->typeCount(); ++t)
    if (in1->types[static_cast<std::size_t>(t)].name == "CoyoteIII") coyote = t;
  REQUIRE(coyote >= 0);
  const long long dA = in1->travelSeconds(coyote, index("depot"), index("A"));
  const long long dB = in1->travelSeconds(coyote, index("depot"), index("B"));
  const long long AB = in1->travelSeconds(coyote, index("A"), index("B"));
  // The carrier leaves after t1 >= 1 s (the start requirement holds it); A needs a payload by t2
  // (three 1 s gaps to t5), B by t4 (one gap).
  const long long inTurn = 1 + std::min(dA + AB + 1, dB + AB + 3);
  const long long parallel = 1 + std::max(dA + 3, dB + 1);
  CHECK(inTurn > parallel);
  // Two payloads: nothing else makes one agent serve both sites, only the routing sees it.
  const auto pool = poolOf(*in1, {{"CoyoteIII", 1}, {"Payload", 2}});
  CHECK(cp::poolHorizonFloor(*in1, pool, true) == inTurn);
  CHECK(cp::poolHorizonFloor(*in1, pool, false) < parallel + 10);
  // One payload serves both: shared travel already says so; the routing floor is never lower.
  const auto lone = poolOf(*in1, {{"CoyoteIII", 1}, {"Payload", 1}});
  CHECK(cp::poolHorizonFloor(*in1, lone, true) >= std::max(inTurn, cp::poolHorizonFloor(*in1, lone, false)));
  // No carrier: nobody can deliver, so no plan fits the horizon cap.
  CHECK(cp::poolHorizonFloor(*in1, poolOf(*in1, {{"Payload", 2}}), true) == in1->horizonMax + 1);
  const auto two = loadText(twoSitesInTurn(2));
  const auto in2 = instanceOf(two);
  const auto both = poolOf(*in2, {{"CoyoteIII", 2}, {"Payload", 2}});
  CHECK(cp::poolHorizonFloor(*in2, both, true) == cp::poolHorizonFloor(*in2, both, false));
  CHECK(cp::poolHorizonFloor(*in2, both, true) < parallel + 10);
  CHECK(cp::poolHorizonFloor(*in2, poolOf(*in2, {{"CoyoteIII", 1}, {"Payload", 2}}), true) == inTurn);
  // A lone carrier gets legs across layers (exact by the lone-carrier lemma): no restriction.
  REQUIRE(in1->transitLegs);
  CHECK(cp::poolHorizonFloor(*in1, pool, true) == inTurn);
  // With one leg per gap (model.transit-legs 0) the floor is the same: it holds for every plan.
  // (A one-leg-per-gap variant that was higher here cut a valid restricted plan elsewhere,
  // test/search/restricted_bound_test.cpp, and was removed.)
  search::PlannerOptions layered;
  layered.model.transitLegs = 0;
  const auto built = cp::buildModelInstance(one, layered.model);
  REQUIRE(built.instance);
  REQUIRE_FALSE(built.instance->transitLegs);
  CHECK(cp::poolHorizonFloor(*built.instance, pool, true) == inTurn);
  // The solver's plan of the one-carrier mission respects it, and so does its root bound: at
  // least one payload (one can serve both sites in turn) and the carrier, 75 W, over inTurn.
  search::PlannerOptions options;
  options.search.strategy = search::Strategy::Bab;
  options.search.timeLimitSeconds = 10;
  // The solver's horizon with and without legs across layers (its verified plan).
  auto solvedHorizon = [&](int transitLegs) {
    options.model.transitLegs = transitLegs;
    const auto out = search::solve(one, options);
    REQUIRE(out.best);
    const auto checked = cp::verifyPlan(*one, *out.best, out.best->options);
    REQUIRE(checked.valid());
    return std::pair{out, checked.score};
  };
  const auto [solved, score] = solvedHorizon(-1);
  CHECK(score.horizonSeconds >= static_cast<double>(inTurn) - 1e-6);
  CHECK(solvedHorizon(0).second.horizonSeconds >= static_cast<double>(inTurn) - 1e-6);
  options.model.transitLegs = -1;
  const double eBound = (solved.stats.rootBound - options.model.semantics.beta - options.model.semantics.epsilon) *
                        in1->eMaxKwh;
  CHECK(eBound >= 75.0 * static_cast<double>(inTurn) / 3.6e6 * (1 - 1e-4));
  CHECK(eBound <= score.energyKwh + 1e-6);
}

TEST_CASE("transport travel: payloads held at two sites must both reach two others (exact bottleneck)") {
  // Payloads held at A and B on [t2, t3] are asked at C and D on [t4, t5]; B is far from both.
  // One at a time (occupancy travel) the nearest held payload (A's) serves each; jointly one of
  // them comes from B.
  const std::string schema = "http://www.rock-robotics.org/2014/01/om-schema#";
  std::string xml = test::tinyMissionHead("transport-bottleneck", 2, 0, 2);
  xml += R"(  <constants>
    <location><id>depot</id><x>0</x><y>0</y><z>0</z></location>
    <location><id>A</id><x>0</x><y>500</y><z>0</z></location>
    <location><id>B</id><x>10000</x><y>0</y><z>0</z></location>
    <location><id>C</id><x>0</x><y>1000</y><z>0</z></location>
    <location><id>D</id><x>0</x><y>-1000</y><z>0</z></location>
  </constants>
  <requirements>
)";
  xml += fmt::format(R"(    <requirement id="0"><spatial-requirement><location><id>depot</id></location></spatial-requirement>
      <temporal-requirement><from>t0</from><to>t1</to></temporal-requirement><resource-requirement>
      <resource><model>{0}SherpaTT</model><minCardinality>2</minCardinality></resource>
      <resource><model>{0}Payload</model><minCardinality>2</minCardinality></resource></resource-requirement></requirement>
)", schema);
  int id = 1;
  for (const auto& [site, from, to] : {std::tuple{"A", "t2", "t3"}, std::tuple{"B", "t2", "t3"}, std::tuple{"C", "t4", "t5"},
                                       std::tuple{"D", "t4", "t5"}})
    xml += fmt::format(R"(    <requirement id="{}"><spatial-requirement><location><id>{}</id></location></spatial-requirement>
      <temporal-requirement><from>{}</from><to>{}</to></temporal-requirement><resource-requirement>
      <resource><model>{}Payload</model><minCardinality>1</minCardinality></resource></resource-requirement></requirement>
)", id++, site, from, to, schema);
  xml += "  </requirements>\n  <constraints><temporal-constraints>\n";
  for (int k = 1; k < 5; ++k) xml += fmt::format("    <lessThan lval=\"t{}\" rval=\"t{}\"/>\n", k, k + 1);
  xml += "  </temporal-constraints></constraints>\n</mission>\n";
  const auto mission = loadText(xml);
  const auto in = instanceOf(mission);
  auto loc = [&](const std::string& n) {
    return static_cast<int>(std::find(in->locations.begin(), in->locations.end(), n) - in->locations.begin());
  };
  int payload = -1;
  for (int t = 0; t < in->typeCount(); ++t)
    if (in->types[static_cast<std::size_t>(t)].name == "Payload") payload = t;
  REQUIRE(payload >= 0);
  const auto closure = cp::travelClosureSeconds(*in);
  auto d = [&](const std::string& a, const std::string& b) {
    return static_cast<long long>(closure[static_cast<std::size_t>(payload)][static_cast<std::size_t>(loc(a) * in->locationCount() + loc(b))]);
  };
  const long long joint = std::min(std::max(d("A", "C"), d("B", "D")), std::max(d("A", "D"), d("B", "C")));
  const int k3 = in->layerOf(static_cast<int>(std::find(in->timepoints.begin(), in->timepoints.end(), "t3") - in->timepoints.begin()));
  const int k4 = in->layerOf(static_cast<int>(std::find(in->timepoints.begin(), in->timepoints.end(), "t4") - in->timepoints.begin()));
  const auto pool = poolOf(*in, {{"SherpaTT", 2}, {"Payload", 2}});
  long long budget = 1'000'000'000;
  long long transport = 0, occupancy = 0;
  for (const auto& f : cp::transportTravel(*in, pool, budget))
    if (f.from == k3 && f.to == k4) transport = std::max<long long>(transport, f.seconds);
  for (const auto& f : cp::occupancyTravel(*in, pool, budget))
    if (f.from == k3 && f.to == k4) occupancy = std::max<long long>(occupancy, f.seconds);
  CHECK(transport == joint);
  CHECK(occupancy < joint / 2);
  // Three payloads: the third may wait at C or D, so no payload needs to come from B.
  const auto roomy = poolOf(*in, {{"SherpaTT", 2}, {"Payload", 3}});
  long long spare = 0;
  for (const auto& f : cp::transportTravel(*in, roomy, budget))
    if (f.from == k3 && f.to == k4) spare = std::max<long long>(spare, f.seconds);
  CHECK(spare < joint / 2);
}

TEST_CASE("visit routing: below the horizon of the generated witness plans") {
  Tally tally;
  for (auto [n, p, l, r] : {std::tuple{2, 4, 3, 4}, std::tuple{3, 8, 4, 8}, std::tuple{4, 16, 6, 16}})
    for (std::uint32_t seed = 1; seed <= 5; ++seed) {
      const auto made = generated(n, p, l, r, seed);
      INFO("size ", n, ",", p, ",", l, ",", r, " seed ", seed);
      checkFloorHolds(*instanceOf(made.mission), *made.mission, made.witness, tally);
    }
  MESSAGE(tally.plans, " plans checked, routing floor stronger on ", tally.stronger, "; ", tally.transportFacts,
          " transport-travel facts checked");
  CHECK(tally.plans == 15);
  CHECK(tally.stronger >= 1);
}
}
