// SPDX-License-Identifier: BSD-3-Clause
// MissionVars: the mission model posted into any Gecode::Home, and the handles of its variables
// (docs/design/model.md, docs/embedding.md). This is the one code path of the model: redplan's own
// space (MissionModel, mission_model.hpp) is a thin Space holding one MissionVars, and a host
// program posts the same model into a space of its own and keeps the handles as a member.
//
//   class Host : public Gecode::IntMinimizeSpace {        // derives from no redplan class
//     cp::MissionVars vars;
//     Host(instance)  : vars(cp::MissionVars::post(*this, instance)) {}
//     Host(Host& o)   : IntMinimizeSpace(o) { vars.update(*this, o.vars); }
//     IntVar cost() const override { return vars.cost(); }
//   };
//
// Value functions of redplan's branchings read other variables of the space they branch in
// (where an agent was at the previous layer, who serves a requirement), so they need the handles
// of *that* space, a clone: a VarsLocator maps a space to its MissionVars (memberVars(&Host::vars)
// for a direct member).
#pragma once

#include <gecode/int.hh>
#include <gecode/minimodel.hh>

#include <functional>
#include <memory>

#include "cp/model/model_instance.hpp"
#include "cp/plan/plan.hpp"
#include "propagators/flow_feasibility.hpp"

namespace redplan::cp {

class MissionVars;

/// The MissionVars of a space (a clone of the one the model was posted into).
using VarsLocator = std::function<const MissionVars&(const Gecode::Space&)>;

/// Locator of a MissionVars held as the member `member` of the host space type S.
template <class S>
[[nodiscard]] VarsLocator memberVars(MissionVars S::*member) {
  return [member](const Gecode::Space& home) -> const MissionVars& { return static_cast<const S&>(home).*member; };
}

/// Handles of the mission model's variables in one space. A default-constructed MissionVars holds
/// no variables; post() fills one, update() copies one into a clone.
class MissionVars {
 public:
  MissionVars() = default;
  /// Post the model of `instance` into `home` (its options select psi, the checks and the bounds)
  /// and return the handles. The instance is shared, never copied, by the clones. May leave
  /// `home` failed (a mission with no admissible composition); throws std::invalid_argument for
  /// an instance without timepoints.
  [[nodiscard]] static MissionVars post(Gecode::Home home, std::shared_ptr<const ModelInstance> instance);
  /// Make these the handles of `home` (a clone being constructed) from `other`'s: call it in the
  /// host's copy constructor, as for any Gecode variable.
  void update(Gecode::Space& home, MissionVars& other);

  /// The instance the model was built from.
  [[nodiscard]] const ModelInstance& instance() const { return *instance_; }
  [[nodiscard]] const std::shared_ptr<const ModelInstance>& sharedInstance() const { return instance_; }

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
  /// Carry-free relaxation only (cp/model/relaxation.hpp): the carrier of each delivery, -1 none.
  [[nodiscard]] const Gecode::IntVarArray& deliveryWho() const { return deliveryWho_; }
  /// SAF scaled by safetyResolution, and |alpha| * E/E_max scaled by costResolution: cost terms
  /// a host may constrain.
  [[nodiscard]] Gecode::IntVar safety() const { return safety_; }
  [[nodiscard]] Gecode::IntVar energyTerm() const { return energyTerm_; }
  /// The integer cost (the real cost times options.costResolution) that BAB minimises.
  [[nodiscard]] Gecode::IntVar cost() const { return cost_; }
  /// Real-valued cost of a solved space from the cost variable.
  [[nodiscard]] double realCost() const;

  /// A simple complete default branching (satisfaction, compositions, assignments, routes layer
  /// by layer, times) posted on `home`, whose clones `locate` maps to their handles. Tests and
  /// first plans; search/ provides the tuned strategies.
  void branchDefault(Gecode::Home home, const VarsLocator& locate) const;
  /// Value of a position in positionsLayerMajor() order: stay where the agent was at the previous
  /// layer, else the smallest location (cp/model/position_value.hpp). `vars` are the handles of
  /// the space being branched.
  static int layerMajorStayValue(const MissionVars& vars, Gecode::IntVar x, int i);

  /// The transport flow check's shared pieces (data, nogood store, counters); data is null when
  /// the check is off or there is nothing to carry (docs/design/model.md "Transport flow in the search").
  [[nodiscard]] const propagators::FlowFeasibility::Shared& transportFlow() const { return transportFlow_; }
  /// The check's variables in its data's order: mobile positions (mobile agents in index order,
  /// agent-major), immobile positions (same), assignment booleans of immobile agents
  /// (requirement-major).
  void transportFlowVars(Gecode::IntVarArgs& mobile, Gecode::IntVarArgs& immobile, Gecode::BoolVarArgs& bools) const;

 private:
  // One post function per constraint family of docs/design/model.md, in post()'s order.
  void postTime(Gecode::Home home);
  void postCompositions(Gecode::Home home);
  void postPresence(Gecode::Home home);
  void postTransport(Gecode::Home home);
  void postLegTiming(Gecode::Home home);
  void postOccupancy(Gecode::Home home);
  void postUsed(Gecode::Home home);
  void postRelaxation(Gecode::Home home);
  void postRelaxedDelivery(Gecode::Home home, const std::vector<int>& carriers);
  void postTransportFlow(Gecode::Home home);  // cp/model/transport_flow_model.cpp
  void postModelConstraints(Gecode::Home home);
  void postSymmetryBreaking(Gecode::Home home);
  Gecode::IntVarArgs postReliabilityAndSafety(Gecode::Home home);  // returns the duration variables
  void postAgentSequencing(Gecode::Home home, const Gecode::IntVarArgs& durations);  // agent_sequencing.cpp
  void postEnergy(Gecode::Home home, Gecode::IntVar powerFloor);
  void postCost(Gecode::Home home);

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
  Gecode::IntVarArray deliveryWho_;  ///< carry-free relaxation only: who delivers (postRelaxedDelivery)
  Gecode::IntVarArray reliability_;  // floor(R(A_r) * safetyResolution) per requirement
  Gecode::IntVar safety_;            // SAF scaled by safetyResolution
  Gecode::IntVar energyTerm_;        // |alpha| * E/E_max scaled by costResolution
  Gecode::IntVar cost_;
  propagators::FlowFeasibility::Shared transportFlow_;  // shared by every clone
};

/// The plan of a solved space (all decision variables assigned), read from its handles: times,
/// assignments with reliabilities, routes, legs with carriers/carried, cost components. Status
/// is Feasible; the caller (search/, a host) sets status, bound and statistics.
[[nodiscard]] Plan extractPlan(const MissionVars& vars);

}  // namespace redplan::cp
