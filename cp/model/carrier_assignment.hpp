// SPDX-License-Identifier: BSD-3-Clause
// Carrier assignment: who carries whom on the fixed layered routes of a solved model.
//
// The model only guarantees the aggregate transport rule of semantics §3.4 per group leg (all
// agents going l -> l' in one layer gap: carried demand <= the carriers' summed capacity). To
// write per-carrier legs into the plan, every carried (immobile) agent is routed over the
// per-carrier port network of docs/design/flow.md "Transfers" and solved with flow::solve:
//   * each carrier c of each group leg g gets its own ride arc (capacity = c's transport
//     capacity); a per-class limit of c that can bind gets a gate arc in front of it;
//   * an item's consecutive moves are joined by connection arcs Rout(g_j, c) -> Rin(g_j+1, c'),
//     secondary cost 1 when c != c' (a transfer), 0 when it stays on its carrier;
//   * the routes are fixed, so primary cost is 0 (pure feasibility); an item only reaches its
//     own connection arcs (each item is its own flow class and every other item's class has
//     capacity 0 on them), which keeps it on its own route without waypoints;
//   * an item may ride carrier c only if c's type has a non-zero limit for every class the
//     item's type is in (ModelInstance limit classes, which include the docking classes).
// solve() returns, among feasible assignments, one with the fewest transfers. The answer is
// re-checked exactly (capacity and every class limit per carrier). Packing is independent per
// group leg, so when the whole problem is infeasible the group legs that cannot be packed on
// their own (sizes that do not pack, ...) are left out and the rest is solved again
// (PartlyAssigned); the caller keeps those group legs whole.
#pragma once

#include <optional>
#include <vector>

#include "cp/model/model_instance.hpp"
#include "flow/multi_commodity_flow.hpp"
#include "flow/network.hpp"

namespace redplan::cp {

/// Outcome of assignCarriers().
enum class CarrierAssignmentStatus {
  Assigned,             ///< every carried agent has one carrier per move (carrierOf)
  NothingCarried,       ///< no immobile agent moves: nothing to assign
  NoPerCarrierRouting,  ///< the aggregate rule may hold, but no per-carrier assignment exists
  SolverFailure,        ///< the flow solver gave no answer (numerical failure)
  /// Every group leg whose riders can be packed onto its carriers has them (carrierOf), with the
  /// fewest transfers; the others (listed in `unassigned`) have no per-carrier packing.
  PartlyAssigned,
};

/// One ride: carrier `carrier` (agent index) on the group leg of layer gap `layer` from -> to.
struct CarrierRide {
  int layer = 0;    ///< gap between layers layer and layer + 1
  int from = 0;     ///< location index
  int to = 0;       ///< location index
  int carrier = 0;  ///< agent index of the mobile carrier
};

/// The per-carrier port network of a set of layered routes (exposed for benchmarks and tests).
struct CarrierNetwork {
  flow::Network network;          ///< commodities = carried agents that move at least once
  std::vector<int> itemAgent;     ///< commodity index -> agent index
  std::vector<CarrierRide> rides; ///< ride arcs' meaning
  std::vector<int> rideOfArc;     ///< arc index -> index into rides, or -1 (connections, gates)
  /// Some move of a carried agent has no carrier it may ride (no compatible carrier on that group
  /// leg): no per-carrier assignment exists, whatever the capacities.
  bool structurallyInfeasible = false;
};

/// Result of assignCarriers().
struct CarrierAssignment {
  CarrierAssignmentStatus status = CarrierAssignmentStatus::NothingCarried;  ///< outcome
  /// carrierOf[a][k]: agent index of the carrier of immobile agent a in layer gap k (a moves
  /// positions[a][k] -> positions[a][k+1]); -1 where a does not move or is mobile.
  std::vector<std::vector<int>> carrierOf;
  /// Group legs without a per-carrier packing (PartlyAssigned; carrier = -1): their riders'
  /// moves there have carrierOf -1, and the plan keeps them as one group leg.
  std::vector<CarrierRide> unassigned;
  int transfers = 0;        ///< number of carrier changes between consecutive named rides
  int nodes = 0;            ///< size of the flow network
  int arcs = 0;             ///< "
  int commodities = 0;      ///< "
  int lpRows = 0;           ///< rows of the MIP flow::solve built (0 on the fast path)
  int lpColumns = 0;        ///< columns of that MIP
  flow::FlowMethod method = flow::FlowMethod::FastPath;  ///< how the flow was solved
};

/// Whether an agent of type `carriedType` may ride a carrier of type `carrierType`: the carrier's
/// limit is non-zero for every limit class (incl. docking classes) the carried type belongs to.
[[nodiscard]] bool canRide(const ModelInstance& in, int carriedType, int carrierType);

/// Build the per-carrier port network of the routes positions[agent][layer] (one row per agent
/// of `in`, all of the same length = number of layers; location indices).
[[nodiscard]] CarrierNetwork buildCarrierNetwork(const ModelInstance& in, const std::vector<std::vector<int>>& positions);

/// Assign a carrier to every move of every carried agent with the fewest transfers, within each
/// carrier's capacity and per-class limits (see the file comment).
[[nodiscard]] CarrierAssignment assignCarriers(const ModelInstance& in, const std::vector<std::vector<int>>& positions,
                                               const flow::FlowOptions& options = {});

/// Transfers of an assignment table (carrierOf as above): per agent, the number of consecutive
/// moves made on different carriers.
[[nodiscard]] int countTransfers(const std::vector<std::vector<int>>& carrierOf);

/// Whether carrierOf respects, for every ride, the carrier's capacity (sum of max(1, demand))
/// and every per-class limit, and only uses carriers that make the same move and may be ridden;
/// every move of a carried agent must have a carrier unless allowUncarried.
[[nodiscard]] bool assignmentRespectsLimits(const ModelInstance& in, const std::vector<std::vector<int>>& positions,
                                            const std::vector<std::vector<int>>& carrierOf, bool allowUncarried = false);

}  // namespace redplan::cp
