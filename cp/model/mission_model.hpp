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
  /// Post the model of `instance` (its options select formulation and ψ).
  explicit MissionModel(std::shared_ptr<const ModelInstance> instance);
  /// Clone (Gecode copy constructor: updates variables, shares the instance).
  MissionModel(MissionModel& other);
  Gecode::Space* copy() override;
  /// The integer cost variable minimised by BAB.
  Gecode::IntVar cost() const override { return cost_; }

  /// The instance the model was built from.
  [[nodiscard]] const ModelInstance& instance() const { return *instance_; }
  [[nodiscard]] const std::shared_ptr<const ModelInstance>& instancePtr() const { return instance_; }

  /// tau per timepoint [s] (index = timepoint index).
  [[nodiscard]] const Gecode::IntVarArray& times() const { return times_; }
  /// tau(layer k+1) - tau(layer k), k = 0..layers-2 [s].
  [[nodiscard]] const Gecode::IntVarArray& gaps() const { return gaps_; }
  /// tau of the last layer = horizon H [s].
  [[nodiscard]] Gecode::IntVar horizon() const { return horizon_; }
  /// Chosen composition (type counts) per requirement: row-major requirements x types.
  [[nodiscard]] const Gecode::IntVarArray& composition() const { return composition_; }
  [[nodiscard]] Gecode::IntVar composition(int r, int t) const;
  /// Number of assigned agents per requirement and type: row-major requirements x types.
  [[nodiscard]] const Gecode::IntVarArray& counts() const { return counts_; }
  [[nodiscard]] Gecode::IntVar count(int r, int t) const;
  /// Agent a serves requirement r: row-major requirements x agents.
  [[nodiscard]] const Gecode::BoolVarArray& assignment() const { return assignment_; }
  [[nodiscard]] Gecode::BoolVar assigned(int r, int a) const;
  /// Location of each agent at each layer: row-major agents x layers (Layered formulation).
  [[nodiscard]] const Gecode::IntVarArray& positions() const { return positions_; }
  [[nodiscard]] Gecode::IntVar position(int a, int layer) const;
  /// Requirement satisfied (fixed to 1 without allow-partial).
  [[nodiscard]] const Gecode::BoolVarArray& satisfied() const { return satisfied_; }
  /// Agent takes part in the plan (serves a non-start requirement or moves).
  [[nodiscard]] const Gecode::BoolVarArray& used() const { return used_; }
  /// floor(R(A_s) * safetyResolution) per requirement.
  [[nodiscard]] const Gecode::IntVarArray& reliability() const { return reliability_; }
  /// Number of satisfied requirements.
  [[nodiscard]] Gecode::IntVar satCount() const { return satCount_; }
  /// SAF scaled by safetyResolution.
  [[nodiscard]] Gecode::IntVar safety() const { return safety_; }
  /// Sum of nominal power of the used agents [W, rounded].
  [[nodiscard]] Gecode::IntVar power() const { return power_; }
  /// alpha * E/E_max scaled by costResolution.
  [[nodiscard]] Gecode::IntVar energyTerm() const { return energyTerm_; }

  /// Variables grouped for branchers: all mobile positions, then all immobile ones.
  [[nodiscard]] Gecode::IntVarArgs mobilePositions() const;
  [[nodiscard]] Gecode::IntVarArgs immobilePositions() const;

  /// A simple complete default branching in the order above (tests and first plans; search/
  /// provides the tuned strategies).
  void branchDefault();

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
  void postTime();
  void postCompositions();
  void postRoutesLayered();
  void postRoutesVisits();
  void postModelConstraints();
  void postSymmetryBreaking();
  void postCost();
  void postTransportFlow();  // cp/model/transport_flow_model.cpp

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
  Gecode::IntVarArray reliability_;
  Gecode::IntVar satCount_;
  Gecode::IntVar safety_;
  Gecode::IntVar power_;
  Gecode::IntVar energyTerm_;
  Gecode::IntVar cost_;
  propagators::FlowFeasibility::Shared transportFlow_;  // shared by every clone
};

/// The plan of a solved space (all decision variables assigned): times, assignments with
/// reliabilities, routes, legs with carriers/carried, cost components. Status is Feasible; the
/// caller (search/) sets status, bound and statistics.
[[nodiscard]] Plan extractPlan(const MissionModel& model);

}  // namespace redplan::cp
