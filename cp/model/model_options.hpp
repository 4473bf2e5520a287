// SPDX-License-Identifier: BSD-3-Clause
// Options of the Gecode mission model (cp/model): the knobs that shape the search space but not
// what a valid plan is. What changes validity or scoring (weights, allow-partial, templ-compat,
// E_max, min-activity) lives in cp/plan/semantic_options.hpp and is carried here as one member,
// so solver and verifier read the same value.
#pragma once

#include "cp/plan/semantic_options.hpp"
#include "flow/multi_commodity_flow.hpp"
#include "propagators/flow_check_mode.hpp"

namespace redplan::cp {

/// When the model checks that the immobile agents can be carried as a multi-commodity flow
/// (propagators/flow_feasibility.hpp, docs/design/model.md "Transport flow in the search").
using FlowCheck = propagators::FlowCheckMode;

/// Model options. A plain aggregate: the options table of search/ points into it.
struct ModelOptions {
  SemanticOptions semantics;     ///< validity and scoring (weights, allow-partial, templ-compat, E_max, ...)
  int psiMobile = 0;             ///< ψ_m: per requirement, at most this many mobile agents beyond the chosen minimal composition
  int psiImmobile = 0;           ///< ψ_¬m: same for immobile agents
  bool symmetryBreaking = true;  ///< lex-order interchangeable agents (same type, start and start group)
  bool agentSequencing = true;   ///< travel between two requirements one agent serves bounds their times
  /// Agent sequencing is posted only while it has at most this many facts (agent x ordered pair of
  /// requirements at different locations; each is a reified propagator and a Boolean): it is a
  /// redundant bound, and on generated (8,64,12,64) missions its ~150 000 facts made posting,
  /// root propagation and every clone cost seconds (docs/design/search.md). 0 = no limit.
  long long agentSequencingLimit = 50000;
  /// Shared-travel facts and the fleet profile (cp/model/fleet_bounds.hpp): bounds from the fleet's size.
  bool fleetBound = true;
  int horizonMaxSeconds = 0;     ///< upper bound on every timepoint [s]; 0: derived (docs/design/model.md)
  int safetyResolution = 100000; ///< SAF is an integer in [0, safetyResolution]
  /// Restriction SAF >= this (0 = none); `redplan pareto` tightens it point by point, so
  /// "optimal" then means optimal among the plans that meet it.
  double minSafety = 0;
  /// Restriction SAT >= this (fraction of requirements satisfied; 0 = none), for pareto's
  /// efficacy axis with allow-partial.
  double minEfficacy = 0;
  int costResolution = 1000000;  ///< cost units per unit of the real-valued cost (docs/design/model.md)
  /// Search every timepoint order the network allows (one search per linear extension, sharing the
  /// incumbent) when there are at most this many; above, one order only (a named restriction).
  int maxOrders = 200;
  /// Search one order per class of equivalent orders (images of each other under a symmetry of
  /// twin requirements, cp/model/order_symmetry.hpp); false: every admitted order (for comparison).
  bool mergeOrders = true;
  /// Waypoint layers per gap between timepoints (several legs per gap, cp/model/waypoints.hpp);
  /// -1: none, except where the lone-carrier lemma bounds the legs a better plan needs, and then as
  /// many as it asks for, up to maxWaypoints (docs/design/model.md, "Several legs per gap").
  int waypoints = -1;
  int maxWaypoints = 8;
  /// Legs may span layers (propagators/agent_clocks.hpp): an agent not needed at a layer may be on
  /// its way there. 1 on, 0 off (every leg ends by the next layer), -1 where a lemma needs it to
  /// drop the leg restriction (docs/design/model.md, "Legs across layers").
  int transitLegs = -1;
  /// Refuse to post a model whose estimate (cp/model/model_size.hpp) exceeds this; 0 = no limit.
  long long maxModelSize = 2000000;
  FlowCheck flowCheck = FlowCheck::Leaves;  ///< transport flow check (docs/design/model.md)
  bool flowNogoods = false;      ///< learn nogoods from infeasible flows (shared by all clones; measured slower, docs/design/model.md)
  flow::FlowOptions flow;        ///< how the transport flow is solved (the flow.* options)
};

}  // namespace redplan::cp
