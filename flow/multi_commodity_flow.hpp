// SPDX-License-Identifier: BSD-3-Clause
// Integral multi-commodity min-cost flow over a flow::Network (docs/design/flow.md).
//
// solve() routes every item of every commodity from its origin through its waypoints to its
// destination, within total and per-class arc capacities, at minimum primary cost and, among
// those, minimum secondary cost (lexicographic). With the default options it
//   * routes every commodity alone by successive shortest paths (flow/min_cost_flow.hpp), a
//     relaxation that is exact when no joint capacity is violated (single commodity, roomy
//     carriers);
//   * otherwise adds the violated capacities as rows and solves the arc-based MIP through
//     flow::LpSolver (GLPK) over the commodities they involve, until nothing is violated (row
//     generation; exact). allowFastPath = false solves the full MIP at once.
// Arcs are pruned to those on some origin -> waypoints -> destination path of the commodity.
// On infeasibility it explains: a set of capacities (arc total, or arc x class) such that the
// network stays infeasible even when every OTHER capacity is removed — a sound nogood "raise one
// of these capacities" (flow/infeasibility_explanation.cpp).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "flow/flow_status.hpp"
#include "flow/lp_solver.hpp"
#include "flow/network.hpp"

namespace redplan::flow {

/// How solve() may proceed.
struct FlowOptions {
  bool integral = true;      ///< false: LP relaxation only (a bound; flows may be fractional)
  bool allowFastPath = true; ///< independent shortest paths + row generation (else full MIP)
  bool explain = true;       ///< compute an Explanation when Infeasible
  int maxExplanationSolves = 64;  ///< cap on MIP re-solves while minimising an explanation
  LpLimits limits;           ///< per backend solve
};

/// One capacity of the network: an arc's total capacity (cls invalid) or its limit for a class.
struct CapacityRef {
  ArcId arc;    ///< which arc
  ClassId cls;  ///< invalid: the total capacity; valid: the class capacity
  auto operator<=>(const CapacityRef&) const = default;
};

/// Why a network is infeasible.
struct Explanation {
  /// Capacities that together are insufficient: with all other capacities removed the network
  /// is still infeasible. Empty when structural is true.
  std::vector<CapacityRef> capacities;
  /// True when some commodity cannot reach its waypoints/destination at all, whatever the
  /// capacities (then `commodity` names it).
  bool structural = false;
  CommodityId commodity;  ///< the unroutable commodity when structural
  bool minimal = false;   ///< true when no capacity can be dropped (irreducible)
};

/// How the answer was obtained: shortest paths only, a MIP (full or row-generated), or the LP.
enum class FlowMethod { FastPath, Mip, LpRelaxation };

/// The answer of solve(). Flow values are per (commodity, arc); integral unless integral=false.
struct FlowResult {
  FlowStatus status = FlowStatus::NumericalFailure;  ///< outcome
  FlowMethod method = FlowMethod::Mip;               ///< which solver produced it
  double cost = 0.0;           ///< primary objective (Optimal only)
  double secondaryCost = 0.0;  ///< secondary objective at the primary optimum (Optimal only)
  std::vector<double> flows;   ///< commodityCount x arcCount, row-major by commodity
  std::optional<Explanation> explanation;  ///< when Infeasible and options.explain
  int lpRows = 0;     ///< rows of the (pruned) formulation, 0 on the fast path
  int lpColumns = 0;  ///< columns of the formulation, 0 on the fast path
  int backendSolves = 0;  ///< LpSolver::solve calls (incl. explanation)

  /// Flow of commodity k on arc a.
  [[nodiscard]] double flow(const Network& n, CommodityId k, ArcId a) const {
    return flows[k.index() * static_cast<std::size_t>(n.arcCount()) + a.index()];
  }
};

/// Solve the flow problem on n.
[[nodiscard]] FlowResult solve(const Network& n, const FlowOptions& options = {});

/// The LP relaxation's optimum (a lower bound on the integral primary cost); Infeasible proves
/// integral infeasibility too.
[[nodiscard]] FlowResult solveRelaxation(const Network& n, const FlowOptions& options = {});

/// Split an integral flow of commodity k into item paths (arc sequences origin -> destination),
/// one per item; used to name the carrier of each leg.
[[nodiscard]] std::vector<std::vector<ArcId>> decomposePaths(const Network& n,
                                                             const FlowResult& r, CommodityId k);

/// Check r against n independently of how it was found: conservation, waypoints, integrality
/// (if asked), capacities. Returns the first violation as text, or empty if none.
[[nodiscard]] std::string checkFlow(const Network& n, const FlowResult& r, bool integral = true);

}  // namespace redplan::flow
