// SPDX-License-Identifier: BSD-3-Clause
// Constructive first plan (search.constructive): a greedy that builds compositions, assignments
// and routes requirement by requirement in time order, outside Gecode, and posts them into a clone
// of the root in one go, so that the first descent has almost nothing left to decide.
//
// Why: on large missions (generated (8,64,12,64): 72 agents x 34 layers, about 7 000 decisions)
// the staged branching's first descent costs one clone and one propagation of the whole model per
// decision (~130 nodes/s), so it did not finish within 60 s. The greedy decides everything with
// plain loops and the model propagates once; the plan it leads to is still checked by every
// propagator and, as every plan, by the independent verifier.
//
// The greedy (docs/design/search.md, "Constructive first plan"): every immobile agent is dealt to
// a mobile agent of the same start with room for it (round-robin, transport-limit classes
// respected), and the two travel as one unit; a payload never assigned by a first pass stays at
// its start in the second. Requirements are taken by the layer of their start; for each, the
// admissible composition whose agents arrive soonest is chosen, its mobile agents are the free ones
// nearest to the site, its immobile agents come from the units already there or going there,
// then from the nearest other units, then from agents parked there. A unit that has to change
// site makes one leg in the gap just before the requirement starts. Interchangeable agents (same
// type and start) then get their plans in the order the model's symmetry breaking asks for.
// The search stays complete: the plan only gives LNS its first incumbent.
#pragma once

#include <gecode/int.hh>

#include <memory>
#include <optional>
#include <vector>

#include "cp/model/mission_model.hpp"
#include "cp/model/mission_vars.hpp"

namespace redplan::search {

/// The greedy's values of the decision variables; -1 leaves a variable to the search.
struct ConstructivePlan {
  std::vector<int> composition;  ///< requirements x types (start requirements: -1)
  std::vector<int> assignment;   ///< requirements x agents, 0/1 (start requirements: -1)
  std::vector<int> positions;    ///< agents x layers (as MissionVars::positions)
};

/// Build the greedy plan over the domains of `vars` (the root space's handles: compositions,
/// assignments and positions its propagation excluded are not chosen). `parkUnused`: immobile
/// agents listed there (by index) stay at their start. Returns nullopt when the greedy finds no
/// agents for some requirement (the search then starts from the root as before).
[[nodiscard]] std::optional<ConstructivePlan> constructPlan(const cp::MissionVars& vars,
                                                            const std::vector<bool>& parkUnused = {});

/// The greedy plan in two passes: the second parks every immobile agent the first never assigned
/// (fewer agents moving: less energy and reconfiguration time). Falls back to the first pass's
/// plan when the second finds none.
[[nodiscard]] std::optional<ConstructivePlan> constructFirstPlan(const cp::MissionVars& vars);

/// Post `plan` on `home` (a clone of the root whose handles are `vars`) and propagate. Returns
/// false when the space failed.
bool postConstructivePlan(Gecode::Space& home, const cp::MissionVars& vars, const ConstructivePlan& plan);

/// A clone of `root` (stable, branchers posted) with the greedy plan posted, for the engine's
/// first descent; when the routes do not propagate, the clone keeps only compositions and
/// assignments; null when the greedy finds no plan or even those fail.
[[nodiscard]] std::unique_ptr<cp::MissionModel> constructiveStart(const cp::MissionModel& root);

}  // namespace redplan::search
