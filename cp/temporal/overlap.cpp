// SPDX-License-Identifier: BSD-3-Clause
// Overlap relation and maximal cliques (Bron-Kerbosch with pivoting, capped), see overlap.hpp.
#include "cp/temporal/overlap.hpp"

#include <algorithm>
#include <functional>

namespace redplan::cp {

RequirementOverlap RequirementOverlap::compute(const Mission& mission, const TemporalNetwork& net,
                                               std::size_t cliqueCap) {
  RequirementOverlap out;
  const auto& reqs = mission.requirements();
  const std::size_t n = reqs.size();
  out.n_ = n;
  out.overlap_.assign(n * n, 0);
  out.differentLocation_.assign(n * n, 0);
  auto disjointBefore = [&](TimepointIndex end, TimepointIndex start) {
    // end < start in every plan: qualitatively, or because the time windows cannot meet
    return net.mustPrecede(end, start) || net.latest(end).value < net.earliest(start).value;
  };
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      const auto &a = reqs[i], &b = reqs[j];
      const bool ov = i == j || !(disjointBefore(a.to, b.from) || disjointBefore(b.to, a.from));
      out.overlap_[i * n + j] = ov ? 1 : 0;
      out.differentLocation_[i * n + j] = a.location != b.location ? 1 : 0;
    }
  // Bron-Kerbosch with pivot on the overlap graph
  std::vector<std::size_t> r;
  std::function<void(std::vector<std::size_t>, std::vector<std::size_t>)> bk = [&](std::vector<std::size_t> p,
                                                                                    std::vector<std::size_t> x) {
    if (out.truncated_) return;
    if (p.empty() && x.empty()) {
      if (out.cliques_.size() >= cliqueCap) {
        out.truncated_ = true;
        return;
      }
      std::vector<RequirementId> c;
      for (auto v : r) c.push_back(RequirementId(static_cast<std::int32_t>(v)));
      std::sort(c.begin(), c.end());
      out.cliques_.push_back(std::move(c));
      return;
    }
    auto adj = [&](std::size_t u, std::size_t v) { return u != v && out.overlap_[u * n + v]; };
    std::size_t pivot = p.empty() ? x.front() : p.front(), best = 0;
    for (auto u : p) {
      std::size_t k = 0;
      for (auto v : p) k += adj(u, v);
      if (k >= best) best = k, pivot = u;
    }
    const auto candidates = p;
    for (auto v : candidates) {
      if (adj(pivot, v)) continue;
      std::vector<std::size_t> p2, x2;
      for (auto w : p) if (adj(v, w)) p2.push_back(w);
      for (auto w : x) if (adj(v, w)) x2.push_back(w);
      r.push_back(v);
      bk(std::move(p2), std::move(x2));
      r.pop_back();
      p.erase(std::find(p.begin(), p.end(), v));
      x.push_back(v);
    }
  };
  std::vector<std::size_t> all(n);
  for (std::size_t i = 0; i < n; ++i) all[i] = i;
  if (n > 0) bk(all, {});
  std::sort(out.cliques_.begin(), out.cliques_.end());
  return out;
}

}  // namespace redplan::cp
