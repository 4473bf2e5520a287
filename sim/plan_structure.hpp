// SPDX-License-Identifier: BSD-3-Clause
// What the failure simulation needs to know about a mission and a plan, computed once:
// every component instance of every agent with its failure model (ComponentTable), and per
// requirement the interval, the assigned agents and, per required component class, r, n, the
// class's failure model and which instances can stand in for it (CompiledPlan). Both semantics
// (semantics.hpp) and the re-planning loop (replan.hpp) read only these structures.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "common/strong_id.hpp"
#include "cp/mission/mission.hpp"
#include "cp/plan/plan.hpp"
#include "orgmodel/organization_model.hpp"

namespace redplan::sim {

/// One physical component instance (a Camera of SherpaTT#0).
struct Component {
  orgmodel::Iri cls;                 ///< its told class (the agent type's `has` resource)
  orgmodel::FailureModel model;      ///< the failure model of that class (nearest ancestor, else the default)
  std::string label;                 ///< "Camera of SherpaTT#0"
  std::string causeLabel;            ///< "Camera (SherpaTT)": how causes are grouped
};

/// Every component of every agent of a mission; components of agent a occupy
/// [offset[a], offset[a+1]) of `components`.
struct ComponentTable {
  std::vector<Component> components;  ///< all instances, agents in mission order, classes in IRI order
  std::vector<std::size_t> offset;    ///< per AgentId index, plus one end marker
  /// Build from the mission's organisation model; classes without a failure model get `defaultModel`.
  static ComponentTable build(const cp::Mission& mission, const orgmodel::FailureModel& defaultModel);
};

/// One required component class of a requirement.
struct ClassNeed {
  orgmodel::Iri cls;                  ///< required class
  std::uint32_t required = 0;         ///< r
  std::uint32_t available = 0;        ///< n: instances of cls or a subclass in A_s, plus agents that are a cls
  orgmodel::FailureModel model;       ///< the failure model the formula uses for cls
  std::vector<std::size_t> instances; ///< ComponentTable indices that count for cls
  std::uint32_t bodies = 0;           ///< agents that are themselves a cls (they do not fail)
};

/// One satisfied, non-start requirement of a plan, as the simulation reads it.
struct SimRequirement {
  RequirementId id;               ///< requirement in the mission the plan belongs to
  std::vector<int> fileIds;       ///< its file ids (stable across the remainder missions of re-planning)
  std::string label;              ///< "requirement 3 at b1 [t2,t3]"
  double ts = 0.0, te = 0.0;      ///< interval [s] on the simulation's clock (plan time + origin)
  std::vector<AgentId> agents;    ///< assigned agents, as ids of the ORIGINAL mission (component owners)
  std::vector<ClassNeed> needs;   ///< per required class, IRI order
  double predicted = 0.0;         ///< R(A_s, F_s) by the verifier's scoring code
};

/// The requirements of a plan.
struct CompiledPlan {
  std::vector<SimRequirement> requirements;  ///< mission order
  double horizon = 0.0;                      ///< tau(last) - tau(first) of the plan [s]
};

/// Maps a plan's agent name to the original mission's agent (invalid: unknown).
using AgentResolver = std::function<AgentId(const std::string&)>;

/// Compile `plan` of `mission`. `resolve` names the original agent that owns the components of a
/// plan agent (identity for the original plan); `origin` is added to every plan time.
/// `table` must have been built from the original mission.
[[nodiscard]] CompiledPlan compilePlan(const cp::Mission& mission, const cp::Plan& plan, const ComponentTable& table,
                                       const cp::Mission& original, const AgentResolver& resolve, double origin);
/// compilePlan for the original plan itself.
[[nodiscard]] CompiledPlan compilePlan(const cp::Mission& mission, const cp::Plan& plan, const ComponentTable& table);

}  // namespace redplan::sim
