// SPDX-License-Identifier: BSD-3-Clause
// The branching of the mission model, posted by search/ on the root space (the model posts only
// constraints). Order as documented in cp/model/mission_model.hpp and docs/design/search.md:
// satisfaction (allow-partial), compositions and assignments requirement by requirement in layer
// order, then the routes of all agents layer by layer (stay where it was, else the smallest
// location; Branching::StagedAgentRoutes instead routes mobile agents one by one with the route
// brancher and immobile ones from the transport flow), times at their earliest, and finally the
// cost (fixed by then; the last brancher is a safety net so a leaf is always a full assignment).
#pragma once

#include <gecode/int.hh>

#include <cstdint>

#include "cp/model/mission_model.hpp"
#include "search/planner_options.hpp"

namespace redplan::search {

/// Post the branchers of `opts` on the model `vars` posted into `home` (call once, on the root,
/// before any engine); `locate` finds the handles in a clone of `home` (the value functions
/// read other variables of the space they branch in). With opts.randomTieBreak the value order
/// of compositions is randomised from `seed`.
void postMissionBranching(Gecode::Home home, const cp::MissionVars& vars, const cp::VarsLocator& locate,
                          const SearchOptions& opts, std::uint64_t seed);
/// The same on redplan's own space.
void postMissionBranching(cp::MissionModel& model, const SearchOptions& opts, std::uint64_t seed);

/// The decision variables LNS keeps or frees: compositions and positions (ints), satisfaction
/// and assignments (bools).
void missionDecisions(const cp::MissionModel& model, Gecode::IntVarArgs& ints, Gecode::BoolVarArgs& bools);

}  // namespace redplan::search
