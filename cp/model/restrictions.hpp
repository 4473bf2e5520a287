// SPDX-License-Identifier: BSD-3-Clause
// What the layered model of an instance leaves out of the plans semantics §3 allows
// (docs/model.md, "Exactness"). A run may print `optimal` or `infeasible` only when this list is
// empty; otherwise it says `optimal-under-restriction` / `infeasible-under-restriction` and names
// every entry. Each entry is dropped only where a lemma of docs/model.md proves it loses no
// optimal plan (and no feasible one) for this instance.
#pragma once

#include <vector>

#include "cp/model/model_instance.hpp"
#include "cp/plan/plan.hpp"

namespace redplan::cp {

/// How the timepoint order is searched.
struct OrderCoverage {
  bool allExtensions = false;  ///< every linear extension of the network is searched (solve's order branch)
  /// The class orders searched when not all are (the others proved to have no plan,
  /// occupancyAdmits); empty: every extension.
  std::vector<std::vector<int>> orders;
};

/// False when no valid plan can have its timepoints in the layer order `layerOrder` (timepoint
/// indices): at some layer, requirements active at different locations need more agents of a
/// type than exist (every composition of each uses that many; without allow-partial every
/// requirement holds). Such orders need no search (docs/design/model.md, "Every order, searched").
[[nodiscard]] bool occupancyAdmits(const ModelInstance& in, const std::vector<int>& layerOrder);

/// The class orders of a network with several linear extensions that a search must cover: those
/// occupancyAdmits, found among at most 100 000 extensions, one per class of equivalent orders
/// when in.options.mergeOrders (cp/model/order_symmetry.hpp: the others post the same model
/// renamed). `complete`: every extension was visited and at most `maxOrders` classes were
/// admitted (then `orders` holds one order of each, possibly none: no plan exists); otherwise one
/// order only is searched and `timepoint-order` is named. Used by `search::solve` and by the
/// MiniZinc export, so both cover the same orders.
struct OrderSelection {
  bool complete = false;
  std::vector<std::vector<int>> orders;
  std::size_t merged = 0;  ///< admitted orders not searched: images of one in `orders`
};
[[nodiscard]] OrderSelection selectOrders(const ModelInstance& in, int maxOrders);

/// The restrictions of the layered model of `in` (ids: docs/plan-format.md, "Restrictions").
[[nodiscard]] std::vector<SearchRestriction> searchRestrictions(const ModelInstance& in,
                                                                OrderCoverage coverage = {});

/// Lemma "stationary" (docs/model.md): no available agent is mobile (no plan has a leg), or no
/// available agent can serve a requirement away from its start, no min-access constraint asks for
/// arrivals, and alpha >= 0 (removing every leg of a plan keeps it valid and costs no more). Either
/// way one leg per gap loses nothing.
[[nodiscard]] bool stationaryLemmaHolds(const ModelInstance& in);

/// Lemma "lone mover" (docs/model.md): exactly one available agent is mobile, alpha >= 0, no
/// min-access constraint, no allow-partial, no immobile agent can serve away from its start, the
/// distances obey the triangle inequality, and the mover is pinned (must serve something) at every
/// layer between the first and the last layer at which a requirement starts. Then every valid plan
/// becomes a layered plan of no higher cost: legs arriving after the last requirement start are
/// dropped, no remaining leg spans a timepoint, and the legs between two timepoints are replaced by
/// one direct leg.
[[nodiscard]] bool loneMoverLemmaHolds(const ModelInstance& in);

/// Lemma "no cargo" (docs/design/model.md): legs may span layers (in.transitLegs), some agent is
/// mobile, alpha >= 0, no min-access constraint, no allow-partial, no immobile agent can serve a
/// non-start requirement away from its start, and the distances obey the triangle inequality.
/// Then every valid plan becomes one where each mobile agent travels alone and directly from
/// each requirement it serves to the next, one leg per gap, of no higher cost.
[[nodiscard]] bool noCargoLemmaHolds(const ModelInstance& in);

/// Whether legs across layers (model.transit-legs = -1) are needed by a lemma: "no cargo", or
/// "lone carrier" without its pinning condition. Stationary missions need no legs at all.
[[nodiscard]] bool transitLemmaApplies(const ModelInstance& in);

/// Lemma "lone carrier" (docs/model.md): the lone-mover conditions except that immobile agents
/// may need carrying, and without the pinning when legs may span layers (in.transitLegs). Every leg
/// then has the mover on it, so legs are sequential (and, pinned, no leg spans a timepoint); a plan cheaper than `cost` has every gap shorter than a horizon derived from
/// the cost (alpha > 0 and the power of the agents every plan uses), so it makes at most
/// floor(horizon / shortest leg) legs per gap, and that many waypoint layers per gap
/// (cp/model/waypoints.hpp) represent it. Returns that number, or -1 if the lemma does not apply.
[[nodiscard]] int loneCarrierWaypoints(const ModelInstance& in, double cost);

/// The `horizon-cap` entry for `in` (named where horizonLemmaHolds fails).
[[nodiscard]] SearchRestriction horizonRestriction(const ModelInstance& in);

/// Lemma "horizon" (docs/model.md): the cost cannot fall when a gap grows (alpha >= 0,
/// epsilon <= 0, every failure model with a non-decreasing hazard), and the longest gap-minimal
/// layered plan fits the horizon bound. Then the bound cuts no optimal layered plan.
[[nodiscard]] bool horizonLemmaHolds(const ModelInstance& in);

}  // namespace redplan::cp
