// SPDX-License-Identifier: BSD-3-Clause
// Coalition feasibility (oracles 90-96) and the capacity / class-limit checks semantics §3.4 adds.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "orgmodel/coalition.hpp"
#include "orgmodel/mobility.hpp"
#include "query_fixtures.hpp"

using namespace redplan;
using namespace redplan::orgmodel;
using redplan::test::pool;
using redplan::test::S;

namespace {
// The certificate: a partition of the pool into feasible coalitions.
void checkCertificate(const OrganizationModel& m, const ModelPool& p, const CoalitionResult& r,
                      const CoalitionOptions& opt) {
  ModelPool sum;
  for (const auto& c : r.coalitions) {
    CHECK(isFeasibleCoalition(m, c, opt));
    sum = poolSum(sum, c);
  }
  CHECK(sum == compact(p));
}
}  // namespace

TEST_SUITE("orgmodel") {
  TEST_CASE("coalition: upstream oracles 90-95 without and with capacity checks") {
    const auto& m = *test::transterra();
    struct Row { ModelPool p; bool expected; };
    const Row rows[] = {
        {pool({{"Sherpa", 1}}), true},
        {pool({{"CoyoteIII", 3}, {"Payload", 3}, {"Sherpa", 1}}), true},
        {pool({{"CoyoteIII", 3}, {"Payload", 4}, {"Sherpa", 1}}), true},
        {pool({{"CoyoteIII", 2}, {"Payload", 4}, {"Sherpa", 1}}), true},
        {pool({{"BaseCamp", 2}, {"Payload", 4}}), false},
        {pool({{"BaseCamp", 1}, {"CREX", 1}, {"CoyoteIII", 1}, {"Payload", 9}, {"Sherpa", 1}}), true},
    };
    for (const CoalitionOptions opt : {CoalitionOptions{false, false}, CoalitionOptions{}}) {
      for (const auto& r : rows) {
        CAPTURE(formatModelPool(r.p, m));
        CAPTURE(opt.checkCapacity);
        const auto res = findCoalitionStructure(m, r.p, opt);
        CHECK(res.feasible == r.expected);
        if (res.feasible) checkCertificate(m, r.p, res, opt);
      }
    }
  }

  TEST_CASE("coalition: capacity and per-class limits decide where upstream does not look") {
    const auto& m = *test::transterra();
    // 11 payloads: connectable (13 active >= 11) but a Sherpa carries 10
    const auto heavy = pool({{"Payload", 11}, {"Sherpa", 1}});
    CHECK(findCoalitionStructure(m, heavy, {false, false}).feasible);
    CHECK_FALSE(findCoalitionStructure(m, heavy).feasible);
    CHECK(findCoalitionStructure(m, pool({{"Payload", 10}, {"Sherpa", 1}})).feasible);
    // BaseCamp is a BulkyAgent: a Sherpa takes at most 2, CREX / CoyoteIII none
    CHECK(findCoalitionStructure(m, pool({{"BaseCamp", 2}, {"Sherpa", 1}})).feasible);
    CHECK_FALSE(findCoalitionStructure(m, pool({{"BaseCamp", 3}, {"Sherpa", 1}})).feasible);
    CHECK(findCoalitionStructure(m, pool({{"BaseCamp", 3}, {"Sherpa", 2}})).feasible);
    CHECK_FALSE(findCoalitionStructure(m, pool({{"BaseCamp", 1}, {"CoyoteIII", 1}})).feasible);
    CHECK(canCarry(m, pool({{"Sherpa", 1}, {"CREX", 5}})));  // mobile members are not carried
    // split required: 2 Sherpas with 16 payloads must travel as two groups or one (20 capacity)
    const auto split = pool({{"Payload", 16}, {"Sherpa", 2}});
    const auto r = findCoalitionStructure(m, split);
    CHECK(r.feasible);
    checkCertificate(m, split, r, {});
    CHECK(findCoalitionStructure(m, {}).feasible);
  }

  TEST_CASE("coalition: vrp vehicle with 30 commodities (oracle 96)") {
    REDPLAN_REQUIRE_CORPUS();
    const auto mp = test::corpusModel("moreorg/test/data/om-vrp-v0.2.owl");
    const auto vehicle = test::iriOf(*mp, "Vehicle"), commodity = test::iriOf(*mp, "Commodity");
    const ModelPool p{{vehicle, 1}, {commodity, 30}};
    // upstream checks no capacity: the commodities chain active -> passive behind the vehicle
    const auto r = findCoalitionStructure(*mp, p, {false, false});
    CHECK(r.feasible);
    checkCertificate(*mp, p, r, {false, false});
  }
}
