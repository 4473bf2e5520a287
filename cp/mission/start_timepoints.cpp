// SPDX-License-Identifier: BSD-3-Clause
// Minimal timepoints by reachability over the "<=" graph (see start_timepoints.hpp). O(n (n+m)):
// missions have at most a few hundred timepoints.
#include "cp/mission/start_timepoints.hpp"

namespace redplan::cp {

std::vector<char> minimalTimepoints(std::size_t n, const std::vector<TemporalRelation>& relations) {
  std::vector<std::vector<std::size_t>> before(n);  // before[b] = {a : a <= b}
  for (const auto& r : relations) {
    const auto a = r.lhs.index(), b = r.rhs.index();
    switch (r.kind) {
      case TemporalRelationKind::Less:
      case TemporalRelationKind::LessOrEqual: before[b].push_back(a); break;
      case TemporalRelationKind::Greater:
      case TemporalRelationKind::GreaterOrEqual: before[a].push_back(b); break;
      case TemporalRelationKind::Equal:
        before[b].push_back(a);
        before[a].push_back(b);
        break;
      default: break;
    }
  }
  // pred[t][a]: a <=* t
  std::vector<std::vector<char>> pred(n, std::vector<char>(n, 0));
  for (std::size_t t = 0; t < n; ++t) {
    std::vector<std::size_t> stack{t};
    while (!stack.empty()) {
      const auto v = stack.back();
      stack.pop_back();
      for (auto u : before[v])
        if (!pred[t][u]) pred[t][u] = 1, stack.push_back(u);
    }
  }
  std::vector<char> minimal(n, 1);
  for (std::size_t t = 0; t < n; ++t)
    for (std::size_t a = 0; a < n && minimal[t]; ++a)
      if (a != t && pred[t][a] && !pred[a][t]) minimal[t] = 0;
  return minimal;
}

}  // namespace redplan::cp
