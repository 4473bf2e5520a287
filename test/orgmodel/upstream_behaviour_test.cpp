// SPDX-License-Identifier: BSD-3-Clause
// Upstream assertions without a checkable value (moreorg-oracles.md, last section), ported as
// behaviour tests of the corresponding redplan queries.
#include <doctest/doctest.h>

#include "orgmodel/agent_properties.hpp"
#include "orgmodel/minimal_compositions.hpp"
#include "orgmodel/support.hpp"
#include "orgmodel/vocabulary.hpp"
#include "query_fixtures.hpp"

using namespace redplan;
using namespace redplan::orgmodel;
using redplan::test::pool;
using redplan::test::S;

TEST_SUITE("orgmodel") {
  TEST_CASE("upstream behaviour: Capability is no concrete functionality to query") {
    const auto& m = *test::transterra();
    Diagnostics d;
    CHECK_FALSE(parseFunctionalities("Capability", m, "--functions", d));
    CHECK(d.hasErrors());
  }

  TEST_CASE("upstream behaviour: resource support of an unknown functionality is empty, not a guess") {
    const auto& m = *test::transterra();
    const auto p = pool({{"Sherpa", 1}});
    const auto mapping = functionalityMapping(m, p, {S("ImageProvider")});
    CHECK(resourceSupport(m, mapping, {S("NoSuchFunctionality")}).empty());
  }

  TEST_CASE("upstream behaviour: TransportProvider selection picks a Sherpa, never a Payload") {
    const auto& m = *test::transterra();
    CHECK(isTransportProviderType(m, S("Sherpa")));
    CHECK_FALSE(isTransportProviderType(m, S("Payload")));
    CHECK_FALSE(isTransportProviderType(m, S("BaseCamp")));
  }

  TEST_CASE("upstream behaviour: property lookup agrees with the named accessor, derived energy > 0") {
    const auto& m = *test::transterra();
    const auto p = pool({{"Sherpa", 1}, {"Payload", 2}});
    CHECK(propertyValue(m, p, vocab::kMass) == compositeProperties(m, p).mass);
    CHECK(propertyValue(m, pool({{"Sherpa", 1}}), vocab::kEnergyCapacity) > 0.0);
  }

  TEST_CASE("upstream behaviour: two Sherpas have twice the resources of one, Payload has requirements to offer") {
    const auto& m = *test::transterra();
    const auto one = resourcesOf(m, pool({{"Sherpa", 1}}));
    const auto two = resourcesOf(m, pool({{"Sherpa", 2}}));
    REQUIRE(one.size() == two.size());
    for (const auto& [cls, n] : one) CHECK(two.at(cls) == 2 * n);
    CHECK_FALSE(requirementOf(m, {}, pool({{"Payload", 1}})).empty());
  }

  TEST_CASE("upstream behaviour: a mapping for a large mixed pool keeps BaseCamp's bound 1") {
    const auto& m = *test::transterra();
    const auto p = pool({{"Sherpa", 3}, {"CREX", 3}, {"CoyoteIII", 3}, {"Payload", 2}, {"PayloadCamera", 5},
                         {"PayloadBattery", 5}, {"PayloadSoilSampler", 1}, {"BaseCamp", 3}});
    const auto mapping = functionalityMapping(m, p, allFunctionalities(m));
    CHECK(mapping.at(S("LogisticHubProvider")) == std::vector<ModelPool>{pool({{"BaseCamp", 1}})});
    CHECK(saturationBound(m, S("LogisticHubProvider"), S("BaseCamp")) == 1);
  }
}
