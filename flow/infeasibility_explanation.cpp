// SPDX-License-Identifier: BSD-3-Clause
// Infeasibility explanations from the elastic LP's duals and deletion filters (see header).
#include "flow/infeasibility_explanation.hpp"

#include <algorithm>
#include <cmath>

#include "flow/mcf_formulation.hpp"

namespace redplan::flow::detail {
namespace {

constexpr double kExcessTolerance = 1e-6;  // elastic optimum above this: LP-infeasible
constexpr double kDualTolerance = 1e-9;

Explanation fromRows(const Formulation& f, const std::vector<char>& kept, bool minimal) {
  Explanation x;
  for (std::size_t i = 0; i < f.capacityRows.size(); ++i)
    if (kept[i]) x.capacities.push_back(f.capacityRows[i].ref);
  std::sort(x.capacities.begin(), x.capacities.end());
  x.minimal = minimal;
  return x;
}

// Deletion filter: try to drop each kept row; keep it dropped when `stillInfeasible` says so.
// Returns false when the budget ran out (the kept set is then sound but maybe not minimal).
template <class Check>
bool deletionFilter(LpSolver& lp, const Formulation& f, std::vector<char>& kept,
                    const std::vector<std::size_t>& order, int budget, int& solves,
                    Check stillInfeasible) {
  for (std::size_t i : order) {
    if (!kept[i]) continue;
    if (budget-- <= 0) return false;
    lp.setRowBounds(f.capacityRows[i].row, -kInfinity, kInfinity);
    ++solves;
    if (stillInfeasible()) {
      kept[i] = 0;
    } else {
      lp.setRowBounds(f.capacityRows[i].row, -kInfinity, f.capacityRows[i].capacity);
    }
  }
  return true;
}

}  // namespace

Explanation explainInfeasibility(const Network& n, const std::vector<CommodityScope>& scopes,
                                 const FlowOptions& options, int& solves) {
  // 1. Elastic LP: minimise the total excess over the capacities.
  auto lp = makeGlpkLpSolver();
  const Formulation f = writeFormulation(n, scopes, {false, true, true}, *lp);
  std::vector<char> kept(f.capacityRows.size(), 1);
  ++solves;
  const FlowStatus st = lp->solve(SolveMode::Relaxation, options.limits);
  if (st == FlowStatus::Optimal && lp->objective() > kExcessTolerance) {
    std::vector<char> candidate(kept.size(), 0);
    for (std::size_t i = 0; i < f.capacityRows.size(); ++i)
      candidate[i] = std::fabs(lp->dual(f.capacityRows[i].row)) > kDualTolerance;
    // Drop the rows without dual weight at once and confirm (guards against numerical noise).
    for (std::size_t i = 0; i < kept.size(); ++i)
      if (!candidate[i]) lp->setRowBounds(f.capacityRows[i].row, -kInfinity, kInfinity);
    ++solves;
    auto lpInfeasible = [&] {
      return lp->solve(SolveMode::Relaxation, options.limits) == FlowStatus::Optimal &&
             lp->objective() > kExcessTolerance;
    };
    if (lpInfeasible()) {
      kept = candidate;
    } else {
      for (std::size_t i = 0; i < kept.size(); ++i)
        lp->setRowBounds(f.capacityRows[i].row, -kInfinity, f.capacityRows[i].capacity);
    }
    // LP re-solves are cheap and warm started: no budget beyond the number of rows.
    std::vector<std::size_t> order(kept.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    const bool done =
        deletionFilter(*lp, f, kept, order, static_cast<int>(kept.size()), solves, lpInfeasible);
    return fromRows(f, kept, done);
  }
  if (st != FlowStatus::Optimal) return fromRows(f, kept, false);  // backend trouble: all rows

  // 2. Integrality gap: the LP routes fractionally. Filter with MIP feasibility checks on the
  // non-elastic integral variant (slacks fixed to zero).
  auto mip = makeGlpkLpSolver();
  const Formulation g = writeFormulation(n, scopes, {true, true, false}, *mip);
  std::vector<char> keptMip(g.capacityRows.size(), 1);
  // Rows tight in the fractional routing are likelier culprits: try dropping the others first.
  // (Both formulations list the same capacity rows in the same order.)
  std::vector<std::size_t> order;
  for (int pass = 0; pass < 2; ++pass)
    for (std::size_t i = 0; i < f.capacityRows.size(); ++i) {
      const bool tight = lp->rowActivity(f.capacityRows[i].row) >= f.capacityRows[i].capacity - 1e-7;
      if (tight == (pass == 1)) order.push_back(i);
    }
  const bool done = deletionFilter(*mip, g, keptMip, order, options.maxExplanationSolves, solves, [&] {
    return mip->solve(SolveMode::Integral, options.limits) == FlowStatus::Infeasible;
  });
  return fromRows(g, keptMip, done);
}

}  // namespace redplan::flow::detail
