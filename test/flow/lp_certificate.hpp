// SPDX-License-Identifier: BSD-3-Clause
// Test support: an LP kept on the test side as plain data, loaded into any LpSolver, and the
// optimality certificate checked from the solver's primal and dual values alone: primal
// feasibility, dual feasibility (signs of row duals and reduced costs against the bound that
// is active), complementary slackness, and equal primal and dual objectives.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "flow/lp_solver.hpp"

namespace redplan::flow::test {

/// An LP: min c x, rowLo <= A x <= rowUp, colLo <= x <= colUp (dense A, small).
struct DenseLp {
  std::vector<double> cost, colLo, colUp, rowLo, rowUp;
  std::vector<std::vector<double>> a;  ///< rows x columns
};

/// Load lp into s; returns the columns and rows created.
inline void load(const DenseLp& lp, LpSolver& s, std::vector<LpColumn>& cols, std::vector<LpRow>& rows) {
  for (std::size_t j = 0; j < lp.cost.size(); ++j)
    cols.push_back(s.addColumn(lp.colLo[j], lp.colUp[j], lp.cost[j], false));
  for (std::size_t i = 0; i < lp.a.size(); ++i) {
    std::vector<LpColumn> c;
    std::vector<double> v;
    for (std::size_t j = 0; j < cols.size(); ++j)
      if (lp.a[i][j] != 0.0) { c.push_back(cols[j]); v.push_back(lp.a[i][j]); }
    rows.push_back(s.addRow(c, v, lp.rowLo[i], lp.rowUp[i]));
  }
}

/// Empty if (x, y) from s certify optimality of lp, else the first failed condition.
inline std::string checkCertificate(const DenseLp& lp, const LpSolver& s, const std::vector<LpColumn>& cols,
                                    const std::vector<LpRow>& rows, double tol = 1e-6) {
  const std::size_t n = cols.size(), m = rows.size();
  std::vector<double> x(n), y(m), d(lp.cost);
  double primal = 0.0, dualObj = 0.0;
  for (std::size_t j = 0; j < n; ++j) { x[j] = s.primal(cols[j]); primal += lp.cost[j] * x[j]; }
  for (std::size_t i = 0; i < m; ++i) y[i] = s.dual(rows[i]);
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t j = 0; j < n; ++j) d[j] -= lp.a[i][j] * y[i];
  auto scale = [tol](double v) { return tol * (1.0 + std::fabs(v)); };
  for (std::size_t j = 0; j < n; ++j) {
    if (x[j] < lp.colLo[j] - scale(lp.colLo[j]) || x[j] > lp.colUp[j] + scale(lp.colUp[j]))
      return "column " + std::to_string(j) + " violates its bounds";
    if (std::fabs(d[j] - s.reducedCost(cols[j])) > 1e-5) return "reported reduced cost differs";
    // d_j > 0 needs x_j at a finite lower bound, d_j < 0 at a finite upper bound.
    if (d[j] > tol) {
      if (!std::isfinite(lp.colLo[j])) return "positive reduced cost on a column without lower bound";
      if (std::fabs(x[j] - lp.colLo[j]) > scale(x[j])) return "complementary slackness fails (column)";
      dualObj += d[j] * lp.colLo[j];
    } else if (d[j] < -tol) {
      if (!std::isfinite(lp.colUp[j])) return "negative reduced cost on a column without upper bound";
      if (std::fabs(x[j] - lp.colUp[j]) > scale(x[j])) return "complementary slackness fails (column)";
      dualObj += d[j] * lp.colUp[j];
    }
  }
  for (std::size_t i = 0; i < m; ++i) {
    double act = 0.0;
    for (std::size_t j = 0; j < n; ++j) act += lp.a[i][j] * x[j];
    if (act < lp.rowLo[i] - scale(lp.rowLo[i]) || act > lp.rowUp[i] + scale(lp.rowUp[i]))
      return "row " + std::to_string(i) + " violated";
    if (y[i] > tol) {
      if (!std::isfinite(lp.rowLo[i])) return "positive dual on a row without lower bound";
      if (std::fabs(act - lp.rowLo[i]) > scale(act)) return "complementary slackness fails (row)";
      dualObj += y[i] * lp.rowLo[i];
    } else if (y[i] < -tol) {
      if (!std::isfinite(lp.rowUp[i])) return "negative dual on a row without upper bound";
      if (std::fabs(act - lp.rowUp[i]) > scale(act)) return "complementary slackness fails (row)";
      dualObj += y[i] * lp.rowUp[i];
    }
  }
  if (std::fabs(primal - dualObj) > 1e-5 * (1.0 + std::fabs(primal)))
    return "primal objective " + std::to_string(primal) + " != dual objective " + std::to_string(dualObj);
  if (std::fabs(primal - s.objective()) > 1e-6 * (1.0 + std::fabs(primal))) return "reported objective differs";
  return {};
}

}  // namespace redplan::flow::test
