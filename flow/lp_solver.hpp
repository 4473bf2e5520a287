// SPDX-License-Identifier: BSD-3-Clause
// A small abstract LP/MIP interface (columns, rows, bounds, costs, integrality, solve, primal and
// dual values), in the spirit of LEMON's LpBase: the flow code talks only to this class, so the
// backend (GLPK, flow/glpk_lp_solver.cpp) is replaceable and the only file that sees <glpk.h>.
//
// Model:  minimise  sum_j cost_j x_j
//         s.t.      rowLower_i <= sum_j a_ij x_j <= rowUpper_i     (rows)
//                   colLower_j <= x_j <= colUpper_j                 (columns; integral if asked)
// Infinite bounds are +-kInfinity. Misuse (bad index, NaN) throws std::invalid_argument before the
// backend sees it; every outcome of solve() is a FlowStatus.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <span>

#include "common/strong_id.hpp"
#include "flow/flow_status.hpp"

namespace redplan::flow {

struct LpColumnTag {};
struct LpRowTag {};
using LpColumn = StrongId<LpColumnTag>;  ///< a column (variable) of an LpSolver
using LpRow = StrongId<LpRowTag>;        ///< a row (linear constraint) of an LpSolver

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();  ///< no bound

/// Whether solve() honours integrality marks or solves the LP relaxation.
enum class SolveMode {
  Relaxation,  ///< ignore integrality: LP; duals and reduced costs are available
  Integral,    ///< branch and bound on the integral columns; primal values only
};

/// Limits for one solve call. A limit hit without a proof is NumericalFailure.
struct LpLimits {
  double timeLimitSeconds = 0.0;  ///< <= 0: none
  int iterationLimit = 0;         ///< simplex iterations per LP, <= 0: none
};

/// An LP/MIP model held by a backend. Not copyable; one thread at a time.
class LpSolver {
 public:
  virtual ~LpSolver() = default;

  /// Add a variable lower <= x <= upper with objective coefficient cost.
  virtual LpColumn addColumn(double lower, double upper, double cost, bool integral) = 0;
  /// Add the row lower <= sum coefs[i] * x[cols[i]] <= upper (repeated columns are summed).
  virtual LpRow addRow(std::span<const LpColumn> cols, std::span<const double> coefs,
                       double lower, double upper) = 0;
  virtual void setColumnBounds(LpColumn c, double lower, double upper) = 0;  ///< new bounds
  virtual void setRowBounds(LpRow r, double lower, double upper) = 0;        ///< new bounds
  virtual void setCost(LpColumn c, double cost) = 0;                         ///< new cost
  virtual void setIntegral(LpColumn c, bool integral) = 0;                   ///< integrality mark

  [[nodiscard]] virtual int columnCount() const = 0;  ///< columns added so far
  [[nodiscard]] virtual int rowCount() const = 0;     ///< rows added so far

  /// Solve; a later call after changing bounds or costs starts from the previous basis
  /// (warm start) where the backend allows it.
  virtual FlowStatus solve(SolveMode mode, const LpLimits& limits = {}) = 0;

  /// Values of the last solve that returned Optimal (unspecified otherwise).
  [[nodiscard]] virtual double objective() const = 0;             ///< sum cost_j x_j
  [[nodiscard]] virtual double primal(LpColumn c) const = 0;      ///< x_j
  [[nodiscard]] virtual double rowActivity(LpRow r) const = 0;    ///< sum_j a_ij x_j
  /// Dual value y_i of a row after a Relaxation solve (min problem: y_i >= 0 when the row is at
  /// its lower bound, <= 0 at its upper bound, 0 when slack). Reduced cost d_j = c_j - sum_i a_ij y_i.
  [[nodiscard]] virtual double dual(LpRow r) const = 0;
  [[nodiscard]] virtual double reducedCost(LpColumn c) const = 0;  ///< d_j after a Relaxation solve
  [[nodiscard]] virtual int lastIterationCount() const = 0;        ///< simplex iterations, last solve
};

/// A fresh GLPK-backed model (terminal output off, fatal errors contained). See glpk_lp_solver.hpp.
[[nodiscard]] std::unique_ptr<LpSolver> makeGlpkLpSolver();

}  // namespace redplan::flow
