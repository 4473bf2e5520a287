// SPDX-License-Identifier: BSD-3-Clause
// redplan public API: the mission model as Gecode constraints (docs/embedding.md).
//
// MissionSpace is redplan's own space of a mission: an IntMinimizeSpace whose constructor posts
// the whole model and whose cost() BAB minimises. A host adds constraints of its own by deriving
// from it (constructor: post on *this after the base; copy constructor: call the base's, then
// update its own variables), reads the handles below (times, assignments, compositions, positions,
// cost terms) to state them, and runs any Gecode engine on it.
#pragma once

#include <gecode/int.hh>

#include <cstdint>

#include "cp/model/mission_model.hpp"
#include "redplan/instance.hpp"

namespace redplan {

/// The mission as a Gecode space (handles: times(), assigned(r, a), composition(r, t),
/// position(a, layer), satisfied(), used(), safety(), energyTerm(), cost()).
using MissionSpace = cp::MissionModel;

/// Post redplan's branchings on `space` in the order of options.search (Branching::Staged by
/// default: compositions, assignments, routes layer by layer, times, cost), with the value
/// order randomised from `seed` where options.search asks for it. Call once, before searching.
void postBranching(MissionSpace& space, const search::SearchOptions& options, std::uint64_t seed);

/// Index of an agent by name ("SherpaTT#0"), of a location by name, or -1.
[[nodiscard]] int agentIndex(const ModelInstance& instance, const std::string& name);
[[nodiscard]] int locationIndex(const ModelInstance& instance, const std::string& name);

}  // namespace redplan
