// SPDX-License-Identifier: BSD-3-Clause
// Epsilon-constraint sweeps (pareto_front.hpp). Each sub-problem is an ordinary search::solve
// with alpha = 1 and the tie-break weights on SAT and SAF set to one integer cost unit each, so
// energy decides and ties go to the safer, fuller plan; the restrictions are the model options
// model.min-safety and model.min-efficacy (cp/model/model_options.hpp).
#include "app/pareto_front.hpp"

#include <cmath>

#include "cp/plan/verifier.hpp"
#include "search/solve.hpp"

namespace redplan::app::pareto {
namespace {

/// Whether a is at least as good as b on every axis and better on one.
bool dominates(const ParetoPoint& a, const ParetoPoint& b) {
  constexpr double tol = 1e-9;
  const bool noWorse = a.energyKwh <= b.energyKwh + tol && a.saf >= b.saf - tol && a.sat >= b.sat - tol;
  const bool better = a.energyKwh < b.energyKwh - tol || a.saf > b.saf + tol || a.sat > b.sat + tol;
  return noWorse && better;
}

bool sameValues(const ParetoPoint& a, const ParetoPoint& b) {
  constexpr double tol = 1e-9;
  return std::abs(a.energyKwh - b.energyKwh) <= tol && std::abs(a.saf - b.saf) <= tol && std::abs(a.sat - b.sat) <= tol;
}

}  // namespace

void markDominated(std::vector<ParetoPoint>& points) {
  for (std::size_t i = 0; i < points.size(); ++i) {
    points[i].dominated = false;
    for (std::size_t j = 0; j < points.size() && !points[i].dominated; ++j) {
      if (i == j || points[i].psiMobile != points[j].psiMobile) continue;
      if (dominates(points[j], points[i]) || (j < i && sameValues(points[j], points[i]))) points[i].dominated = true;
    }
  }
}

ParetoFront computeFront(const std::shared_ptr<const cp::Mission>& mission, const ParetoSettings& s,
                         ParetoProgress progress, void* context) {
  ParetoFront front;
  const int K = s.base.model.safetyResolution;
  const int R = std::max<int>(1, static_cast<int>(mission->requirements().size()));
  for (int psi : s.psiMobile) {
    search::PlannerOptions o = s.base;
    o.model.psiMobile = psi;
    o.model.costResolution = 10000000;  // leaves room below one energy unit for the tie-breaks
    o.model.semantics.alpha = 1;
    o.model.semantics.epsilon = -static_cast<double>(K) / o.model.costResolution;  // one unit per SAF step
    o.model.semantics.beta = s.efficacyAxis ? -static_cast<double>(R) / o.model.costResolution : 0;
    int found = 0;
    std::string reason = "complete";
    bool restricted = false;
    // Efficacy levels from all requirements down; one level (no restriction) without that axis.
    for (int k = s.efficacyAxis ? R : 0; k >= (s.efficacyAxis ? 1 : 0) && reason == "complete"; --k) {
      o.model.minEfficacy = s.efficacyAxis ? static_cast<double>(k) / R : 0;
      int next = 0;  // SAF >= next / K
      while (true) {
        if (found >= s.maxPoints) {
          reason = "max-points";
          break;
        }
        o.model.minSafety = static_cast<double>(next) / K;
        const auto r = search::solve(mission, o);
        if (r.status == search::SolveStatus::Infeasible) break;  // this level is complete
        if (r.status == search::SolveStatus::InfeasibleUnderRestriction) {
          restricted = true;  // complete only among the plans the restrictions leave
          break;
        }
        if (!r.best) {
          reason = "limit";
          break;
        }
        ParetoPoint p;
        p.psiMobile = psi;
        p.epsilon = o.model.minSafety;
        p.minEfficacy = o.model.minEfficacy;
        p.plan = *r.best;
        const auto report = cp::verifyPlan(*mission, p.plan, o.model.semantics);
        p.verified = report.valid();
        p.energyKwh = report.score.energyKwh;
        p.saf = report.score.saf;
        p.sat = report.score.sat;
        p.cost = r.best->cost.cost;
        p.status = std::string(search::toString(r.status));
        p.proved = r.status == search::SolveStatus::Optimal;
        p.seconds = r.stats.engine.elapsedSeconds;
        front.points.push_back(p);
        if (progress != nullptr) progress(front.points.back(), found, context);
        ++found;
        // The model's SAF is floor(SAF * K); the next sub-problem needs one grid step more.
        // (At least one step past the last epsilon, whatever rounding the two SAF values saw.)
        next = std::max(next + 1, static_cast<int>(std::floor(p.saf * K + 1e-9)) + 1);
        if (next > K) {
          reason = s.efficacyAxis ? "complete" : "saf-1";
          break;
        }
      }
    }
    if (restricted && (reason == "complete" || reason == "saf-1")) reason += "-under-restriction";
    front.ends.push_back({psi, reason});
  }
  markDominated(front.points);
  return front;
}

}  // namespace redplan::app::pareto
