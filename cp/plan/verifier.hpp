// SPDX-License-Identifier: BSD-3-Clause
// The independent plan verifier (semantics §3 and §4): re-checks a Plan against its Mission
// with its own code, sharing only the organisation-model queries and the mission value with the
// solver, so that a solver bug cannot hide in shared code. It reports every violation it finds
// (not only the first), each with a kind (for tests and tools) and a one-line message in the
// style `requirement 3 at b1 [t2,t3]: 2 Payload assigned, at least 3 required`.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "cp/mission/mission.hpp"
#include "cp/plan/plan.hpp"
#include "cp/plan/scoring.hpp"
#include "cp/plan/semantic_options.hpp"

namespace redplan::cp {

/// Class of a violation; one per item of semantics §3/§4 the verifier checks.
enum class ViolationKind {
  UnknownName,       ///< the plan names a timepoint, location, agent or requirement the mission lacks
  MissingTime,       ///< a mission timepoint has no time
  TimeOrigin,        ///< times are negative or the earliest time is not 0
  TemporalRelation,  ///< a qualitative relation (`<` = at least 1 s) is violated
  DurationBound,     ///< a duration(from,to) bound is violated
  MinActivity,       ///< a requirement lasts less than min-activity
  Unsatisfied,       ///< a requirement is missing or marked unsatisfied without allow-partial
  Cardinality,       ///< type counts of A_s outside s's min/max
  FunctionalSupport, ///< efficacy(A_s, F_s) < 1
  PropertyBound,     ///< min/max-property on the providers of a functionality violated
  Presence,          ///< an assigned agent is not at l_s during the whole [ts,te]
  UnavailableAgent,  ///< an agent no start requirement names is used
  RouteStart,        ///< a route does not start at the agent's start location at time 0
  RouteOrder,        ///< stays not time-ordered, overlapping, or repeating a location
  LegMismatch,       ///< a movement between stays has no leg, or a leg member does not move so
  SelfMobility,      ///< an immobile agent moves itself, or a carrier is not mobile
  TransportCapacity, ///< carried demand exceeds the carriers' capacity (or no carrier)
  ClassLimit,        ///< a per-class carrying limit (e.g. 2 BulkyAgent on a SherpaTT) is exceeded
  Connectivity,      ///< a carried agent cannot be docked to any carrier of its leg
  TravelTime,        ///< a leg is faster than distance / v of its slowest carrier
  Reconfiguration,   ///< a group departs before its reconfiguration rho has finished
  LegPolicy,         ///< more legs per timepoint slot than the plan's leg policy allows
  ModelConstraint,   ///< a mission model constraint (min/max card, distinct, equal, access) is violated
  ScoreMismatch,     ///< the file's SAT/SAF/E/cost differ from the recomputed ones
};
/// Stable kebab-case name of a kind ("cardinality", "travel-time", ...).
std::string_view toString(ViolationKind kind);

/// One violation.
struct Violation {
  ViolationKind kind = ViolationKind::UnknownName;  ///< class
  std::string message;                              ///< one line, no trailing period
};

/// Result of a verification.
struct VerificationReport {
  std::vector<Violation> violations;  ///< in check order
  ScoreBreakdown score;               ///< recomputed objectives
  [[nodiscard]] bool valid() const { return violations.empty(); }  ///< no violation at all
  /// Number of violations of one kind.
  [[nodiscard]] std::size_t count(ViolationKind kind) const;
};

/// Tolerances: times compare with kTimeTolerance seconds; scores with kScoreTolerance (relative).
inline constexpr double kTimeTolerance = 1e-6;
inline constexpr double kScoreTolerance = 1e-6;

/// Verify `plan` against `mission` under `options` (normally plan.options, possibly overridden on
/// the command line). The mission must have been built with options.distance (the caller's job,
/// see Mission::withMetric). Plans with status infeasible/unknown carry no assignment: they are
/// only checked for names and scored.
[[nodiscard]] VerificationReport verifyPlan(const Mission& mission, const Plan& plan,
                                            const SemanticOptions& options);

/// Printable "requirement 3 at b1 [t2,t3]" for messages (the lowest file id of a merged requirement).
[[nodiscard]] std::string describeRequirement(const Mission& mission, const Requirement& r);

}  // namespace redplan::cp
