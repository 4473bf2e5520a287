// SPDX-License-Identifier: BSD-3-Clause
// The safety / energy (/ efficacy) Pareto front of a mission by the epsilon-constraint method
// (Haimes et al. 1971; augmented as in Mavrotas 2009): minimise energy subject to SAF >= s,
// then raise s just above the SAF of the plan found, until no plan meets it. A tiny weight on
// SAF (and on SAT) breaks energy ties towards the safer plan, so a sub-problem solved to
// optimality gives a Pareto-optimal point. With the efficacy axis (allow-partial) the sweep
// runs once per efficacy level SAT >= k/|requirements|, k from all down. docs/pareto.md.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cp/mission/mission.hpp"
#include "cp/plan/plan.hpp"
#include "search/planner_options.hpp"

namespace redplan::app::pareto {

/// One sub-problem's answer: a verified plan on the front, or a dominated one kept for the record.
struct ParetoPoint {
  int psiMobile = 0;          ///< psi_m of the sweep
  double epsilon = 0;         ///< SAF >= this was imposed (model.min-safety)
  double minEfficacy = 0;     ///< SAT >= this was imposed (model.min-efficacy; 0 without that axis)
  double energyKwh = 0;       ///< E of the plan
  double saf = 0;             ///< SAF of the plan (verifier's score)
  double sat = 0;             ///< SAT of the plan
  double cost = 0;            ///< the sub-problem's objective value (tie-break weights)
  std::string status;         ///< the sub-problem's solve status
  bool proved = false;        ///< sub-problem proved optimal
  bool verified = false;      ///< the independent verifier accepted the plan
  bool dominated = false;     ///< another point of the same psi_m is at least as good on every axis
  double seconds = 0;         ///< solve time
  cp::Plan plan;              ///< the plan
};

/// How one psi_m sweep ended.
struct SweepEnd {
  int psiMobile = 0;      ///< psi_m
  std::string reason;     ///< "complete" (next sub-problem proved infeasible), "limit", "max-points", "saf-1"
};

/// Settings of a sweep.
struct ParetoSettings {
  search::PlannerOptions base;   ///< options every sub-problem starts from (strategy, limits, semantics)
  std::vector<int> psiMobile{0}; ///< one sweep per value
  bool efficacyAxis = false;     ///< third axis (needs allow-partial)
  int maxPoints = 20;            ///< sub-problems per psi_m at most
};

/// Observer of the sweep's progress (one call per sub-problem).
using ParetoProgress = void (*)(const ParetoPoint& point, int index, void* context);

/// The whole front: every point found (dominated ones marked), and how each sweep ended.
struct ParetoFront {
  std::vector<ParetoPoint> points;  ///< in order found
  std::vector<SweepEnd> ends;       ///< one per psi_m
};

/// Run the sweeps. `progress` (may be null) is told of each point as it is found.
[[nodiscard]] ParetoFront computeFront(const std::shared_ptr<const cp::Mission>& mission, const ParetoSettings& s,
                                       ParetoProgress progress = nullptr, void* context = nullptr);

/// Mark the points of each psi_m that another of the same psi_m dominates (energy lower is
/// better, SAF and SAT higher; equal on all axes: the later one is marked).
void markDominated(std::vector<ParetoPoint>& points);

}  // namespace redplan::app::pareto
