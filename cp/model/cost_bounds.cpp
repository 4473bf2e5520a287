// SPDX-License-Identifier: BSD-3-Clause
// Horizon and power lower bounds of the energy term (see the header).
#include "cp/model/cost_bounds.hpp"

#include <gecode/minimodel.hh>

#include <algorithm>
#include <cmath>

#include "cp/model/mission_model.hpp"
#include "propagators/layer_distance.hpp"

namespace redplan::cp {

using namespace Gecode;

namespace {

/// Shortest-path closure of a travel matrix (Floyd-Warshall; a handful of locations). The
/// distances need not satisfy the triangle inequality (legacy Mercator, rounding), so several
/// legs may be faster than one; the closure stays a lower bound either way.
void closeShortestPaths(std::vector<long long>& d, int L) {
  for (int k = 0; k < L; ++k)
    for (int i = 0; i < L; ++i)
      for (int j = 0; j < L; ++j)
        d[static_cast<std::size_t>(i * L + j)] =
            std::min(d[static_cast<std::size_t>(i * L + j)],
                     d[static_cast<std::size_t>(i * L + k)] + d[static_cast<std::size_t>(k * L + j)]);
}

bool activeAt(const ModelInstance& in, const ModelRequirement& r, int k) {
  return in.layerOf(r.from) <= k && k <= in.layerOf(r.to);
}

}  // namespace

std::vector<std::vector<int>> travelClosureSeconds(const ModelInstance& in) {
  const int L = static_cast<int>(in.locations.size());
  const int T = static_cast<int>(in.types.size());
  // Legs of an immobile agent take at least the travel of some carrier type on that leg.
  std::vector<long long> carried(static_cast<std::size_t>(L * L), kUnreachableSeconds);
  std::vector<std::vector<long long>> perType(static_cast<std::size_t>(T));
  for (int t = 0; t < T; ++t) {
    auto& d = perType[static_cast<std::size_t>(t)];
    d.assign(static_cast<std::size_t>(L * L), kUnreachableSeconds);
    const auto& ty = in.types[static_cast<std::size_t>(t)];
    for (int a = 0; a < L; ++a) {
      d[static_cast<std::size_t>(a * L + a)] = 0;
      if (!ty.mobile) continue;
      for (int b = 0; b < L; ++b) {
        const long long s = std::min<long long>(in.travelSeconds(t, a, b), kUnreachableSeconds);
        d[static_cast<std::size_t>(a * L + b)] = s;
        if (ty.capacity > 0) carried[static_cast<std::size_t>(a * L + b)] = std::min(carried[static_cast<std::size_t>(a * L + b)], s);
      }
    }
  }
  for (int a = 0; a < L; ++a) carried[static_cast<std::size_t>(a * L + a)] = 0;
  for (int t = 0; t < T; ++t)
    if (!in.types[static_cast<std::size_t>(t)].mobile) perType[static_cast<std::size_t>(t)] = carried;
  for (auto& d : perType) closeShortestPaths(d, L);
  std::vector<std::vector<int>> out;
  for (const auto& d : perType) {
    std::vector<int> row(d.size());
    for (std::size_t x = 0; x < d.size(); ++x) row[x] = static_cast<int>(std::min<long long>(d[x], kUnreachableSeconds));
    out.push_back(std::move(row));
  }
  return out;
}

std::vector<std::vector<int>> earliestArrivalSeconds(const ModelInstance& in) {
  const int L = static_cast<int>(in.locations.size());
  const auto perType = travelClosureSeconds(in);
  std::vector<std::vector<int>> out;
  for (const auto& ag : in.agents) {
    const auto& d = perType[static_cast<std::size_t>(ag.type)];
    std::vector<int> row(static_cast<std::size_t>(L));
    for (int l = 0; l < L; ++l) row[static_cast<std::size_t>(l)] = d[static_cast<std::size_t>(ag.start * L + l)];
    out.push_back(std::move(row));
  }
  return out;
}

std::vector<int> requirementStartBounds(const ModelInstance& in, const std::vector<std::vector<int>>& arrival) {
  const int T = static_cast<int>(in.types.size());
  std::vector<int> out;
  for (const auto& req : in.requirements) {
    if (req.start || req.compositions.empty()) {
      out.push_back(0);
      continue;
    }
    // Arrivals at the requirement's location per type, sorted: the j-th serves j agents.
    std::vector<std::vector<int>> sorted(static_cast<std::size_t>(T));
    for (std::size_t a = 0; a < in.agents.size(); ++a)
      sorted[static_cast<std::size_t>(in.agents[a].type)].push_back(arrival[a][static_cast<std::size_t>(req.location)]);
    for (auto& v : sorted) std::sort(v.begin(), v.end());
    long long best = kUnreachableSeconds;
    for (const auto& c : req.compositions) {
      long long need = 0;
      for (int t = 0; t < T; ++t) {
        const int n = c[static_cast<std::size_t>(t)];
        if (n <= 0) continue;
        const auto& v = sorted[static_cast<std::size_t>(t)];
        need = std::max<long long>(need, n <= static_cast<int>(v.size()) ? v[static_cast<std::size_t>(n - 1)] : kUnreachableSeconds);
      }
      best = std::min(best, need);
    }
    out.push_back(static_cast<int>(best));
  }
  return out;
}

std::vector<int> floorPowerWatts(const ModelInstance& in) {
  std::vector<int> out;
  for (const auto& t : in.types) out.push_back(static_cast<int>(std::floor(std::max(0.0, t.powerWatts) + 1e-9)));
  return out;
}

std::vector<int> requirementPowerBounds(const ModelInstance& in) {
  const auto w = floorPowerWatts(in);
  std::vector<int> out;
  for (const auto& req : in.requirements) {
    long long best = req.start || req.compositions.empty() ? 0 : Int::Limits::max;
    if (!req.start)
      for (const auto& c : req.compositions) {
        long long p = 0;
        for (std::size_t t = 0; t < c.size(); ++t) p += static_cast<long long>(c[t]) * w[t];
        best = std::min(best, p);
      }
    out.push_back(static_cast<int>(best));
  }
  return out;
}

long long missionPowerFloor(const ModelInstance& in) {
  const auto p = requirementPowerBounds(in);
  const int K = static_cast<int>(in.layerOrder.size()), L = static_cast<int>(in.locations.size());
  long long best = 0;
  for (int k = 0; k < K; ++k) {
    std::vector<long long> here(static_cast<std::size_t>(L), 0);
    for (std::size_t r = 0; r < in.requirements.size(); ++r) {
      const auto& req = in.requirements[r];
      if (req.start || !activeAt(in, req, k)) continue;
      auto& h = here[static_cast<std::size_t>(req.location)];
      h = std::max<long long>(h, p[r]);
    }
    long long sum = 0;
    for (auto h : here) sum += h;
    best = std::max(best, sum);
  }
  return best;
}

IntVar postCostBounds(MissionModel& m, const IntVarArgs& durations) {
  const auto& in = m.instance();
  const int R = static_cast<int>(in.requirements.size()), T = static_cast<int>(in.types.size());
  const int A = static_cast<int>(in.agents.size()), K = static_cast<int>(in.layerOrder.size());
  const int L = static_cast<int>(in.locations.size());
  const int cap = std::max(0, in.horizonMax) + 1;  // "unreachable" clipped: times >= cap fails
  const auto arrival = earliestArrivalSeconds(in);
  // Requirement starts: statically from the compositions, dynamically from the counts.
  const auto startLb = requirementStartBounds(in, arrival);
  for (int r = 0; r < R; ++r) {
    const auto& req = in.requirements[static_cast<std::size_t>(r)];
    if (req.start) continue;
    IntVar ts = m.times()[req.from];
    if (startLb[static_cast<std::size_t>(r)] > 0)
      rel(m, ts, IRT_GQ, std::min(cap, startLb[static_cast<std::size_t>(r)]), Reify(m.satisfied()[r], RM_IMP));
    for (int t = 0; t < T; ++t) {
      std::vector<int> v;
      for (int a = 0; a < A; ++a)
        if (in.agents[static_cast<std::size_t>(a)].type == t) v.push_back(arrival[static_cast<std::size_t>(a)][static_cast<std::size_t>(req.location)]);
      std::sort(v.begin(), v.end());
      for (std::size_t j = 0; j < v.size(); ++j) {
        if (v[j] <= 0 || (j > 0 && v[j] == v[j - 1])) continue;
        rel(m, ts, IRT_GQ, std::min(cap, v[j]), Reify(expr(m, m.count(r, t) >= static_cast<int>(j + 1)), RM_IMP));
      }
    }
  }
  // Every agent's position at every layer (layered formulation only).
  if (in.options.formulation != RouteFormulation::Visits && m.positions().size() == A * K) {
    for (int a = 0; a < A; ++a) {
      IntArgs e;
      bool any = false;
      for (int l = 0; l < L; ++l) {
        const int v = std::min(cap, arrival[static_cast<std::size_t>(a)][static_cast<std::size_t>(l)]);
        e << v;
        any = any || v > 0;
      }
      if (!any) continue;
      for (int k = 1; k < K; ++k) {
        IntVar when = expr(m, element(e, m.position(a, k)));
        rel(m, m.times()[in.layerOrder[static_cast<std::size_t>(k)]] >= when);
      }
    }
    // Agent sequencing: an agent serving r1 and then r2 (at another location, r2 starting at or
    // after r1's last layer) travels between them, so tau(r2.from) - tau(r1.to) >= its shortest
    // travel l1 -> l2. Once assignments are fixed this bounds the horizon before any route is
    // branched; the per-gap leg timing only sees travel between consecutive fixed positions.
    if (in.options.agentSequencing) {
      const auto closure = travelClosureSeconds(in);
      propagators::LayerDistanceData facts;
      BoolVarArgs factBools;
      for (int a = 0; a < A; ++a) {
        const auto& d = closure[static_cast<std::size_t>(in.agents[static_cast<std::size_t>(a)].type)];
        for (int r1 = 0; r1 < R; ++r1)
          for (int r2 = 0; r2 < R; ++r2) {
            const auto& q1 = in.requirements[static_cast<std::size_t>(r1)];
            const auto& q2 = in.requirements[static_cast<std::size_t>(r2)];
            if (r1 == r2 || q1.location == q2.location || in.layerOf(q1.to) > in.layerOf(q2.from)) continue;
            const int travel = std::min(cap, d[static_cast<std::size_t>(q1.location * L + q2.location)]);
            if (travel <= 0) continue;
            BoolVar both = expr(m, m.assigned(r1, a) && m.assigned(r2, a));
            linear(m, IntArgs({1, -1}), IntVarArgs({m.times()[q2.from], m.times()[q1.to]}), IRT_GQ, travel,
                   Reify(both, RM_IMP));
            facts.facts.push_back({in.layerOf(q1.to), in.layerOf(q2.from), travel});
            factBools << both;
          }
      }
      // The same facts bound the durations that contain them (the reliability bound reads those).
      if (factBools.size() > 0 && durations.size() == R) {
        for (const auto& q : in.requirements) facts.intervals.emplace_back(in.layerOf(q.from), in.layerOf(q.to));
        propagators::layerDistance(m, m.gaps(), factBools, durations, std::move(facts));
      }
    }
    // (Pairwise layer bounds tau_j - tau_i >= closure(pos_i, pos_j) for every agent were measured
    // too: 3000 element constraints on the paper mission cost 5x the nodes per second and moved
    // no bound, so they are not posted.)
  }
  // Power floor: f = sum floor(P) used; per layer, the locations' largest requirement powers fit in f.
  const auto w = floorPowerWatts(in);
  IntArgs wa;
  long long total = 0;
  for (int a = 0; a < A; ++a) {
    wa << w[static_cast<std::size_t>(in.agents[static_cast<std::size_t>(a)].type)];
    total += w[static_cast<std::size_t>(in.agents[static_cast<std::size_t>(a)].type)];
  }
  IntVar f(m, 0, static_cast<int>(std::min<long long>(total, Int::Limits::max)));
  linear(m, wa, m.used(), IRT_EQ, f);
  const auto pLb = requirementPowerBounds(in);
  std::vector<IntVar> reqPower(static_cast<std::size_t>(R));
  IntArgs tw(w);
  for (int r = 0; r < R; ++r) {
    const auto& req = in.requirements[static_cast<std::size_t>(r)];
    if (req.start) continue;
    IntVarArgs cnt;
    for (int t = 0; t < T; ++t) cnt << m.count(r, t);
    IntVar p(m, 0, f.max());
    linear(m, tw, cnt, IRT_EQ, p);
    rel(m, p >= pLb[static_cast<std::size_t>(r)] * m.satisfied()[r]);
    reqPower[static_cast<std::size_t>(r)] = p;
  }
  for (int k = 0; k < K; ++k) {
    IntVarArgs perLocation;
    for (int l = 0; l < L; ++l) {
      IntVarArgs here;
      for (int r = 0; r < R; ++r) {
        const auto& req = in.requirements[static_cast<std::size_t>(r)];
        if (!req.start && req.location == l && activeAt(in, req, k)) here << reqPower[static_cast<std::size_t>(r)];
      }
      if (here.size() == 1) perLocation << here[0];
      else if (here.size() > 1) perLocation << expr(m, max(here));
    }
    if (perLocation.size() > 0) linear(m, perLocation, IRT_LQ, f);
  }
  return f;
}

}  // namespace redplan::cp
