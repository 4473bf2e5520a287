// SPDX-License-Identifier: BSD-3-Clause
// flow::solve: pruning, the choice between the combinatorial fast path and the MIP, the
// lexicographic secondary objective, and the independent flow checker (docs/design/flow.md).
#include "flow/multi_commodity_flow.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "flow/commodity_scope.hpp"
#include "flow/infeasibility_explanation.hpp"
#include "flow/mcf_formulation.hpp"
#include "flow/min_cost_flow.hpp"

namespace redplan::flow {
namespace {

using detail::CommodityScope;

std::size_t slot(const Network& n, int k, int e) {
  return static_cast<std::size_t>(k) * static_cast<std::size_t>(n.arcCount()) + static_cast<std::size_t>(e);
}

void fillCosts(const Network& n, FlowResult& r) {
  r.cost = r.secondaryCost = 0.0;
  for (int k = 0; k < n.commodityCount(); ++k)
    for (int e = 0; e < n.arcCount(); ++e) {
      const double x = r.flows[slot(n, k, e)];
      r.cost += x * n.arc(ArcId(e)).cost;
      r.secondaryCost += x * n.arc(ArcId(e)).secondaryCost;
    }
}

// Each commodity alone, segment by segment, with its own item bounds as arc capacities. Exact
// when no joint capacity can bind (bindingCapacityConstraints is empty).
FlowResult fastPath(const Network& n, const std::vector<CommodityScope>& scopes,
                    const FlowOptions& options) {
  FlowResult r;
  r.method = FlowMethod::FastPath;
  r.flows.assign(static_cast<std::size_t>(n.commodityCount()) * static_cast<std::size_t>(n.arcCount()), 0.0);
  for (int k = 0; k < n.commodityCount(); ++k) {
    const CommodityScope& s = scopes[static_cast<std::size_t>(k)];
    const Commodity& c = n.commodity(CommodityId(k));
    for (const detail::Segment& seg : s.segments) {
      MinCostFlow mcf(n.nodeCount());
      for (ArcId a : seg.arcs) {
        const Arc& arc = n.arc(a);
        mcf.addArc(arc.from.value, arc.to.value, detail::itemBound(n, a, CommodityId(k), false),
                   {arc.cost, arc.secondaryCost});
      }
      mcf.setSupply(seg.from.value, c.units);
      mcf.setSupply(seg.to.value, -c.units);
      if (mcf.run() != FlowStatus::Optimal) {
        // The cut's forward arcs each admit fewer than `units` items (else the cut could carry
        // them all), so their binding capacities alone keep this segment infeasible.
        r.status = FlowStatus::Infeasible;
        if (options.explain) {
          Explanation x;
          for (std::size_t i = 0; i < seg.arcs.size(); ++i)
            if (mcf.cutSide(n.arc(seg.arcs[i]).from.value) && !mcf.cutSide(n.arc(seg.arcs[i]).to.value))
              x.capacities.push_back(detail::bindingCapacity(n, seg.arcs[i], CommodityId(k)));
          std::sort(x.capacities.begin(), x.capacities.end());
          x.capacities.erase(std::unique(x.capacities.begin(), x.capacities.end()), x.capacities.end());
          r.explanation = std::move(x);
        }
        return r;
      }
      for (std::size_t i = 0; i < seg.arcs.size(); ++i)
        r.flows[slot(n, k, seg.arcs[i].value)] += static_cast<double>(mcf.flow(static_cast<int>(i)));
    }
  }
  r.status = FlowStatus::Optimal;
  fillCosts(n, r);
  return r;
}

bool hasSecondaryCosts(const Network& n) {
  for (const Arc& a : n.arcs())
    if (a.secondaryCost != 0.0) return true;
  return false;
}

// Solves the formulation written by `fo` (lexicographically when secondary costs exist) and
// writes the flows of the commodities it contains into r.flows. Returns the status.
FlowStatus solveFormulation(const Network& n, const std::vector<CommodityScope>& scopes,
                            const detail::FormulationOptions& fo, const FlowOptions& options,
                            FlowResult& r) {
  const SolveMode mode = options.integral ? SolveMode::Integral : SolveMode::Relaxation;
  auto lp = makeGlpkLpSolver();
  const detail::Formulation f = detail::writeFormulation(n, scopes, fo, *lp);
  r.lpRows = lp->rowCount();
  r.lpColumns = lp->columnCount();
  ++r.backendSolves;
  const FlowStatus status = lp->solve(mode, options.limits);
  if (status != FlowStatus::Optimal) return status;
  auto readFlows = [&] {
    for (std::size_t i = 0; i < f.column.size(); ++i)
      if (f.column[i].valid()) {
        const double x = lp->primal(f.column[i]);
        r.flows[i] = options.integral ? std::round(x) : x;
      }
  };
  readFlows();
  if (hasSecondaryCosts(n)) {
    // Lexicographic: keep the primary optimum as a row, minimise the secondary cost.
    const double best = lp->objective();
    std::vector<LpColumn> cols;
    std::vector<double> coefs;
    for (std::size_t i = 0; i < f.column.size(); ++i)
      if (f.column[i].valid()) {
        const Arc& arc = n.arc(ArcId(static_cast<std::int32_t>(i % static_cast<std::size_t>(n.arcCount()))));
        cols.push_back(f.column[i]);
        coefs.push_back(arc.cost);
        lp->setCost(f.column[i], arc.secondaryCost);
      }
    lp->addRow(cols, coefs, -kInfinity, best + 1e-7 * (1.0 + std::fabs(best)));
    ++r.backendSolves;
    // If the second stage fails numerically, the first stage's routing stays: still optimal
    // for the primary objective, only the tie-break is lost.
    if (lp->solve(mode, options.limits) == FlowStatus::Optimal) readFlows();
  }
  return FlowStatus::Optimal;
}

// Load of a capacity constraint under the flows in r.
double loadOf(const Network& n, const detail::CapacityConstraint& cc, const FlowResult& r) {
  double load = 0.0;
  for (std::size_t i = 0; i < cc.commodities.size(); ++i)
    load += static_cast<double>(cc.coefs[i]) * r.flow(n, cc.commodities[i], cc.ref.arc);
  return load;
}

// The LP relaxation over the full formulation.
FlowResult viaLp(const Network& n, const std::vector<CommodityScope>& scopes,
                 const FlowOptions& options) {
  FlowResult r;
  r.method = FlowMethod::LpRelaxation;
  r.flows.assign(static_cast<std::size_t>(n.commodityCount()) * static_cast<std::size_t>(n.arcCount()), 0.0);
  r.status = solveFormulation(n, scopes, {false, false, false}, options, r);
  if (r.status == FlowStatus::Infeasible && options.explain)
    r.explanation = detail::explainInfeasibility(n, scopes, options, r.backendSolves);
  if (r.status == FlowStatus::Optimal) fillCosts(n, r);
  return r;
}

// Integral solve by row generation. Start from every commodity's own optimum (the fast path
// without the joint capacities, a relaxation). While some joint capacity is violated, add it
// to the active set and re-solve the MIP over the commodities the active constraints involve;
// all others keep their own optimum, which stays optimal because no active constraint names
// them. Each round solves a relaxation exactly, so the first routing that meets every
// capacity is optimal (lexicographically too), and an infeasible round proves infeasibility.
FlowResult viaRowGeneration(const Network& n, const std::vector<CommodityScope>& scopes,
                            const FlowOptions& options) {
  FlowResult r = fastPath(n, scopes, options);
  if (r.status != FlowStatus::Optimal) return r;  // one commodity alone cannot pass: explained
  const FlowResult independent = r;
  const std::vector<detail::CapacityConstraint> all = detail::bindingCapacityConstraints(n, scopes, false);
  std::vector<char> active(all.size(), 0);
  std::vector<detail::CapacityConstraint> rows;
  std::vector<char> mask(static_cast<std::size_t>(n.commodityCount()), 0);
  for (;;) {
    bool added = false;
    for (std::size_t i = 0; i < all.size(); ++i) {
      if (active[i] || loadOf(n, all[i], r) <= static_cast<double>(all[i].capacity) + 1e-6) continue;
      active[i] = 1;
      added = true;
      rows.push_back(all[i]);
      for (CommodityId k : all[i].commodities) mask[k.index()] = 1;
    }
    if (!added) break;
    r.method = FlowMethod::Mip;
    detail::FormulationOptions fo{true, false, false};
    fo.commodityMask = &mask;
    fo.constraints = &rows;
    r.flows = independent.flows;
    r.status = solveFormulation(n, scopes, fo, options, r);
    if (r.status == FlowStatus::Infeasible && options.explain)
      r.explanation = detail::explainInfeasibility(n, scopes, options, r.backendSolves);
    if (r.status != FlowStatus::Optimal) return r;
  }
  fillCosts(n, r);
  return r;
}

}  // namespace

FlowResult solve(const Network& n, const FlowOptions& options) {
  const std::vector<CommodityScope> scopes = detail::computeScopes(n);
  for (int k = 0; k < n.commodityCount(); ++k) {
    if (scopes[static_cast<std::size_t>(k)].routable) continue;
    FlowResult r;
    r.status = FlowStatus::Infeasible;
    r.method = FlowMethod::FastPath;
    Explanation x;
    x.structural = true;
    x.commodity = CommodityId(k);
    x.minimal = true;
    if (options.explain) r.explanation = std::move(x);
    return r;
  }
  if (!options.integral) return viaLp(n, scopes, options);
  if (options.allowFastPath) return viaRowGeneration(n, scopes, options);
  // The full MIP at once (no combinatorial steps): the reference the fast paths are tested on.
  FlowResult r;
  r.method = FlowMethod::Mip;
  r.flows.assign(static_cast<std::size_t>(n.commodityCount()) * static_cast<std::size_t>(n.arcCount()), 0.0);
  r.status = solveFormulation(n, scopes, {true, false, false}, options, r);
  if (r.status == FlowStatus::Infeasible && options.explain)
    r.explanation = detail::explainInfeasibility(n, scopes, options, r.backendSolves);
  if (r.status == FlowStatus::Optimal) fillCosts(n, r);
  return r;
}

FlowResult solveRelaxation(const Network& n, const FlowOptions& options) {
  FlowOptions o = options;
  o.integral = false;
  return solve(n, o);
}

std::vector<std::vector<ArcId>> decomposePaths(const Network& n, const FlowResult& r, CommodityId k) {
  std::vector<std::int64_t> left(static_cast<std::size_t>(n.arcCount()));
  for (int e = 0; e < n.arcCount(); ++e) left[static_cast<std::size_t>(e)] = std::llround(r.flow(n, k, ArcId(e)));
  const Commodity& c = n.commodity(k);
  std::vector<std::vector<ArcId>> paths;
  for (std::int64_t item = 0; item < c.units && c.origin != c.destination; ++item) {
    std::vector<ArcId> path;
    NodeId v = c.origin;
    while (v != c.destination) {
      ArcId next;
      for (ArcId a : n.outArcs(v))
        if (left[a.index()] > 0) { next = a; break; }
      if (!next.valid()) return paths;  // not a flow of this commodity: stop, checkFlow says why
      --left[next.index()];
      path.push_back(next);
      v = n.arc(next).to;
    }
    paths.push_back(std::move(path));
  }
  return paths;
}

std::string checkFlow(const Network& n, const FlowResult& r, bool integral) {
  constexpr double kTol = 1e-6;
  const std::size_t expected = static_cast<std::size_t>(n.commodityCount()) * static_cast<std::size_t>(n.arcCount());
  if (r.flows.size() != expected) return "flow vector has the wrong size";
  std::vector<double> load(static_cast<std::size_t>(n.arcCount()), 0.0);
  for (int k = 0; k < n.commodityCount(); ++k) {
    const Commodity& c = n.commodity(CommodityId(k));
    const std::string who = "commodity " + std::to_string(k);
    std::vector<double> net(static_cast<std::size_t>(n.nodeCount()), 0.0), in(net);
    for (int e = 0; e < n.arcCount(); ++e) {
      const double x = r.flows[slot(n, k, e)];
      if (x < -kTol) return who + ": negative flow on arc " + std::to_string(e);
      if (integral && std::fabs(x - std::round(x)) > kTol) return who + ": fractional flow on arc " + std::to_string(e);
      net[n.arc(ArcId(e)).from.index()] += x;
      net[n.arc(ArcId(e)).to.index()] -= x;
      in[n.arc(ArcId(e)).to.index()] += x;
      load[static_cast<std::size_t>(e)] += x * static_cast<double>(c.size);
    }
    for (int v = 0; v < n.nodeCount(); ++v) {
      double b = 0.0;
      if (c.origin != c.destination) {
        if (NodeId(v) == c.origin) b = static_cast<double>(c.units);
        if (NodeId(v) == c.destination) b = -static_cast<double>(c.units);
      }
      if (std::fabs(net[static_cast<std::size_t>(v)] - b) > kTol) return who + ": conservation fails at node " + std::to_string(v);
    }
    for (NodeId w : c.waypoints)
      if (w != c.origin && in[w.index()] < static_cast<double>(c.units) - kTol)
        return who + ": misses waypoint " + std::to_string(w.value);
  }
  for (int e = 0; e < n.arcCount(); ++e) {
    const Arc& arc = n.arc(ArcId(e));
    if (arc.capacity != kUnlimited && load[static_cast<std::size_t>(e)] > static_cast<double>(arc.capacity) + kTol)
      return "arc " + std::to_string(e) + ": total capacity exceeded";
    for (const ClassCapacity& cc : arc.classCapacities) {
      double items = 0.0;
      for (int k = 0; k < n.commodityCount(); ++k)
        if (n.commodity(CommodityId(k)).cls == cc.cls) items += r.flows[slot(n, k, e)];
      if (items > static_cast<double>(cc.capacity) + kTol)
        return "arc " + std::to_string(e) + ": class capacity exceeded";
    }
  }
  return {};
}

}  // namespace redplan::flow
