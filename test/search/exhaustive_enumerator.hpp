// SPDX-License-Identifier: BSD-3-Clause
// Exhaustive optimum of a tiny mission, independent of the Gecode model (no cp/model,
// propagators or search code): the reference the enumeration test compares search::solve with.
//
// It works under the restriction the solver documents (docs/design/model.md, "Restriction of the layered
// formulation"): the timepoints follow one given linear order (layers), each agent is at one
// location per layer and makes at most one move between consecutive layers, and all agents making
// the same move in the same gap travel as one leg (mobile ones as carriers, immobile ones carried).
// Every agent's location per layer and every requirement's agent subset is enumerated; a
// candidate becomes a cp::Plan and the independent verifier (cp/plan/verifier.hpp) is the judge.
// Times: gap k gets the smallest integer number of seconds for which the verifier accepts the
// plan with every other gap left huge. This is exact when each requirement and each duration
// spans at most one gap (tiny_mission_generator.hpp generates such missions): validity is then
// a conjunction of per-gap conditions, each monotone in its gap, and the cost (energy ~ horizon,
// reliability falling with duration) only grows with any gap. Cost: cp::scorePlan.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "cp/mission/mission.hpp"
#include "cp/plan/plan.hpp"
#include "cp/plan/scoring.hpp"
#include "cp/plan/verifier.hpp"

namespace redplan::test {

/// Result of an enumeration.
struct EnumerationResult {
  std::optional<double> optimum;  ///< minimum cost over valid plans; empty: no valid plan
  std::optional<cp::Plan> best;   ///< a plan reaching it
  std::uint64_t candidates = 0;   ///< complete candidates built
  std::uint64_t valid = 0;        ///< candidates the verifier accepted (with huge gaps)
};

class ExhaustiveEnumerator {
 public:
  /// `timeline`: every timepoint name of `mission`, in the layer order.
  ExhaustiveEnumerator(const cp::Mission& mission, std::vector<std::string> timeline, cp::SemanticOptions options)
      : m_(mission), timeline_(std::move(timeline)), options_(options) {
    options_.legPolicy = cp::LegPolicy::OnePerTimepointSlot;
    for (const auto& tp : timeline_) layerOf_[tp] = static_cast<int>(layerOf_.size());
  }

  /// Enumerate everything and return the minimum cost.
  EnumerationResult run() {
    const auto& reqs = m_.requirements();
    const int A = static_cast<int>(m_.agents().size());
    const int K = static_cast<int>(timeline_.size());
    // Per requirement, every agent subset whose per-type counts lie within [minCount, maxCount]
    // (a necessary condition of validity, read off the Mission value).
    std::vector<std::vector<std::uint32_t>> subsets(reqs.size());
    for (std::size_t r = 0; r < reqs.size(); ++r)
      for (std::uint32_t mask = 0; mask < (1u << A); ++mask) {
        std::vector<std::uint32_t> n(m_.pool().size(), 0);
        for (int a = 0; a < A; ++a)
          if (mask >> a & 1u) ++n[m_.agents()[static_cast<std::size_t>(a)].type.index()];
        bool ok = true;
        for (std::size_t t = 0; t < n.size(); ++t)
          ok = ok && n[t] >= reqs[r].minCount[t] && n[t] <= reqs[r].maxCount[t];
        if (ok) subsets[r].push_back(mask);
      }
    choice_.assign(reqs.size(), 0);
    EnumerationResult result;
    assignRequirement(0, subsets, A, K, result);
    return result;
  }

 private:
  void assignRequirement(std::size_t r, const std::vector<std::vector<std::uint32_t>>& subsets, int A, int K,
                         EnumerationResult& out) {
    if (r < subsets.size()) {
      for (std::uint32_t mask : subsets[r]) {
        choice_[r] = mask;
        assignRequirement(r + 1, subsets, A, K, out);
      }
      return;
    }
    // Fixed positions from the assignment; a conflict (two places at one layer) cannot be valid.
    fixed_.assign(static_cast<std::size_t>(A * K), -1);
    for (int a = 0; a < A; ++a) fixed_[static_cast<std::size_t>(a * K)] = m_.agents()[static_cast<std::size_t>(a)].start.value;
    for (std::size_t q = 0; q < subsets.size(); ++q) {
      const auto& req = m_.requirements()[q];
      const int from = layer(req.from), to = layer(req.to);
      for (int a = 0; a < A; ++a) {
        if (!(choice_[q] >> a & 1u)) continue;
        for (int k = from; k <= to; ++k) {
          int& f = fixed_[static_cast<std::size_t>(a * K + k)];
          if (f != -1 && f != req.location.value) return;
          f = req.location.value;
        }
      }
    }
    pos_ = fixed_;
    placeFree(0, A, K, out);
  }

  void placeFree(int cell, int A, int K, EnumerationResult& out) {
    if (cell == A * K) {
      evaluate(A, K, out);
      return;
    }
    if (fixed_[static_cast<std::size_t>(cell)] != -1) {
      placeFree(cell + 1, A, K, out);
      return;
    }
    for (int l = 0; l < static_cast<int>(m_.locations().size()); ++l) {
      pos_[static_cast<std::size_t>(cell)] = l;
      placeFree(cell + 1, A, K, out);
    }
  }

  int at(int a, int k, int K) const { return pos_[static_cast<std::size_t>(a * K + k)]; }

  void evaluate(int A, int K, EnumerationResult& out) {
    ++out.candidates;
    // An immobile agent moves only with a mobile one making the same move (necessary).
    for (int a = 0; a < A; ++a) {
      if (m_.agents()[static_cast<std::size_t>(a)].mobile) continue;
      for (int k = 0; k + 1 < K; ++k) {
        if (at(a, k, K) == at(a, k + 1, K)) continue;
        bool carrier = false;
        for (int b = 0; b < A && !carrier; ++b)
          carrier = m_.agents()[static_cast<std::size_t>(b)].mobile && at(b, k, K) == at(a, k, K) && at(b, k + 1, K) == at(a, k + 1, K);
        if (!carrier) return;
      }
    }
    constexpr double kHuge = 1 << 20;
    std::vector<double> gaps(static_cast<std::size_t>(K - 1), kHuge);
    if (!cp::verifyPlan(m_, build(gaps, A, K), options_).valid()) return;
    ++out.valid;
    for (int k = 0; k + 1 < K; ++k) {
      // Smallest integer gap accepted with the others huge (validity is monotone in the gap).
      double lo = 0, hi = kHuge;  // lo rejected (a "<" needs >= 1 s), hi accepted
      while (hi - lo > 1) {
        const double mid = std::floor((lo + hi) / 2);
        gaps[static_cast<std::size_t>(k)] = mid;
        (cp::verifyPlan(m_, build(gaps, A, K), options_).valid() ? hi : lo) = mid;
      }
      gaps[static_cast<std::size_t>(k)] = hi;
    }
    cp::Plan plan = build(gaps, A, K);
    if (!cp::verifyPlan(m_, plan, options_).valid()) return;  // per-gap minima not jointly valid
    const double cost = cp::scorePlan(m_, plan, options_).cost;
    if (!out.optimum || cost < *out.optimum) {
      out.optimum = cost;
      out.best = std::move(plan);
    }
  }

  /// The plan of the current positions and assignment with the given gaps.
  cp::Plan build(const std::vector<double>& gaps, int A, int K) const {
    cp::Plan plan;
    plan.generator = "exhaustive-enumerator";
    plan.options = options_;
    plan.costReported = false;
    std::vector<double> tau(static_cast<std::size_t>(K), 0.0);
    for (int k = 1; k < K; ++k) tau[static_cast<std::size_t>(k)] = tau[static_cast<std::size_t>(k - 1)] + gaps[static_cast<std::size_t>(k - 1)];
    for (const auto& tp : m_.timepoints()) plan.times.push_back({tp.name, tau[static_cast<std::size_t>(layerOf_.at(tp.name))]});
    const auto& locs = m_.locations();
    for (std::size_t r = 0; r < m_.requirements().size(); ++r) {
      const auto& req = m_.requirements()[r];
      cp::RequirementAssignment ra;
      ra.id = *std::min_element(req.fileIds.begin(), req.fileIds.end());
      ra.location = locs[static_cast<std::size_t>(req.location.value)].name;
      ra.from = m_.timepoints()[static_cast<std::size_t>(req.from.value)].name;
      ra.to = m_.timepoints()[static_cast<std::size_t>(req.to.value)].name;
      std::vector<AgentId> ids;
      for (int a = 0; a < A; ++a)
        if (choice_[r] >> a & 1u) {
          ra.agents.push_back(m_.agents()[static_cast<std::size_t>(a)].name);
          ids.push_back(AgentId(a));
        }
      ra.reliability = cp::requirementReliability(m_, req, ids, tau[static_cast<std::size_t>(layer(req.from))],
                                                  tau[static_cast<std::size_t>(layer(req.to))]);
      plan.requirements.push_back(std::move(ra));
    }
    std::vector<cp::AgentRoute> routes(static_cast<std::size_t>(A));
    for (int a = 0; a < A; ++a) {
      const auto& ag = m_.agents()[static_cast<std::size_t>(a)];
      routes[static_cast<std::size_t>(a)].agent = ag.name;
      routes[static_cast<std::size_t>(a)].type = m_.pool()[ag.type.index()].type;
      routes[static_cast<std::size_t>(a)].stays.push_back({locs[static_cast<std::size_t>(at(a, 0, K))].name, 0.0, std::nullopt});
    }
    for (int k = 0; k + 1 < K; ++k) {
      std::map<std::pair<int, int>, std::vector<int>> groups;
      for (int a = 0; a < A; ++a)
        if (at(a, k, K) != at(a, k + 1, K)) groups[{at(a, k, K), at(a, k + 1, K)}].push_back(a);
      for (const auto& [move, members] : groups) {
        cp::Leg leg;
        leg.from = locs[static_cast<std::size_t>(move.first)].name;
        leg.to = locs[static_cast<std::size_t>(move.second)].name;
        double travel = 0;  // slowest mobile member, whole seconds (as the solver rounds)
        for (int a : members) {
          const auto& ag = m_.agents()[static_cast<std::size_t>(a)];
          (ag.mobile ? leg.carriers : leg.carried).push_back(ag.name);
          if (ag.mobile)
            travel = std::max(travel, std::ceil(m_.travelTime(ag.type, LocationId(move.first), LocationId(move.second)).value - 1e-9));
        }
        // Depart as late as possible: whatever reconfiguration precedes the departure gets the most time.
        leg.arrival = tau[static_cast<std::size_t>(k + 1)];
        leg.departure = leg.arrival - travel;
        for (int a : members) {
          auto& stays = routes[static_cast<std::size_t>(a)].stays;
          stays.back().departure = leg.departure;
          stays.push_back({leg.to, leg.arrival, std::nullopt});
        }
        plan.legs.push_back(std::move(leg));
      }
    }
    plan.agents = std::move(routes);
    return plan;
  }

  int layer(TimepointIndex t) const { return layerOf_.at(m_.timepoints()[static_cast<std::size_t>(t.value)].name); }

  const cp::Mission& m_;
  std::vector<std::string> timeline_;
  cp::SemanticOptions options_;
  std::map<std::string, int> layerOf_;
  std::vector<std::uint32_t> choice_;  // agent subset per requirement
  std::vector<int> fixed_, pos_;       // location per (agent, layer); -1 free
};

}  // namespace redplan::test
