// SPDX-License-Identifier: BSD-3-Clause
// Issue 10 item 4: on generated tiny missions with unordered timepoints (partial orders, equal
// times allowed) and missions that need two trips in one gap (a ferry), search::solve is compared
// with an enumeration of the plans semantics §3 allows (exact_enumerator.hpp: every timepoint
// order, any number of legs per gap, shares no code with the Gecode model, judged by the verifier).
// The rule follows the status: `optimal` must equal the exhaustive optimum (1e-6); a restricted
// answer may not beat it; `infeasible` needs the enumeration to find no plan. Once the model drops
// a restriction for a mission, its answer is `optimal` and equality is demanded automatically.
// The ferry family is also solved by the layered one-leg-per-gap enumeration
// (exhaustive_enumerator.hpp): on some missions the exhaustive optimum must be strictly better
// (or the restricted space empty), so a solver confined to one leg per gap fails this test.
#include <doctest/doctest.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cp/mission/mission_reader.hpp"
#include "cp/plan/verifier.hpp"
#include "cp/plan/plan_json.hpp"
#include "exact_enumerator.hpp"
#include "exhaustive_enumerator.hpp"
#include "search/solve.hpp"
#include "test_paths.hpp"
#include "tiny_mission_generator.hpp"
#include "twin_mission_generator.hpp"
#include "test/violations.hpp"

using namespace redplan;

namespace {

constexpr std::uint32_t kPartialOrderMissions = 24;
constexpr std::uint32_t kFerryMissions = 16;
constexpr double kTolerance = 1e-6;

/// Outcome counts of a family.
struct Tally {
  int exact = 0;        ///< `optimal` equal to the exhaustive optimum, or `infeasible` with none
  int restricted = 0;   ///< optimal-under-restriction (cost >= exhaustive optimum)
  int restrictedInfeasible = 0;  ///< infeasible-under-restriction (no claim)
  int limit = 0;        ///< a limit stopped the run (its plan still checked)
  int beatsOneLeg = 0;  ///< ferry: exhaustive optimum strictly below the one-leg-per-gap optimum
  std::string lines;    ///< per mission
};

std::string restrictionIds(const search::SolveResult& r) {
  std::string ids;
  for (const auto& x : r.restrictions) ids += (ids.empty() ? "" : ",") + x.id;
  return ids;
}

std::string json(const std::optional<cp::Plan>& p) { return p ? cp::planToJson(*p) : std::string("none"); }

std::string cost(const std::optional<double>& c) { return c ? fmt::format("{:.6f}", *c) : std::string("none"); }

/// Solve the mission `xml` and compare it with the exhaustive enumeration; returns the exhaustive result.
test::ExactEnumeration compare(const std::string& xml, const std::string& label, Tally& tally) {
  cp::LoadOptions load;
  load.catalog = orgmodel::Catalog::fromEnvironment();
  auto loaded = cp::loadMissionText(xml, label + ".xml", load);
  INFO(loaded.diagnostics.format());
  REQUIRE(loaded.mission);
  const cp::Mission& mission = *loaded.mission;
  search::PlannerOptions options;
  options.search.strategy = search::Strategy::Bab;
  options.search.timeLimitSeconds = 20;
  const auto solved = search::solve(loaded.mission, options);
  INFO(solved.diagnostics.format());
  REQUIRE((solved.status != search::SolveStatus::ModelError));

  const cp::SemanticOptions semantics = solved.best ? solved.best->options : cp::SemanticOptions{};
  const cp::RedundancyCaps caps{options.model.psiMobile, options.model.psiImmobile};
  test::ExactEnumerator enumerator(mission, semantics, caps);
  const auto started = std::chrono::steady_clock::now();
  const auto reference = enumerator.run();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  INFO("exhaustive: ", cost(reference.optimum), " (", reference.structures, " structures, ", reference.verified,
       " verified, depth ", reference.depth, ")");
  // The enumeration closed every branch (its leg bound held) and its own plan verifies.
  REQUIRE(reference.complete);
  if (reference.best) CHECK(cp::verifyPlan(mission, *reference.best, reference.best->options).valid());

  // On a failure, both plans (stringified only then).
  INFO("solver plan: ", json(solved.best));
  INFO("exhaustive plan: ", json(reference.best));
  std::optional<double> solverCost;
  if (solved.best) {
    const auto report = cp::verifyPlan(mission, *solved.best, solved.best->options);
    INFO(test::violationText(report));
    CHECK(report.valid());
    solverCost = report.score.cost;
    CHECK(std::abs(solved.best->cost.cost - report.score.cost) <= kTolerance);
  }
  switch (solved.status) {
    case search::SolveStatus::Optimal:
      // A real bug if the exhaustive optimum is lower: the solver claimed optimality.
      REQUIRE(reference.optimum);
      CHECK(*solverCost <= *reference.optimum + kTolerance);
      CHECK(*solverCost >= *reference.optimum - kTolerance);
      ++tally.exact;
      break;
    case search::SolveStatus::Infeasible:
      CHECK_FALSE(reference.optimum);
      ++tally.exact;
      break;
    case search::SolveStatus::OptimalUnderRestriction:
      REQUIRE(reference.optimum);
      CHECK(*solverCost >= *reference.optimum - kTolerance);
      CHECK_FALSE(solved.restrictions.empty());
      ++tally.restricted;
      break;
    case search::SolveStatus::InfeasibleUnderRestriction:
      CHECK_FALSE(solved.restrictions.empty());
      ++tally.restrictedInfeasible;
      break;
    default:  // a limit on a loaded machine: no claim, but the plan must still be no better than the optimum
      if (solverCost) {
        REQUIRE(reference.optimum);
        CHECK(*solverCost >= *reference.optimum - kTolerance);
      }
      ++tally.limit;
      break;
  }
  tally.lines += fmt::format("{}: {} agents, {} requirements; exhaustive {} ({} structures, {:.2f} s); solver {} {} [{}]\n",
                             label, mission.agents().size(), mission.requirements().size(), cost(reference.optimum),
                             reference.structures, seconds, search::toString(solved.status), cost(solverCost), restrictionIds(solved));
  return reference;
}

}  // namespace

TEST_SUITE("search") {
TEST_CASE("exact enumeration: partially ordered tiny missions match the exhaustive optimum over every order") {
  Tally tally;
  int feasible = 0;
  for (std::uint32_t seed = 1; seed <= kPartialOrderMissions; ++seed) {
    const auto tiny = test::generatePartialOrderMission(seed);
    CAPTURE(seed);
    INFO(tiny.xml);
    feasible += compare(tiny.xml, fmt::format("partial-order-{}", seed), tally).optimum ? 1 : 0;
  }
  MESSAGE(kPartialOrderMissions, " partial-order missions: ", tally.exact, " matched exactly (optimal/infeasible), ",
          tally.restricted, " optimal-under-restriction, ", tally.restrictedInfeasible, " infeasible-under-restriction, ",
          tally.limit, " stopped by a limit; ", feasible, " feasible\n", tally.lines);
  CHECK(feasible >= 20);
  // Exactness, not only consistency: the model proves its answer for the mission on most of the
  // family (several rovers on their own clocks, every order the occupancy admits). The rest are
  // one carrier whose leg bound exceeds model.max-waypoints (named legs-per-gap).
  CHECK(tally.exact >= 20);
}

TEST_CASE("exact enumeration: twin missions, searched one order per class of equivalent orders, match the exhaustive optimum") {
  // model.merge-orders (default): the merged orders are images of searched ones (order_symmetry.hpp).
  Tally tally;
  for (std::uint32_t seed = 1; seed <= 10; ++seed) {
    const auto twin = test::generateTwinMission(seed);
    CAPTURE(seed);
    INFO(twin.xml);
    compare(twin.xml, fmt::format("twins-{}", seed), tally);
  }
  MESSAGE("10 twin missions: ", tally.exact, " matched exactly, ", tally.restricted, " optimal-under-restriction, ",
          tally.limit, " stopped by a limit\n", tally.lines);
  CHECK(tally.exact >= 8);
}

TEST_CASE("exact enumeration: ferry missions need several legs in one gap and match the exhaustive optimum") {
  Tally tally;
  int chains = 0;  // missions whose timepoints form a chain
  cp::LoadOptions load;
  load.catalog = orgmodel::Catalog::fromEnvironment();
  for (std::uint32_t seed = 1; seed <= kFerryMissions; ++seed) {
    const auto tiny = test::generateFerryMission(seed);
    CAPTURE(seed);
    INFO(tiny.xml);
    const auto exact = compare(tiny.xml, fmt::format("ferry-{}", seed), tally);
    REQUIRE(exact.optimum);  // every ferry mission has a plan (two trips)
    if (tiny.timeline.empty()) continue;  // no chain: the layered reference needs one order
    ++chains;
    // The one-leg-per-gap optimum over the chain's layers (the model's old restriction).
    auto loaded = cp::loadMissionText(tiny.xml, fmt::format("ferry-{}.xml", seed), load);
    REQUIRE(loaded.mission);
    test::ExhaustiveEnumerator layered(*loaded.mission, tiny.timeline, exact.best->options);
    const auto oneLeg = layered.run();
    INFO("one leg per gap: ", cost(oneLeg.optimum));
    // A one-leg plan is a plan: the exhaustive optimum is never worse.
    if (oneLeg.optimum) CHECK(*exact.optimum <= *oneLeg.optimum + kTolerance);
    if (!oneLeg.optimum || *exact.optimum < *oneLeg.optimum - kTolerance) ++tally.beatsOneLeg;
  }
  MESSAGE(kFerryMissions, " ferry missions: ", tally.exact, " matched exactly (optimal/infeasible), ", tally.restricted,
          " optimal-under-restriction, ", tally.restrictedInfeasible, " infeasible-under-restriction, ", tally.limit,
          " stopped by a limit; the exhaustive optimum beats one leg per gap on ", tally.beatsOneLeg, " of ", chains,
          " chains\n", tally.lines);
  // The family really needs several legs in one gap (so this test can fail a one-leg solver).
  CHECK(chains >= static_cast<int>(kFerryMissions) / 2);
  CHECK(tally.beatsOneLeg >= chains / 2);
  // Several trips in one gap, proved: the lone-carrier bound with legs across layers.
  CHECK(tally.exact + tally.limit >= static_cast<int>(kFerryMissions));
  CHECK(tally.exact >= 10);
}

TEST_CASE("exact enumeration: the issue's bundled missions (ferry, renumbered partial-order visits)") {
  Tally tally;
  std::vector<double> optima;
  for (const std::string name : {"ferry-three-basecamps", "partial-order-visits-a", "partial-order-visits-b"}) {
    CAPTURE(name);
    std::ifstream in(test::kMissionsDir / "tiny" / (name + ".xml"));
    REQUIRE(in);
    const std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto exact = compare(xml, name, tally);
    REQUIRE(exact.optimum);
    optima.push_back(*exact.optimum);
    // The ferry's optimum makes three legs between t1 and t2 (out with two, back, out with one).
    if (name == "ferry-three-basecamps") CHECK(exact.best->legs.size() == 3);
  }
  // Renumbering the two visits changes nothing; C (1 km) first is the optimum the issue names.
  CHECK(std::abs(optima[1] - optima[2]) <= kTolerance);
  CHECK(optima[1] == doctest::Approx(-109.7974).epsilon(1e-6));
  MESSAGE("bundled missions: ", tally.exact, " matched exactly, ", tally.restricted, " optimal-under-restriction, ",
          tally.restrictedInfeasible, " infeasible-under-restriction\n", tally.lines);
}

TEST_CASE("exact enumeration: a reconfiguration may run while its agents still serve a requirement") {
  // One SherpaTT and one Payload at the depot on [t0,t1] for at least 1800 s; the Payload is
  // needed 1 km away on [t2,t3]. Coupling (rho = 2 x 600 + 2 x 100 = 1400 s) counts from the last
  // arrival (time 0, semantics §3.4 and the verifier), so the pair leaves at tau(t1) = 1800 s,
  // not at tau(t1) + rho: t2 = 1800 + 2000 s. A model departing at tau_k + rho misses this plan.
  std::string xml = test::tinyMissionHead("rho-during-start", 1, 0, 1);
  xml += "  <constants>\n    <location><id>depot</id><x>0</x><y>0</y><z>0</z></location>\n"
         "    <location><id>site</id><x>1000</x><y>0</y><z>0</z></location>\n  </constants>\n  <requirements>\n";
  xml += test::tinyRequirement(0, "depot", "t0", "t1", {{"SherpaTT", 1}, {"Payload", 1}});
  xml += test::tinyRequirement(1, "site", "t2", "t3", {{"Payload", 1}});
  xml += "  </requirements>\n  <constraints>\n    <temporal-constraints>\n      <lessThan lval=\"t1\" rval=\"t2\"/>\n"
         "      <duration min=\"1800\"><from>t0</from><to>t1</to></duration>\n    </temporal-constraints>\n  </constraints>\n</mission>\n";
  Tally tally;
  const auto exact = compare(xml, "rho-during-start", tally);
  REQUIRE(exact.best);
  REQUIRE(exact.best->legs.size() == 1);
  CHECK(exact.best->legs[0].departure == doctest::Approx(1800));
  CHECK(exact.best->timeOf("t2").value_or(0) == doctest::Approx(3800));
  MESSAGE(tally.lines);
}
}

namespace {
/// A start requirement element marked <start-coalition/>: its agents start docked.
std::string docked(std::string requirementXml) {
  const std::string after = "</temporal-requirement>\n";
  return requirementXml.insert(requirementXml.find(after) + after.size(), "      <start-coalition/>\n");
}

/// A depot and a site 1 km away (SherpaTT: 2000 s).
std::string twoPlaces() {
  return "  <constants>\n    <location><id>depot</id><x>0</x><y>0</y><z>0</z></location>\n"
         "    <location><id>site</id><x>1000</x><y>0</y><z>0</z></location>\n  </constants>\n  <requirements>\n";
}
}  // namespace

TEST_SUITE("search") {
TEST_CASE("exact enumeration: start-coalition groups leave together without rho and pay it when others join") {
  // The solver reads <start-coalition/> as the verifier does (cp/plan/verify_motion.cpp): agents of
  // a marked start requirement that have not moved are one coalition, so leaving together (or a
  // part of them leaving) costs no rho, and rho counts the group as one coalition when others join.
  Tally tally;
  // The solver's plan, verified, at the exhaustive optimum (compare() also checks the status).
  auto solveDocked = [&](const std::string& xml, const std::string& label) {
    const auto exact = compare(xml, label, tally);
    REQUIRE(exact.optimum);
    cp::LoadOptions load;
    load.catalog = orgmodel::Catalog::fromEnvironment();
    auto loaded = cp::loadMissionText(xml, label + ".xml", load);
    REQUIRE(loaded.mission);
    search::PlannerOptions options;
    options.search.strategy = search::Strategy::Bab;
    options.search.timeLimitSeconds = 20;
    auto solved = search::solve(loaded.mission, options);
    REQUIRE(solved.best);
    CHECK(cp::verifyPlan(*loaded.mission, *solved.best, solved.best->options).valid());
    CHECK(solved.best->cost.cost == doctest::Approx(*exact.optimum).epsilon(1e-9));
    return *solved.best;
  };
  // 1. One SherpaTT docked with one Payload; the Payload is needed at the site. Without the mark
  // the pair pays rho = 2 x 600 + 2 x 100 = 1400 s from time 0 (t2 = 3400, H = 3401 s); docked it
  // leaves at tau(t1) = 1 s: t2 = 1 + 2000 s, H = 2002 s.
  const auto pairReqs = [](bool mark) {
    const auto start = test::tinyRequirement(0, "depot", "t0", "t1", {{"SherpaTT", 1}, {"Payload", 1}});
    return (mark ? docked(start) : start) + test::tinyRequirement(1, "site", "t2", "t3", {{"Payload", 1}});
  };
  const std::string tail = "  </requirements>\n  <constraints>\n    <temporal-constraints>\n"
                           "      <lessThan lval=\"t1\" rval=\"t2\"/>\n      <lessThan lval=\"t4\" rval=\"t2\"/>\n"
                           "    </temporal-constraints>\n  </constraints>\n</mission>\n";
  const std::string pairTail = "  </requirements>\n  <constraints>\n    <temporal-constraints>\n"
                               "      <lessThan lval=\"t1\" rval=\"t2\"/>\n    </temporal-constraints>\n  </constraints>\n</mission>\n";
  const auto loose = solveDocked(test::tinyMissionHead("pair-loose", 1, 0, 1) + twoPlaces() + pairReqs(false) + pairTail, "pair-loose");
  const auto pair = solveDocked(test::tinyMissionHead("pair-docked", 1, 0, 1) + twoPlaces() + pairReqs(true) + pairTail, "pair-docked");
  CHECK(loose.timeOf("t3").value_or(0) == doctest::Approx(3401));
  CHECK(pair.timeOf("t3").value_or(0) == doctest::Approx(2002));
  REQUIRE(pair.legs.size() == 1);
  CHECK(pair.legs[0].departure == doctest::Approx(1));
  CHECK(pair.cost.energyKwh < loose.cost.energyKwh);
  CHECK(pair.cost.cost < loose.cost.cost);

  // 2. Join: the docked pair and a second Payload that starts on its own; both Payloads are needed
  // at the site. Together they are 2 coalitions: rho = 2 x 600 + 3 x 100 = 1500 s from time 0, so
  // t2 = 3500 s (ferrying instead, back empty and re-docking, arrives only at 7401 s); unmarked
  // the three are 3 coalitions, rho = 3 x 600 + 300 = 2100 s, t2 = 4100 s.
  const auto joinReqs = [](bool mark) {
    const auto start = test::tinyRequirement(0, "depot", "t0", "t1", {{"SherpaTT", 1}, {"Payload", 1}});
    return (mark ? docked(start) : start) + test::tinyRequirement(2, "depot", "t0", "t4", {{"Payload", 1}}) +
           test::tinyRequirement(1, "site", "t2", "t3", {{"Payload", 2}});
  };
  const auto join = solveDocked(test::tinyMissionHead("join-docked", 1, 0, 2) + twoPlaces() + joinReqs(true) + tail, "join-docked");
  const auto joinLoose = solveDocked(test::tinyMissionHead("join-loose", 1, 0, 2) + twoPlaces() + joinReqs(false) + tail, "join-loose");
  CHECK(join.timeOf("t2").value_or(0) == doctest::Approx(3500));
  CHECK(joinLoose.timeOf("t2").value_or(0) == doctest::Approx(4100));

  // 3. Split: SherpaTT and two Payloads docked; one Payload stays for a 3000 s depot task from
  // t4 = 2 s, the other is needed at the site. The part that leaves was one coalition: no rho, so
  // it arrives at 2001 s, before the depot task ends (H = 3002 s); charged rho = 1400 s it could
  // not arrive before 3400 s (H = 3401 s).
  const auto splitReqs = [](bool mark) {
    const auto start = test::tinyRequirement(0, "depot", "t0", "t1", {{"SherpaTT", 1}, {"Payload", 2}});
    return (mark ? docked(start) : start) + test::tinyRequirement(2, "depot", "t4", "t5", {{"Payload", 1}}) +
           test::tinyRequirement(1, "site", "t2", "t3", {{"Payload", 1}});
  };
  const std::string splitTail = "  </requirements>\n  <constraints>\n    <temporal-constraints>\n"
                                "      <lessThan lval=\"t1\" rval=\"t2\"/>\n      <lessThan lval=\"t1\" rval=\"t4\"/>\n"
                                "      <lessThan lval=\"t4\" rval=\"t2\"/>\n"
                                "      <duration min=\"3000\"><from>t4</from><to>t5</to></duration>\n"
                                "    </temporal-constraints>\n  </constraints>\n</mission>\n";
  const auto split = solveDocked(test::tinyMissionHead("split-docked", 1, 0, 2) + twoPlaces() + splitReqs(true) + splitTail, "split-docked");
  const auto splitLoose = solveDocked(test::tinyMissionHead("split-loose", 1, 0, 2) + twoPlaces() + splitReqs(false) + splitTail, "split-loose");
  CHECK(splitLoose.timeOf("t3").value_or(0) == doctest::Approx(3401));

  // 4. A docked Payload and two loose ones at one depot (the start requirement naming more
  // Payloads receives Payload#0 and #1, the docked one #2): not interchangeable, so symmetry
  // breaking may not order them; the docked one is the one to send (compare() checks the optimum).
  const std::string mixedReqs =
      docked(test::tinyRequirement(0, "depot", "t0", "t1", {{"SherpaTT", 1}, {"Payload", 1}})) +
      test::tinyRequirement(2, "depot", "t0", "t4", {{"Payload", 2}}) + test::tinyRequirement(1, "site", "t2", "t3", {{"Payload", 1}}) +
      test::tinyRequirement(3, "depot", "t5", "t6", {{"Payload", 2}});
  const std::string mixedTail = "  </requirements>\n  <constraints>\n    <temporal-constraints>\n"
                                "      <lessThan lval=\"t1\" rval=\"t2\"/>\n      <lessThan lval=\"t4\" rval=\"t2\"/>\n"
                                "      <lessThan lval=\"t2\" rval=\"t5\"/>\n    </temporal-constraints>\n  </constraints>\n</mission>\n";
  const auto mixed = solveDocked(test::tinyMissionHead("mixed-docked", 1, 0, 3) + twoPlaces() + mixedReqs + mixedTail, "mixed-docked");
  CHECK(mixed.timeOf("t2").value_or(0) == doctest::Approx(2001));
  CHECK(split.timeOf("t5").value_or(0) == doctest::Approx(3002));
  CHECK(split.timeOf("t3").value_or(0) <= 3002);
  MESSAGE(tally.lines);
}
}
