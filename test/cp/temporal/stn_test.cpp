// SPDX-License-Identifier: BSD-3-Clause
// Simple temporal network: earliest/latest times of small networks checked against brute force
// over integer schedules, and negative cycles reported as exactly the constraints that form them.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>

#include "cp/temporal/stn.hpp"

using namespace redplan::cp;

TEST_SUITE("cp/temporal") {
  TEST_CASE("stn: earliest and latest times match brute force over integer schedules") {
    std::mt19937 rng(11);
    for (int round = 0; round < 200; ++round) {
      const std::size_t n = 2 + rng() % 2;
      SimpleTemporalNetwork stn(n);
      stn.anchor(0);
      struct C { std::size_t u, v; int w; };
      std::vector<C> cs;  // x_v - x_u <= w
      for (int k = 0; k < 4; ++k) {
        const std::size_t u = rng() % n, v = rng() % n;
        if (u == v) continue;
        const int w = static_cast<int>(rng() % 9) - 3;
        stn.addUpperBound(u, v, w, "c");
        cs.push_back({u, v, w});
      }
      // horizon 0..24 for the brute force; only networks whose latest times are all bounded or
      // whose schedule fits are compared
      const int H = 24;
      std::vector<int> lo(n, H + 1), hi(n, -1);
      std::vector<int> x(n, 0);
      bool any = false;
      std::function<void(std::size_t)> rec = [&](std::size_t i) {
        if (i == n) {
          if (x[0] != 0) return;
          for (const auto& c : cs)
            if (x[c.v] - x[c.u] > c.w) return;
          any = true;
          for (std::size_t t = 0; t < n; ++t) lo[t] = std::min(lo[t], x[t]), hi[t] = std::max(hi[t], x[t]);
          return;
        }
        for (int v = 0; v <= H; ++v) x[i] = v, rec(i + 1);
      };
      rec(0);
      const auto sol = stn.solve();
      CHECK(sol.consistent == any);
      if (!any) {
        CHECK_FALSE(sol.negativeCycle.empty());
        double sum = 0;
        for (const auto& e : sol.negativeCycle) sum += e.weight;
        CHECK(sum < 0);
        for (std::size_t i = 0; i < sol.negativeCycle.size(); ++i)  // a closed walk
          CHECK(sol.negativeCycle[i].to == sol.negativeCycle[(i + 1) % sol.negativeCycle.size()].from);
        continue;
      }
      for (std::size_t t = 0; t < n; ++t) {
        CHECK(sol.earliest[t] == doctest::Approx(lo[t]));
        // finite latest times are at most the sum of positive weights (< H); an unbounded one
        // reaches at least H minus the largest chain of negative weights (4 x 3) in the box
        if (std::isfinite(sol.latest[t])) CHECK(sol.latest[t] == doctest::Approx(hi[t]));
        else CHECK(hi[t] >= H - 12);
      }
    }
  }

  TEST_CASE("stn: a negative cycle names its constraints") {
    SimpleTemporalNetwork stn(3);
    stn.addUpperBound(0, 1, 100, "a");
    stn.addUpperBound(1, 2, 100, "b");
    stn.addLowerBound(0, 2, 500, "c");
    stn.addLowerBound(0, 1, 1, "unrelated");
    const auto sol = stn.solve();
    REQUIRE_FALSE(sol.consistent);
    std::vector<std::string> labels;
    for (const auto& e : sol.negativeCycle) labels.push_back(e.label);
    std::sort(labels.begin(), labels.end());
    CHECK(labels == std::vector<std::string>{"a", "b", "c"});
  }
}
