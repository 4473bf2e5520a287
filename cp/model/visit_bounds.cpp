// SPDX-License-Identifier: BSD-3-Clause
// Carrier visits and their routing floor of the horizon (see the header).
#include "cp/model/visit_bounds.hpp"

#include <algorithm>
#include <climits>

#include "cp/model/cost_bounds.hpp"

namespace redplan::cp {
namespace {

using Types = std::vector<char>;

bool subset(const Types& a, const Types& b) {
  for (std::size_t t = 0; t < a.size(); ++t)
    if (a[t] && !b[t]) return false;
  return true;
}

bool none(const Types& a) { return std::none_of(a.begin(), a.end(), [](char c) { return c != 0; }); }

/// The mobile types that can be on a leg carrying an agent of immobile type m: some carrier on it
/// has a non-zero limit in every transport class m belongs to, and the leg's capacity is >= m's
/// demand >= 1, so some carrier has capacity. Each rule names a set; the smallest is kept.
Types carriersOf(const ModelInstance& in, int m) {
  const auto& item = in.types[static_cast<std::size_t>(m)];
  const int T = in.typeCount();
  Types best(static_cast<std::size_t>(T), 0);
  for (int t = 0; t < T; ++t) best[static_cast<std::size_t>(t)] = in.types[static_cast<std::size_t>(t)].mobile && in.types[static_cast<std::size_t>(t)].capacity > 0;
  for (std::size_t d = 0; d < item.limitMember.size(); ++d) {
    if (!item.limitMember[d]) continue;
    Types s(static_cast<std::size_t>(T), 0);
    for (int t = 0; t < T; ++t) {
      const auto& car = in.types[static_cast<std::size_t>(t)];
      s[static_cast<std::size_t>(t)] = car.mobile && d < car.limitCapacity.size() && car.limitCapacity[d] > 0;
    }
    if (std::count(s.begin(), s.end(), 1) < std::count(best.begin(), best.end(), 1)) best = s;
  }
  return best;
}

}  // namespace

std::vector<CarrierVisit> carrierVisits(const ModelInstance& in, const std::vector<std::vector<const std::vector<int>*>>& fit,
                                        const std::vector<long long>& duration) {
  const int T = in.typeCount(), L = in.locationCount();
  std::vector<std::vector<int>> startsAt(static_cast<std::size_t>(T), std::vector<int>(static_cast<std::size_t>(L), 0));
  for (const auto& a : in.agents) ++startsAt[static_cast<std::size_t>(a.type)][static_cast<std::size_t>(a.start)];
  std::vector<Types> carriers;
  for (int m = 0; m < T; ++m) carriers.push_back(in.types[static_cast<std::size_t>(m)].mobile ? Types(static_cast<std::size_t>(T), 0) : carriersOf(in, m));
  std::vector<CarrierVisit> out;
  for (int r = 0; r < in.requirementCount(); ++r) {
    const auto& q = in.requirement(r);
    const auto& cs = fit[static_cast<std::size_t>(r)];
    if (q.start || cs.empty()) continue;
    const auto& here = [&](int m) { return startsAt[static_cast<std::size_t>(m)][static_cast<std::size_t>(q.location)]; };
    // A witness of composition c: a type of which c needs more agents than start at the location.
    auto witnessed = [&](const std::vector<int>& c, bool mobile, const Types& eligible) {
      for (int m = 0; m < T; ++m) {
        if (in.types[static_cast<std::size_t>(m)].mobile != mobile || c[static_cast<std::size_t>(m)] <= here(m)) continue;
        if (mobile ? eligible[static_cast<std::size_t>(m)] != 0 : subset(carriers[static_cast<std::size_t>(m)], eligible)) return true;
      }
      return false;
    };
    for (bool mobile : {false, true}) {
      // Candidate eligible sets: one type's (its carriers, or itself), and the union of all witnesses.
      std::vector<Types> candidates;
      Types all(static_cast<std::size_t>(T), 0);
      for (int m = 0; m < T; ++m) {
        if (in.types[static_cast<std::size_t>(m)].mobile != mobile) continue;
        Types e = mobile ? Types(static_cast<std::size_t>(T), 0) : carriers[static_cast<std::size_t>(m)];
        if (mobile) e[static_cast<std::size_t>(m)] = 1;
        for (int t = 0; t < T; ++t) all[static_cast<std::size_t>(t)] |= e[static_cast<std::size_t>(t)];
        candidates.push_back(std::move(e));
      }
      candidates.push_back(all);
      for (const auto& e : candidates) {
        if (none(e)) continue;
        if (!std::all_of(cs.begin(), cs.end(), [&](const std::vector<int>* c) { return witnessed(*c, mobile, e); })) continue;
        CarrierVisit v;
        v.location = q.location;
        v.layer = in.layerOf(q.from);
        if (mobile) {
          v.untilLayer = in.layerOf(q.to);
          v.stay = duration[static_cast<std::size_t>(r)];
        }
        v.types = e;
        out.push_back(std::move(v));
      }
    }
  }
  // Drop a visit another one implies (the same agent makes both in the routing).
  auto implies = [](const CarrierVisit& a, const CarrierVisit& b) {
    if (a.location != b.location || a.layer > b.layer || !subset(a.types, b.types)) return false;
    if (b.untilLayer < 0) return true;  // a delivery needs only an eligible agent there in time
    return a.untilLayer == b.untilLayer && a.layer == b.layer && a.stay >= b.stay;
  };
  std::vector<CarrierVisit> kept;
  for (std::size_t i = 0; i < out.size(); ++i) {
    bool dropped = false;
    for (std::size_t j = 0; j < out.size() && !dropped; ++j)
      dropped = j != i && implies(out[j], out[i]) && (!implies(out[i], out[j]) || j < i);
    if (!dropped) kept.push_back(out[i]);
  }
  return kept;
}

long long visitHorizonFloor(const ModelInstance& in, std::vector<CarrierVisit> visits, const VisitRouting& r,
                            long long& budget, int maxVisits, std::map<std::vector<long long>, long long>* memo) {
  const int L = in.locationCount();
  const auto& closure = *r.closure;
  const long long hMax = std::max(0, in.horizonMax);
  constexpr long long kInf = LLONG_MAX / 4;
  // Agent classes: type and start, at most pool[t] of the type (per start: a relaxation when a
  // type starts at several places, since the pool caps the type's total).
  struct Class {
    int type, start, count;
    int hold = 0;  ///< a start requirement there holds every agent of the class until this layer
  };
  std::vector<Class> classes;
  for (int t = 0; t < in.typeCount(); ++t) {
    if (!in.types[static_cast<std::size_t>(t)].mobile || r.pool[static_cast<std::size_t>(t)] <= 0) continue;
    std::map<int, int> starts;
    for (const auto& a : in.agents)
      if (a.type == t) ++starts[a.start];
    for (const auto& [s, n] : starts) {
      Class c{t, s, std::min(n, r.pool[static_cast<std::size_t>(t)])};
      for (const auto& q : in.requirements)
        if (q.start && q.location == s && !q.compositions.empty() &&
            std::all_of(q.compositions.begin(), q.compositions.end(), [&, n = n](const std::vector<int>& comp) {
              return comp[static_cast<std::size_t>(t)] >= n;
            }))
          c.hold = std::max(c.hold, in.layerOf(q.to));
      classes.push_back(c);
    }
  }
  auto travel = [&](int t, int a, int b) -> long long {
    return closure[static_cast<std::size_t>(t)][static_cast<std::size_t>(a * L + b)];
  };
  auto eligible = [](const CarrierVisit& v, const Class& c) {
    return v.types[static_cast<std::size_t>(c.type)] && (v.untilLayer < 0 || c.start != v.location);
  };
  auto tailOf = [&](int k) { return r.tail[static_cast<std::size_t>(k)]; };
  // Each visit alone: its earliest eligible arrival plus its tail (and no eligible agent: no plan).
  long long lo = r.floor;
  std::vector<std::pair<long long, std::size_t>> order;
  for (std::size_t i = 0; i < visits.size(); ++i) {
    long long first = kInf;
    for (const auto& c : classes)
      if (eligible(visits[i], c)) first = std::min<long long>(first, travel(c.type, c.start, visits[i].location));
    if (first >= kUnreachableSeconds) return hMax + 1;
    lo = std::max(lo, first + tailOf(visits[i].layer));
    order.emplace_back(first + tailOf(visits[i].layer), i);
  }
  if (lo > hMax) return hMax + 1;
  if (static_cast<int>(visits.size()) > maxVisits) {
    std::stable_sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    std::vector<CarrierVisit> top;
    for (int i = 0; i < maxVisits; ++i) top.push_back(visits[order[static_cast<std::size_t>(i)].second]);
    visits = std::move(top);
  }
  const int V = static_cast<int>(visits.size());
  if (V == 0) return lo;
  std::vector<long long> key;
  if (memo) {
    key.push_back(lo);
    for (const auto& c : classes) key.insert(key.end(), {c.type, c.start, c.count, c.hold});
    key.push_back(-1);
    for (const auto& v : visits) {
      key.insert(key.end(), {v.location, v.layer, v.untilLayer, v.stay, tailOf(v.layer), r.earliest[static_cast<std::size_t>(v.layer)],
                             v.untilLayer < 0 ? 0 : r.earliest[static_cast<std::size_t>(v.untilLayer)]});
      for (char t : v.types) key.push_back(t);
    }
    if (auto it = memo->find(key); it != memo->end()) return it->second;
  }
  const std::size_t S = std::size_t{1} << V;
  const std::size_t full = S - 1;
  long long threePow = 1;
  for (int i = 0; i < V; ++i) threePow *= 3;
  long long copies = 0;
  for (const auto& c : classes) copies += std::min(c.count, V);
  const long long step = static_cast<long long>(classes.size()) * static_cast<long long>(S) * V * V + copies * threePow;
  auto freeAt = [&](const CarrierVisit& v, long long x) {
    if (v.untilLayer < 0) return x;
    return std::max(std::max(x, r.earliest[static_cast<std::size_t>(v.layer)]) + v.stay, r.earliest[static_cast<std::size_t>(v.untilLayer)]);
  };
  std::vector<long long> arrive(S * static_cast<std::size_t>(V)), leave(S * static_cast<std::size_t>(V));
  std::vector<char> feas(S), reach(S), next(S);
  // Whether the classes' agents can make every visit by its deadline T - tail.
  auto coverable = [&](long long target) {
    std::vector<long long> deadline;
    for (const auto& v : visits) deadline.push_back(target - tailOf(v.layer));
    std::fill(reach.begin(), reach.end(), 0);
    reach[0] = 1;
    for (const auto& c : classes) {
      // Subsets one agent of the class can make: arrival and leaving time per (subset, last),
      // each the least over the orders (optimistic together: a relaxation).
      std::fill(arrive.begin(), arrive.end(), kInf);
      std::fill(leave.begin(), leave.end(), kInf);
      std::fill(feas.begin(), feas.end(), 0);
      feas[0] = 1;
      for (int v = 0; v < V; ++v) {
        const auto& to = visits[static_cast<std::size_t>(v)];
        if (!eligible(to, c)) continue;
        const bool moves = c.start != to.location;
        const long long x = (moves ? r.earliest[static_cast<std::size_t>(c.hold)] : 0) + travel(c.type, c.start, to.location);
        if (x > deadline[static_cast<std::size_t>(v)]) continue;
        const std::size_t at = (std::size_t{1} << v) * static_cast<std::size_t>(V) + static_cast<std::size_t>(v);
        arrive[at] = x;
        leave[at] = freeAt(to, x);
      }
      for (std::size_t m = 1; m < S; ++m)
        for (int v = 0; v < V; ++v) {
          const std::size_t at = m * static_cast<std::size_t>(V) + static_cast<std::size_t>(v);
          if (arrive[at] >= kInf) continue;
          feas[m] = 1;
          const auto& from = visits[static_cast<std::size_t>(v)];
          for (int w = 0; w < V; ++w) {
            if (m >> w & 1) continue;
            const auto& to = visits[static_cast<std::size_t>(w)];
            if (!eligible(to, c)) continue;
            // Held at a presence visit's location until its last layer: elsewhere only later.
            bool ok = true;
            for (int u = 0; u < V && ok; ++u) {
              const auto& held = visits[static_cast<std::size_t>(u)];
              ok = !(m >> u & 1) || held.untilLayer < 0 || to.layer > held.untilLayer ||
                   travel(c.type, held.location, to.location) == 0;
            }
            if (!ok) continue;
            const bool same = from.location == to.location;
            const long long x = same ? arrive[at] : leave[at] + travel(c.type, from.location, to.location);
            if (x > deadline[static_cast<std::size_t>(w)]) continue;
            const long long y = same ? std::max(leave[at], freeAt(to, x)) : freeAt(to, x);
            const std::size_t nat = (m | std::size_t{1} << w) * static_cast<std::size_t>(V) + static_cast<std::size_t>(w);
            arrive[nat] = std::min(arrive[nat], x);
            leave[nat] = std::min(leave[nat], y);
          }
        }
      // A subset of a makeable set is makeable (skip the visits).
      for (std::size_t m = full; m > 0; --m)
        if (feas[m])
          for (int v = 0; v < V; ++v)
            if (m >> v & 1) feas[m & ~(std::size_t{1} << v)] = 1;
      for (int copy = 0; copy < std::min(c.count, V); ++copy) {
        for (std::size_t b = 0; b < S; ++b) {
          char ok = reach[b];
          for (std::size_t s = b; s > 0 && !ok; s = (s - 1) & b) ok = feas[s] && reach[b & ~s];
          next[b] = ok;
        }
        reach.swap(next);
        if (reach[full]) return true;
      }
    }
    return reach[full] != 0;
  };
  long long result = lo;
  if (budget >= step) {
    budget -= step;
    if (!coverable(lo)) {
      long long low = lo + 1, high = hMax;
      if (budget >= step) {
        budget -= step;
        if (!coverable(high)) {
          result = hMax + 1;
        } else {
          while (low < high && budget >= step) {
            budget -= step;
            const long long mid = low + (high - low) / 2;
            if (coverable(mid))
              high = mid;
            else
              low = mid + 1;
          }
          result = low;  // proved: no cover by low - 1 (high when the search finished)
        }
      } else {
        result = low;
      }
    }
  }
  if (memo) memo->emplace(std::move(key), result);
  return result;
}

}  // namespace redplan::cp
