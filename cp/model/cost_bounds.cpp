// SPDX-License-Identifier: BSD-3-Clause
// Horizon and power lower bounds of the energy term (see the header).
#include "cp/model/cost_bounds.hpp"

#include <gecode/minimodel.hh>

#include <algorithm>
#include <cmath>

#include "cp/model/mission_vars.hpp"

namespace redplan::cp {

using namespace Gecode;

namespace {

/// A square travel table over the locations (row-major), indexed by location pairs.
struct TravelTable {
  std::size_t L;
  std::vector<long long> d;
  TravelTable(std::size_t locations, long long fill) : L(locations), d(locations * locations, fill) {}
  long long& at(std::size_t from, std::size_t to) { return d[from * L + to]; }

  /// Shortest-path closure (Floyd-Warshall; a handful of locations). The distances need not
  /// satisfy the triangle inequality (legacy Mercator, rounding), so several legs may be faster
  /// than one; the closure stays a lower bound either way.
  void close() {
    for (std::size_t k = 0; k < L; ++k)
      for (std::size_t i = 0; i < L; ++i)
        for (std::size_t j = 0; j < L; ++j) at(i, j) = std::min(at(i, j), at(i, k) + at(k, j));
  }
};

}  // namespace

std::vector<std::vector<int>> travelClosureSeconds(const ModelInstance& in) {
  const std::size_t L = in.locations.size();
  // Legs of an immobile agent take at least the travel of some carrier type on that leg.
  TravelTable carried(L, kUnreachableSeconds);
  std::vector<TravelTable> perType;
  for (int t = 0; t < in.typeCount(); ++t) {
    TravelTable& d = perType.emplace_back(L, kUnreachableSeconds);
    const auto& ty = in.types[static_cast<std::size_t>(t)];
    for (std::size_t a = 0; a < L; ++a) {
      d.at(a, a) = 0;
      if (!ty.mobile) continue;
      for (std::size_t b = 0; b < L; ++b) {
        const long long s =
            std::min<long long>(in.travelSeconds(t, static_cast<int>(a), static_cast<int>(b)), kUnreachableSeconds);
        d.at(a, b) = s;
        if (ty.capacity > 0) carried.at(a, b) = std::min(carried.at(a, b), s);
      }
    }
  }
  for (std::size_t a = 0; a < L; ++a) carried.at(a, a) = 0;
  for (std::size_t t = 0; t < in.types.size(); ++t)
    if (!in.types[t].mobile) perType[t] = carried;
  std::vector<std::vector<int>> out;
  for (auto& d : perType) {
    d.close();
    std::vector<int> row(d.d.size());
    for (std::size_t x = 0; x < d.d.size(); ++x) row[x] = static_cast<int>(std::min<long long>(d.d[x], kUnreachableSeconds));
    out.push_back(std::move(row));
  }
  return out;
}

std::vector<std::vector<int>> earliestArrivalSeconds(const ModelInstance& in) {
  const std::size_t L = in.locations.size();
  const auto perType = travelClosureSeconds(in);
  std::vector<std::vector<int>> out;
  for (int a = 0; a < in.agentCount(); ++a) {
    const auto& d = perType[static_cast<std::size_t>(in.agent(a).type)];
    const auto from = d.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(in.agent(a).start) * L);
    out.emplace_back(from, from + static_cast<std::ptrdiff_t>(L));
  }
  return out;
}

std::vector<int> requirementStartBounds(const ModelInstance& in, const std::vector<std::vector<int>>& arrival) {
  std::vector<int> out;
  for (const auto& req : in.requirements) {
    if (req.start || req.compositions.empty()) {
      out.push_back(0);
      continue;
    }
    // Arrivals at the requirement's location per type, sorted: the j-th serves j agents.
    std::vector<std::vector<int>> sorted(in.types.size());
    for (int a = 0; a < in.agentCount(); ++a)
      sorted[static_cast<std::size_t>(in.agent(a).type)].push_back(
          arrival[static_cast<std::size_t>(a)][static_cast<std::size_t>(req.location)]);
    for (auto& v : sorted) std::sort(v.begin(), v.end());
    long long best = kUnreachableSeconds;
    for (const auto& c : req.compositions) {
      long long need = 0;
      for (std::size_t t = 0; t < c.size(); ++t) {
        const auto n = static_cast<std::size_t>(std::max(0, c[t]));
        if (n == 0) continue;
        const auto& v = sorted[t];
        need = std::max<long long>(need, n <= v.size() ? v[n - 1] : kUnreachableSeconds);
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
  long long best = 0;
  for (int k = 0; k < in.layerCount(); ++k) {
    std::vector<long long> here(in.locations.size(), 0);
    for (int r = 0; r < in.requirementCount(); ++r) {
      const auto& req = in.requirement(r);
      if (req.start || !in.activeAt(r, k)) continue;
      auto& h = here[static_cast<std::size_t>(req.location)];
      h = std::max<long long>(h, p[static_cast<std::size_t>(r)]);
    }
    long long sum = 0;
    for (auto h : here) sum += h;
    best = std::max(best, sum);
  }
  return best;
}

void postArrivalBounds(Home home, const MissionVars& m) {
  const auto& in = m.instance();
  const int R = in.requirementCount(), T = in.typeCount(), A = in.agentCount();
  const int K = in.layerCount(), L = in.locationCount();
  const int cap = std::max(0, in.horizonMax) + 1;  // "unreachable" clipped: times >= cap fails
  const auto arrival = earliestArrivalSeconds(in);
  auto arrivalAt = [&](int a, int l) { return arrival[static_cast<std::size_t>(a)][static_cast<std::size_t>(l)]; };
  // Requirement starts: statically from the compositions, dynamically from the counts.
  const auto startLb = requirementStartBounds(in, arrival);
  for (int r = 0; r < R; ++r) {
    const auto& req = in.requirement(r);
    if (req.start) continue;
    IntVar ts = m.times()[req.from];
    if (const int lb = startLb[static_cast<std::size_t>(r)]; lb > 0)
      rel(home, ts, IRT_GQ, std::min(cap, lb), Reify(m.satisfied()[r], RM_IMP));
    for (int t = 0; t < T; ++t) {
      std::vector<int> v;
      for (int a = 0; a < A; ++a)
        if (in.agent(a).type == t) v.push_back(arrivalAt(a, req.location));
      std::sort(v.begin(), v.end());
      for (std::size_t j = 0; j < v.size(); ++j) {
        if (v[j] <= 0 || (j > 0 && v[j] == v[j - 1])) continue;
        rel(home, ts, IRT_GQ, std::min(cap, v[j]), Reify(expr(home, m.count(r, t) >= static_cast<int>(j + 1)), RM_IMP));
      }
    }
  }
  // Every agent's position at every layer: tau(layer k) >= earliest arrival there (unless legs may
  // span layers: the position is then where the agent is going, not where it has arrived).
  for (int a = 0; a < A && !in.transitLegs; ++a) {
    IntArgs e;
    bool any = false;
    for (int l = 0; l < L; ++l) {
      const int v = std::min(cap, arrivalAt(a, l));
      e << v;
      any = any || v > 0;
    }
    if (!any) continue;
    for (int k = 1; k < K; ++k) {
      IntVar when = expr(home, element(e, m.position(a, k)));
      rel(home, m.layerTime(k) >= when);
    }
  }
  // (Pairwise layer bounds tau_j - tau_i >= closure(pos_i, pos_j) for every agent were measured
  // too: 3000 element constraints on the paper mission cost 5x the nodes per second and moved
  // no bound, so they are not posted.)
}

IntVar postPowerFloor(Home home, const MissionVars& m) {
  const auto& in = m.instance();
  const int R = in.requirementCount(), T = in.typeCount(), A = in.agentCount();
  // f = sum floor(P) used; per layer, the locations' largest requirement powers fit in f.
  const auto w = floorPowerWatts(in);
  IntArgs wa;
  long long total = 0;
  for (int a = 0; a < A; ++a) {
    const int wt = w[static_cast<std::size_t>(in.agent(a).type)];
    wa << wt;
    total += wt;
  }
  IntVar f(home, 0, static_cast<int>(std::min<long long>(total, Int::Limits::max)));
  linear(home, wa, m.used(), IRT_EQ, f);
  const auto pLb = requirementPowerBounds(in);
  std::vector<IntVar> reqPower(static_cast<std::size_t>(R));
  IntArgs tw(w);
  for (int r = 0; r < R; ++r) {
    if (in.requirement(r).start) continue;
    IntVarArgs cnt;
    for (int t = 0; t < T; ++t) cnt << m.count(r, t);
    IntVar p(home, 0, f.max());
    linear(home, tw, cnt, IRT_EQ, p);
    rel(home, p >= pLb[static_cast<std::size_t>(r)] * m.satisfied()[r]);
    reqPower[static_cast<std::size_t>(r)] = p;
  }
  for (int k = 0; k < in.layerCount(); ++k) {
    IntVarArgs perLocation;
    for (int l = 0; l < in.locationCount(); ++l) {
      IntVarArgs here;
      for (int r = 0; r < R; ++r) {
        const auto& req = in.requirement(r);
        if (!req.start && req.location == l && in.activeAt(r, k)) here << reqPower[static_cast<std::size_t>(r)];
      }
      if (here.size() == 1) perLocation << here[0];
      else if (here.size() > 1) perLocation << expr(home, max(here));
    }
    if (perLocation.size() > 0) linear(home, perLocation, IRT_LQ, f);
  }
  return f;
}

}  // namespace redplan::cp
