// SPDX-License-Identifier: BSD-3-Clause
// Engines (DFS, BAB, RBS Luby/geometric, LNS) on a toy knapsack space against brute force:
// the proved optimum equals the enumerated one, every reported solution improves, limits stop
// the run without a proof, and a run is repeatable from its seed.
#include <doctest/doctest.h>

#include <gecode/int.hh>
#include <gecode/minimodel.hh>

#include <random>
#include <vector>

#include "search/engine.hpp"

namespace {

using namespace redplan::search;

struct Knapsack {
  std::vector<int> weight, value;
  int capacity = 0;
  int minItems = 0;  // forces infeasibility when too large
};

Knapsack randomKnapsack(unsigned seed, int n) {
  std::mt19937 g(seed);
  std::uniform_int_distribution<int> w(1, 20), v(1, 30);
  Knapsack k;
  for (int i = 0; i < n; ++i) {
    k.weight.push_back(w(g));
    k.value.push_back(v(g));
  }
  int total = 0;
  for (int x : k.weight) total += x;
  k.capacity = total / 3;
  return k;
}

/// Minimise -value subject to weight <= capacity and at least minItems items.
class KnapsackSpace : public Gecode::IntMinimizeSpace {
 public:
  explicit KnapsackSpace(const Knapsack& k)
      : x_(*this, static_cast<int>(k.weight.size()), 0, 1), cost_(*this, -100000, 0) {
    Gecode::IntArgs w(k.weight), v(k.value);
    Gecode::linear(*this, w, x_, Gecode::IRT_LQ, k.capacity);
    Gecode::linear(*this, x_, Gecode::IRT_GQ, k.minItems);
    Gecode::IntVar val(*this, 0, 100000);
    Gecode::linear(*this, v, x_, Gecode::IRT_EQ, val);
    Gecode::rel(*this, cost_ == -val);
    Gecode::branch(*this, x_, Gecode::BOOL_VAR_NONE(), Gecode::BOOL_VAL_MAX());
  }
  KnapsackSpace(KnapsackSpace& s) : Gecode::IntMinimizeSpace(s) {
    x_.update(*this, s.x_);
    cost_.update(*this, s.cost_);
  }
  Gecode::Space* copy() override { return new KnapsackSpace(*this); }
  Gecode::IntVar cost() const override { return cost_; }
  const Gecode::BoolVarArray& x() const { return x_; }

 private:
  Gecode::BoolVarArray x_;
  Gecode::IntVar cost_;
};

/// Exhaustive optimum (cost = -value), or 1 if infeasible.
int bruteForce(const Knapsack& k) {
  const int n = static_cast<int>(k.weight.size());
  int best = 1;
  for (int m = 0; m < (1 << n); ++m) {
    int w = 0, v = 0, c = 0;
    for (int i = 0; i < n; ++i)
      if (m & (1 << i)) {
        w += k.weight[i];
        v += k.value[i];
        ++c;
      }
    if (w <= k.capacity && c >= k.minItems) best = std::min(best, -v);
  }
  return best;
}

DecisionVars<KnapsackSpace> knapsackDecisions() {
  return [](const KnapsackSpace& s, Gecode::IntVarArgs&, Gecode::BoolVarArgs& b) {
    b = Gecode::BoolVarArgs(s.x());
  };
}

SearchOptions optionsFor(Strategy s) {
  SearchOptions o;
  o.strategy = s;
  o.timeLimitSeconds = 20;
  o.restartScale = 5;  // small cutoffs so the toy really restarts
  o.lnsIterationFails = 5;
  o.lnsProofEvery = 4;
  return o;
}

}  // namespace

TEST_SUITE("search") {
TEST_CASE("engine: every complete strategy proves the brute-force optimum of random knapsacks") {
  for (Strategy st : {Strategy::Bab, Strategy::RbsLuby, Strategy::RbsGeometric, Strategy::Lns}) {
    for (unsigned seed = 1; seed <= 6; ++seed) {
      Knapsack k = randomKnapsack(seed, 12);
      KnapsackSpace root(k);
      std::vector<int> seen;
      auto r = runEngine<KnapsackSpace>(
          root, optionsFor(st), seed,
          [&](const KnapsackSpace& s, const EngineStats&) { seen.push_back(s.cost().val()); },
          knapsackDecisions());
      INFO("strategy ", std::string(toString(st)), " seed ", seed);
      REQUIRE((r.outcome == EngineOutcome::Complete));
      REQUIRE(r.best != nullptr);
      CHECK(r.best->cost().val() == bruteForce(k));
      for (std::size_t i = 1; i < seen.size(); ++i) CHECK(seen[i] < seen[i - 1]);
      CHECK(r.stats.solutions == seen.size());
      CHECK(r.stats.timeToFirstSeconds <= r.stats.timeToBestSeconds);
    }
  }
}

TEST_CASE("engine: RBS restarts and LNS explores neighbourhoods on a knapsack of 16 items") {
  Knapsack k = randomKnapsack(99, 16);
  KnapsackSpace root(k);
  auto rbs = runEngine<KnapsackSpace>(root, optionsFor(Strategy::RbsLuby), 1, {}, knapsackDecisions());
  CHECK(rbs.stats.restarts > 0);
  CHECK(rbs.best->cost().val() == bruteForce(k));
  auto lns = runEngine<KnapsackSpace>(root, optionsFor(Strategy::Lns), 1, {}, knapsackDecisions());
  CHECK(lns.stats.restarts > 0);
  CHECK(lns.stats.lnsProofRuns > 0);
  CHECK(lns.best->cost().val() == bruteForce(k));
}

TEST_CASE("engine: LNS proves the optimum with and without neighbourhood growth") {
  for (std::int64_t growAfter : {0, 1, 8}) {
    for (unsigned seed = 1; seed <= 4; ++seed) {
      Knapsack k = randomKnapsack(seed + 20, 12);
      KnapsackSpace root(k);
      SearchOptions o = optionsFor(Strategy::Lns);
      o.lnsGrowAfter = growAfter;
      auto r = runEngine<KnapsackSpace>(root, o, seed, {}, knapsackDecisions());
      INFO("grow-after ", growAfter, " seed ", seed);
      REQUIRE((r.outcome == EngineOutcome::Complete));
      CHECK(r.best->cost().val() == bruteForce(k));
    }
  }
}

TEST_CASE("engine: a growing neighbourhood budget reaches the optimum without complete runs") {
  // Every decision freed and a budget that doubles after each neighbourhood without improvement:
  // once the budget exceeds the whole tree (at most 2^13 nodes here), a neighbourhood is a full
  // BAB under the bound and must find the optimum. Without complete runs LNS never proves it, so
  // the run ends at the fail limit.
  for (unsigned seed = 1; seed <= 4; ++seed) {
    Knapsack k = randomKnapsack(seed + 40, 12);
    KnapsackSpace root(k);
    SearchOptions o = optionsFor(Strategy::Lns);
    o.lnsProofEvery = 0;
    o.lnsRelaxProbability = 1.0;
    o.lnsIterationFails = 1;
    o.lnsGrowAfter = 1;
    o.lnsMaxGrowth = 1 << 14;
    o.failLimit = 200000;
    auto r = runEngine<KnapsackSpace>(root, o, seed, {}, knapsackDecisions());
    INFO("seed ", seed);
    CHECK((r.outcome == EngineOutcome::Incomplete));
    REQUIRE(r.best != nullptr);
    CHECK(r.best->cost().val() == bruteForce(k));
  }
}

TEST_CASE("engine: an infeasible toy is proved infeasible by every strategy") {
  Knapsack k = randomKnapsack(3, 10);
  k.minItems = 10;
  k.capacity = 5;  // all ten items never fit
  for (Strategy st : {Strategy::Dfs, Strategy::Bab, Strategy::RbsLuby, Strategy::RbsGeometric,
                      Strategy::Lns}) {
    KnapsackSpace root(k);
    auto r = runEngine<KnapsackSpace>(root, optionsFor(st), 1, {}, knapsackDecisions());
    CHECK((r.outcome == EngineOutcome::Complete));
    CHECK(r.best == nullptr);
  }
}

TEST_CASE("engine: DFS stops at the first plan without claiming optimality") {
  Knapsack k = randomKnapsack(5, 12);
  KnapsackSpace root(k);
  auto r = runEngine<KnapsackSpace>(root, optionsFor(Strategy::Dfs), 1, {});
  REQUIRE(r.best != nullptr);
  CHECK((r.outcome == EngineOutcome::Incomplete));
  CHECK(r.stats.solutions == 1);
  CHECK(r.best->cost().val() >= bruteForce(k));
}

TEST_CASE("engine: node and fail limits stop a run as incomplete") {
  Knapsack k = randomKnapsack(7, 20);
  KnapsackSpace root(k);
  SearchOptions o = optionsFor(Strategy::Bab);
  o.nodeLimit = 30;
  auto r = runEngine<KnapsackSpace>(root, o, 1, {});
  CHECK((r.outcome == EngineOutcome::Incomplete));
  CHECK(r.stats.nodes <= 40);  // Gecode checks the stop between nodes, a few may follow
  o.nodeLimit = 0;
  o.failLimit = 10;
  for (Strategy st : {Strategy::Bab, Strategy::RbsGeometric, Strategy::Lns}) {
    o.strategy = st;
    auto f = runEngine<KnapsackSpace>(root, o, 1, {}, knapsackDecisions());
    CHECK((f.outcome == EngineOutcome::Incomplete));
    CHECK(f.stats.fails <= 20);
  }
}

TEST_CASE("engine: the same seed gives the same run, single-threaded") {
  Knapsack k = randomKnapsack(11, 18);
  for (Strategy st : {Strategy::RbsLuby, Strategy::Lns}) {
    SearchOptions o = optionsFor(st);
    o.lnsProofEvery = 0;
    o.nodeLimit = 3000;
    KnapsackSpace r1(k), r2(k);
    auto a = runEngine<KnapsackSpace>(r1, o, 42, {}, knapsackDecisions());
    auto b = runEngine<KnapsackSpace>(r2, o, 42, {}, knapsackDecisions());
    CHECK(a.stats.nodes == b.stats.nodes);
    CHECK(a.stats.solutions == b.stats.solutions);
    REQUIRE(a.best);
    REQUIRE(b.best);
    CHECK(a.best->cost().val() == b.best->cost().val());
  }
}

TEST_CASE("engine: parallel BAB with two threads proves the same optimum") {
  Knapsack k = randomKnapsack(13, 14);
  KnapsackSpace root(k);
  SearchOptions o = optionsFor(Strategy::Bab);
  o.threads = 2;
  auto r = runEngine<KnapsackSpace>(root, o, 1, {});
  REQUIRE((r.outcome == EngineOutcome::Complete));
  CHECK(r.best->cost().val() == bruteForce(k));
}
}
