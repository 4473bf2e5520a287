// SPDX-License-Identifier: BSD-3-Clause
// The state of a mission at a moment of its execution, turned into the mission that remains
// (docs/simulation.md, "Re-planning"). At plan time t:
//  - time 0 of the remainder is t (timepoint "replan-now"); timepoints after t keep their names,
//    each is after replan-now; timepoints at or before t are gone, durations from them to later
//    ones become durations from replan-now, shortened by the time already elapsed;
//  - requirements finished by t are dropped, and so are requirements broken while in progress
//    (their interval can no longer be covered); a requirement in progress and not broken resumes at
//    "replan-resume" = replan-now + 1 s (the format's `<` has a 1 s grain and a requirement at the
//    earliest timepoint only names start locations); pending requirements are kept as written;
//  - every agent that is still usable starts where it is at t: at its current location, or at the
//    destination of the leg it is on, held there (duration of the start requirement) until the
//    leg would have arrived; a group still docked (arrived on one leg, on one, or docking at t for
//    a departure less than its rho away) gets its own start requirement with <start-coalition/>;
//    damaged agents (one of their components failed) get no start
//    requirement, so the mission keeps them in its pool but not available (the format has no
//    per-agent component state).
// The remainder is a MissionSpec validated into a Mission; with nothing damaged, the rest of the
// original plan translated to it (`rest`) is one of its plans, with no exception.
#pragma once

#include <map>
#include <memory>
#include <set>
#include <string>

#include "common/diagnostic.hpp"
#include "cp/mission/mission.hpp"
#include "cp/mission/mission_spec.hpp"
#include "cp/plan/plan.hpp"

namespace redplan::sim {

/// What is known at the re-planning moment, in the plan's own clock.
struct ExecutionState {
  double time = 0.0;                     ///< plan time of the moment [s]
  std::set<std::string> damaged;         ///< plan agents that lost a component: withdrawn
  std::set<RequirementId> broken;        ///< requirements whose planned support has ended
};

/// Base names of the new timepoints (a "'" is appended while a name is taken).
inline constexpr const char* kNowTimepoint = "replan-now";
inline constexpr const char* kResumeTimepoint = "replan-resume";
inline constexpr const char* kStartEndTimepoint = "replan-start-";  ///< + location name

/// The remaining mission.
struct RemainingMission {
  cp::MissionSpec spec;                          ///< the remainder as written
  std::shared_ptr<const cp::Mission> mission;    ///< validated (null iff diagnostics has errors)
  Diagnostics diagnostics;                       ///< of the validation
  std::map<std::string, std::string> agentOrigin;  ///< remainder agent name -> agent name of the plan
  cp::Plan rest;                                 ///< the rest of the plan in the remainder's names and clock
  double origin = 0.0;                           ///< plan time of the remainder's time 0
  std::string nowName;                           ///< name of the remainder's time-0 timepoint
  std::set<RequirementId> dropped;               ///< requirements of `mission` not in the remainder
};

/// Build the remainder of `mission` executed by `plan` from `state`.
[[nodiscard]] RemainingMission remainingMission(const cp::Mission& mission, const cp::Plan& plan,
                                                const ExecutionState& state);

}  // namespace redplan::sim
