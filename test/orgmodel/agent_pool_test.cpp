// SPDX-License-Identifier: BSD-3-Clause
// ModelPool algebra (oracles 121-128 of moreorg-oracles.md, ModelPool utilities) and the
// "Type:count" parser's diagnostics.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "orgmodel/agent_pool.hpp"
#include "query_fixtures.hpp"

using namespace redplan;
using namespace redplan::orgmodel;

namespace {
ModelPool P(std::initializer_list<std::pair<const char*, std::uint32_t>> items) {
  ModelPool p;
  for (const auto& [k, v] : items) p[k] = v;
  return p;
}
}  // namespace

TEST_SUITE("orgmodel") {
  TEST_CASE("agent pool: elementwise max and min take a missing key from the other operand (oracles 121-124)") {
    CHECK(poolMax(P({{"a", 1}, {"b", 1}}), P({{"a", 2}, {"b", 1}, {"c", 2}})) == P({{"a", 2}, {"b", 1}, {"c", 2}}));
    CHECK(poolMax({P({{"a", 1}, {"b", 1}}), P({{"a", 2}, {"b", 1}, {"c", 2}}), P({{"a", 4}, {"b", 0}, {"c", 1}, {"d", 1}})}) ==
          P({{"a", 4}, {"b", 1}, {"c", 2}, {"d", 1}}));
    CHECK(poolMin(P({{"a", 1}, {"b", 1}}), P({{"a", 2}, {"b", 0}, {"c", 2}})) == P({{"a", 1}, {"b", 0}, {"c", 2}}));
    CHECK(poolMin({P({{"a", 1}, {"b", 1}}), P({{"a", 2}, {"b", 0}, {"c", 2}}), P({{"a", 4}, {"b", 1}, {"c", 1}, {"d", 1}})}) ==
          P({{"a", 1}, {"b", 0}, {"c", 1}, {"d", 1}}));
  }

  TEST_CASE("agent pool: maxCompositions of sets (oracles 125-128)") {
    const ModelPool a = P({{"a", 1}, {"b", 4}, {"c", 3}});
    const ModelPool b = P({{"a", 2}, {"b", 4}, {"c", 1}});
    const ModelPool ab = P({{"a", 2}, {"b", 4}, {"c", 3}});
    CHECK(maxCompositions({a}, {}) == std::vector<ModelPool>{a});
    CHECK(maxCompositions({}, {a}) == std::vector<ModelPool>{a});
    CHECK(maxCompositions({a}, {b}) == std::vector<ModelPool>{ab});
    const auto two = maxCompositions({a}, {a, b});
    CHECK(two.size() == 2);
    CHECK(std::count(two.begin(), two.end(), a) == 1);
    CHECK(std::count(two.begin(), two.end(), ab) == 1);
    const auto three = maxCompositions({a, b}, {a, b});
    CHECK(three.size() == 3);
    CHECK(std::count(three.begin(), three.end(), b) == 1);
  }

  TEST_CASE("agent pool: sub-pools, subsets and upper bounds") {
    // every non-empty sub-multiset: (1+1)(2+1) - 1 = 5
    CHECK(subPools(P({{"x", 1}, {"y", 2}})).size() == 5);
    CHECK(subPools(P({{"a", 10}})).size() == 10);  // the ModelPoolIterator a1..a10 step 1
    CHECK(isSubPool({}, {}));
    CHECK(isSubPool({}, P({{"a", 1}})));
    CHECK_FALSE(isSubPool(P({{"a", 2}}), P({{"a", 1}})));
    CHECK(isSubPool(P({{"a", 1}}), P({{"a", 1}, {"b", 3}})));
    // upstream applyUpperBound on sets: {[Sherpa], [Sherpa, CREX], [CREX x3]} by {Sherpa 1, CREX 1} keeps 2
    const std::vector<ModelPool> set{P({{"S", 1}}), P({{"S", 1}, {"C", 1}}), P({{"C", 3}})};
    const ModelPool bound = P({{"S", 1}, {"C", 1}});
    CHECK(std::count_if(set.begin(), set.end(), [&](const ModelPool& p) { return isSubPool(p, bound); }) == 2);
    CHECK(applyUpperBound(P({{"S", 3}, {"C", 1}, {"X", 2}}), bound) == P({{"S", 1}, {"C", 1}}));
    CHECK(poolSize(P({{"a", 2}, {"b", 3}})) == 5);
    CHECK(poolSum(P({{"a", 2}}), P({{"a", 1}, {"b", 1}})) == P({{"a", 3}, {"b", 1}}));
  }

  TEST_CASE("agent pool: parse resolves short names and rejects malformed input with a position") {
    const auto m = test::transterra();
    Diagnostics d;
    auto p = parseModelPool("SherpaTT:1, PayloadBattery:2", *m, "--agents", d);
    REQUIRE(p);
    CHECK(*p == test::pool({{"SherpaTT", 1}, {"PayloadBattery", 2}}));
    CHECK_FALSE(d.hasErrors());
    for (const char* bad : {"Sherpa:-1", "Sherpa", "Sherpa:x", "Nobody:1", "Sherpa:1,,CREX:1", "Sherpa:1,Sherpa:2", "", "MoveTo:1"}) {
      Diagnostics e;
      CHECK_MESSAGE(!parseModelPool(bad, *m, "--agents", e), bad);
      REQUIRE(e.hasErrors());
      CHECK(e.items().front().format().rfind("--agents:1:", 0) == 0);
    }
    Diagnostics neg;
    (void)parseModelPool("Sherpa:1,CREX:-2", *m, "--pool", neg);
    CHECK(neg.format().find("--pool:1:10: error: negative count -2") != std::string::npos);
    Diagnostics f;
    auto fs = parseFunctionalities("LocationImageProvider,MoveTo", *m, "--functions", f);
    REQUIRE(fs);
    CHECK(fs->size() == 2);
    Diagnostics g;
    CHECK_FALSE(parseFunctionalities("Teleport", *m, "--functions", g));
    CHECK(g.format().find("unknown functionality 'Teleport'") != std::string::npos);
    CHECK_FALSE(parseFunctionalities("Sherpa", *m, "--functions", g));  // an agent type is no functionality
  }
}
