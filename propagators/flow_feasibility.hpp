// SPDX-License-Identifier: BSD-3-Clause
// FlowFeasibility: can the immobile agents be carried along the mobile agents' legs? (issue 6)
//
// The layered model gives every agent a position per layer. Immobile agents (payloads, base
// camps) move only when carried: a step l -> l' between layers k and k+1 needs mobile agents
// taking the same leg whose transport capacity covers the carried demand (per class as well).
// This is a multi-commodity flow on the time-expanded network
//   nodes     (l, k) for every location and layer, plus a sink;
//   arcs      waiting (l,k) -> (l,k+1), unlimited; moving (l,k) -> (l',k+1) for EVERY l != l',
//             capacity = sum of the transport capacities of the mobile agents on that leg (0 if
//             none), per class the sum of their class limits; (l, last) -> sink;
//   items     one per immobile agent: origin (start, 0), waypoints (l_r, k) for k in [first_r,
//             last_r] of each requirement r it serves, and every position already fixed.
// Every completion of the model induces such a flow (its immobile routes), so an infeasible flow
// proves that no completion exists: failing is sound. The rule is weaker than the model only
// where it ignores things (timing, docking, an agent in several limit classes counts in one), never
// stronger. With the mobile positions not yet fixed, a leg's capacity is taken over every mobile
// agent that may still take it (the LP check, a relaxation again).
//
// Moving arcs exist for every pair, also without carriers (capacity 0), so that an explanation
// (flow::Explanation: a set of capacities that stays infeasible when all others are unlimited)
// names all it relies on. It becomes a nogood (propagators/nogood_store.hpp): for each explained
// leg (l,k,l') and each mobile agent b able to add capacity there that is NOT possibly on it, the
// literal that keeps it off ("pos[b][k] != l" or "pos[b][k+1] != l'"), plus the waypoints' causes
// (assignment booleans = 1, fixed immobile positions). While these hold, every explained capacity
// is at most its value now (agents possibly on the leg were already counted) and every commodity
// has at least these waypoints, so the network of any such node is at least as constrained: the
// nogood is valid everywhere in the search, not only below this node.
#pragma once

#include <gecode/int.hh>

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include "flow/multi_commodity_flow.hpp"
#include "propagators/flow_check_mode.hpp"
#include "propagators/nogood_store.hpp"

namespace redplan::propagators {

/// The plain tables the check needs (no mission types). Mobile agents m in [0, M), immobile
/// agents i in [0, I); positions are location indices; layers 0..layers-1.
struct FlowCheckData {
  int locations = 0;  ///< positions range over 0..locations-1
  int layers = 0;     ///< number of layers
  int classes = 0;    ///< number of limit classes
  std::vector<int> mobileCapacity;                    ///< transport units per mobile agent
  std::vector<std::vector<int>> mobileClassCapacity;  ///< [class][mobile]: items of the class it carries
  std::vector<int> immobileStart;  ///< start location per immobile agent
  std::vector<int> immobileSize;   ///< transport demand (>= 1) per immobile agent
  std::vector<int> immobileClass;  ///< limit class per immobile agent, -1 none
  /// Per assignment boolean j: the immobile agent, the requirement's location and layer range.
  std::vector<int> boolAgent, boolLocation, boolFirst, boolLast;
  flow::FlowOptions flow;  ///< how the flow is solved (flow.* options)
  [[nodiscard]] int mobileCount() const { return static_cast<int>(mobileCapacity.size()); }    ///< M
  [[nodiscard]] int immobileCount() const { return static_cast<int>(immobileStart.size()); }  ///< I
};

/// Outcome of one flow check.
struct TransportFlow {
  flow::FlowStatus status = flow::FlowStatus::NumericalFailure;  ///< Optimal: carried routes exist
  std::vector<int> routes;  ///< I x layers, row-major: a carried route per immobile agent (exact, Optimal)
  /// When Infeasible: explained legs (layer k, from, to) and class (-1: total capacity).
  struct Leg {
    int layer, from, to, cls;
  };
  std::vector<Leg> explained;
  bool structural = false;  ///< Infeasible whatever the capacities; `commodity` is the agent
  int commodity = -1;       ///< immobile agent index when structural (the first of its group)
  std::vector<int> structuralAgents;  ///< when structural: the agents of the unroutable commodity
                                      ///< (identical agents share one commodity)
};

/// Leg capacities: total[(k*L + l)*L + l'] and cls[d][same index].
struct LegCapacities {
  std::vector<std::int64_t> total;
  std::vector<std::vector<std::int64_t>> cls;
};

/// Capacities of fixed mobile routes (mobile: M x layers, row-major).
[[nodiscard]] LegCapacities legCapacities(const FlowCheckData& data, const std::vector<int>& mobile);

/// Solve the flow: `waypoints` is I x layers (-1: free) — the required positions; exact (integral
/// flow, routes) or relaxation (LP; no routes).
[[nodiscard]] TransportFlow solveTransportFlow(const FlowCheckData& data, const LegCapacities& caps,
                                               const std::vector<int>& waypoints, bool relaxation);

/// Waypoints (I x layers, -1 free) from fixed immobile positions (-1 free) and assignment
/// booleans (1 = assigned; other values ignored). `conflict` is set when two of them (or a
/// position at layer 0 and the start) disagree: no route can pass both.
[[nodiscard]] std::vector<int> flowWaypoints(const FlowCheckData& data, const std::vector<int>& immobile,
                                             const std::vector<int>& assigned, bool& conflict);

/// The checker for complete assignments, independent of flow/: immobile routes start at their
/// start, pass every assigned requirement's location over its layers, and every leg's carried
/// demand (and per-class count) fits the capacity of the mobile agents taking it.
[[nodiscard]] bool immobileRoutesCarried(const FlowCheckData& data, const std::vector<int>& mobile,
                                         const std::vector<int>& immobile, const std::vector<int>& assigned);

/// Counters of one search (shared by its clones; atomics).
struct FlowCheckStats {
  std::atomic<std::int64_t> checks{0};    ///< exact flow solves
  std::atomic<std::int64_t> lpChecks{0};  ///< relaxation solves
  std::atomic<std::int64_t> failures{0};  ///< nodes failed by a flow check
  std::atomic<std::int64_t> nanoseconds{0};  ///< wall time spent in flow solves (checks and suggestions)
  std::atomic<std::int64_t> suggestions{0};  ///< flow solves of the route brancher (cache misses)
};

/// The last exact answer (its inputs and routes), so that the brancher reuses what the
/// propagator just computed on the same node instead of solving again. A pure function of its
/// key, so whichever clone filled it, a hit returns what a fresh solve would.
class FlowAnswerCache {
 public:
  /// Routes for `key` if it is the cached one.
  [[nodiscard]] std::shared_ptr<const std::vector<int>> find(const std::vector<int>& key) const {
    std::lock_guard<std::mutex> lock(mutex_);
    return key == key_ ? routes_ : nullptr;
  }
  /// Remember routes for key.
  void store(std::vector<int> key, std::shared_ptr<const std::vector<int>> routes) {
    std::lock_guard<std::mutex> lock(mutex_);
    key_ = std::move(key);
    routes_ = std::move(routes);
  }

 private:
  mutable std::mutex mutex_;
  std::vector<int> key_;
  std::shared_ptr<const std::vector<int>> routes_;
};

/// The cache key of an exact check: mobile positions, then waypoints.
[[nodiscard]] std::vector<int> flowAnswerKey(const std::vector<int>& mobile, const std::vector<int>& waypoints);

/// The propagator. Views: mobile positions (M x layers), immobile positions (I x layers), the
/// assignment booleans (data.bool*).
class FlowFeasibility : public Gecode::Propagator {
 public:
  /// Shared pieces: the data, where nogoods go (may be null), counters (may be null).
  struct Shared {
    std::shared_ptr<const FlowCheckData> data;
    std::shared_ptr<NogoodStore> nogoods;
    std::shared_ptr<FlowCheckStats> stats;
    FlowCheckMode mode = FlowCheckMode::Leaves;
    std::shared_ptr<FlowAnswerCache> cache;  ///< last exact answer for the brancher (may be null)
  };
  static Gecode::ExecStatus post(Gecode::Home home, Gecode::ViewArray<Gecode::Int::IntView>& mobile,
                                 Gecode::ViewArray<Gecode::Int::IntView>& immobile,
                                 Gecode::ViewArray<Gecode::Int::BoolView>& bools, Shared shared);
  FlowFeasibility(Gecode::Space& home, FlowFeasibility& other);
  Gecode::Propagator* copy(Gecode::Space& home) override;
  Gecode::PropCost cost(const Gecode::Space& home, const Gecode::ModEventDelta& med) const override;
  void reschedule(Gecode::Space& home) override;
  Gecode::ExecStatus propagate(Gecode::Space& home, const Gecode::ModEventDelta& med) override;
  std::size_t dispose(Gecode::Space& home) override;

 private:
  FlowFeasibility(Gecode::Home home, Gecode::ViewArray<Gecode::Int::IntView>& mobile,
                  Gecode::ViewArray<Gecode::Int::IntView>& immobile,
                  Gecode::ViewArray<Gecode::Int::BoolView>& bools, Shared shared);
  /// Turn an infeasible answer into a nogood over the current domains.
  void learn(const TransportFlow& f) const;
  Gecode::ViewArray<Gecode::Int::IntView> mobile_, immobile_;
  Gecode::ViewArray<Gecode::Int::BoolView> bools_;
  Shared shared_;
  std::shared_ptr<const std::vector<int>> witness_;  // routes of the last exact solve (this subtree)
};

/// Post the flow check (mode Off posts nothing). With a store, a NogoodCheck over the same
/// variables (ints = mobile then immobile positions, bools) is posted as well.
void flowFeasibility(Gecode::Home home, const Gecode::IntVarArgs& mobile, const Gecode::IntVarArgs& immobile,
                     const Gecode::BoolVarArgs& bools, FlowFeasibility::Shared shared);

}  // namespace redplan::propagators
