// SPDX-License-Identifier: BSD-3-Clause
// MissionModel: the Gecode Space of a mission (docs/design/model.md). Thin: variable arrays plus one
// shared handle to the immutable ModelInstance. The constructor posts the whole static model at the
// root (times, compositions, assignments, routes, transport capacity, cost); search/ adds the
// branchers and engines. A solution leaves the Space only through extractPlan().
//
// Intended branching order (what search/ should post, docs/design/model.md "Branching"):
//   1. satisfied()  (allow-partial only; value 1 first)
//   2. composition() per requirement in layer order (smallest first = fewest agents)
//   3. assignment() per requirement row (value 1 first; agents of a type are lex-ordered, so the
//      lowest free agent is the canonical choice)
//   4. positions() of mobile agents, layer by layer (value: stay where it was, then nearest)
//   5. positions() of immobile agents (value: stay, then follow a carrier)
//   6. times() (min value) — every remaining time is then fixed at its earliest consistent value.
#pragma once

#include <gecode/int.hh>
#include <gecode/minimodel.hh>

#include <memory>

#include "cp/model/model_instance.hpp"
#include "cp/plan/plan.hpp"
#include "propagators/flow_feasibility.hpp"

namespace redplan::cp {

/// The Gecode model. Minimises cost() (an integer: the real cost times options.costResolution).
class MissionModel : public Gecode::IntMinimizeSpace {
 public:
  /// Post the model of `instance` (its options select ψ, the checks and the bounds).
  explicit MissionModel(std::shared_ptr<const ModelInstance> instance);
  /// Clone (Gecode copy constructor: updates variables, shares the instance).
  MissionModel(MissionModel& other);
  Gecode::Space* copy() override;
  /// The integer cost variable minimised by BAB.
  Gecode::IntVar cost() const override { return cost_; }

  /// The instance the model was built from.
  [[nodiscard]] const ModelInstance& instance() const { return *instance_; }

  /// tau per timepoint [s] (index = timepoint index).
  [[nodiscard]] const Gecode::IntVarArray& times() const { return times_; }
  /// tau(layer k+1) - tau(layer k), k = 0..layers-2 [s].
  [[nodiscard]] const Gecode::IntVarArray& gaps() const { return gaps_; }
  /// tau of the last layer = horizon H [s].
  [[nodiscard]] Gecode::IntVar horizon() const { return horizon_; }
  /// Chosen composition (type counts) per requirement: row-major requirements x types.
  [[nodiscard]] const Gecode::IntVarArray& composition() const { return composition_; }
  [[nodiscard]] Gecode::IntVar composition(int r, int t) const;
  /// Number of agents of type t assigned to requirement r.
  [[nodiscard]] Gecode::IntVar count(int r, int t) const;
  /// Agent a serves requirement r: row-major requirements x agents.
  [[nodiscard]] const Gecode::BoolVarArray& assignment() const { return assignment_; }
  [[nodiscard]] Gecode::BoolVar assigned(int r, int a) const;
  /// Location of each agent at each layer: row-major agents x layers.
  [[nodiscard]] const Gecode::IntVarArray& positions() const { return positions_; }
  [[nodiscard]] Gecode::IntVar position(int a, int layer) const;
  /// The positions of agent a, layer by layer.
  [[nodiscard]] Gecode::IntVarArgs route(int a) const;
  /// All positions layer by layer (index = layer * agents + agent).
  [[nodiscard]] Gecode::IntVarArgs positionsLayerMajor() const;
  /// tau of layer k.
  [[nodiscard]] Gecode::IntVar layerTime(int k) const;
  /// Requirement satisfied (fixed to 1 without allow-partial).
  [[nodiscard]] const Gecode::BoolVarArray& satisfied() const { return satisfied_; }
  /// Agent takes part in the plan (serves a non-start requirement or moves).
  [[nodiscard]] const Gecode::BoolVarArray& used() const { return used_; }
  /// SAF scaled by safetyResolution, and |alpha| * E/E_max scaled by costResolution: cost terms
  /// a host may constrain (the public API documents them, include/redplan/model.hpp).
  [[nodiscard]] Gecode::IntVar safety() const { return safety_; }
  [[nodiscard]] Gecode::IntVar energyTerm() const { return energyTerm_; }
  /// A simple complete default branching in the order above (tests and first plans; search/
  /// provides the tuned strategies).
  void branchDefault();
  /// Value of a position in positionsLayerMajor() order (a Gecode INT_VAL function): stay where
  /// the agent was at the previous layer, else the smallest location (cp/model/position_value.hpp).
  static int layerMajorStayValue(const Gecode::Space& home, Gecode::IntVar x, int i);

  /// The transport flow check's shared pieces (data, nogood store, counters); data is null when
  /// the check is off or there is nothing to carry (docs/design/model.md "Transport flow in the search").
  [[nodiscard]] const propagators::FlowFeasibility::Shared& transportFlow() const { return transportFlow_; }
  /// The check's variables in its data's order: mobile positions (mobile agents in index order,
  /// agent-major), immobile positions (same), assignment booleans of immobile agents
  /// (requirement-major).
  void transportFlowVars(Gecode::IntVarArgs& mobile, Gecode::IntVarArgs& immobile, Gecode::BoolVarArgs& bools) const;

  /// Real-valued cost of a (solved) space from the cost variable.
  [[nodiscard]] double realCost() const;

 private:
  // One post function per constraint family of docs/design/model.md, in the constructor's order.
  void postTime();
  void postCompositions();
  void postPresence();
  void postTransport();
  void postLegTiming();
  void postOccupancy();
  void postUsed();
  void postTransportFlow();  // cp/model/transport_flow_model.cpp
  void postModelConstraints();
  void postSymmetryBreaking();
  Gecode::IntVarArgs postReliabilityAndSafety();  // returns the duration variables
  void postAgentSequencing(const Gecode::IntVarArgs& durations);  // cp/model/agent_sequencing.cpp
  void postEnergy(Gecode::IntVar powerFloor);
  void postCost();

  std::shared_ptr<const ModelInstance> instance_;
  Gecode::IntVarArray times_;
  Gecode::IntVarArray gaps_;  // tau(layer k+1) - tau(layer k)
  Gecode::IntVar horizon_;
  Gecode::IntVarArray composition_;
  Gecode::IntVarArray counts_;
  Gecode::BoolVarArray assignment_;
  Gecode::IntVarArray positions_;
  Gecode::BoolVarArray satisfied_;
  Gecode::BoolVarArray used_;
  Gecode::IntVarArray reliability_;  // floor(R(A_r) * safetyResolution) per requirement
  Gecode::IntVar safety_;            // SAF scaled by safetyResolution
  Gecode::IntVar energyTerm_;        // |alpha| * E/E_max scaled by costResolution
  Gecode::IntVar cost_;
  propagators::FlowFeasibility::Shared transportFlow_;  // shared by every clone
};

/// The plan of a solved space (all decision variables assigned): times, assignments with
/// reliabilities, routes, legs with carriers/carried, cost components. Status is Feasible; the
/// caller (search/) sets status, bound and statistics.
[[nodiscard]] Plan extractPlan(const MissionModel& model);

}  // namespace redplan::cp
