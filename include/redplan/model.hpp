// SPDX-License-Identifier: BSD-3-Clause
// redplan public API: the mission model as Gecode constraints in any space (docs/embedding.md).
//
// post(home, instance) posts the whole mission model into a host's Gecode::Home and returns the
// handles of its variables (MissionVars: times, assignments, compositions, positions, cost
// terms). The host keeps them as a member, calls vars.update(*this, other.vars) in its copy
// constructor, states constraints of its own on them, posts redplan's branchings with
// postBranching(...) and runs any Gecode engine. The host derives from no redplan class:
//
//   class Host : public Gecode::IntMinimizeSpace {
//    public:
//     redplan::MissionVars vars;
//     explicit Host(std::shared_ptr<const redplan::ModelInstance> in) : vars(redplan::post(*this, in)) {}
//     Host(Host& other) : Gecode::IntMinimizeSpace(other) { vars.update(*this, other.vars); }
//     Gecode::Space* copy() override { return new Host(*this); }
//     Gecode::IntVar cost() const override { return vars.cost(); }
//   };
//   Host root(instance);
//   redplan::postBranching(root, &Host::vars, options.search, seed);
//
// redplan's own solver runs the same code: MissionSpace (cp::MissionModel) is a Space holding
// one MissionVars, posted by the same post().
#pragma once

#include <gecode/int.hh>

#include <cstdint>
#include <memory>
#include <string>

#include "cp/model/mission_model.hpp"
#include "cp/model/mission_vars.hpp"
#include "redplan/instance.hpp"

namespace redplan {

/// Handles of the mission model's variables in one space: times(), gaps(), horizon(),
/// composition(r, t), count(r, t), assigned(r, a), position(a, layer), route(a), satisfied(),
/// used(), safety(), energyTerm(), cost(); update(home, other) for the host's copy constructor.
using MissionVars = cp::MissionVars;
/// Maps a space (a clone of the host's) to its MissionVars; memberVars(&Host::vars) for a member.
using VarsLocator = cp::VarsLocator;
using cp::memberVars;

/// redplan's own space of a mission: an IntMinimizeSpace holding one MissionVars (member `vars`)
/// whose cost() BAB minimises. A ready-made host for programs without constraints of their own.
using MissionSpace = cp::MissionModel;

/// Post the mission model of `instance` into `home` and return its handles. The instance's
/// options (ModelOptions: psi, checks, bounds) shape the model; it is shared by every clone.
/// May leave `home` failed (no plan at all); throws std::invalid_argument for an instance
/// without timepoints.
[[nodiscard]] MissionVars post(Gecode::Home home, std::shared_ptr<const ModelInstance> instance);

/// Post redplan's branchings on the model `vars` posted into `home`, in the order of
/// options.search (Branching::Staged by default: compositions, assignments, routes layer by
/// layer, times, cost), with the value order randomised from `seed` where options.search asks
/// for it. `locate` maps a clone of `home` to its handles (the value functions read other
/// variables of the space they branch in). Call once, before searching.
void postBranching(Gecode::Home home, const MissionVars& vars, const VarsLocator& locate,
                   const search::SearchOptions& options, std::uint64_t seed);

/// The same for a host space of type S that keeps its handles in the member `member`.
template <class S>
void postBranching(S& home, MissionVars S::*member, const search::SearchOptions& options, std::uint64_t seed) {
  postBranching(home, home.*member, memberVars(member), options, seed);
}

/// The same on redplan's own space.
void postBranching(MissionSpace& space, const search::SearchOptions& options, std::uint64_t seed);

/// Index of an agent by name ("SherpaTT#0"), of a location by name, or -1.
[[nodiscard]] int agentIndex(const ModelInstance& instance, const std::string& name);
[[nodiscard]] int locationIndex(const ModelInstance& instance, const std::string& name);

}  // namespace redplan
