// SPDX-License-Identifier: BSD-3-Clause
// search::solve on the bundled tiny missions with every strategy: solvable ones end with an
// exhausted search and a plan the independent verifier accepts (and every improving plan on the
// way is valid too), infeasible ones end without a plan; both report the restrictions they worked
// under and say optimal / infeasible only without one; a run repeats from its seed; ψ_m = 1 never
// lowers safety.
#include <doctest/doctest.h>

#include <utility>

#include <memory>
#include <vector>

#include "cp/mission/mission_reader.hpp"
#include "cp/plan/verifier.hpp"
#include "search/solve.hpp"
#include "test_paths.hpp"
#include "test/violations.hpp"

using namespace redplan;
using namespace redplan::search;

namespace {

/// A bundled mission, path relative to missions/.
std::shared_ptr<const cp::Mission> loadBundled(const std::string& relative) {
  cp::LoadOptions options;
  options.catalog = orgmodel::Catalog::fromEnvironment();
  auto result = cp::loadMission(test::kMissionsDir / relative, options);
  INFO(result.diagnostics.format());
  REQUIRE(result.mission);
  return result.mission;
}

std::shared_ptr<const cp::Mission> loadTiny(const std::string& file) { return loadBundled("tiny/" + file); }

/// Verifies every plan it receives.
struct VerifyingObserver : SolutionObserver {
  const cp::Mission* mission = nullptr;
  int plans = 0, invalid = 0;
  std::vector<double> costs;
  void onPlan(const cp::Plan& plan, const Progress& p) override {
    ++plans;
    costs.push_back(p.cost);
    auto report = cp::verifyPlan(*mission, plan, plan.options);
    if (!report.valid()) {
      ++invalid;
      MESSAGE(test::violationText(report));
    }
  }
};

PlannerOptions optionsFor(Strategy s) {
  PlannerOptions o;
  o.search.strategy = s;
  o.search.timeLimitSeconds = 30;
  o.search.restartScale = 20;
  o.search.lnsIterationFails = 20;
  o.search.lnsProofEvery = 2;
  return o;
}

const Strategy kStrategies[] = {Strategy::Bab, Strategy::RbsLuby, Strategy::RbsGeometric, Strategy::Lns};

/// How far the model's integer cost may lie from the exact cost (docs/design/model.md "Cost resolution").
constexpr double kCostResolutionSlack = 2e-4;

/// The optimum BAB proves for `mission` (exhaustive search; under the layered model's named
/// restrictions, which the root bound also assumes). Fails the test if BAB proves nothing.
double provedOptimum(const std::shared_ptr<const cp::Mission>& mission) {
  PlannerOptions o = optionsFor(Strategy::Bab);
  o.search.timeLimitSeconds = 0;
  o.search.nodeLimit = 200000;
  auto r = solve(mission, o);
  REQUIRE(r.best);
  REQUIRE((r.status == SolveStatus::Optimal || r.status == SolveStatus::OptimalUnderRestriction));
  return r.best->cost.cost;
}

}  // namespace

TEST_SUITE("search") {
bool names(const SolveResult& r, const std::string& id) {
  for (const auto& x : r.restrictions)
    if (x.id == id) return true;
  return false;
}

TEST_CASE("solve: solvable tiny missions end optimal, exact or under the named leg restriction, verified, under every strategy") {
  // (one-rover-one-payload has a lone carrier and is exact: see the ferry test case.) Exact:
  // two-rovers-image (two rovers, nothing to carry: lemma "no cargo", legs across layers) and
  // two-sites-two-payloads (one carrier: lemma "lone carrier" without pinning). relay-three-sites
  // has two carriers and payloads: one leg per gap stays a named restriction.
  for (auto [file, exact] : {std::pair{std::string("relay-three-sites.xml"), false},
                             std::pair{std::string("two-sites-two-payloads.xml"), true},
                             std::pair{std::string("two-rovers-image.xml"), true}}) {
    auto mission = loadTiny(file);
    std::optional<double> optimum;
    for (Strategy st : kStrategies) {
      INFO(file, " ", std::string(toString(st)));
      VerifyingObserver obs;
      obs.mission = mission.get();
      auto r = solve(mission, optionsFor(st), &obs);
      INFO(r.diagnostics.format());
      REQUIRE(r.best);
      // Where no lemma proves one leg per gap w.l.o.g. it is named, and there is no `optimal`.
      CHECK(names(r, "one-leg-per-gap") == !exact);
      CHECK((r.status == (exact ? SolveStatus::Optimal : SolveStatus::OptimalUnderRestriction)));
      CHECK((r.best->status == (exact ? cp::PlanStatus::Optimal : cp::PlanStatus::OptimalUnderRestriction)));
      if (exact) {
        // The layered model without legs across layers searches a subset: never better.
        PlannerOptions layered = optionsFor(st);
        layered.model.transitLegs = 0;
        const auto l = solve(mission, layered);
        if (l.best) CHECK(l.best->cost.cost >= r.best->cost.cost - 1e-6);
      }
      CHECK(r.best->restrictions.size() == r.restrictions.size());
      REQUIRE(r.best->caps);
      CHECK(r.best->caps->psiMobile == 0);
      auto report = cp::verifyPlan(*mission, *r.best, r.best->options);
      INFO(test::violationText(report));
      CHECK(report.valid());
      CHECK(obs.invalid == 0);
      CHECK(obs.plans >= 1);
      for (std::size_t i = 1; i < obs.costs.size(); ++i) CHECK(obs.costs[i] < obs.costs[i - 1]);
      REQUIRE(r.bound);
      CHECK(*r.bound == doctest::Approx(r.best->cost.cost));
      CHECK(r.gap.value_or(1) == doctest::Approx(0.0));
      // The root bound (before any branching) is a lower bound of the proved optimum, up to the
      // integer cost's resolution (docs/design/model.md "Cost resolution": SAF floored to 1e-5, x 10).
      CHECK(r.stats.rootBound <= r.best->cost.cost + kCostResolutionSlack);
      // All complete strategies agree on the optimum.
      if (!optimum) optimum = r.best->cost.cost;
      CHECK(r.best->cost.cost == doctest::Approx(*optimum).epsilon(1e-9));
    }
  }
}

TEST_CASE("solve: infeasible tiny missions say infeasible only where the model is exact") {
  // no-carrier: nothing is mobile, so no plan has a leg (stationary lemma): exact. infeasible-in-time:
  // one SherpaTT that must reach the site alone (lone-mover lemma): exact. carriers-too-few needs
  // payloads carried, and the layered model's one leg per gap is a named restriction there.
  for (auto [file, exact] : {std::pair{std::string("carriers-too-few.xml"), false}, std::pair{std::string("no-carrier.xml"), true},
                             std::pair{std::string("infeasible-in-time.xml"), true}}) {
    auto mission = loadTiny(file);
    for (Strategy st : kStrategies) {
      INFO(file, " ", std::string(toString(st)));
      auto r = solve(mission, optionsFor(st));
      CHECK_FALSE(r.best);
      CHECK(r.restrictions.empty() == exact);
      CHECK((r.status == (exact ? SolveStatus::Infeasible : SolveStatus::InfeasibleUnderRestriction)));
    }
  }
}

TEST_CASE("solve: the ferry mission is optimal with three legs in one gap (issue 10, must show)") {
  // One SherpaTT carries at most two BaseCamps: it ferries, returns and ferries again before t2.
  // Waypoint layers deepen until the lone-carrier bound on the legs of a better plan is met.
  auto mission = loadTiny("ferry-three-basecamps.xml");
  for (Strategy st : kStrategies) {
    INFO(std::string(toString(st)));
    auto r = solve(mission, optionsFor(st));
    REQUIRE(r.best);
    CHECK(r.restrictions.empty());
    CHECK((r.status == SolveStatus::Optimal));
    CHECK(cp::verifyPlan(*mission, *r.best, r.best->options).valid());
    int sherpaLegsBeforeT2 = 0;
    double t2 = 0;
    for (const auto& t : r.best->times)
      if (t.name == "t2") t2 = t.time;
    for (const auto& leg : r.best->legs)
      if (!leg.carriers.empty() && leg.carriers[0] == "SherpaTT#0" && leg.arrival <= t2 + 1e-6) ++sherpaLegsBeforeT2;
    CHECK(sherpaLegsBeforeT2 == 3);  // there, back, there
    CHECK(r.stats.waypoints >= 3);
  }
  // One leg per gap finds nothing, and that is named, never called infeasible.
  PlannerOptions one = optionsFor(Strategy::Bab);
  one.model.waypoints = 0;
  auto r0 = solve(mission, one);
  CHECK_FALSE(r0.best);
  CHECK(names(r0, "one-leg-per-gap"));
  CHECK((r0.status == SolveStatus::InfeasibleUnderRestriction));
  // The same lemma on the one-payload mission: one trip is the optimum, now proved for the mission.
  auto single = solve(loadTiny("one-rover-one-payload.xml"), optionsFor(Strategy::Bab));
  REQUIRE(single.best);
  CHECK((single.status == SolveStatus::Optimal));
  CHECK(cp::verifyPlan(*loadTiny("one-rover-one-payload.xml"), *single.best, single.best->options).valid());
  // Too few waypoints allowed to meet the bound: the plan is found, the answer stays restricted.
  PlannerOptions capped = optionsFor(Strategy::Bab);
  capped.model.maxWaypoints = 3;
  auto r3 = solve(mission, capped);
  REQUIRE(r3.best);
  CHECK(names(r3, "legs-per-gap"));
  CHECK((r3.status == SolveStatus::OptimalUnderRestriction));
}

TEST_CASE("solve: DFS and a short limit give verified plans reported as feasible") {
  // DFS stops at its first plan on a mission bab proves at once; RBS gets 5000 nodes on the paper
  // mission, which no strategy proves within minutes (a node limit, not a time limit: the same
  // run on a loaded machine; 2 s found no plan there).
  for (auto [st, file] : {std::pair{Strategy::Dfs, std::string("tiny/relay-three-sites.xml")},
                          std::pair{Strategy::RbsLuby, std::string("paper/lunar-transterra.xml")}}) {
    INFO(file);
    auto mission = loadBundled(file);
    PlannerOptions o = optionsFor(st);
    o.search.timeLimitSeconds = 0;
    o.search.nodeLimit = 5000;
    VerifyingObserver obs;
    obs.mission = mission.get();
    auto r = solve(mission, o, &obs);
    REQUIRE(r.best);
    CHECK((r.status == SolveStatus::Feasible));
    CHECK((r.best->status == cp::PlanStatus::Feasible));
    CHECK(cp::verifyPlan(*mission, *r.best, r.best->options).valid());
    CHECK(obs.invalid == 0);
    // (r.bound <= cost and gap >= 0 hold by construction: solve reports min(root bound, cost).)
    // The root bound is a lower bound of every plan, the proved optimum included; the paper
    // mission's optimum is not proved within minutes, so there only the plan's cost is compared.
    CHECK(r.stats.rootBound <= r.best->cost.cost + kCostResolutionSlack);
    if (st == Strategy::Dfs) CHECK(r.stats.rootBound <= provedOptimum(mission) + kCostResolutionSlack);
  }
}

TEST_CASE("solve: a run repeats from its seed (one thread)") {
  auto mission = loadTiny("relay-three-sites.xml");
  for (Strategy st : {Strategy::RbsLuby, Strategy::Lns}) {
    PlannerOptions o = optionsFor(st);
    o.search.randomTieBreak = true;
    o.search.timeLimitSeconds = 0;
    o.search.nodeLimit = 20000;
    o.seed = 7;
    auto a = solve(mission, o);
    auto b = solve(mission, o);
    REQUIRE(a.best);
    REQUIRE(b.best);
    CHECK(a.stats.engine.nodes == b.stats.engine.nodes);
    CHECK(a.best->cost.cost == b.best->cost.cost);
  }
}

TEST_CASE("solve: a node limit of 1 ends without a proof") {
  auto mission = loadTiny("relay-three-sites.xml");
  PlannerOptions o = optionsFor(Strategy::Bab);
  o.search.nodeLimit = 1;
  auto r = solve(mission, o);
  CHECK((r.status == SolveStatus::LimitReached || r.status == SolveStatus::Feasible));
}

TEST_CASE("solve: psi-mobile 1 and 2 reach safety at least as high as psi-mobile 0") {
  auto mission = loadTiny("two-rovers-image.xml");
  double saf0 = 0;
  for (int psi : {0, 1, 2}) {
    PlannerOptions o = optionsFor(Strategy::Bab);
    o.model.psiMobile = psi;
    auto r = solve(mission, o);
    REQUIRE(r.best);
    CHECK((r.status == exhaustedStatus(true, r.restrictions)));
    if (psi == 0) saf0 = r.best->cost.saf;
    CHECK(r.best->cost.saf >= saf0 - 1e-9);
  }
}
}
