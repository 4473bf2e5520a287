// SPDX-License-Identifier: BSD-3-Clause
// redplan public API: the plan of a solved space and its independent verification.
#pragma once

#include "cp/plan/plan.hpp"
#include "cp/plan/plan_json.hpp"
#include "cp/plan/verifier.hpp"
#include "redplan/model.hpp"

namespace redplan {

using Plan = cp::Plan;
using VerificationReport = cp::VerificationReport;

/// The plan of a solved space, read from its handles (every decision variable assigned): times,
/// assignments, routes, legs and cost, status Feasible (the host knows whether its search
/// proved optimality).
[[nodiscard]] Plan extractPlan(const MissionVars& solved);
/// The same for redplan's own space (its member `vars`).
[[nodiscard]] Plan extractPlan(const MissionSpace& solved);

/// Re-check `plan` against `mission` with redplan's verifier (which shares no code with the
/// model) under the semantics the plan records. valid() iff it breaks no rule.
[[nodiscard]] VerificationReport verify(const cp::Mission& mission, const Plan& plan);

}  // namespace redplan
