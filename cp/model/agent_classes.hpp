// SPDX-License-Identifier: BSD-3-Clause
// Classes of interchangeable agents. Nothing in a mission names an agent: requirements, model
// constraints, failure models, power and transport properties all refer to types. So two available
// agents differ only by their type, their start location and whether they start docked in a
// <start-coalition/> group (which makes them one coalition until they move, LegTimingData::startGroup).
// Agents equal in all three are interchangeable: permuting them maps plans to plans of the same
// cost. The symmetry breaking of the model orders each class; a class that starts undocked is what
// a counts formulation (one count per location and layer instead of one position per agent) could
// represent (docs/design/model.md, "Interchangeable agents").
#pragma once

#include <vector>

namespace redplan::cp {

struct ModelInstance;

/// One class of interchangeable agents.
struct AgentClass {
  int type = 0;             ///< ModelInstance::types index
  int start = 0;            ///< start location index
  int startGroup = -1;      ///< docked start group (ModelAgent::startGroup), -1: each starts on its own
  std::vector<int> agents;  ///< member agent indices, ascending
  /// Members start undocked: a count per location and layer describes them without tracking which
  /// of them left a docked group (the docked ones are one coalition only while none has moved).
  [[nodiscard]] bool undocked() const { return startGroup < 0; }
};

/// The classes of `instance`'s agents, ordered by their first member; every agent is in exactly one.
[[nodiscard]] std::vector<AgentClass> agentClasses(const ModelInstance& instance);

}  // namespace redplan::cp
