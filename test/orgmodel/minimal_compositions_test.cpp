// SPDX-License-Identifier: BSD-3-Clause
// Minimality, functionality mappings and resource support (oracles 32-58).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "orgmodel/minimal_compositions.hpp"
#include "orgmodel/support.hpp"
#include "orgmodel/vocabulary.hpp"
#include "query_fixtures.hpp"

using namespace redplan;
using namespace redplan::orgmodel;
using redplan::test::pool;
using redplan::test::S;

namespace {
const std::set<Iri>& threeF() {
  static const std::set<Iri> f{S("StereoImageProvider"), S("EmiPowerProvider"), S("LocationImageProvider")};
  return f;
}
MappingOptions unbounded() {
  MappingOptions o;
  o.applySaturationBound = false;
  return o;
}
}  // namespace

TEST_SUITE("orgmodel") {
  TEST_CASE("minimal compositions: isMinimal, oracles 32-39") {
    const auto& m = *test::transterra();
    const std::set<Iri> stereo{S("StereoImageProvider")};
    CHECK(isMinimal(m, pool({{"Sherpa", 1}}), stereo));
    CHECK(isMinimal(m, pool({{"Sherpa", 1}}), threeF()));
    CHECK_FALSE(isMinimal(m, pool({{"CREX", 1}, {"Sherpa", 1}}), stereo));
    CHECK_FALSE(isMinimal(m, pool({{"CREX", 1}, {"Sherpa", 1}}), threeF()));
    CHECK_FALSE(isMinimal(m, pool({{"CREX", 2}, {"Sherpa", 1}}), stereo));
    CHECK_FALSE(isMinimal(m, pool({{"CREX", 2}, {"Sherpa", 1}}), threeF()));
    // 38/39: upstream calls {CREX 2} minimal although it is not connectable; here minimality is
    // over "efficacy and connectable", so it is not (and the bounded mapping excludes it either way, oracle 43).
    CHECK(efficacy(m, pool({{"CREX", 2}}), stereo));
    CHECK_FALSE(efficacy(m, pool({{"CREX", 1}}), stereo));  // removing a CREX loses support: minimal for support
    CHECK_FALSE(isMinimal(m, pool({{"CREX", 2}}), stereo));
    // not minimal: a second Sherpa adds only redundancy
    CHECK_FALSE(isMinimal(m, pool({{"Sherpa", 2}}), stereo));
  }

  TEST_CASE("minimal compositions: bounded resource support of StereoImageProvider, oracles 40-43") {
    const auto& m = *test::transterra();
    const std::set<Iri> stereo{S("StereoImageProvider")};
    for (const auto& p : {pool({{"Sherpa", 1}}), pool({{"CREX", 1}, {"Sherpa", 1}}), pool({{"CREX", 2}, {"Sherpa", 1}})}) {
      CAPTURE(formatModelPool(p, m));
      const auto mapping = functionalityMapping(m, p, stereo);
      CHECK_FALSE(resourceSupport(m, mapping, stereo, &p).empty());
    }
    const auto crex2 = pool({{"CREX", 2}});
    CHECK(resourceSupport(m, functionalityMapping(m, crex2, stereo), stereo, &crex2).empty());
  }

  TEST_CASE("minimal compositions: unbounded and bounded counts, oracles 44-49") {
    const auto& m = *test::transterra();
    const std::set<Iri> stereo{S("StereoImageProvider")};
    CHECK(minimalCompositions(m, pool({{"CREX", 1}}), stereo, unbounded()).empty());
    const auto two = minimalCompositions(m, pool({{"Sherpa", 1}, {"CREX", 1}}), stereo, unbounded());
    CHECK(two == std::vector<ModelPool>{pool({{"CREX", 1}, {"Sherpa", 1}}), pool({{"Sherpa", 1}})});
    const auto payloads = pool({{"PayloadBattery", 2}, {"PayloadCamera", 2}});
    CHECK(minimalCompositions(m, payloads, stereo, unbounded()).size() == 2);
    const auto bounded = minimalCompositions(m, payloads, stereo);
    CHECK(bounded == std::vector<ModelPool>{pool({{"PayloadBattery", 1}, {"PayloadCamera", 2}})});

    const std::set<Iri> f{S("StereoImageProvider"), S("ImageProvider"), S("EmiPowerProvider")};
    const auto p = pool({{"Sherpa", 1}, {"CREX", 2}, {"Payload", 1}});
    CHECK(resourceSupport(m, functionalityMapping(m, p, f, unbounded()), f).size() == 6);
    const auto minimal = resourceSupport(m, functionalityMapping(m, p, f), f, &p);
    CHECK(minimal == std::vector<ModelPool>{pool({{"Sherpa", 1}})});
    // the joint composition search agrees
    CHECK(minimalCompositions(m, p, f) == minimal);
  }

  TEST_CASE("minimal compositions: resource support and supported functionalities, oracles 50-54") {
    const auto& m = *test::transterra();
    const auto sherpa = pool({{"Sherpa", 1}});
    CHECK_FALSE(resourceSupport(m, functionalityMapping(m, sherpa, {S("ImageProvider")}, unbounded()), {S("ImageProvider")}).empty());
    const std::set<Iri> ie{S("ImageProvider"), S("EmiPowerProvider")};
    CHECK_FALSE(resourceSupport(m, functionalityMapping(m, pool({{"Sherpa", 1}, {"CREX", 1}}), ie, unbounded()), ie).empty());
    const std::set<Iri> ts{S("TransportProvider"), S("StereoImageProvider")};
    CHECK_FALSE(resourceSupport(m, functionalityMapping(m, pool({{"Sherpa", 4}, {"CREX", 10}}), ts), ts).empty());
    // an unknown functionality has no composition, so a set containing it has no support
    CHECK(resourceSupport(m, functionalityMapping(m, sherpa, {S("ImageProvider")}), {S("ImageProvider"), S("Nothing")}).empty());

    const auto mapping = functionalityMapping(m, pool({{"Sherpa", 2}, {"Payload", 10}}), allFunctionalities(m));
    CHECK(supportedFunctionalities(mapping, {}).empty());
    const auto supported = supportedFunctionalities(mapping, pool({{"Sherpa", 2}, {"Payload", 12}}));
    CHECK_FALSE(supported.empty());
    CHECK(supported.count(S("MoveTo")) == 1);
  }

  TEST_CASE("minimal compositions: TransportProvider with transportCapacity >= v, oracles 55-58") {
    const auto& m = *test::transterra();
    auto tp = [](double v) {
      return std::vector<ConstrainedFunctionality>{
          {S("TransportProvider"), {{vocab::kTransportCapacity, PropertyConstraint::Op::GreaterEqual, v}}}};
    };
    const auto small = pool({{"CREX", 1}, {"Sherpa", 1}});
    const auto smallMap = functionalityMapping(m, small, {S("TransportProvider")}, unbounded());
    const auto ten = resourceSupport(m, smallMap, tp(10), small);
    CHECK(std::count(ten.begin(), ten.end(), pool({{"Sherpa", 1}})) == 1);  // needs no scaling
    CHECK(std::count(ten.begin(), ten.end(), pool({{"CREX", 5}})) == 0);    // scaled beyond the pool
    CHECK(resourceSupport(m, smallMap, tp(30), small).empty());
    const auto big = pool({{"CREX", 10}, {"Sherpa", 4}});
    const auto bigMap = functionalityMapping(m, big, {S("TransportProvider")});
    CHECK_FALSE(resourceSupport(m, bigMap, tp(10), big).empty());
    const auto thirty = resourceSupport(m, bigMap, tp(30), big);
    CHECK(std::count(thirty.begin(), thirty.end(), pool({{"Sherpa", 3}})) == 1);
  }

  TEST_CASE("minimal compositions: bounded TransTerrA mapping examples of moreorg.md §2.2") {
    const auto& m = *test::transterra();
    const auto p = pool({{"Sherpa", 3}, {"CREX", 2}, {"CoyoteIII", 3}, {"BaseCamp", 5}, {"Payload", 16}});
    const auto mapping = functionalityMapping(m, p, allFunctionalities(m));
    const std::vector<ModelPool> singles{pool({{"CREX", 1}}), pool({{"CoyoteIII", 1}}), pool({{"Sherpa", 1}})};
    for (const char* f : {"MoveTo", "TransportProvider", "LocationImageProvider", "ImageProvider"}) {
      CAPTURE(f);
      CHECK(mapping.at(S(f)) == singles);
    }
    CHECK(mapping.at(S("StereoImageProvider")) == std::vector<ModelPool>{pool({{"Sherpa", 1}})});
    CHECK(mapping.at(S("ManipulationProvider")) == std::vector<ModelPool>{pool({{"Sherpa", 1}})});
    CHECK(mapping.at(S("LogisticHubProvider")) == std::vector<ModelPool>{pool({{"BaseCamp", 1}})});
    // every composition found is minimal, connectable and within the pool
    for (const auto& [f, comps] : mapping)
      for (const auto& c : comps) {
        CAPTURE(m.shortName(f));
        CHECK(isSubPool(c, p));
        CHECK(isMinimal(m, c, {f}));
      }
  }
}
