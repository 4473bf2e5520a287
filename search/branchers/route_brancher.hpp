// SPDX-License-Identifier: BSD-3-Clause
// RouteBrancher: branches on position variables (agents x layers, row-major) agent by agent,
// each route from the first layer to the last, and tries first to stay where the agent was at the
// previous layer, else the nearest location still in its domain. Agent by agent measured far
// better than layer by layer on the paper mission (first plan 0.45 s against none in 10 s): a
// whole route lets the carrying and timing propagators fail early on that agent. Staying is what a cheap plan does most of the time (energy counts
// the horizon, not the distance), and "nearest next" keeps legs short so travel times leave the
// temporal constraints satisfiable. Two alternatives: x = v, then x != v, so the brancher is
// complete on any domains.
//
// Generic over integers: it knows positions as location indices and a distance table, not
// mission types, so the unit test drives it on toy spaces.
#pragma once

#include <gecode/int.hh>

#include <vector>

namespace redplan::search {

/// Post the route brancher on `positions` (row-major agents x layers; values are location
/// indices in [0, locations)); `distance` is locations x locations, row-major, any unit.
/// Throws Gecode::Int::ArgumentSizeMismatch if sizes disagree.
void routeBranch(Gecode::Home home, const Gecode::IntVarArgs& positions, int agents, int layers,
                 const std::vector<int>& distance, int locations);

}  // namespace redplan::search
