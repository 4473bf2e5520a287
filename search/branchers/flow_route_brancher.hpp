// SPDX-License-Identifier: BSD-3-Clause
// FlowRouteBrancher: branches on the immobile agents' positions, trying first where the transport
// flow routes them (issue 6). Once the mobile routes and the immobile assignments are fixed, the
// flow (propagators/flow_feasibility.hpp) gives every payload a carried route consistent with the
// carriers' legs; the brancher follows it, so a feasible flow usually becomes a leaf without a
// fail. Without a flow answer (mobile routes open, flow infeasible or off) it falls back to the
// route brancher's order (stay where the agent was, else the nearest location). Alternatives
// x = v, then x != v: complete on any domains, whatever the suggestion.
#pragma once

#include <gecode/int.hh>

#include <memory>
#include <vector>

#include "propagators/flow_feasibility.hpp"

namespace redplan::search {

/// Post the brancher on `immobile` (I x layers, agent-major, as in `data`), reading `mobile`
/// (M x layers) and `bools` (data.bool*) to compute the flow; `shared` is the model's flow check
/// (its data; its answer cache and counters when set); `distance` is locations x locations,
/// row-major (for the fallback order).
void flowRouteBranch(Gecode::Home home, const Gecode::IntVarArgs& mobile, const Gecode::IntVarArgs& immobile,
                     const Gecode::BoolVarArgs& bools, const propagators::FlowFeasibility::Shared& shared,
                     const std::vector<int>& distance);

}  // namespace redplan::search
