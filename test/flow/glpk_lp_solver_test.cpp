// SPDX-License-Identifier: BSD-3-Clause
// The GLPK LpSolver: optimality certificates on random LPs, warm start, and every failure path
// mapped to a FlowStatus (never an abort).
#include <doctest/doctest.h>

#include <random>
#include <stdexcept>

#include "flow/glpk_lp_solver.hpp"
#include "lp_certificate.hpp"

using namespace redplan::flow;
using redplan::flow::test::DenseLp;

namespace {

// A random LP that is feasible by construction (rows are built around a point x0 inside the
// column bounds) and bounded (every column has a finite bound on the side its cost pulls to).
DenseLp randomLp(std::mt19937& rng, int n, int m) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> kind(0, 3);
  DenseLp lp;
  std::vector<double> x0(n);
  for (int j = 0; j < n; ++j) {
    x0[j] = 3.0 * u(rng);
    lp.cost.push_back(std::round(10.0 * u(rng)));
    lp.colLo.push_back(x0[j] - 1.0 - std::fabs(u(rng)));
    lp.colUp.push_back(x0[j] + 1.0 + std::fabs(u(rng)));
    if (kind(rng) == 0) (lp.cost[j] >= 0 ? lp.colUp[j] : lp.colLo[j]) = lp.cost[j] >= 0 ? kInfinity : -kInfinity;
  }
  for (int i = 0; i < m; ++i) {
    std::vector<double> row(n, 0.0);
    double act = 0.0;
    for (int j = 0; j < n; ++j)
      if (u(rng) > 0.0) { row[j] = std::round(5.0 * u(rng)); act += row[j] * x0[j]; }
    lp.a.push_back(row);
    switch (kind(rng)) {
      case 0: lp.rowLo.push_back(act - std::fabs(u(rng))); lp.rowUp.push_back(kInfinity); break;
      case 1: lp.rowLo.push_back(-kInfinity); lp.rowUp.push_back(act + std::fabs(u(rng))); break;
      case 2: lp.rowLo.push_back(act); lp.rowUp.push_back(act); break;
      default: lp.rowLo.push_back(act - 1.0); lp.rowUp.push_back(act + 1.0); break;
    }
  }
  return lp;
}

}  // namespace

TEST_SUITE("flow") {
TEST_CASE("glpk lp: random LPs carry a primal-dual optimality certificate") {
  std::mt19937 rng(20261213);
  int checked = 0;
  for (int round = 0; round < 200; ++round) {
    const DenseLp lp = randomLp(rng, 2 + round % 7, 1 + round % 6);
    auto s = makeGlpkLpSolver();
    std::vector<LpColumn> cols;
    std::vector<LpRow> rows;
    redplan::flow::test::load(lp, *s, cols, rows);
    REQUIRE(s->solve(SolveMode::Relaxation) == FlowStatus::Optimal);
    const std::string why = redplan::flow::test::checkCertificate(lp, *s, cols, rows);
    INFO("round " << round << ": " << why);
    CHECK(why.empty());
    ++checked;
  }
  CHECK(checked == 200);
}

TEST_CASE("glpk lp: re-solving after a bound change is warm and agrees with a cold solve") {
  std::mt19937 rng(7);
  for (int round = 0; round < 30; ++round) {
    DenseLp lp = randomLp(rng, 8, 6);
    auto warm = makeGlpkLpSolver();
    std::vector<LpColumn> cols;
    std::vector<LpRow> rows;
    redplan::flow::test::load(lp, *warm, cols, rows);
    REQUIRE(warm->solve(SolveMode::Relaxation) == FlowStatus::Optimal);
    CHECK(warm->solve(SolveMode::Relaxation) == FlowStatus::Optimal);
    CHECK(warm->lastIterationCount() == 0);  // the basis is kept: nothing to do
    // Tighten one row around its current activity, then compare with a cold solve.
    const double act = warm->rowActivity(rows[0]);
    lp.rowLo[0] = act - 0.25;
    lp.rowUp[0] = act - 0.25;
    warm->setRowBounds(rows[0], lp.rowLo[0], lp.rowUp[0]);
    auto cold = makeGlpkLpSolver();
    std::vector<LpColumn> c2;
    std::vector<LpRow> r2;
    redplan::flow::test::load(lp, *cold, c2, r2);
    const FlowStatus a = warm->solve(SolveMode::Relaxation), b = cold->solve(SolveMode::Relaxation);
    CHECK(a == b);
    if (a == FlowStatus::Optimal) {
      CHECK(warm->objective() == doctest::Approx(cold->objective()));
      CHECK(redplan::flow::test::checkCertificate(lp, *warm, cols, rows).empty());
    }
  }
}

TEST_CASE("glpk lp: infeasible, unbounded and crossed bounds are status values") {
  auto s = makeGlpkLpSolver();
  const LpColumn x = s->addColumn(0.0, kInfinity, -1.0, false);
  const LpColumn y = s->addColumn(0.0, kInfinity, 0.0, false);
  const std::vector<LpColumn> both{x, y};
  const std::vector<double> ones{1.0, 1.0};
  CHECK(s->solve(SolveMode::Relaxation) == FlowStatus::Unbounded);
  CHECK(s->solve(SolveMode::Integral) == FlowStatus::Unbounded);
  const LpRow r = s->addRow(both, ones, -kInfinity, 3.0);
  REQUIRE(s->solve(SolveMode::Relaxation) == FlowStatus::Optimal);
  CHECK(s->objective() == doctest::Approx(-3.0));
  s->setRowBounds(r, 5.0, 4.0);  // crossed: never handed to GLPK
  CHECK(s->solve(SolveMode::Relaxation) == FlowStatus::Infeasible);
  s->setRowBounds(r, -kInfinity, -1.0);  // x, y >= 0 cannot sum to -1
  CHECK(s->solve(SolveMode::Relaxation) == FlowStatus::Infeasible);
  CHECK(s->solve(SolveMode::Integral) == FlowStatus::Infeasible);
}

TEST_CASE("glpk lp: integrality gaps and integral unboundedness are decided exactly") {
  auto s = makeGlpkLpSolver();
  // 2x = 1 has the LP solution x = 0.5 but no integral one.
  const LpColumn x = s->addColumn(0.0, 10.0, 1.0, true);
  const std::vector<LpColumn> cx{x};
  const std::vector<double> two{2.0};
  s->addRow(cx, two, 1.0, 1.0);
  CHECK(s->solve(SolveMode::Relaxation) == FlowStatus::Optimal);
  CHECK(s->solve(SolveMode::Integral) == FlowStatus::Infeasible);
  // Unbounded LP relaxation with integral points: 2y - 2z = 2, minimise -y.
  auto t = makeGlpkLpSolver();
  const LpColumn y = t->addColumn(0.0, kInfinity, -1.0, true);
  const LpColumn z = t->addColumn(0.0, kInfinity, 0.0, true);
  const std::vector<LpColumn> yz{y, z};
  const std::vector<double> c{2.0, -2.0};
  const LpRow row = t->addRow(yz, c, 2.0, 2.0);
  CHECK(t->solve(SolveMode::Relaxation) == FlowStatus::Unbounded);
  CHECK(t->solve(SolveMode::Integral) == FlowStatus::Unbounded);
  // Without integral points (2y - 2z = 1) branch and bound cannot close an unbounded region:
  // the time limit turns that into a numerical failure instead of a hang.
  t->setRowBounds(row, 1.0, 1.0);
  LpLimits quick;
  quick.timeLimitSeconds = 0.2;
  CHECK(t->solve(SolveMode::Integral, quick) == FlowStatus::NumericalFailure);
  // Fractional bounds on an integral column are rounded inward.
  auto w = makeGlpkLpSolver();
  const LpColumn v = w->addColumn(0.5, 2.7, -1.0, true);
  REQUIRE(w->solve(SolveMode::Integral) == FlowStatus::Optimal);
  CHECK(w->primal(v) == doctest::Approx(2.0));
}

TEST_CASE("glpk lp: an iteration limit hit without a proof is a numerical failure") {
  std::mt19937 rng(99);
  const DenseLp lp = randomLp(rng, 30, 25);
  auto s = makeGlpkLpSolver();
  std::vector<LpColumn> cols;
  std::vector<LpRow> rows;
  redplan::flow::test::load(lp, *s, cols, rows);
  LpLimits limits;
  limits.iterationLimit = 1;
  CHECK(s->solve(SolveMode::Relaxation, limits) == FlowStatus::NumericalFailure);
  CHECK(s->solve(SolveMode::Relaxation) == FlowStatus::Optimal);
}

TEST_CASE("glpk lp: misuse throws before GLPK sees it") {
  auto s = makeGlpkLpSolver();
  const LpColumn x = s->addColumn(0.0, 1.0, 1.0, false);
  const std::vector<LpColumn> bad{LpColumn(5)};
  const std::vector<double> one{1.0};
  CHECK_THROWS_AS(s->addRow(bad, one, 0.0, 1.0), std::invalid_argument);
  CHECK_THROWS_AS(s->setColumnBounds(x, std::nan(""), 1.0), std::invalid_argument);
  CHECK_THROWS_AS(s->setCost(LpColumn(), 1.0), std::invalid_argument);
  // Repeated columns in a row are summed (GLPK itself would treat them as fatal).
  const std::vector<LpColumn> twice{x, x};
  const std::vector<double> halves{0.5, 0.5};
  s->addRow(twice, halves, 0.75, kInfinity);
  REQUIRE(s->solve(SolveMode::Relaxation) == FlowStatus::Optimal);
  CHECK(s->primal(x) == doctest::Approx(0.75));
}

TEST_CASE("glpk lp: a GLPK fatal error is contained and kills only this thread's models") {
  auto before = makeGlpkLpSolver();
  before->addColumn(0.0, 1.0, 1.0, false);
  CHECK(redplan::flow::detail::provokeGlpkFatalErrorForTest());
  CHECK(before->solve(SolveMode::Relaxation) == FlowStatus::NumericalFailure);
  auto after = makeGlpkLpSolver();  // a fresh environment works again
  const LpColumn x = after->addColumn(1.0, 2.0, 1.0, false);
  REQUIRE(after->solve(SolveMode::Relaxation) == FlowStatus::Optimal);
  CHECK(after->primal(x) == doctest::Approx(1.0));
}
}
