// SPDX-License-Identifier: BSD-3-Clause
// The mission model's LNS neighbourhoods (runLns's NeighbourhoodPost, search/engine.hpp).
//
// Every neighbourhood bounds the horizon near the incumbent's: horizon <= (1 + lnsHorizonSlack)
// times the best plan's. Why: a neighbourhood whose fixed routes and cost bound leave no timing is
// found infeasible by the linear time constraints only after their bounds have crept towards each
// other step by step across the whole time domain (model.horizon-max, derived: up to ~10^6 s);
// measured on generated (6,32,8,32) seed 3: one neighbourhood of 92 nodes took 10 s and 868 M
// propagations, with the horizon bounded at 80 000 s 400 nodes took 0.5 s. A better plan rarely
// needs a much longer horizon (energy grows with it, reliabilities fall with durations), and a
// neighbourhood is incomplete anyway; the complete runs keep the whole domain.
#pragma once

#include <gecode/int.hh>

#include <cstdint>

#include "cp/model/mission_model.hpp"
#include "search/engine.hpp"

namespace redplan::search {

/// Post the horizon bound of a neighbourhood: horizon <= ceil((1 + slack) * best's horizon).
/// slack < 0: no bound.
void boundHorizonNear(cp::MissionModel& space, const cp::MissionModel& best, double slack);

/// The mission model's neighbourhood post for LNS with the options `opts`.
[[nodiscard]] NeighbourhoodPost<cp::MissionModel> missionNeighbourhood(const SearchOptions& opts);

}  // namespace redplan::search
