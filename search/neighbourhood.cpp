// SPDX-License-Identifier: BSD-3-Clause
// The mission model's LNS neighbourhoods (neighbourhood.hpp).
#include "search/neighbourhood.hpp"

#include <gecode/minimodel.hh>

#include <cmath>

#include "search/branching.hpp"

namespace redplan::search {

void boundHorizonNear(cp::MissionModel& space, const cp::MissionModel& best, double slack) {
  if (slack < 0) return;
  const Gecode::IntVar h = space.vars.horizon();
  const double cap = std::ceil((1.0 + slack) * static_cast<double>(best.vars.horizon().val()));
  if (cap < static_cast<double>(h.max())) Gecode::rel(space, h, Gecode::IRT_LQ, static_cast<int>(cap));
}

NeighbourhoodPost<cp::MissionModel> missionNeighbourhood(const SearchOptions& opts) {
  const double relax = opts.lnsRelaxProbability;
  const double slack = opts.lnsHorizonSlack;
  return [relax, slack](cp::MissionModel& s, const cp::MissionModel& best, Gecode::Rnd& rnd, std::uint64_t) {
    relaxAround<cp::MissionModel>(s, best, missionDecisions, rnd, relax);
    boundHorizonNear(s, best, slack);
  };
}

}  // namespace redplan::search
