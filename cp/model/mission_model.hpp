// SPDX-License-Identifier: BSD-3-Clause
// MissionModel: redplan's own Gecode Space of a mission (docs/design/model.md). Thin: one
// MissionVars (the model posted by MissionVars::post, the same code a host program runs into a
// space of its own, cp/model/mission_vars.hpp) and nothing else. search/ adds the branchers and
// engines. A solution leaves the Space only through extractPlan().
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

#include <memory>

#include "cp/model/mission_vars.hpp"

namespace redplan::cp {

/// The Gecode model. Minimises cost() (an integer: the real cost times options.costResolution).
class MissionModel : public Gecode::IntMinimizeSpace {
 public:
  /// Post the model of `instance` (its options select psi, the checks and the bounds).
  explicit MissionModel(std::shared_ptr<const ModelInstance> instance);
  /// Clone (Gecode copy constructor: updates the handles, shares the instance).
  MissionModel(MissionModel& other);
  Gecode::Space* copy() override;
  /// The integer cost variable minimised by BAB.
  Gecode::IntVar cost() const override { return vars.cost(); }

  /// The instance the model was built from.
  [[nodiscard]] const ModelInstance& instance() const { return vars.instance(); }
  /// Real-valued cost of a (solved) space from the cost variable.
  [[nodiscard]] double realCost() const { return vars.realCost(); }
  /// MissionVars::branchDefault on this space.
  void branchDefault();
  /// Where a MissionModel keeps its handles (for redplan's branchings).
  [[nodiscard]] static VarsLocator locator();

  /// The handles of this space's variables (times, compositions, assignments, positions, cost terms).
  MissionVars vars;
};

/// extractPlan(model.vars).
[[nodiscard]] inline Plan extractPlan(const MissionModel& model) { return extractPlan(model.vars); }

}  // namespace redplan::cp
