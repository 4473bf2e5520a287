// SPDX-License-Identifier: BSD-3-Clause
// Internal to flow/: the arc-based formulation of the multi-commodity flow written into an
// LpSolver (docs/design/flow.md, "Formulation"):
//   variables  x[k,e] in [0, bound(k,e)] for arcs e usable by k  (integral when asked)
//   rows       out_k(v) - in_k(v) = b_k(v)                          per commodity, touched node
//              sum_k size_k x[k,e] <= cap_e                         per binding total capacity
//              sum_{k in c} x[k,e] <= cap_{e,c}                      per binding class capacity
//   objective  sum cost_e x[k,e]
// The explanation variant keeps capacities only in rows (bound = units) and may add an elastic
// slack s >= 0 per capacity row (row reads sum - s <= cap) with the objective sum s.
#pragma once

#include <vector>

#include "flow/commodity_scope.hpp"
#include "flow/lp_solver.hpp"
#include "flow/network.hpp"

namespace redplan::flow::detail {

/// How to write the formulation.
struct FormulationOptions {
  bool integral = true;          ///< integral x
  bool capacitiesInRowsOnly = false;  ///< explanation variant: bound(k,e) = units
  bool elastic = false;          ///< add slacks and minimise their sum (objective costs dropped)
  /// Row generation: only these commodities (nullptr: all) ...
  const std::vector<char>* commodityMask = nullptr;
  /// ... and only these capacity constraints (nullptr: every binding one).
  const std::vector<CapacityConstraint>* constraints = nullptr;
};

/// A capacity row with its constraint and (elastic) slack.
struct CapacityRowInfo {
  CapacityRef ref;     ///< which capacity
  double capacity;     ///< right-hand side
  LpRow row;           ///< the row
  LpColumn slack;      ///< the slack (invalid unless elastic)
};

/// The written model: column of (k, e) and the capacity rows.
struct Formulation {
  std::vector<LpColumn> column;          ///< commodityCount x arcCount; invalid: not usable
  std::vector<CapacityRowInfo> capacityRows;  ///< in network order
  int arcCount = 0;                      ///< for indexing `column`
  [[nodiscard]] LpColumn at(int k, int e) const {
    return column[static_cast<std::size_t>(k) * static_cast<std::size_t>(arcCount) + static_cast<std::size_t>(e)];
  }
};

/// Write the formulation of n into lp (which must be empty).
Formulation writeFormulation(const Network& n, const std::vector<CommodityScope>& scopes,
                             const FormulationOptions& options, LpSolver& lp);

}  // namespace redplan::flow::detail
