// SPDX-License-Identifier: BSD-3-Clause
// ModelQueries: cached answers equal the direct queries, repeated queries hit the cache, and two
// models never share answers.
#include <doctest/doctest.h>

#include <thread>

#include "orgmodel/connectivity.hpp"
#include "orgmodel/mobility.hpp"
#include "orgmodel/model_queries.hpp"
#include "orgmodel/saturation_bound.hpp"
#include "orgmodel/toml_io.hpp"
#include "query_fixtures.hpp"

using namespace redplan;
using namespace redplan::orgmodel;
using redplan::test::pool;
using redplan::test::S;

TEST_SUITE("orgmodel") {
  TEST_CASE("model queries: cached answers equal the direct queries and repeat from the cache") {
    const auto m = test::transterra();
    ModelQueries q(m);
    const auto p = pool({{"Sherpa", 1}, {"Payload", 3}});
    CHECK(q.isMobile(p) == isMobile(*m, p));
    CHECK(q.isConnectable(pool({{"CREX", 2}})) == false);
    CHECK(q.saturationBound(S("StereoImageProvider"), S("PayloadCamera")) == 2);
    CHECK(q.saturationBound({S("StereoImageProvider")}, pool({{"CREX", 5}})) == pool({{"CREX", 2}}));
    CHECK(q.efficacy(pool({{"Sherpa", 1}}), {S("LocationImageProvider")}));
    CHECK(q.properties(p).transportCapacity == 7.0);
    CHECK(q.transportLimit(S("Sherpa"), S("CREX")) == 2);
    CHECK(q.coalitionStructure(pool({{"BaseCamp", 2}, {"Payload", 4}})).feasible == false);
    CHECK(q.minimalCompositions(pool({{"Sherpa", 2}, {"CREX", 2}}), {S("MoveTo")}).size() == 2);
    const auto hits = q.cacheHits();
    CHECK(q.isMobile(p) == isMobile(*m, p));
    CHECK(q.coalitionStructure(pool({{"BaseCamp", 2}, {"Payload", 4}})).feasible == false);
    CHECK(q.minimalCompositions(pool({{"Sherpa", 2}, {"CREX", 2}}), {S("MoveTo")}).size() == 2);
    CHECK(q.cacheHits() >= hits + 3);
  }

  TEST_CASE("model queries: caches belong to one model instance") {
    Diagnostics d;
    auto paper = readOrganizationModelToml(test::kMissionsDir / "orgmodels" / "paper-example.toml", d);
    REQUIRE(paper);
    ModelQueries a(test::transterra()), b(paper);
    // LocationImageProvider needs 6 classes in TransTerrA, 5 in the paper example
    CHECK(a.requirement({S("LocationImageProvider")}).size() == 6);
    CHECK(b.requirement({S("LocationImageProvider")}).size() == 5);
    CHECK(a.requirement({S("LocationImageProvider")}).size() == 6);
  }

  TEST_CASE("model queries: concurrent use from several threads gives the same answers") {
    ModelQueries q(test::transterra());
    std::vector<std::thread> threads;
    std::vector<int> ok(4, 0);
    for (int t = 0; t < 4; ++t)
      threads.emplace_back([&, t] {
        int good = 0;
        for (std::uint32_t n = 1; n <= 12; ++n)
          good += q.isConnectable(pool({{"CREX", 10}, {"Sherpa", n}})) == (n >= 9) ? 1 : 0;
        ok[t] = good;
      });
    for (auto& th : threads) th.join();
    for (int v : ok) CHECK(v == 12);
  }
}
