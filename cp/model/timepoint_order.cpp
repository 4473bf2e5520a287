// SPDX-License-Identifier: BSD-3-Clause
// Equal-timepoint classes (strongly connected components of the `<=` graph) and the linear
// extensions of the class DAG (see timepoint_order.hpp).
#include "cp/model/timepoint_order.hpp"

#include <algorithm>
#include <map>

#include "cp/model/model_instance.hpp"

namespace redplan::cp {

TimepointOrder timepointOrder(int n, const std::vector<PrecedenceEdge>& edges) {
  TimepointOrder out;
  // Reachability over all edges; a and b are one class iff each reaches the other (a cycle of
  // `<=` forces equality). n is small (timepoints of a mission), so a closure per node is cheap.
  std::vector<std::vector<int>> adj(static_cast<std::size_t>(n));
  for (const auto& e : edges) adj[static_cast<std::size_t>(e.from)].push_back(e.to);
  std::vector<std::vector<char>> reach(static_cast<std::size_t>(n), std::vector<char>(static_cast<std::size_t>(n), 0));
  for (int s = 0; s < n; ++s) {
    auto& r = reach[static_cast<std::size_t>(s)];
    std::vector<int> stack{s};
    r[static_cast<std::size_t>(s)] = 1;
    while (!stack.empty()) {
      const int a = stack.back();
      stack.pop_back();
      for (int b : adj[static_cast<std::size_t>(a)])
        if (!r[static_cast<std::size_t>(b)]) {
          r[static_cast<std::size_t>(b)] = 1;
          stack.push_back(b);
        }
    }
  }
  out.classOf.assign(static_cast<std::size_t>(n), -1);
  for (int a = 0; a < n; ++a) {
    if (out.classOf[static_cast<std::size_t>(a)] >= 0) continue;
    const int c = out.classes();
    out.members.emplace_back();
    for (int b = a; b < n; ++b)
      if (reach[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)] && reach[static_cast<std::size_t>(b)][static_cast<std::size_t>(a)]) {
        out.classOf[static_cast<std::size_t>(b)] = c;
        out.members.back().push_back(b);
      }
  }
  out.succ.assign(out.members.size(), {});
  for (const auto& e : edges) {
    const int a = out.classOf[static_cast<std::size_t>(e.from)], b = out.classOf[static_cast<std::size_t>(e.to)];
    if (a == b) out.strictCycle = out.strictCycle || e.strict;
    else out.succ[static_cast<std::size_t>(a)].insert(b);
  }
  return out;
}

TimepointOrder timepointOrderOf(const ModelInstance& in) {
  std::vector<PrecedenceEdge> edges;
  for (const auto& r : in.relations) {
    switch (r.kind) {
      case ModelRelation::Kind::Less: edges.push_back({r.lhs, r.rhs, true}); break;
      case ModelRelation::Kind::LessEqual: edges.push_back({r.lhs, r.rhs, false}); break;
      case ModelRelation::Kind::Equal:
        edges.push_back({r.lhs, r.rhs, false});
        edges.push_back({r.rhs, r.lhs, false});
        break;
      case ModelRelation::Kind::Distinct: break;
    }
  }
  for (const auto& d : in.durations) edges.push_back({d.from, d.to, true});
  for (const auto& r : in.requirements) edges.push_back({r.from, r.to, true});
  return timepointOrder(static_cast<int>(in.timepoints.size()), edges);
}

std::vector<int> TimepointOrder::layerOrder(const std::vector<int>& classOrder) const {
  std::vector<int> order;
  for (int c : classOrder)
    for (int t : members[static_cast<std::size_t>(c)]) order.push_back(t);
  return order;
}

namespace {
std::vector<int> inDegrees(const TimepointOrder& o) {
  std::vector<int> indeg(o.members.size(), 0);
  for (const auto& s : o.succ)
    for (int b : s) ++indeg[static_cast<std::size_t>(b)];
  return indeg;
}
}  // namespace

std::vector<int> TimepointOrder::firstExtension() const {
  // Classes are numbered by their smallest member, so "smallest class first" is the tie rule.
  auto indeg = inDegrees(*this);
  std::set<int> ready;
  for (int c = 0; c < classes(); ++c)
    if (indeg[static_cast<std::size_t>(c)] == 0) ready.insert(c);
  std::vector<int> order;
  while (!ready.empty()) {
    const int c = *ready.begin();
    ready.erase(ready.begin());
    order.push_back(c);
    for (int b : succ[static_cast<std::size_t>(c)])
      if (--indeg[static_cast<std::size_t>(b)] == 0) ready.insert(b);
  }
  return order;
}

bool TimepointOrder::unique() const {
  const auto order = firstExtension();
  for (std::size_t i = 0; i + 1 < order.size(); ++i)
    if (!succ[static_cast<std::size_t>(order[i])].count(order[i + 1])) return false;
  return true;
}

std::uint64_t TimepointOrder::countExtensions(std::uint64_t cap) const {
  if (unique()) return 1;
  const int n = classes();
  if (n > 24) return cap;
  std::vector<std::uint32_t> pred(static_cast<std::size_t>(n), 0);
  for (int a = 0; a < n; ++a)
    for (int b : succ[static_cast<std::size_t>(a)]) pred[static_cast<std::size_t>(b)] |= 1u << a;
  // ways[S] = number of orders of the set S of classes placed first (S closed under predecessors).
  std::vector<std::uint64_t> ways(std::size_t{1} << n, 0);
  ways[0] = 1;
  for (std::uint32_t s = 0; s < (1u << n); ++s) {
    if (ways[s] == 0) continue;
    for (int c = 0; c < n; ++c) {
      if ((s >> c) & 1u || (pred[static_cast<std::size_t>(c)] & ~s) != 0) continue;
      auto& w = ways[s | (1u << c)];
      w = std::min(cap, w + ways[s]);
    }
  }
  return std::min(cap, ways[(std::size_t{1} << n) - 1]);
}

bool TimepointOrder::forEachExtension(const std::function<bool(const std::vector<int>&)>& visit) const {
  auto indeg = inDegrees(*this);
  std::vector<int> order;
  std::vector<char> placed(members.size(), 0);
  std::function<bool()> rec = [&]() -> bool {
    if (order.size() == members.size()) return visit(order);
    for (int c = 0; c < classes(); ++c) {
      if (placed[static_cast<std::size_t>(c)] || indeg[static_cast<std::size_t>(c)] != 0) continue;
      placed[static_cast<std::size_t>(c)] = 1;
      order.push_back(c);
      for (int b : succ[static_cast<std::size_t>(c)]) --indeg[static_cast<std::size_t>(b)];
      const bool go = rec();
      for (int b : succ[static_cast<std::size_t>(c)]) ++indeg[static_cast<std::size_t>(b)];
      order.pop_back();
      placed[static_cast<std::size_t>(c)] = 0;
      if (!go) return false;
    }
    return true;
  };
  return rec();
}

std::string describeOrder(const TimepointOrder& order, const std::vector<int>& classOrder,
                          const std::vector<std::string>& names) {
  std::string s;
  for (std::size_t i = 0; i < classOrder.size(); ++i) {
    if (i > 0) s += " -> ";
    const auto& m = order.members[static_cast<std::size_t>(classOrder[i])];
    for (std::size_t j = 0; j < m.size(); ++j) {
      if (j > 0) s += " = ";
      s += names[static_cast<std::size_t>(m[j])];
    }
  }
  return s;
}

}  // namespace redplan::cp
