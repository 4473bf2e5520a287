// SPDX-License-Identifier: BSD-3-Clause
// Scoring of a plan (semantics §4): SAT, SAF, E and the weighted cost, computed from a Plan and
// its Mission with the verifier's own code (organisation-model queries only, nothing of the
// solver), plus the E_max rule both the solver and the verifier use.
//
// E_max rule (printed by `verify`/`analyse`, docs/plan-format.md): unless the user gives E_max,
//   E_max = sum over available agents a of P(a) * H_ref / 3.6e6  [kWh],
//   H_ref = (|T| - 1) * (max(min-activity, 1 s) + D_max / v_min),
// D_max = largest distance between two used locations, v_min = smallest nominal velocity of an
// available mobile agent type (the D_max / v_min term is 0 without mobile agents). H_ref is a
// mission-only horizon in which every timepoint slot can hold one slowest crossing of the
// mission area, so E / E_max is about 1 for a plan that uses every agent over such a horizon.
#pragma once

#include <string>
#include <vector>

#include "common/strong_id.hpp"
#include "cp/mission/mission.hpp"
#include "cp/plan/plan.hpp"
#include "cp/plan/semantic_options.hpp"

namespace redplan::cp {

/// Energy of one agent taking part in the plan.
struct AgentEnergy {
  std::string agent;        ///< agent name
  double powerWatts = 0.0;  ///< nominal power consumption P(a)
  double energyKwh = 0.0;   ///< P(a) * H / 3.6e6
};

/// Per (merged) mission requirement: whether the plan satisfies it and R(A_s, F_s).
struct RequirementScore {
  RequirementId requirement;     ///< mission requirement
  bool satisfied = false;        ///< the plan lists it with satisfied = true (validity is the verifier's job)
  double reliability = 0.0;      ///< R(A_s, F_s and the types s names) over [tau(ts), tau(te)]
};

/// The recomputed objectives.
struct ScoreBreakdown {
  double sat = 0.0;              ///< satisfied / |STR|
  double saf = 1.0;              ///< min reliability over satisfied requirements (1 if none)
  double energyKwh = 0.0;        ///< E
  double eMaxKwh = 0.0;          ///< E_max used
  bool eMaxDerived = true;       ///< E_max from the rule above (false: user-given)
  double cost = 0.0;             ///< alpha*E/E_max + beta*SAT + epsilon*SAF
  double horizonSeconds = 0.0;   ///< H = tau(last) - tau(t0)
  std::vector<RequirementScore> requirements;  ///< in mission order
  std::vector<AgentEnergy> agents;             ///< agents taking part, in mission order
};

/// E_max by the rule in the file comment (ignores options.eMaxKwh).
[[nodiscard]] double deriveEMaxKwh(const Mission& mission, const SemanticOptions& options);
/// E_max to use: options.eMaxKwh if given, else deriveEMaxKwh.
[[nodiscard]] double eMaxKwh(const Mission& mission, const SemanticOptions& options);
/// R(A, F_s and the types s names) for agents `agents` over [ts, te] (seconds).
[[nodiscard]] double requirementReliability(const Mission& mission, const Requirement& requirement,
                                            const std::vector<AgentId>& agents, double ts, double te);
/// An agent takes part iff it is assigned to a non-start requirement or travels on a leg.
[[nodiscard]] std::vector<AgentId> participatingAgents(const Mission& mission, const Plan& plan);
/// Recompute SAT, SAF, E and cost of `plan`. Unknown names in the plan are skipped (the verifier
/// reports them); a requirement missing from the plan counts as unsatisfied.
[[nodiscard]] ScoreBreakdown scorePlan(const Mission& mission, const Plan& plan, const SemanticOptions& options);

}  // namespace redplan::cp
