// SPDX-License-Identifier: BSD-3-Clause
// Writes the arc-based multi-commodity formulation into an LpSolver (see the header).
#include "flow/mcf_formulation.hpp"

#include <vector>

namespace redplan::flow::detail {

Formulation writeFormulation(const Network& n, const std::vector<CommodityScope>& scopes,
                             const FormulationOptions& options, LpSolver& lp) {
  Formulation f;
  f.arcCount = n.arcCount();
  const std::size_t m = static_cast<std::size_t>(n.arcCount());
  f.column.assign(static_cast<std::size_t>(n.commodityCount()) * m, LpColumn());

  std::vector<LpColumn> cols;
  std::vector<double> coefs;
  std::vector<int> touched(static_cast<std::size_t>(n.nodeCount()), -1);
  for (int k = 0; k < n.commodityCount(); ++k) {
    const CommodityScope& s = scopes[static_cast<std::size_t>(k)];
    if (s.trivial || !s.routable) continue;
    if (options.commodityMask && !(*options.commodityMask)[static_cast<std::size_t>(k)]) continue;
    const Commodity& c = n.commodity(CommodityId(k));
    std::vector<NodeId> nodes;
    for (int e = 0; e < n.arcCount(); ++e) {
      if (!s.usable[static_cast<std::size_t>(e)]) continue;
      const ArcId a(e);
      const double bound =
          static_cast<double>(itemBound(n, a, CommodityId(k), options.capacitiesInRowsOnly));
      const double cost = options.elastic ? 0.0 : n.arc(a).cost;
      f.column[static_cast<std::size_t>(k) * m + static_cast<std::size_t>(e)] =
          lp.addColumn(0.0, bound, cost, options.integral);
      for (NodeId v : {n.arc(a).from, n.arc(a).to})
        if (touched[v.index()] != k) { touched[v.index()] = k; nodes.push_back(v); }
    }
    // Conservation per touched node: out - in = units at the origin, -units at the destination.
    for (NodeId v : nodes) {
      cols.clear();
      coefs.clear();
      for (ArcId a : n.outArcs(v))
        if (LpColumn col = f.at(k, a.value); col.valid()) { cols.push_back(col); coefs.push_back(1.0); }
      for (ArcId a : n.inArcs(v))
        if (LpColumn col = f.at(k, a.value); col.valid()) { cols.push_back(col); coefs.push_back(-1.0); }
      double b = 0.0;
      if (v == c.origin) b = static_cast<double>(c.units);
      if (v == c.destination) b = -static_cast<double>(c.units);
      lp.addRow(cols, coefs, b, b);
    }
  }

  const std::vector<CapacityConstraint> all =
      options.constraints ? std::vector<CapacityConstraint>{}
                          : bindingCapacityConstraints(n, scopes, options.capacitiesInRowsOnly);
  for (const CapacityConstraint& cc : options.constraints ? *options.constraints : all) {
    cols.clear();
    coefs.clear();
    for (std::size_t i = 0; i < cc.commodities.size(); ++i) {
      const LpColumn col = f.at(cc.commodities[i].value, cc.ref.arc.value);
      if (!col.valid()) continue;
      cols.push_back(col);
      coefs.push_back(static_cast<double>(cc.coefs[i]));
    }
    CapacityRowInfo info{cc.ref, static_cast<double>(cc.capacity), LpRow(), LpColumn()};
    if (options.elastic) {
      info.slack = lp.addColumn(0.0, kInfinity, 1.0, false);
      cols.push_back(info.slack);
      coefs.push_back(-1.0);
    }
    info.row = lp.addRow(cols, coefs, -kInfinity, info.capacity);
    f.capacityRows.push_back(info);
  }
  return f;
}

}  // namespace redplan::flow::detail
