// SPDX-License-Identifier: BSD-3-Clause
// Command-line pieces shared by the plan commands (verify, analyse, import-templ, export-dot):
// the mission/model options and the semantic-option overrides, registered identically on each.
#pragma once

#include <CLI/CLI.hpp>

#include "cp/plan/plan_loading.hpp"

namespace redplan::app {

/// MISSION positional, --om, --om-path.
void addMissionSourceOptions(CLI::App& cmd, cp::MissionSource& source);
/// --upstream-compatible, --min-activity, --rho, --templ-compat, --allow-partial, --alpha,
/// --beta, --epsilon, --e-max, --distance, --leg-policy.
void addSemanticOverrideOptions(CLI::App& cmd, cp::SemanticOverrides& overrides);

}  // namespace redplan::app
