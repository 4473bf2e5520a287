// SPDX-License-Identifier: BSD-3-Clause
// search::solve on the bundled tiny missions with every strategy: solvable ones end Optimal with a
// plan the independent verifier accepts (and every improving plan on the way is valid too),
// infeasible ones are proved Infeasible; a run repeats from its seed; ψ_m = 1 never lowers safety.
#include <doctest/doctest.h>

#include <limits>

#include <utility>

#include <memory>
#include <vector>

#include "cp/mission/mission_reader.hpp"
#include "cp/plan/verifier.hpp"
#include "search/solve.hpp"
#include "test_paths.hpp"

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

std::string violations(const cp::VerificationReport& r) {
  std::string all;
  for (const auto& v : r.violations) all += std::string(cp::toString(v.kind)) + ": " + v.message + "\n";
  return all;
}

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
      MESSAGE(violations(report));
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

/// How far the model's integer cost may lie from the exact cost (docs/model.md "Cost resolution").
constexpr double kCostResolutionSlack = 2e-4;

/// The optimum BAB proves for `mission`, or +infinity when it proves nothing within 30 s (the
/// paper mission: then the comparison with the root bound is vacuous, the plan's cost check stays).
double provedOptimum(const std::shared_ptr<const cp::Mission>& mission) {
  PlannerOptions o = optionsFor(Strategy::Bab);
  o.search.timeLimitSeconds = 0;
  o.search.nodeLimit = 200000;
  auto r = solve(mission, o);
  return r.status == SolveStatus::Optimal && r.best ? r.best->cost.cost : std::numeric_limits<double>::infinity();
}

}  // namespace

TEST_SUITE("search") {
TEST_CASE("solve: solvable tiny missions end optimal with verified plans under every strategy") {
  for (std::string file : {"one-rover-one-payload.xml", "two-sites-two-payloads.xml", "two-rovers-image.xml"}) {
    auto mission = loadTiny(file);
    std::optional<double> optimum;
    for (Strategy st : kStrategies) {
      INFO(file, " ", std::string(toString(st)));
      VerifyingObserver obs;
      obs.mission = mission.get();
      auto r = solve(mission, optionsFor(st), &obs);
      INFO(r.diagnostics.format());
      REQUIRE(r.best);
      CHECK((r.status == SolveStatus::Optimal));
      CHECK((r.best->status == cp::PlanStatus::Optimal));
      auto report = cp::verifyPlan(*mission, *r.best, r.best->options);
      INFO(violations(report));
      CHECK(report.valid());
      CHECK(obs.invalid == 0);
      CHECK(obs.plans >= 1);
      for (std::size_t i = 1; i < obs.costs.size(); ++i) CHECK(obs.costs[i] < obs.costs[i - 1]);
      REQUIRE(r.bound);
      CHECK(*r.bound == doctest::Approx(r.best->cost.cost));
      CHECK(r.gap.value_or(1) == doctest::Approx(0.0));
      // The root bound (before any branching) is a lower bound of the proved optimum, up to the
      // integer cost's resolution (docs/model.md "Cost resolution": SAF floored to 1e-5, x 10).
      CHECK(r.stats.rootBound <= r.best->cost.cost + kCostResolutionSlack);
      // All complete strategies agree on the optimum.
      if (!optimum) optimum = r.best->cost.cost;
      CHECK(r.best->cost.cost == doctest::Approx(*optimum).epsilon(1e-9));
    }
  }
}

TEST_CASE("solve: infeasible tiny missions are proved infeasible") {
  for (std::string file : {"carriers-too-few.xml", "no-carrier.xml", "infeasible-in-time.xml"}) {
    auto mission = loadTiny(file);
    for (Strategy st : kStrategies) {
      INFO(file, " ", std::string(toString(st)));
      auto r = solve(mission, optionsFor(st));
      CHECK_FALSE(r.best);
      CHECK((r.status == SolveStatus::Infeasible));
    }
  }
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
    // (bound <= cost and gap >= 0 hold by construction here: solve reports min(root bound, cost).)
    // The root bound is a lower bound of every plan, the proved optimum included.
    CHECK(r.stats.rootBound <= r.best->cost.cost + kCostResolutionSlack);
    CHECK(r.stats.rootBound <= provedOptimum(mission) + kCostResolutionSlack);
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
    CHECK((r.status == SolveStatus::Optimal));
    if (psi == 0) saf0 = r.best->cost.saf;
    CHECK(r.best->cost.saf >= saf0 - 1e-9);
  }
}
}
