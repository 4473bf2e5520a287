// SPDX-License-Identifier: BSD-3-Clause
// Twin-requirement symmetries of an instance and the canonical image of a layer order under them
// (order_symmetry.hpp; the argument is in docs/design/model.md, "Equivalent orders").
#include "cp/model/order_symmetry.hpp"

#include <algorithm>
#include <deque>
#include <set>
#include <tuple>

#include "cp/model/model_instance.hpp"

namespace redplan::cp {
namespace {

bool sameRows(const std::vector<LinearRow>& a, const std::vector<LinearRow>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].coef != b[i].coef || a[i].bound != b[i].bound || a[i].atLeast != b[i].atLeast) return false;
  return true;
}

bool sameFactors(const std::vector<ReliabilityTerm>& a, const std::vector<ReliabilityTerm>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const auto& x = a[i];
    const auto& y = b[i];
    if (x.perType != y.perType || x.required != y.required || x.failureKind != y.failureKind || x.p != y.p ||
        x.lambda != y.lambda || x.eta != y.eta || x.beta != y.beta)
      return false;
  }
  return true;
}

/// Everything the model reads of a requirement except where and when it is (and its plan id).
bool sameContent(const ModelRequirement& a, const ModelRequirement& b) {
  return a.start == b.start && a.minCount == b.minCount && a.maxCount == b.maxCount && sameRows(a.rows, b.rows) &&
         a.compositions == b.compositions && a.compositionsTruncated == b.compositionsTruncated &&
         sameFactors(a.reliability, b.reliability);
}

int at(const std::vector<int>& perm, int i) { return perm[static_cast<std::size_t>(i)]; }

using RelationKey = std::tuple<int, int, int>;  // kind, lhs, rhs (symmetric kinds: lhs <= rhs)

RelationKey relationKey(ModelRelation::Kind kind, int lhs, int rhs) {
  const bool symmetric = kind == ModelRelation::Kind::Equal || kind == ModelRelation::Kind::Distinct;
  if (symmetric && rhs < lhs) std::swap(lhs, rhs);
  return {static_cast<int>(kind), lhs, rhs};
}

}  // namespace

bool isSymmetry(const ModelInstance& in, const InstanceSymmetry& g) {
  const std::size_t T = in.timepoints.size(), R = in.requirements.size(), L = in.locations.size();
  if (g.timepoint.size() != T || g.requirement.size() != R || g.location.size() != L) return false;
  // Timepoints: waypoint layers (none when orders are selected) stay.
  for (std::size_t t = 0; t < T; ++t)
    if (static_cast<int>(t) >= in.missionTimepointCount() && at(g.timepoint, static_cast<int>(t)) != static_cast<int>(t)) return false;
  // Locations: every distance kept (travel times follow), every agent's start fixed.
  for (std::size_t a = 0; a < L; ++a)
    for (std::size_t b = 0; b < L; ++b)
      if (in.distance[a][b] != in.distance[static_cast<std::size_t>(g.location[a])][static_cast<std::size_t>(g.location[b])]) return false;
  for (const auto& a : in.agents)
    if (at(g.location, a.start) != a.start) return false;
  // Requirements: each image is the requirement at the mapped place and interval, same content.
  // Start requirements stay (agents' start groups name them).
  for (std::size_t r = 0; r < R; ++r) {
    const auto& q = in.requirements[r];
    const int image = g.requirement[r];
    if (image < 0 || image >= static_cast<int>(R)) return false;
    const auto& p = in.requirements[static_cast<std::size_t>(image)];
    if (q.start && image != static_cast<int>(r)) return false;
    if (p.location != at(g.location, q.location) || p.from != at(g.timepoint, q.from) || p.to != at(g.timepoint, q.to) ||
        !sameContent(q, p))
      return false;
  }
  for (const auto* perm : {&g.timepoint, &g.requirement, &g.location}) {
    std::vector<int> sorted = *perm;
    std::sort(sorted.begin(), sorted.end());
    for (std::size_t i = 0; i < sorted.size(); ++i)
      if (sorted[i] != static_cast<int>(i)) return false;  // not a bijection
  }
  // Relations and durations: the same multiset after renaming.
  std::multiset<RelationKey> rel, relImage;
  for (const auto& r : in.relations) {
    rel.insert(relationKey(r.kind, r.lhs, r.rhs));
    relImage.insert(relationKey(r.kind, at(g.timepoint, r.lhs), at(g.timepoint, r.rhs)));
  }
  if (rel != relImage) return false;
  std::multiset<std::tuple<int, int, long long, long long>> dur, durImage;
  for (const auto& d : in.durations) {
    dur.insert({d.from, d.to, d.min, d.max});
    durImage.insert({at(g.timepoint, d.from), at(g.timepoint, d.to), d.min, d.max});
  }
  if (dur != durImage) return false;
  // Model constraints over requirement sets (read as sets) and access locations.
  using ConstraintKey = std::tuple<int, int, int, std::vector<int>, int>;
  std::multiset<ConstraintKey> con, conImage;
  for (const auto& c : in.constraints) {
    std::vector<int> rs = c.requirements, image;
    for (int r : rs) image.push_back(at(g.requirement, r));
    std::sort(rs.begin(), rs.end());
    std::sort(image.begin(), image.end());
    con.insert({static_cast<int>(c.kind), c.type, c.value, rs, c.location});
    conImage.insert({static_cast<int>(c.kind), c.type, c.value, image, c.location < 0 ? -1 : at(g.location, c.location)});
  }
  return con == conImage;
}

std::vector<InstanceSymmetry> twinSymmetries(const ModelInstance& in) {
  std::vector<InstanceSymmetry> out;
  const int T = static_cast<int>(in.timepoints.size()), R = in.requirementCount(), L = in.locationCount();
  auto identity = [](int n) {
    std::vector<int> v(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) v[static_cast<std::size_t>(i)] = i;
    return v;
  };
  for (int r = 0; r < R; ++r) {
    for (int s = r + 1; s < R; ++s) {
      const auto& a = in.requirement(r);
      const auto& b = in.requirement(s);
      if (a.start || b.start || !sameContent(a, b)) continue;
      // The endpoints swap pairwise; a shared endpoint stays, a crossed one cannot be swapped.
      if (a.from == b.to || a.to == b.from) continue;
      InstanceSymmetry g{identity(T), identity(R), identity(L)};
      std::swap(g.timepoint[static_cast<std::size_t>(a.from)], g.timepoint[static_cast<std::size_t>(b.from)]);
      std::swap(g.timepoint[static_cast<std::size_t>(a.to)], g.timepoint[static_cast<std::size_t>(b.to)]);
      std::swap(g.location[static_cast<std::size_t>(a.location)], g.location[static_cast<std::size_t>(b.location)]);
      // The other requirements follow: each maps to the one at its renamed place and interval.
      bool ok = true;
      for (int q = 0; q < R && ok; ++q) {
        const auto& x = in.requirement(q);
        const int from = at(g.timepoint, x.from), to = at(g.timepoint, x.to), loc = at(g.location, x.location);
        int image = -1;
        for (int p = 0; p < R; ++p) {
          const auto& y = in.requirement(p);
          if (y.from == from && y.to == to && y.location == loc && sameContent(x, y)) {
            image = p;
            break;  // requirements at one place and interval are merged: at most one matches
          }
        }
        ok = image >= 0;
        if (ok) g.requirement[static_cast<std::size_t>(q)] = image;
      }
      if (ok && isSymmetry(in, g)) out.push_back(std::move(g));
    }
  }
  return out;
}

std::vector<int> canonicalLayerOrder(const std::vector<int>& layerOrder, const std::vector<InstanceSymmetry>& generators,
                                     std::size_t cap) {
  if (generators.empty()) return layerOrder;
  std::set<std::vector<int>> seen{layerOrder};
  std::deque<std::vector<int>> queue{layerOrder};
  while (!queue.empty() && seen.size() < cap) {
    const auto order = std::move(queue.front());
    queue.pop_front();
    for (const auto& g : generators) {
      std::vector<int> image(order.size());
      for (std::size_t k = 0; k < order.size(); ++k) image[k] = at(g.timepoint, order[k]);
      if (seen.insert(image).second) queue.push_back(std::move(image));
      if (seen.size() >= cap) break;
    }
  }
  return *seen.begin();
}

}  // namespace redplan::cp
