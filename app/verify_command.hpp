// SPDX-License-Identifier: BSD-3-Clause
// Command-line pieces shared by the plan commands (verify, analyse, import-templ, export-dot):
// the mission/model options and the semantic-option overrides, registered identically on each.
#pragma once

#include <CLI/CLI.hpp>

#include <optional>
#include <string>

#include "cp/plan/plan.hpp"
#include "cp/plan/plan_loading.hpp"

namespace redplan::app {

/// MISSION positional, --om, --om-path.
void addMissionSourceOptions(CLI::App& cmd, cp::MissionSource& source);
/// --upstream-compatible, --min-activity, --rho, --templ-compat, --allow-partial, --alpha,
/// --beta, --epsilon, --e-max, --distance, --leg-policy.
void addSemanticOverrideOptions(CLI::App& cmd, cp::SemanticOverrides& overrides);

/// A plan with the mission it belongs to and the semantic options it is judged under.
struct LoadedPlan {
  cp::Plan plan;                          ///< the plan file's content
  cp::SemanticOptions options;            ///< the plan's options with the overrides applied
  std::shared_ptr<const cp::Mission> mission;  ///< the mission, loaded under those options
};

/// Read PLAN.json, apply the overrides, load the mission. On bad input prints the diagnostics
/// (warnings too if `showWarnings`) prefixed with `command`, and returns nothing (exit 2).
std::optional<LoadedPlan> loadPlanAndMission(const std::string& command, const cp::MissionSource& source,
                                             const std::string& planFile, const cp::SemanticOverrides& overrides,
                                             bool showWarnings);

}  // namespace redplan::app
