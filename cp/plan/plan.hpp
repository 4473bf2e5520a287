// SPDX-License-Identifier: BSD-3-Clause
// The Plan value: what a solver produces (cp/model `extractPlan`), what a plan file holds
// (docs/plan-format.md) and what the verifier and analyser read.
//
// A plan refers to mission entities by name (timepoint names, location ids, agent names
// `<TypeShortName>#<i>`, requirement ids), never by solver-internal index, so a plan file can be
// read without the solver and re-checked against the mission by the verifier alone.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cp/plan/semantic_options.hpp"

namespace redplan::cp {

/// Version of the plan file format written by this build (docs/plan-format.md, "format_version").
inline constexpr int kPlanFormatVersion = 1;

/// Outcome of a run (semantics §4, docs/plan-format.md "status"). `optimal` and `infeasible` are
/// claims about the mission; the `-under-restriction` forms are the same search outcome when the
/// search did not cover every plan semantics §3 allows (Plan::restrictions names what it left out).
enum class PlanStatus {
  Optimal,     ///< every plan within the caps searched; the plan is optimal for the mission
  Feasible,    ///< a limit was reached with a plan (no claim beyond its validity)
  Infeasible,  ///< proved that the mission has no plan within the caps (the plan carries no assignment)
  Unknown,     ///< a limit was reached without a plan
  OptimalUnderRestriction,     ///< best among the plans the restrictions leave; a better plan may exist
  InfeasibleUnderRestriction,  ///< no plan within the restrictions; the mission may still have one
};
std::string_view toString(PlanStatus s);                    ///< "optimal" | "feasible" | ...
std::optional<PlanStatus> parsePlanStatus(std::string_view s);  ///< inverse of toString
/// The status of an exhausted search (`plan`: it found one): Optimal / Infeasible only when the
/// search worked under no restriction.
PlanStatus exhaustedPlanStatus(bool plan, bool restricted);
/// True for the statuses whose file carries no plan (infeasible, unknown, infeasible-under-restriction).
bool carriesNoPlan(PlanStatus s);

/// A part of the plans semantics §3 allows that the producing search did not cover (e.g. "at most
/// one leg per agent between consecutive timepoints"). A status is a claim about the mission only
/// when the producer lists none.
struct SearchRestriction {
  std::string id;    ///< stable name, e.g. "one-leg-per-gap", "timepoint-order" (docs/plan-format.md)
  std::string text;  ///< what was left out, for people
};

/// The redundancy caps psi_m / psi_notm a run used (semantics §3: the user's parameters, not a
/// restriction: `optimal` means optimal among the plans within them).
struct RedundancyCaps {
  int psiMobile = 0;    ///< extra mobile agents per requirement beyond a minimal composition
  int psiImmobile = 0;  ///< extra immobile agents per requirement
};

/// The scored objectives (semantics §4) as the producer computed them.
struct PlanCost {
  double cost = 0.0;        ///< alpha*E/E_max + beta*SAT + epsilon*SAF
  double sat = 0.0;         ///< fraction of satisfied requirements
  double saf = 1.0;         ///< min reliability over satisfied requirements (1 if none)
  double energyKwh = 0.0;   ///< E [kWh]
  double eMaxKwh = 0.0;     ///< the E_max used to normalise E
  std::optional<double> bound;  ///< proved lower bound on cost, if any
  std::optional<double> gap;    ///< (cost - bound) / |cost|, if a bound is known
};

/// The time of one timepoint.
struct TimepointTime {
  std::string name;    ///< timepoint name from the mission
  double time = 0.0;   ///< tau(t) [s], tau(t0) = 0
};

/// One (merged) requirement and the agents assigned to it.
struct RequirementAssignment {
  int id = -1;                      ///< requirement id (the lowest mission id of a merged group)
  std::string location;             ///< location id
  std::string from;                 ///< timepoint name of ts
  std::string to;                   ///< timepoint name of te
  std::vector<std::string> agents;  ///< assigned atomic agents (names)
  double reliability = 0.0;         ///< R(A_s, F_s) as the producer computed it
  bool satisfied = true;            ///< false only with allow-partial
  bool reliabilityReported = true;  ///< false: the file gives no reliability (hand-written plans)
};

/// An agent's stay at one location: from arrival to departure.
struct Stay {
  std::string location;             ///< location id
  double arrival = 0.0;             ///< [s]; 0 for the start stay
  std::optional<double> departure;  ///< [s]; empty: stays until the end of the mission
};

/// The route of one atomic agent: time-ordered stays, the first at its start location at time 0.
struct AgentRoute {
  std::string agent;        ///< agent name, e.g. "SherpaTT#0"
  std::string type;         ///< agent type IRI
  std::vector<Stay> stays;  ///< between stay i and i+1 the agent is on a leg
};

/// A group of agents travelling together from one location to another.
struct Leg {
  std::string from;                  ///< location id of departure
  std::string to;                    ///< location id of arrival
  double departure = 0.0;            ///< [s]
  double arrival = 0.0;              ///< [s]
  std::vector<std::string> carriers; ///< mobile agents moving themselves
  std::vector<std::string> carried;  ///< agents carried by the carriers (immobile, or mobile riding along)
};

/// Search statistics of the producing run (all zero for hand-written or imported plans).
struct SolverStatistics {
  std::uint64_t nodes = 0;     ///< search nodes
  std::uint64_t fails = 0;     ///< failed nodes
  std::uint64_t restarts = 0;  ///< restarts
  std::uint64_t solutions = 0; ///< solutions found
  double timeSeconds = 0.0;    ///< wall-clock time of the run
};

/// A whole plan. An immutable value once built.
struct Plan {
  int formatVersion = kPlanFormatVersion;     ///< plan file format version
  std::string generator;                      ///< e.g. "redplan 0.1.0", "import-templ", "hand-written"
  std::string missionFile;                    ///< mission path as given to the producer
  std::string modelIri;                       ///< organisation model the plan was made with (IRI), if known
  std::string modelFile;                      ///< ... and the file it was read from, if known
  SemanticOptions options;                    ///< semantics the plan was produced under
  PlanStatus status = PlanStatus::Feasible;   ///< run outcome
  PlanCost cost;                              ///< objectives as reported by the producer
  bool costReported = true;                   ///< false: the file has no "cost" (hand-written plans)
  std::vector<TimepointTime> times;           ///< every mission timepoint
  std::vector<RequirementAssignment> requirements;  ///< every (merged) requirement
  std::vector<AgentRoute> agents;             ///< every agent taking part (others may be omitted)
  std::vector<Leg> legs;                      ///< every movement of every agent
  SolverStatistics statistics;                ///< search statistics
  /// What the producing search left out; empty: the status is a claim about the mission.
  std::vector<SearchRestriction> restrictions;
  std::optional<RedundancyCaps> caps;         ///< the psi caps of the producing run (solver plans)

  /// Time of a timepoint by name, if present.
  [[nodiscard]] std::optional<double> timeOf(std::string_view timepoint) const;
  /// Route of an agent by name, or null.
  [[nodiscard]] const AgentRoute* routeOf(std::string_view agent) const;
};

}  // namespace redplan::cp
