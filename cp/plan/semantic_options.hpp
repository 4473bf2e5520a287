// SPDX-License-Identifier: BSD-3-Clause
// The semantic options shared by the solver and the independent verifier (semantics §1-§4).
//
// Both sides must read a mission the same way, so every switch that changes what a valid plan is
// or how it is scored lives here, in one value, and is written into the plan file. The verifier
// re-checks a plan under the options stored in it unless the command line overrides them.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "common/enum_names.hpp"
#include "cp/mission/mission_spec.hpp"  // DistanceMetric (shared with the mission)

namespace redplan::cp {

/// Which reconfiguration-time formula (semantics §1) is used.
enum class RhoVariant {
  Paper,     ///< rho(GA,CS) = t_a*|CS| + t_b*|GA|, t_a = 600 s, t_b = 100 s
  Upstream,  ///< TemPl/MoreOrg heuristic: sum over target x other source agents of t_a + t_b*|A∩B|, t_b = 180 s
};

/// How many legs a plan may make between consecutive timepoints (semantics §3).
enum class LegPolicy {
  Free,               ///< any number of legs (the semantics)
  OnePerTimepointSlot ///< at most one leg per pair of consecutive timepoints (upstream restriction)
};

/// Every switch that changes validity or score. Defaults are the paper's semantics.
struct SemanticOptions {
  double minActivitySeconds = 0.0;              ///< every requirement lasts at least this (upstream: 1800)
  RhoVariant rho = RhoVariant::Paper;           ///< reconfiguration-time formula
  bool templCompat = false;                     ///< upstream readings of minCard/maxCard (union) and min/maxDistinct (symmetric difference)
  bool allowPartial = false;                    ///< requirements may be left unsatisfied
  double alpha = 1.0;                           ///< weight of E / E_max
  double beta = -100.0;                         ///< weight of SAT
  double epsilon = -10.0;                       ///< weight of SAF
  std::optional<double> eMaxKwh;                ///< user-given E_max [kWh]; empty: derived (scoring.hpp)
  DistanceMetric distance = DistanceMetric::Auto;  ///< distance metric (cp/mission/mission_spec.hpp); Auto: Euclidean / great-circle
  LegPolicy legPolicy = LegPolicy::Free;        ///< restriction a solver put on itself
  /// Reconfiguration constant t_a [s] of the chosen variant (600 s in both).
  [[nodiscard]] double rhoCoalitionSeconds() const { return 600.0; }
  /// Reconfiguration constant t_b [s] of the chosen variant (paper 100 s, upstream 180 s).
  [[nodiscard]] double rhoAgentSeconds() const { return rho == RhoVariant::Paper ? 100.0 : 180.0; }

  /// The options upstream TemPl effectively used: legacy distance, 1800 s activity, upstream rho,
  /// templ-compat readings, one leg per timepoint slot.
  static SemanticOptions upstreamCompatible();
};

/// Stable names used on the command line and in plan files (the only place they are written).
inline constexpr std::array<EnumName<RhoVariant>, 2> kRhoVariantNames{{{RhoVariant::Paper, "paper"},
                                                                       {RhoVariant::Upstream, "upstream"}}};
inline constexpr std::array<EnumName<LegPolicy>, 2> kLegPolicyNames{
    {{LegPolicy::Free, "free"}, {LegPolicy::OnePerTimepointSlot, "one-per-timepoint-slot"}}};

std::string_view toString(RhoVariant v);
std::string_view toString(LegPolicy p);
/// Parse the names above ("paper"|"upstream", "free"|"one-per-timepoint-slot"); nullopt on an
/// unknown name. Distance metric names are cp/mission's (toString / parseDistanceMetric there).
std::optional<RhoVariant> parseRhoVariant(std::string_view s);
std::optional<LegPolicy> parseLegPolicy(std::string_view s);

}  // namespace redplan::cp
