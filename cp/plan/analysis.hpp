// SPDX-License-Identifier: BSD-3-Clause
// The analyser: a readable report of a plan for a mission designer (cost breakdown, per
// requirement the agents and their reliability, per agent the route as a timeline, per leg
// carriers and cargo, reconfigurations, energy per agent, verification result), as text,
// markdown or JSON, and the plan's space-time graph as GraphViz DOT.
#pragma once

#include <string>
#include <string_view>

#include "cp/mission/mission.hpp"
#include "cp/plan/plan.hpp"
#include "cp/plan/semantic_options.hpp"
#include "cp/plan/verifier.hpp"

namespace redplan::cp {

/// Output formats of `redplan analyse`.
enum class AnalysisFormat { Text, Markdown, Json, Dot };
/// Parse "text" | "markdown" | "json" | "dot".
std::optional<AnalysisFormat> parseAnalysisFormat(std::string_view s);

/// The report of `plan` (verified and scored under `options`) in `format`. JSON keys include
/// efficacy, safety, energy_kwh, cost, e_max_kwh, horizon_s, requirements, agents, legs,
/// reconfigurations, violations.
[[nodiscard]] std::string analysePlan(const Mission& mission, const Plan& plan, const SemanticOptions& options,
                                      AnalysisFormat format);

/// Space-time graph: one cluster per location, a node per stay (location, arrival..departure),
/// an edge per leg labelled with carriers and cargo, timepoints as a ruler.
[[nodiscard]] std::string planToDot(const Mission& mission, const Plan& plan);

}  // namespace redplan::cp
