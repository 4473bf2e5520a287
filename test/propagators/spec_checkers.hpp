// SPDX-License-Identifier: BSD-3-Clause
// Checkers for the brute-force propagator tests (propagator_check.hpp), written from
// ../shared/spec/semantics.md and not from the propagators' own helpers: the brute force then
// compares a propagator with a second, independent reading of the same formula. Only the data
// structs of propagators/ are shared (they say what the numbers are).
#pragma once

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>
#include <utility>
#include <vector>

#include "propagators/composition_support.hpp"
#include "propagators/flow_feasibility.hpp"
#include "propagators/leg_timing.hpp"
#include "propagators/reliability_bound.hpp"
#include "propagators/route_presence.hpp"
#include "propagators/transport_capacity.hpp"

namespace redplan::test::spec {

using propagators::FlowCheckData;
using propagators::LegTimingData;
using propagators::LinearRow;
using propagators::PresenceData;
using propagators::ReliabilityFactor;
using propagators::TransportData;

/// Composition rows: sum_m coef_m n_m >= bound (support) or <= bound (max-property).
inline bool rowsHold(const std::vector<LinearRow>& rows, const std::vector<int>& n) {
  for (const auto& row : rows) {
    int sum = 0;
    for (std::size_t m = 0; m < row.coef.size(); ++m) sum += row.coef[m] * n[m];
    const bool ok = row.atLeast ? sum >= row.bound : sum <= row.bound;
    if (!ok) return false;
  }
  return true;
}

/// §1 Reliability: survival of one instance over [ts, te], S(te)/S(ts) for the PDF models
/// (exponential S(t) = exp(-lambda t), Weibull S(t) = exp(-(t/eta)^beta)); a constant model keeps
/// 1 - p (ReliabilityFactor::p is the failure probability).
inline double conditionalSurvival(const ReliabilityFactor& f, double ts, double te) {
  auto survivalAt = [&](double t) {
    if (f.failureKind == 1) return std::exp(-f.lambda * t);
    return std::exp(-std::pow(t / f.eta, f.beta));
  };
  if (f.failureKind == 0) return 1.0 - f.p;
  return survivalAt(te) / survivalAt(ts);
}

/// §1: R(A, F) = prod_i rsub(req_i, avl_i, p_i), rsub(r, n, p) = 1 - (1 - p^r)^(n/r) if n >= r else 0.
inline double reliability(const std::vector<ReliabilityFactor>& factors, const std::vector<int>& counts, double ts, double te) {
  double product = 1.0;
  for (const auto& f : factors) {
    int available = 0;
    for (std::size_t m = 0; m < counts.size(); ++m) available += f.perType[m] * counts[m];
    const double p = conditionalSurvival(f, ts, te);
    const int r = f.required;
    product *= available >= r ? 1.0 - std::pow(1.0 - std::pow(p, r), double(available) / double(r)) : 0.0;
  }
  return product;
}

/// r = floor(K R), with the documented guard of 1e-9 (propagators/reliability_bound.hpp) so that
/// values such as K 0.95^2 that are exact in decimal do not floor one below.
inline int scaledReliability(const std::vector<ReliabilityFactor>& factors, const std::vector<int>& counts, double ts,
                      double te, int resolution) {
  return static_cast<int>(std::floor(resolution * reliability(factors, counts, ts, te) + 1e-9));
}

/// §1 and §3.4 for the gap between layers k and k+1: every group of agents making the same leg
/// l -> l' needs the travel time of its slowest mobile member plus the reconfiguration rho at l.
/// The coalition structure of a group: members that arrived at l on the same leg (same gap, same
/// origin) form one coalition, an agent that never moved is a coalition of its own unless it starts
/// docked (LegTimingData::startGroup: the unmoved agents of one start group are one); one coalition
/// only means nothing is reconfigured (rho = 0). Paper: rho = t_a |CS| + t_b |G|; upstream
/// (reference §6.2): the sum over source coalitions B of t_a + t_b |G n B|.
inline long long neededGap(const LegTimingData& d, const std::vector<std::vector<int>>& pos) {
  const int k = d.layer;
  struct Arrival {
    int gap, from, to, loner;
    bool operator<(const Arrival& o) const {
      return std::tie(gap, from, to, loner) < std::tie(o.gap, o.from, o.to, o.loner);
    }
  };
  std::map<std::pair<int, int>, std::vector<int>> groups;  // (l, l') -> members
  for (int a = 0; a < static_cast<int>(pos.size()); ++a)
    if (pos[a][k] != pos[a][k + 1]) groups[{pos[a][k], pos[a][k + 1]}].push_back(a);
  long long need = 0;
  for (const auto& [leg, members] : groups) {
    int travel = 0;
    for (int a : members)
      if (d.mobile[a]) travel = std::max(travel, d.travel[d.type[a]][leg.first * d.locations + leg.second]);
    std::map<Arrival, int> coalitions;  // arrival -> members of G in it
    for (int a : members) {
      // An agent that never moved is on its own, or in its docked start group (<start-coalition/>).
      const bool docked = static_cast<std::size_t>(a) < d.startGroup.size() && d.startGroup[a] >= 0;
      Arrival arrival{-1, -1, -1, docked ? -2 - d.startGroup[a] : a};
      for (int j = k - 1; j >= 0; --j)
        if (pos[a][j] != pos[a][j + 1]) {
          arrival = Arrival{j, pos[a][j], pos[a][j + 1], -1};
          break;
        }
      ++coalitions[arrival];
    }
    double rho = 0;
    if (coalitions.size() > 1) {
      if (d.upstreamFormula)
        for (const auto& [arrival, inG] : coalitions) rho += d.coalitionSeconds + d.agentSeconds * inG;
      else
        rho = d.coalitionSeconds * double(coalitions.size()) + d.agentSeconds * double(members.size());
    }
    need = std::max(need, travel + static_cast<long long>(std::ceil(rho)));
  }
  return need;
}

/// §3.4 per leg and capacity dimension: the demand of the agents making the leg is at most the
/// capacity of the agents making it.
inline bool capacityHolds(const TransportData& d, const std::vector<int>& from, const std::vector<int>& to) {
  for (int l = 0; l < d.locations; ++l)
    for (int l2 = 0; l2 < d.locations; ++l2) {
      if (l == l2) continue;
      for (std::size_t dim = 0; dim < d.demand.size(); ++dim) {
        int demand = 0, capacity = 0;
        for (std::size_t a = 0; a < from.size(); ++a)
          if (from[a] == l && to[a] == l2) {
            demand += d.demand[dim][a];
            capacity += d.capacity[dim][a];
          }
        if (demand > capacity) return false;
      }
    }
  return true;
}

/// §3.2: an agent that serves requirement r is at r's location on every layer r spans.
inline bool presentWhereServing(const PresenceData& d, const std::vector<int>& serves, const std::vector<int>& pos) {
  for (std::size_t r = 0; r < serves.size(); ++r)
    for (int k = d.first[r]; serves[r] == 1 && k <= d.last[r]; ++k)
      if (pos[k] != d.location[r]) return false;
  return true;
}

/// §4: E = sum over agents taking part of P(a) H, scaled and floored (guard 1e-7, energy_bound.hpp).
inline int scaledEnergy(double scale, const std::vector<double>& power, const std::vector<int>& used, int h) {
  double watts = 0;
  for (std::size_t a = 0; a < power.size(); ++a) watts += used[a] == 1 ? power[a] : 0.0;
  return static_cast<int>(std::floor(scale * watts * h + 1e-7));
}


/// §3.2 and §3.4 for the transport flow check: every immobile agent starts where it starts, stays
/// at a requirement's location over the layers of every requirement it is assigned to, and on
/// every leg (gap k, l -> l') the immobile agents making it need (demand, at least 1 each) no more
/// than the mobile agents making it carry, in total and per limit class. Positions are row-major
/// (agent x layer); `assigned` follows data.boolAgent.
inline bool immobileAgentsCarried(const FlowCheckData& d, const std::vector<int>& mobile,
                                  const std::vector<int>& immobile, const std::vector<int>& assigned) {
  const int K = d.layers;
  auto at = [K](const std::vector<int>& pos, int agent, int k) { return pos[agent * K + k]; };
  for (int i = 0; i < d.immobileCount(); ++i)
    if (at(immobile, i, 0) != d.immobileStart[i]) return false;
  for (std::size_t j = 0; j < assigned.size(); ++j)
    for (int k = d.boolFirst[j]; assigned[j] == 1 && k <= d.boolLast[j]; ++k)
      if (at(immobile, d.boolAgent[j], k) != d.boolLocation[j]) return false;
  for (int k = 0; k + 1 < K; ++k)
    for (int l = 0; l < d.locations; ++l)
      for (int l2 = 0; l2 < d.locations; ++l2) {
        if (l == l2) continue;
        auto onLeg = [&](const std::vector<int>& pos, int agent) { return at(pos, agent, k) == l && at(pos, agent, k + 1) == l2; };
        int need = 0, capacity = 0;
        for (int i = 0; i < d.immobileCount(); ++i) need += onLeg(immobile, i) ? std::max(1, d.immobileSize[i]) : 0;
        for (int m = 0; m < d.mobileCount(); ++m) capacity += onLeg(mobile, m) ? d.mobileCapacity[m] : 0;
        if (need > capacity) return false;
        for (int c = 0; c < d.classes; ++c) {
          int items = 0, limit = 0;
          for (int i = 0; i < d.immobileCount(); ++i) items += onLeg(immobile, i) && d.immobileClass[i] == c ? 1 : 0;
          for (int m = 0; m < d.mobileCount(); ++m) limit += onLeg(mobile, m) ? d.mobileClassCapacity[c][m] : 0;
          if (items > limit) return false;
        }
      }
  return true;
}

}  // namespace redplan::test::spec
