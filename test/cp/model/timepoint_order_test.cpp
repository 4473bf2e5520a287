// SPDX-License-Identifier: BSD-3-Clause
// The qualitative timepoint order (cp/model/timepoint_order.hpp): equal classes from `=` and from
// cycles of `<=`, strict cycles flagged, uniqueness of the linear extension, and the count and
// enumeration of extensions against a brute force over all permutations.
#include <doctest/doctest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <set>

#include "cp/model/timepoint_order.hpp"

using namespace redplan::cp;

namespace {

/// Brute force: class orders (as permutations of all classes) consistent with every edge.
std::uint64_t bruteForceExtensions(const TimepointOrder& o, std::set<std::vector<int>>* all = nullptr) {
  std::vector<int> p(static_cast<std::size_t>(o.classes()));
  std::iota(p.begin(), p.end(), 0);
  std::uint64_t n = 0;
  do {
    std::vector<int> pos(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) pos[static_cast<std::size_t>(p[i])] = static_cast<int>(i);
    bool ok = true;
    for (int a = 0; a < o.classes() && ok; ++a)
      for (int b : o.succ[static_cast<std::size_t>(a)]) ok = ok && pos[static_cast<std::size_t>(a)] < pos[static_cast<std::size_t>(b)];
    if (ok) {
      ++n;
      if (all) all->insert(p);
    }
  } while (std::next_permutation(p.begin(), p.end()));
  return n;
}

}  // namespace

TEST_SUITE("cp/model") {
TEST_CASE("timepoint order: a cycle of <= is one class of equal timepoints, a strict cycle is flagged") {
  // t0 <= t1 <= t2 <= t0, t2 < t3
  const auto o = timepointOrder(4, {{0, 1, false}, {1, 2, false}, {2, 0, false}, {2, 3, true}});
  CHECK_FALSE(o.strictCycle);
  CHECK(o.classes() == 2);
  CHECK(o.classOf[0] == o.classOf[1]);
  CHECK(o.classOf[1] == o.classOf[2]);
  CHECK(o.classOf[3] != o.classOf[0]);
  CHECK(o.unique());
  CHECK(o.layerOrder(o.firstExtension()) == std::vector<int>{0, 1, 2, 3});
  const auto bad = timepointOrder(3, {{0, 1, false}, {1, 2, true}, {2, 0, false}});
  CHECK(bad.strictCycle);
}

TEST_CASE("timepoint order: the issue's two unordered visits allow 6 orders, a chain one") {
  // t0<t1, t1<t2, t2<t3, t1<t4, t4<t5: interleavings of (t2,t3) and (t4,t5) after t1: C(4,2) = 6
  const auto o = timepointOrder(6, {{0, 1, true}, {1, 2, true}, {2, 3, true}, {1, 4, true}, {4, 5, true}});
  CHECK_FALSE(o.unique());
  CHECK(o.countExtensions(1000) == 6);
  int visited = 0;
  CHECK(o.forEachExtension([&](const std::vector<int>&) { return ++visited < 100; }));
  CHECK(visited == 6);
  const auto chain = timepointOrder(3, {{0, 1, true}, {1, 2, false}});
  CHECK(chain.unique());
  CHECK(chain.countExtensions(1000) == 1);
  // Stopping early is reported.
  int seen = 0;
  CHECK_FALSE(o.forEachExtension([&](const std::vector<int>&) { return ++seen < 2; }));
  CHECK(seen == 2);
}

TEST_CASE("timepoint order: count and enumeration agree with a brute force on random networks") {
  std::mt19937 rng(11);
  for (int round = 0; round < 200; ++round) {
    const int n = 2 + static_cast<int>(rng() % 6);
    std::vector<PrecedenceEdge> edges;
    // random DAG edges along a hidden permutation, plus an occasional <= back edge (equalities)
    std::vector<int> hidden(static_cast<std::size_t>(n));
    std::iota(hidden.begin(), hidden.end(), 0);
    std::shuffle(hidden.begin(), hidden.end(), rng);
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j)
        if (rng() % 3 == 0) edges.push_back({hidden[static_cast<std::size_t>(i)], hidden[static_cast<std::size_t>(j)], rng() % 2 == 0});
    if (rng() % 4 == 0 && !edges.empty()) {
      auto e = edges[rng() % edges.size()];
      if (!e.strict) edges.push_back({e.to, e.from, false});
    }
    const auto o = timepointOrder(n, edges);
    CAPTURE(round);
    if (o.strictCycle) continue;
    std::set<std::vector<int>> all;
    const auto brute = bruteForceExtensions(o, &all);
    CHECK(o.countExtensions(1000000) == brute);
    CHECK(o.unique() == (brute == 1));
    std::set<std::vector<int>> enumerated;
    o.forEachExtension([&](const std::vector<int>& order) {
      enumerated.insert(order);
      return true;
    });
    CHECK(enumerated == all);
    CHECK(all.count(o.firstExtension()) == 1);
  }
}
}
