// SPDX-License-Identifier: BSD-3-Clause
// Tidying a plan: a solver may return routes that end with moves serving nothing (a rover drives
// to another site after its last task, because the objective does not see the distance). The
// tidy-up removes, agent by agent, trailing stays that serve no requirement, together with the
// agent's place on the leg that brought it there (the leg itself when nobody else is on it), as
// long as the agent carries nobody on that leg. The result is re-verified with the independent
// verifier and kept only if it is valid and costs no more; otherwise the plan is returned as it
// was. Stays in the middle of a route are left alone.
// Then, mobile agent by mobile agent (plan order), one that carries nobody on any of its legs is
// tried at its start for the whole mission, out of every requirement elsewhere: a search may keep
// a rover busy that no requirement needs (assigned beyond a composition's need, moving for
// nothing), and E counts every agent that takes part. Each such change is kept only if the
// verifier accepts the plan, SAT and SAF do not fall and it costs less.
#pragma once

#include "cp/mission/mission.hpp"
#include "cp/plan/plan.hpp"
#include "cp/plan/semantic_options.hpp"

namespace redplan::cp {

/// What tidyPlan did.
struct TidyResult {
  Plan plan;                 ///< the tidied plan (or the input, if tidying did not verify)
  int removedStays = 0;      ///< stays removed
  int removedLegs = 0;       ///< legs removed because nobody was left on them
  int idleAgents = 0;        ///< mobile agents sent back to their start (they served nothing needed)
};

/// `plan` without trailing stays that serve nothing (see the file comment).
[[nodiscard]] TidyResult tidyPlan(const Mission& mission, const Plan& plan, const SemanticOptions& options);

}  // namespace redplan::cp
