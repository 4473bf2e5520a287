// SPDX-License-Identifier: BSD-3-Clause
// Shared travel and the fleet profile (see the header).
#include "cp/model/fleet_bounds.hpp"

#include <gecode/minimodel.hh>

#include <algorithm>
#include <cmath>
#include <map>

#include "cp/model/cost_bounds.hpp"
#include "cp/model/mission_vars.hpp"
#include "cp/model/visit_bounds.hpp"
#include "flow/min_cost_flow.hpp"
#include "propagators/reliability_bound.hpp"

namespace redplan::cp {

using namespace Gecode;

namespace {

/// The shortest a requirement may last [s] (as the model posts it: min-activity, at least 1 s).
long long minActivitySeconds(const ModelInstance& in) {
  return std::max(1LL, static_cast<long long>(std::ceil(in.options.semantics.minActivitySeconds - 1e-9)));
}

/// Compositions of r that fit the pools (every type t at most pool[t]).
std::vector<const std::vector<int>*> fitting(const ModelRequirement& q, const std::vector<int>& pool) {
  std::vector<const std::vector<int>*> out;
  for (const auto& c : q.compositions) {
    bool ok = true;
    for (std::size_t t = 0; ok && t < c.size(); ++t) ok = c[t] <= pool[t];
    if (ok) out.push_back(&c);
  }
  return out;
}

/// The carrier-visit routing floor over the time floors of one pool (cp/model/visit_bounds.hpp).
long long routedHorizon(const ModelInstance& in, const std::vector<int>& pool,
                        const std::vector<std::vector<const std::vector<int>*>>& fit, const TimeFloors& floors,
                        const std::vector<std::vector<int>>& closure, long long& budget,
                        std::map<std::vector<long long>, long long>* memo) {
  const VisitRouting routing{pool, floors.earliest, floors.tail, floors.earliest.back(), &closure};
  return visitHorizonFloor(in, carrierVisits(in, fit, floors.duration), routing, budget, 10, memo);
}

bool profileApplies(const ModelInstance& in) {
  const auto& sem = in.options.semantics;
  return in.options.fleetBound && !sem.allowPartial && sem.alpha >= 0 && safetyCostCoefficient(in) <= 0;
}

}  // namespace

double energyScale(const ModelInstance& in) {
  return std::abs(in.options.semantics.alpha) * in.options.costResolution / (3.6e6 * std::max(1e-12, in.eMaxKwh));
}

int safetyCostCoefficient(const ModelInstance& in) {
  return static_cast<int>(std::lround(in.options.semantics.epsilon * in.options.costResolution / in.options.safetyResolution));
}

std::vector<SharedTravel> sharedTravel(const ModelInstance& in, const std::vector<int>& usedPool, long long& budget) {
  const int R = in.requirementCount(), L = in.locationCount();
  const auto closure = travelClosureSeconds(in);
  const auto all = in.agentsPerType();
  const long long cap = static_cast<long long>(std::max(0, in.horizonMax)) + 1;
  std::vector<std::vector<const std::vector<int>*>> fitAll, fitUsed;
  for (const auto& q : in.requirements) {
    fitAll.push_back(fitting(q, all));
    fitUsed.push_back(fitting(q, usedPool));
  }
  std::vector<SharedTravel> out;
  for (int r1 = 0; r1 < R && budget > 0; ++r1)
    for (int r2 = 0; r2 < R && budget > 0; ++r2) {
      const auto& q1 = in.requirement(r1);
      const auto& q2 = in.requirement(r2);
      if (r1 == r2 || q1.location == q2.location || in.layerOf(q1.to) > in.layerOf(q2.from)) continue;
      // Agents of a start requirement need not be used: only the whole pool forces sharing then.
      const bool withStart = q1.start || q2.start;
      const auto& pool = withStart ? all : usedPool;
      const auto& c1s = q1.start ? fitAll[static_cast<std::size_t>(r1)] : fitUsed[static_cast<std::size_t>(r1)];
      const auto& c2s = q2.start ? fitAll[static_cast<std::size_t>(r2)] : fitUsed[static_cast<std::size_t>(r2)];
      if (c1s.empty() || c2s.empty()) continue;  // no plan satisfies both: nothing to say here
      long long best = cap;
      const std::size_t link = static_cast<std::size_t>(q1.location * L + q2.location);
      for (const auto* c1 : c1s) {
        for (const auto* c2 : c2s) {
          --budget;
          long long need = 0;
          for (std::size_t t = 0; t < c1->size(); ++t)
            if ((*c1)[t] + (*c2)[t] > pool[t]) need = std::max<long long>(need, closure[t][link]);
          best = std::min(best, need);
          if (best == 0) break;
        }
        if (best == 0) break;
      }
      if (best > 0) out.push_back({r1, r2, static_cast<int>(std::min(best, cap))});
    }
  return out;
}


namespace {

/// Classes of types an agent of which may replace one another here: each type, all mobile
/// types, all immobile types (a composition alternative between types counts in the class).
std::vector<std::vector<int>> agentClasses(const ModelInstance& in) {
  std::vector<std::vector<int>> classes;
  std::vector<int> mobile, immobile;
  for (int t = 0; t < in.typeCount(); ++t) {
    classes.push_back({t});
    (in.types[static_cast<std::size_t>(t)].mobile ? mobile : immobile).push_back(t);
  }
  if (mobile.size() > 1) classes.push_back(mobile);
  if (immobile.size() > 1) classes.push_back(immobile);
  return classes;
}

long long classSize(const std::vector<int>& c, const std::vector<int>& cls) {
  long long n = 0;
  for (int t : cls) n += c[static_cast<std::size_t>(t)];
  return n;
}

/// Per class and location: the agents that the non-start requirements active at layer k hold
/// there (the least any of their fitting compositions has of the class).
std::vector<std::vector<long long>> heldAt(const ModelInstance& in, int k, const std::vector<std::vector<int>>& classes,
                                           const std::vector<std::vector<const std::vector<int>*>>& fit) {
  std::vector<std::vector<long long>> occ(classes.size(), std::vector<long long>(static_cast<std::size_t>(in.locationCount()), 0));
  for (int r = 0; r < in.requirementCount(); ++r) {
    const auto& q = in.requirement(r);
    if (q.start || !in.activeAt(r, k) || fit[static_cast<std::size_t>(r)].empty()) continue;
    for (std::size_t s = 0; s < classes.size(); ++s) {
      long long least = -1;
      for (const auto* c : fit[static_cast<std::size_t>(r)]) {
        const long long n = classSize(*c, classes[s]);
        least = least < 0 ? n : std::min(least, n);
      }
      auto& o = occ[s][static_cast<std::size_t>(q.location)];
      o = std::max(o, least);
    }
  }
  return occ;
}

}  // namespace

std::vector<LayerFact> occupancyTravel(const ModelInstance& in, const std::vector<int>& usedPool, long long& budget) {
  const int R = in.requirementCount(), L = in.locationCount(), K = in.layerCount();
  const auto closure = travelClosureSeconds(in);
  const long long cap = static_cast<long long>(std::max(0, in.horizonMax)) + 1;
  const auto classes = agentClasses(in);
  std::vector<std::vector<const std::vector<int>*>> fit;
  for (const auto& q : in.requirements) fit.push_back(fitting(q, usedPool));
  std::vector<LayerFact> out;
  for (int k = 0; k < K && budget > 0; ++k) {
    // Per class and location: agents that requirements active at layer k hold there.
    const auto occ = heldAt(in, k, classes, fit);
    bool anyone = false;
    for (const auto& o : occ) anyone = anyone || std::any_of(o.begin(), o.end(), [](long long n) { return n > 0; });
    if (!anyone) continue;
    for (int r2 = 0; r2 < R && budget > 0; ++r2) {
      const auto& q2 = in.requirement(r2);
      if (q2.start || in.layerOf(q2.from) <= k || fit[static_cast<std::size_t>(r2)].empty()) continue;
      const int l2 = q2.location;
      long long weight = cap;
      for (const auto* c2 : fit[static_cast<std::size_t>(r2)]) {
        long long w = 0;
        for (std::size_t s = 0; s < classes.size(); ++s) {
          --budget;
          const auto& cls = classes[s];
          long long pool = 0, held = 0;
          for (int t : cls) pool += usedPool[static_cast<std::size_t>(t)];
          std::vector<std::pair<long long, long long>> from;  // (travel, agents held there)
          for (int l = 0; l < L; ++l) {
            const long long o = occ[s][static_cast<std::size_t>(l)];
            if (l == l2 || o == 0) continue;
            held += o;
            long long d = cap;
            for (int t : cls) d = std::min<long long>(d, closure[static_cast<std::size_t>(t)][static_cast<std::size_t>(l * L + l2)]);
            from.emplace_back(d, o);
          }
          // Agents r2 cannot take without one of them travelling from where it is held at k.
          long long excess = classSize(*c2, cls) - (pool - held);
          if (excess <= 0) continue;
          std::sort(from.begin(), from.end());
          for (const auto& [d, o] : from) {  // the excess-th nearest held agent
            if (excess <= o) {
              w = std::max(w, d);
              break;
            }
            excess -= o;
          }
        }
        weight = std::min(weight, w);
        if (weight == 0) break;
      }
      if (weight > 0) out.push_back({k, in.layerOf(q2.from), static_cast<int>(std::min(weight, cap))});
    }
  }
  return out;
}

std::vector<LayerFact> transportTravel(const ModelInstance& in, const std::vector<int>& usedPool, long long& budget,
                                       std::map<std::vector<long long>, long long>* memo) {
  const int L = in.locationCount(), K = in.layerCount();
  const auto closure = travelClosureSeconds(in);
  const auto classes = agentClasses(in);
  std::vector<std::vector<const std::vector<int>*>> fit;
  for (const auto& q : in.requirements) fit.push_back(fitting(q, usedPool));
  // Supply changes only where a requirement ends, demand only where one starts: later supply
  // layers and earlier demand layers give the same or stronger facts.
  std::vector<char> ends(static_cast<std::size_t>(K), 0), starts(static_cast<std::size_t>(K), 0);
  for (const auto& q : in.requirements)
    if (!q.start) {
      ends[static_cast<std::size_t>(in.layerOf(q.to))] = 1;
      starts[static_cast<std::size_t>(in.layerOf(q.from))] = 1;
    }
  std::vector<std::vector<std::vector<long long>>> held;
  for (int k = 0; k < K; ++k) held.push_back(heldAt(in, k, classes, fit));
  std::vector<LayerFact> out;
  for (std::size_t s = 0; s < classes.size(); ++s) {
    const auto& cls = classes[s];
    long long pool = 0;
    for (int t : cls) pool += usedPool[static_cast<std::size_t>(t)];
    std::vector<long long> dist(static_cast<std::size_t>(L * L), kUnreachableSeconds);
    for (int t : cls)
      for (std::size_t x = 0; x < dist.size(); ++x) dist[x] = std::min<long long>(dist[x], closure[static_cast<std::size_t>(t)][x]);
    for (int k = 0; k < K && budget > 0; ++k) {
      if (!ends[static_cast<std::size_t>(k)]) continue;
      const auto& supply = held[static_cast<std::size_t>(k)][s];
      long long free = pool;
      for (long long n : supply) free -= n;
      if (free < 0) continue;  // the pool cannot hold them: other bounds fail this vector
      for (int k2 = k + 1; k2 < K && budget > 0; ++k2) {
        if (!starts[static_cast<std::size_t>(k2)]) continue;
        const auto& demand = held[static_cast<std::size_t>(k2)][s];
        long long unmet = 0, total = 0;
        for (int l = 0; l < L; ++l) {
          unmet += std::max(0LL, demand[static_cast<std::size_t>(l)] - supply[static_cast<std::size_t>(l)]);
          total += demand[static_cast<std::size_t>(l)];
        }
        if (unmet <= free || total > pool) continue;  // no travel needed (or no plan: other bounds)
        std::vector<long long> key;
        if (memo) {
          key = {free};
          key.insert(key.end(), supply.begin(), supply.end());
          key.insert(key.end(), demand.begin(), demand.end());
          key.insert(key.end(), cls.begin(), cls.end());
          if (auto it = memo->find(key); it != memo->end()) {
            if (it->second > 0) out.push_back({k, k2, static_cast<int>(it->second)});
            continue;
          }
        }
        // The least d such that held agents moving at most d (and the free ones, from anywhere)
        // can meet the demand: every agent at a location at tau(k2) was somewhere at tau(k), and
        // at least supply[l] of them were at l. A bottleneck transportation problem.
        std::vector<long long> cands{0};
        for (int l = 0; l < L; ++l)
          for (int l2 = 0; l2 < L; ++l2)
            if (supply[static_cast<std::size_t>(l)] > 0 && demand[static_cast<std::size_t>(l2)] > 0)
              cands.push_back(dist[static_cast<std::size_t>(l * L + l2)]);
        std::sort(cands.begin(), cands.end());
        cands.erase(std::unique(cands.begin(), cands.end()), cands.end());
        auto feasible = [&](long long d) {
          budget -= static_cast<long long>(L) * L;
          const int src = 2 * L + 1, sink = 2 * L + 2;  // supplies 0..L-1, free L, demands L+1..2L
          flow::MinCostFlow f(2 * L + 3);
          f.addArc(src, L, free, {});
          for (int l = 0; l < L; ++l) {
            if (supply[static_cast<std::size_t>(l)] > 0) f.addArc(src, l, supply[static_cast<std::size_t>(l)], {});
            if (demand[static_cast<std::size_t>(l)] > 0) {
              f.addArc(L + 1 + l, sink, demand[static_cast<std::size_t>(l)], {});
              f.addArc(L, L + 1 + l, total, {});
            }
          }
          for (int l = 0; l < L; ++l)
            for (int l2 = 0; l2 < L; ++l2)
              if (supply[static_cast<std::size_t>(l)] > 0 && demand[static_cast<std::size_t>(l2)] > 0 &&
                  dist[static_cast<std::size_t>(l * L + l2)] <= d)
                f.addArc(l, L + 1 + l2, total, {});
          f.setSupply(src, total);
          f.setSupply(sink, -total);
          return f.run() == flow::FlowStatus::Optimal;
        };
        long long w = 0;
        if (feasible(cands.back())) {
          std::size_t lo = 0, hi = cands.size() - 1;  // cands[hi] feasible
          while (lo < hi) {
            const std::size_t mid = (lo + hi) / 2;
            if (feasible(cands[mid]))
              hi = mid;
            else
              lo = mid + 1;
          }
          w = std::min<long long>(cands[hi], static_cast<long long>(std::max(0, in.horizonMax)) + 1);
        }
        if (memo) memo->emplace(std::move(key), w);
        if (w > 0) out.push_back({k, k2, static_cast<int>(w)});
      }
    }
  }
  return out;
}

TimeFloors timeFloors(const ModelInstance& in, const std::vector<SharedTravel>& facts,
                      const std::vector<LayerFact>& layerFacts) {
  const int K = in.layerCount();
  TimeFloors out;
  struct Edge {
    int to;
    long long w;
  };
  std::vector<std::vector<Edge>> edges(static_cast<std::size_t>(K));
  auto add = [&](int a, int b, long long w) {
    if (w <= 0) return;
    if (a >= b) {  // same layer (or backwards): a positive distance is impossible
      if (a == b) out.feasible = false;
      return;
    }
    edges[static_cast<std::size_t>(a)].push_back({b, w});
  };
  for (const auto& r : in.relations)
    if (r.kind == ModelRelation::Kind::Less) add(in.layerOf(r.lhs), in.layerOf(r.rhs), 1);
  for (const auto& d : in.durations) add(in.layerOf(d.from), in.layerOf(d.to), std::max<long long>(1, d.min));
  const long long act = minActivitySeconds(in);
  for (const auto& q : in.requirements) add(in.layerOf(q.from), in.layerOf(q.to), act);
  for (const auto& f : facts) add(in.layerOf(in.requirement(f.first).to), in.layerOf(in.requirement(f.second).from), f.seconds);
  for (const auto& f : layerFacts) add(f.from, f.to, f.seconds);
  // Absolute floors: a satisfied requirement starts no earlier than its agents can arrive.
  std::vector<long long> absolute(static_cast<std::size_t>(K), 0);
  const auto startLb = requirementStartBounds(in, earliestArrivalSeconds(in));
  for (int r = 0; r < in.requirementCount(); ++r) {
    auto& a = absolute[static_cast<std::size_t>(in.layerOf(in.requirement(r).from))];
    a = std::max<long long>(a, startLb[static_cast<std::size_t>(r)]);
  }
  absolute[0] = 0;  // tau(layer 0) = 0 (a start bound > 0 there makes the model fail anyway)
  auto longest = [&](int source, bool withAbsolute) {
    std::vector<long long> dist(static_cast<std::size_t>(K), 0);
    for (int k = source; k < K; ++k) {
      auto& dk = dist[static_cast<std::size_t>(k)];
      if (withAbsolute) dk = std::max(dk, absolute[static_cast<std::size_t>(k)]);
      if (k + 1 < K) dist[static_cast<std::size_t>(k + 1)] = std::max(dist[static_cast<std::size_t>(k + 1)], dk);
      for (const auto& e : edges[static_cast<std::size_t>(k)])
        dist[static_cast<std::size_t>(e.to)] = std::max(dist[static_cast<std::size_t>(e.to)], dk + e.w);
    }
    return dist;
  };
  out.earliest = longest(0, true);
  if (out.earliest.back() > in.horizonMax) out.feasible = false;
  out.tail.assign(static_cast<std::size_t>(K), 0);
  for (int k = K - 2; k >= 0; --k) {
    auto& t = out.tail[static_cast<std::size_t>(k)];
    t = out.tail[static_cast<std::size_t>(k + 1)];
    for (const auto& e : edges[static_cast<std::size_t>(k)]) t = std::max(t, e.w + out.tail[static_cast<std::size_t>(e.to)]);
  }
  std::vector<std::vector<long long>> from(static_cast<std::size_t>(K));
  for (const auto& q : in.requirements) {
    auto& d = from[static_cast<std::size_t>(in.layerOf(q.from))];
    if (d.empty()) d = longest(in.layerOf(q.from), false);
    out.duration.push_back(d[static_cast<std::size_t>(in.layerOf(q.to))]);
  }
  return out;
}

long long poolHorizonFloor(const ModelInstance& in, const std::vector<int>& pool, bool visits) {
  long long budget = 20'000'000, routeBudget = 400'000'000;
  std::vector<std::vector<const std::vector<int>*>> fit;
  for (const auto& q : in.requirements) {
    fit.push_back(fitting(q, q.start ? in.agentsPerType() : pool));
    if (!q.start && fit.back().empty()) return static_cast<long long>(in.horizonMax) + 1;
  }
  auto layerFacts = occupancyTravel(in, pool, budget);
  for (const auto& f : transportTravel(in, pool, budget)) layerFacts.push_back(f);
  const auto floors = timeFloors(in, sharedTravel(in, pool, budget), layerFacts);
  if (!floors.feasible) return static_cast<long long>(in.horizonMax) + 1;
  if (!visits) return floors.earliest.back();
  return routedHorizon(in, pool, fit, floors, travelClosureSeconds(in), routeBudget, nullptr);
}

FleetProfileTable fleetProfileTable(const ModelInstance& in, int maxEntries) {
  FleetProfileTable table;
  if (!profileApplies(in)) return table;
  const auto all = in.agentsPerType();
  const int T = in.typeCount(), K = in.layerCount();
  // Enumerate the types that draw the most power in all (pool x watts), as many as the entry cap
  // allows; the others count with the least power the requirements need of them.
  std::vector<int> order;
  for (int t = 0; t < T; ++t)
    if (all[static_cast<std::size_t>(t)] > 0 && in.types[static_cast<std::size_t>(t)].powerWatts > 0) order.push_back(t);
  auto total = [&](int t) { return all[static_cast<std::size_t>(t)] * in.types[static_cast<std::size_t>(t)].powerWatts; };
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return total(a) > total(b); });
  long long vectors = 1;
  for (int t : order) {
    if (vectors * (all[static_cast<std::size_t>(t)] + 1) > maxEntries) continue;
    vectors *= all[static_cast<std::size_t>(t)] + 1;
    table.types.push_back(t);
  }
  std::sort(table.types.begin(), table.types.end());
  if (table.types.empty()) return table;
  std::vector<char> enumerated(static_cast<std::size_t>(T), 0);
  for (int t : table.types) enumerated[static_cast<std::size_t>(t)] = 1;
  table.data.scale = energyScale(in);
  table.data.safetyCoef = safetyCostCoefficient(in);
  const int resolution = in.options.safetyResolution;
  const double hMax = std::max(0, in.horizonMax);
  long long budget = 20'000'000;  // composition-pair checks over all vectors (about a second at most)
  long long routeBudget = 400'000'000;  // routing steps over all vectors (about a second at most)
  std::map<std::vector<long long>, long long> routeMemo, transportMemo;
  const auto closure = travelClosureSeconds(in);
  std::vector<int> u(table.types.size(), 0);
  for (long long v = 0; v < vectors; ++v) {
    // u: the v-th vector (mixed radix over the enumerated types).
    long long rest = v;
    std::vector<int> pool = all;
    for (std::size_t i = 0; i < table.types.size(); ++i) {
      const int t = table.types[i];
      u[i] = static_cast<int>(rest % (all[static_cast<std::size_t>(t)] + 1));
      rest /= all[static_cast<std::size_t>(t)] + 1;
      pool[static_cast<std::size_t>(t)] = u[i];
    }
    // Every non-start requirement needs a composition within u; per layer, those active at
    // distinct locations need distinct agents.
    bool possible = true;
    std::vector<std::vector<const std::vector<int>*>> fit;
    for (const auto& q : in.requirements) {
      fit.push_back(fitting(q, q.start ? all : pool));
      if (!q.start && fit.back().empty()) possible = false;
    }
    double otherWatts = 0;  // the non-enumerated types' least power
    for (int k = 0; possible && k < K; ++k) {
      std::vector<std::vector<int>> need(static_cast<std::size_t>(in.locationCount()), std::vector<int>(static_cast<std::size_t>(T), 0));
      std::vector<double> watts(static_cast<std::size_t>(in.locationCount()), 0.0);
      for (int r = 0; r < in.requirementCount(); ++r) {
        const auto& q = in.requirement(r);
        if (q.start || !in.activeAt(r, k)) continue;
        double least = -1;
        auto& n = need[static_cast<std::size_t>(q.location)];
        for (int t = 0; t < T; ++t) {
          int m = Int::Limits::max;
          for (const auto* c : fit[static_cast<std::size_t>(r)]) m = std::min(m, (*c)[static_cast<std::size_t>(t)]);
          n[static_cast<std::size_t>(t)] = std::max(n[static_cast<std::size_t>(t)], m);
        }
        for (const auto* c : fit[static_cast<std::size_t>(r)]) {
          double w = 0;
          for (int t = 0; t < T; ++t)
            if (!enumerated[static_cast<std::size_t>(t)])
              w += std::max(0.0, in.types[static_cast<std::size_t>(t)].powerWatts) * (*c)[static_cast<std::size_t>(t)];
          least = least < 0 ? w : std::min(least, w);
        }
        watts[static_cast<std::size_t>(q.location)] = std::max(watts[static_cast<std::size_t>(q.location)], std::max(0.0, least));
      }
      double layerWatts = 0;
      for (double w : watts) layerWatts += w;
      otherWatts = std::max(otherWatts, layerWatts);
      for (int t = 0; t < T; ++t) {
        long long sum = 0;
        for (const auto& n : need) sum += n[static_cast<std::size_t>(t)];
        if (sum > pool[static_cast<std::size_t>(t)]) possible = false;
      }
    }
    if (!possible) continue;
    auto layerFacts = occupancyTravel(in, pool, budget);
    for (const auto& f : transportTravel(in, pool, budget, &transportMemo)) layerFacts.push_back(f);
    const auto floors = timeFloors(in, sharedTravel(in, pool, budget), layerFacts);
    if (!floors.feasible) continue;
    // The used mobile agents make every carrier visit (cp/model/visit_bounds.hpp).
    const long long horizon = routedHorizon(in, pool, fit, floors, closure, routeBudget, &routeMemo);
    if (horizon > in.horizonMax) continue;
    // SAF ceiling: per requirement its best fitting composition with every count at its cap.
    double saf = 1.0;
    for (int r = 0; r < in.requirementCount(); ++r) {
      const auto& q = in.requirement(r);
      if (q.start || q.reliability.empty()) continue;
      const double ts = static_cast<double>(floors.earliest[static_cast<std::size_t>(in.layerOf(q.from))]);
      const double te = static_cast<double>(floors.earliest[static_cast<std::size_t>(in.layerOf(q.to))]);
      const double dur = static_cast<double>(floors.duration[static_cast<std::size_t>(r)]);
      double best = 0;
      for (const auto* c : fit[static_cast<std::size_t>(r)]) {
        double rel = 1.0;
        for (const auto& f : q.reliability) {
          long long avail = 0;
          for (int t = 0; t < T && t < static_cast<int>(f.perType.size()); ++t) {
            const bool mobile = in.types[static_cast<std::size_t>(t)].psiMobile();
            const int extra = mobile ? in.options.psiMobile : in.options.psiImmobile;
            const int n = std::min({(*c)[static_cast<std::size_t>(t)] + std::max(0, extra), q.maxCount[static_cast<std::size_t>(t)],
                                    pool[static_cast<std::size_t>(t)]});
            avail += static_cast<long long>(f.perType[static_cast<std::size_t>(t)]) * std::max(n, (*c)[static_cast<std::size_t>(t)]);
          }
          rel *= propagators::rsub(f.required, static_cast<int>(std::min<long long>(avail, Int::Limits::max)),
                                   f.survivalUpper(ts, hMax, te, dur));
        }
        best = std::max(best, rel);
      }
      saf = std::min(saf, best);
    }
    propagators::FleetProfileData::Entry e;
    e.used = u;
    double enumeratedWatts = 0;
    for (std::size_t i = 0; i < table.types.size(); ++i)
      enumeratedWatts += std::max(0.0, in.types[static_cast<std::size_t>(table.types[i])].powerWatts) * u[i];
    // A hair below the true sum, so that a different summation order in the model never exceeds it.
    e.watts = (enumeratedWatts + otherWatts) * (1.0 - 1e-9);
    e.horizon = static_cast<int>(std::min<long long>(horizon, Int::Limits::max));
    e.safety = static_cast<int>(std::clamp(std::floor(saf * resolution + 1e-6), 0.0, static_cast<double>(resolution)));
    table.data.entries.push_back(std::move(e));
  }
  return table;
}

void postSharedTravel(Home home, const MissionVars& m, std::vector<propagators::LayerDistanceData::Fact>& facts,
                      BoolVarArgs& active) {
  const auto& in = m.instance();
  if (!in.options.fleetBound) return;
  long long budget = 5'000'000;
  for (const auto& f : sharedTravel(in, in.agentsPerType(), budget)) {
    const auto& q1 = in.requirement(f.first);
    const auto& q2 = in.requirement(f.second);
    BoolVar both = expr(home, m.satisfied()[f.first] && m.satisfied()[f.second]);
    linear(home, IntArgs({1, -1}), IntVarArgs({m.times()[q2.from], m.times()[q1.to]}), IRT_GQ, f.seconds,
           Reify(both, RM_IMP));
    facts.push_back({in.layerOf(q1.to), in.layerOf(q2.from), f.seconds});
    active << both;
  }
}

void postFleetProfile(Home home, const MissionVars& m, IntVar satisfactionTerm) {
  const auto& in = m.instance();
  auto table = fleetProfileTable(in);
  if (table.types.empty()) return;
  if (table.data.entries.empty()) {
    home.fail();  // no used-count vector admits a plan
    return;
  }
  IntVarArgs used;
  for (int t : table.types) {
    BoolVarArgs ofType;
    for (int a = 0; a < in.agentCount(); ++a)
      if (in.agent(a).type == t) ofType << m.used()[a];
    IntVar n(home, 0, ofType.size());
    linear(home, ofType, IRT_EQ, n);
    used << n;
  }
  const int coef = table.data.safetyCoef;
  IntVar z(home, Int::Limits::min, Int::Limits::max);
  linear(home, IntArgs({1, coef, -1}), IntVarArgs({m.energyTerm(), m.safety(), z}), IRT_EQ, 0);
  // Redundant with the cost's definition, but through z the cost sees the joint bound.
  linear(home, IntArgs({1, 1, -1}), IntVarArgs({z, satisfactionTerm, m.cost()}), IRT_EQ, 0);
  propagators::fleetProfile(home, used, m.horizon(), m.safety(), z, std::move(table.data));
}

}  // namespace redplan::cp
