// SPDX-License-Identifier: BSD-3-Clause
// Point algebra (see point_algebra.hpp). Consistency uses the classical graph test: build the
// "<=" graph (< and <= and = edges); the network is consistent iff no strongly connected
// component contains a strict edge or a "!=" pair. someOrder() ranks the condensation.
#include "cp/temporal/point_algebra.hpp"

#include <algorithm>
#include <functional>

namespace redplan::cp {

PointRelation converse(PointRelation r) {
  return static_cast<PointRelation>(((r & kBefore) ? kAfter : 0) | (r & kSame) | ((r & kAfter) ? kBefore : 0));
}

PointRelation compose(PointRelation r, PointRelation s) {
  // table of basic compositions: <.< = <, <.= = <, <.> = any, =.x = x, >.> = >, >.= = >
  PointRelation out = 0;
  for (PointRelation a : {kBefore, kSame, kAfter}) {
    if (!(r & a)) continue;
    for (PointRelation b : {kBefore, kSame, kAfter}) {
      if (!(s & b)) continue;
      if (a == kSame) out |= b;
      else if (b == kSame) out |= a;
      else if (a == b) out |= a;
      else out |= kAnyRelation;
    }
  }
  return out;
}

const char* relationSymbol(PointRelation r) {
  switch (r) {
    case 0: return "{}";
    case kBefore: return "<";
    case kBefore | kSame: return "<=";
    case kSame: return "=";
    case kSame | kAfter: return ">=";
    case kAfter: return ">";
    case kBefore | kAfter: return "!=";
    default: return "?";
  }
}

PointAlgebraNetwork::PointAlgebraNetwork(std::size_t n) : n_(n), rel_(n * n, kAnyRelation) {
  for (std::size_t i = 0; i < n; ++i) rel_[i * n + i] = kSame;
}

void PointAlgebraNetwork::constrain(std::size_t a, std::size_t b, PointRelation r) {
  rel_[a * n_ + b] &= r;
  rel_[b * n_ + a] &= converse(r);
}

bool PointAlgebraNetwork::closePathConsistency() {
  std::vector<std::pair<std::size_t, std::size_t>> queue;
  for (std::size_t i = 0; i < n_; ++i)
    for (std::size_t j = 0; j < n_; ++j)
      if (i != j && rel_[i * n_ + j] != kAnyRelation) queue.emplace_back(i, j);
  return propagate(std::move(queue));
}

// PC-2 style: revise every triangle through a pair whose label changed. On a closed network,
// seeding only the pairs just tightened restores closure (what minimise() relies on).
bool PointAlgebraNetwork::propagate(std::vector<std::pair<std::size_t, std::size_t>> queue) {
  while (!queue.empty()) {
    const auto [i, j] = queue.back();
    queue.pop_back();
    for (std::size_t k = 0; k < n_; ++k) {
      if (k == i || k == j) continue;
      // i?k via j: r(i,j) . r(j,k)
      const PointRelation ik = rel_[i * n_ + k] & compose(rel_[i * n_ + j], rel_[j * n_ + k]);
      if (ik != rel_[i * n_ + k]) {
        rel_[i * n_ + k] = ik;
        rel_[k * n_ + i] = converse(ik);
        if (ik == 0) return false;
        queue.emplace_back(i, k);
      }
      // k?j via i: r(k,i) . r(i,j)
      const PointRelation kj = rel_[k * n_ + j] & compose(rel_[k * n_ + i], rel_[i * n_ + j]);
      if (kj != rel_[k * n_ + j]) {
        rel_[k * n_ + j] = kj;
        rel_[j * n_ + k] = converse(kj);
        if (kj == 0) return false;
        queue.emplace_back(k, j);
      }
    }
  }
  return std::none_of(rel_.begin(), rel_.end(), [](PointRelation r) { return r == 0; });
}

namespace {
// Tarjan SCC over the "<=" graph of a label matrix; comp[v] in topological order of the
// condensation (sources get the smallest ranks after the final reversal).
std::vector<int> components(std::size_t n, const std::vector<PointRelation>& rel, int& count) {
  std::vector<int> index(n, -1), low(n, 0), comp(n, -1);
  std::vector<char> onStack(n, 0);
  std::vector<std::size_t> stack;
  int next = 0;
  count = 0;
  std::function<void(std::size_t)> visit = [&](std::size_t v) {
    index[v] = low[v] = next++;
    stack.push_back(v);
    onStack[v] = 1;
    for (std::size_t w = 0; w < n; ++w) {
      if (w == v) continue;
      const PointRelation r = rel[v * n + w];
      if ((r & kAfter) || !(r & (kBefore | kSame))) continue;  // edge v -> w iff v <= w forced
      if (index[w] < 0) {
        visit(w);
        low[v] = std::min(low[v], low[w]);
      } else if (onStack[w]) {
        low[v] = std::min(low[v], index[w]);
      }
    }
    if (low[v] == index[v]) {
      while (true) {
        const auto w = stack.back();
        stack.pop_back();
        onStack[w] = 0;
        comp[w] = count;
        if (w == v) break;
      }
      ++count;
    }
  };
  for (std::size_t v = 0; v < n; ++v)
    if (index[v] < 0) visit(v);
  return comp;  // Tarjan numbers sinks first
}
}  // namespace

bool PointAlgebraNetwork::consistent() const {
  for (auto r : rel_)
    if (r == 0) return false;
  int count = 0;
  const auto comp = components(n_, rel_, count);
  for (std::size_t i = 0; i < n_; ++i)
    for (std::size_t j = 0; j < n_; ++j)
      if (i != j && comp[i] == comp[j] && !(rel_[i * n_ + j] & kSame)) return false;
  return true;
}

std::vector<int> PointAlgebraNetwork::someOrder() const {
  if (!consistent()) return {};
  int count = 0;
  const auto comp = components(n_, rel_, count);
  // Tarjan emits sinks first: rank = count-1-comp orders sources first. Components that must
  // differ ("!=" or strict) get different ranks automatically since ranks are per component.
  std::vector<int> rank(n_);
  for (std::size_t i = 0; i < n_; ++i) rank[i] = count - 1 - comp[i];
  return rank;
}

void PointAlgebraNetwork::minimise() {
  for (std::size_t i = 0; i < n_; ++i) {
    for (std::size_t j = i + 1; j < n_; ++j) {
      PointRelation keep = 0;
      for (PointRelation b : {kBefore, kSame, kAfter}) {
        if (!(relation(i, j) & b)) continue;
        PointAlgebraNetwork probe = *this;
        probe.constrain(i, j, b);
        if (probe.propagate({{i, j}, {j, i}}) && probe.consistent()) keep |= b;
      }
      constrain(i, j, keep);
      propagate({{i, j}, {j, i}});  // keeps the network closed; removes only unrealisable relations
    }
  }
}

}  // namespace redplan::cp
