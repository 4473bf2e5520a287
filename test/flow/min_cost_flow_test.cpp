// SPDX-License-Identifier: BSD-3-Clause
// MinCostFlow (successive shortest paths): on random graphs with fixed seeds, the flow is
// feasible, the potentials certify optimality (reduced costs, dual objective = cost), the cost
// equals GLPK's LP optimum, and an infeasible run comes with a cut that proves it.
#include <doctest/doctest.h>

#include <random>

#include "flow/lp_solver.hpp"
#include "flow/min_cost_flow.hpp"

using namespace redplan::flow;

namespace {

// GLPK's LP optimum of the same problem (single-commodity network LPs are integral).
FlowStatus lpOptimum(const MinCostFlow& g, const std::vector<std::int64_t>& supply, double& cost) {
  auto lp = makeGlpkLpSolver();
  std::vector<LpColumn> cols;
  for (int a = 0; a < g.arcCount(); ++a)
    cols.push_back(lp->addColumn(0.0, static_cast<double>(g.arcCapacity(a)), g.arcCost(a).primary, false));
  for (int v = 0; v < g.nodeCount(); ++v) {
    std::vector<LpColumn> c;
    std::vector<double> k;
    for (int a = 0; a < g.arcCount(); ++a) {
      if (g.arcFrom(a) == v) { c.push_back(cols[a]); k.push_back(1.0); }
      if (g.arcTo(a) == v) { c.push_back(cols[a]); k.push_back(-1.0); }
    }
    lp->addRow(c, k, static_cast<double>(supply[v]), static_cast<double>(supply[v]));
  }
  const FlowStatus st = lp->solve(SolveMode::Relaxation);
  cost = st == FlowStatus::Optimal ? lp->objective() : 0.0;
  return st;
}

}  // namespace

TEST_SUITE("flow") {
TEST_CASE("min-cost flow: potentials certify optimality and costs equal the LP optimum") {
  std::mt19937 rng(424242);
  auto pick = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  int optimal = 0, infeasible = 0;
  for (int round = 0; round < 300; ++round) {
    const int n = pick(2, 9);
    const bool dag = round % 2 == 0;  // DAGs may have negative costs; general graphs not
    MinCostFlow g(n);
    const int m = pick(1, 3 * n);
    for (int i = 0; i < m; ++i) {
      int u = pick(0, n - 1), v = pick(0, n - 1);
      if (u == v) continue;
      if (dag && u > v) std::swap(u, v);
      g.addArc(u, v, pick(0, 4), {static_cast<double>(dag ? pick(-3, 5) : pick(0, 5)), 0.0});
    }
    std::vector<std::int64_t> supply(static_cast<std::size_t>(n), 0);
    for (int i = 0; i < pick(1, 3); ++i) {
      const int s = pick(0, n - 1), t = pick(0, n - 1), d = pick(1, 3);
      supply[s] += d;
      supply[t] -= d;
    }
    for (int v = 0; v < n; ++v) g.setSupply(v, supply[v]);
    const FlowStatus st = g.run();
    double lpCost = 0.0;
    const FlowStatus lpSt = lpOptimum(g, supply, lpCost);
    INFO("round " << round);
    REQUIRE(st == lpSt);
    if (st == FlowStatus::Infeasible) {
      // Cut certificate: the source side needs to ship more than its out-arcs carry.
      std::int64_t need = 0, room = 0;
      for (int v = 0; v < n; ++v) if (g.cutSide(v)) need += supply[v];
      for (int a = 0; a < g.arcCount(); ++a)
        if (g.cutSide(g.arcFrom(a)) && !g.cutSide(g.arcTo(a))) room += g.arcCapacity(a);
      CHECK(need > room);
      ++infeasible;
      continue;
    }
    ++optimal;
    std::vector<std::int64_t> net(static_cast<std::size_t>(n), 0);
    double dualObjective = 0.0;
    for (int a = 0; a < g.arcCount(); ++a) {
      const std::int64_t x = g.flow(a);
      CHECK(x >= 0);
      CHECK(x <= g.arcCapacity(a));
      net[g.arcFrom(a)] += x;
      net[g.arcTo(a)] -= x;
      const double reduced = g.arcCost(a).primary + g.potential(g.arcFrom(a)).primary - g.potential(g.arcTo(a)).primary;
      if (x < g.arcCapacity(a)) CHECK(reduced >= -1e-9);
      if (x > 0) CHECK(reduced <= 1e-9);
      dualObjective += static_cast<double>(g.arcCapacity(a)) * std::min(0.0, reduced);
    }
    for (int v = 0; v < n; ++v) {
      CHECK(net[v] == supply[v]);
      dualObjective -= static_cast<double>(supply[v]) * g.potential(v).primary;
    }
    CHECK(dualObjective == doctest::Approx(g.totalCost().primary));
    CHECK(g.totalCost().primary == doctest::Approx(lpCost));
  }
  MESSAGE(optimal << " optimal, " << infeasible << " infeasible");
  CHECK(optimal >= 50);
  CHECK(infeasible >= 50);
}

TEST_CASE("min-cost flow: lexicographic costs break primary ties by the secondary cost") {
  MinCostFlow g(3);
  g.addArc(0, 2, 1, {2.0, 5.0});
  g.addArc(0, 1, 1, {1.0, 0.0});
  g.addArc(1, 2, 1, {1.0, 1.0});
  g.setSupply(0, 1);
  g.setSupply(2, -1);
  REQUIRE(g.run() == FlowStatus::Optimal);
  CHECK(g.flow(0) == 0);
  CHECK(g.totalCost().primary == doctest::Approx(2.0));
  CHECK(g.totalCost().secondary == doctest::Approx(1.0));
}
}
