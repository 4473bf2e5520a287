// SPDX-License-Identifier: BSD-3-Clause
// Point algebra against brute force: composition is checked against all integer triples, and
// consistency / minimal labels of random small networks against enumeration of all orders.
#include <doctest/doctest.h>

#include <functional>
#include <random>

#include "cp/temporal/point_algebra.hpp"

using namespace redplan::cp;

namespace {
PointRelation basicOf(int a, int b) { return a < b ? kBefore : a == b ? kSame : kAfter; }

// every assignment of values 0..n-1 (weak orders up to renaming are all covered)
void forEachAssignment(std::size_t n, const std::function<void(const std::vector<int>&)>& f) {
  std::vector<int> v(n, 0);
  while (true) {
    f(v);
    std::size_t i = 0;
    while (i < n && ++v[i] == static_cast<int>(n)) v[i++] = 0;
    if (i == n) return;
  }
}
}  // namespace

TEST_SUITE("cp/temporal") {
  TEST_CASE("point algebra: composition and converse agree with all integer triples") {
    for (PointRelation r = 1; r < 8; ++r)
      for (PointRelation s = 1; s < 8; ++s) {
        PointRelation want = 0;
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b)
            for (int c = 0; c < 3; ++c)
              if ((r & basicOf(a, b)) && (s & basicOf(b, c))) want |= basicOf(a, c);
        CHECK(compose(r, s) == want);
      }
    CHECK(converse(kBefore) == kAfter);
    CHECK(converse(kBefore | kSame) == (kSame | kAfter));
    CHECK(std::string(relationSymbol(kBefore | kAfter)) == "!=");
  }

  TEST_CASE("point algebra: consistency and minimal labels match enumeration on random networks") {
    std::mt19937 rng(7);
    const PointRelation labels[] = {kBefore, kBefore | kSame, kSame, kSame | kAfter, kAfter, kBefore | kAfter};
    for (int round = 0; round < 300; ++round) {
      const std::size_t n = 3 + rng() % 3;
      PointAlgebraNetwork net(n);
      const int constraints = 1 + static_cast<int>(rng() % (n * 2));
      std::vector<std::tuple<std::size_t, std::size_t, PointRelation>> cs;
      for (int k = 0; k < constraints; ++k) {
        std::size_t a = rng() % n, b = rng() % n;
        if (a == b) continue;
        const auto r = labels[rng() % 6];
        net.constrain(a, b, r);
        cs.emplace_back(a, b, r);
      }
      // enumeration: realised relations per pair over all satisfying assignments
      std::vector<PointRelation> realised(n * n, 0);
      bool any = false;
      forEachAssignment(n, [&](const std::vector<int>& v) {
        for (const auto& [a, b, r] : cs)
          if (!(r & basicOf(v[a], v[b]))) return;
        any = true;
        for (std::size_t a = 0; a < n; ++a)
          for (std::size_t b = 0; b < n; ++b) realised[a * n + b] |= basicOf(v[a], v[b]);
      });
      const bool pc = net.closePathConsistency() && net.consistent();
      CHECK(pc == any);
      if (!any) continue;
      net.minimise();
      for (std::size_t a = 0; a < n; ++a)
        for (std::size_t b = 0; b < n; ++b) CHECK(net.relation(a, b) == realised[a * n + b]);
      // someOrder satisfies every constraint
      const auto rank = net.someOrder();
      REQUIRE(rank.size() == n);
      for (const auto& [a, b, r] : cs) CHECK((r & basicOf(rank[a], rank[b])) != 0);
    }
  }
}
