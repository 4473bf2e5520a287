// SPDX-License-Identifier: BSD-3-Clause
// The restrictions of the layered model (cp/model/restrictions.hpp) on bundled missions: each is
// named exactly where no lemma of docs/design/model.md ("Exactness") removes it.
#include <doctest/doctest.h>

#include <string>

#include "cp/mission/mission_reader.hpp"
#include "cp/model/restrictions.hpp"
#include "test_paths.hpp"

using namespace redplan;
using namespace redplan::cp;

namespace {

std::shared_ptr<const ModelInstance> instanceOf(const std::string& file, ModelOptions options = {}) {
  LoadOptions load;
  load.catalog = orgmodel::Catalog::fromEnvironment();
  auto result = loadMission(test::kMissionsDir / "tiny" / file, load);
  INFO(result.diagnostics.format());
  REQUIRE(result.mission);
  auto built = buildModelInstance(result.mission, options);
  INFO(built.diagnostics.format());
  REQUIRE(built.instance);
  return built.instance;
}

std::string ids(const std::vector<SearchRestriction>& rs) {
  std::string s;
  for (const auto& r : rs) s += (s.empty() ? "" : ",") + r.id;
  return s;
}

}  // namespace

TEST_SUITE("cp/model") {
TEST_CASE("restrictions: none where nothing can move (one location, or nothing mobile)") {
  for (const char* file : {"stationary-watch.xml", "no-carrier.xml"}) {
    CAPTURE(file);
    const auto in = instanceOf(file);
    CHECK(stationaryLemmaHolds(*in));
    CHECK(horizonLemmaHolds(*in));
    CHECK(ids(searchRestrictions(*in)).empty());
  }
}

TEST_CASE("restrictions: one leg per gap is named wherever an agent may move") {
  for (const char* file : {"one-rover-one-payload.xml", "ferry-three-basecamps.xml", "relay-three-sites.xml"}) {
    CAPTURE(file);
    const auto in = instanceOf(file);
    CHECK_FALSE(stationaryLemmaHolds(*in));
    CHECK_FALSE(noCargoLemmaHolds(*in));
    CHECK(ids(searchRestrictions(*in)) == "one-leg-per-gap");
  }
}

TEST_CASE("restrictions: several rovers with nothing to carry are exact with legs across layers") {
  // two-rovers-image: a SherpaTT and a CoyoteIII, no immobile agent (lemma "no cargo").
  const auto in = instanceOf("two-rovers-image.xml");
  CHECK(in->transitLegs);  // model.transit-legs = -1 turns it on because the lemma needs it
  CHECK(noCargoLemmaHolds(*in));
  CHECK(ids(searchRestrictions(*in)).empty());
  // Without legs across layers the same mission keeps the restriction.
  ModelOptions layered;
  layered.transitLegs = 0;
  const auto off = instanceOf("two-rovers-image.xml", layered);
  CHECK_FALSE(off->transitLegs);
  CHECK(ids(searchRestrictions(*off)) == "one-leg-per-gap");
  // relay-three-sites has payloads to carry and two carriers: no lemma, no legs across layers.
  CHECK_FALSE(instanceOf("relay-three-sites.xml")->transitLegs);
}

TEST_CASE("restrictions: the order of unordered timepoints is named with the number of orders") {
  const auto in = instanceOf("partial-order-visits-a.xml");
  const auto rs = searchRestrictions(*in);
  // One SherpaTT that every requirement needs: the lone-mover lemma holds in every order.
  CHECK(ids(rs) == "timepoint-order");
  CHECK(rs[0].text.find("one of 6 orders") != std::string::npos);
  OrderCoverage all;
  all.allExtensions = true;
  CHECK(ids(searchRestrictions(*in, all)).empty());
}

TEST_CASE("restrictions: the lone-mover lemma needs one pinned mobile agent and nothing worth carrying") {
  CHECK(loneMoverLemmaHolds(*instanceOf("partial-order-visits-a.xml")));
  // The SherpaTT alone must reach the site (the payload stays): its infeasibility is exact.
  CHECK(loneMoverLemmaHolds(*instanceOf("infeasible-in-time.xml")));
  CHECK(ids(searchRestrictions(*instanceOf("infeasible-in-time.xml"))).empty());
  // A payload that must be carried to a site: several trips could pay, the lemma does not apply.
  CHECK_FALSE(loneMoverLemmaHolds(*instanceOf("one-rover-one-payload.xml")));
  CHECK_FALSE(loneMoverLemmaHolds(*instanceOf("ferry-three-basecamps.xml")));
  // Two mobile agents may move asynchronously.
  CHECK_FALSE(loneMoverLemmaHolds(*instanceOf("two-rovers-image.xml")));
  ModelOptions rewarded;
  rewarded.semantics.alpha = -1;  // energy rewarded: a pointless leg could pay
  CHECK_FALSE(loneMoverLemmaHolds(*instanceOf("partial-order-visits-a.xml", rewarded)));
  ModelOptions partial;
  partial.semantics.allowPartial = true;  // a dropped requirement does not pin the mover
  CHECK_FALSE(loneMoverLemmaHolds(*instanceOf("partial-order-visits-a.xml", partial)));
}

TEST_CASE("restrictions: the horizon cap is named when the cost could fall as a gap grows, or the cap is too small") {
  ModelOptions o;
  o.semantics.epsilon = 10;  // rewarding low safety: longer requirements would pay
  CHECK(ids(searchRestrictions(*instanceOf("stationary-watch.xml", o))) == "horizon-cap");
  ModelOptions alpha;
  alpha.semantics.alpha = -1;  // rewarding energy: a longer horizon would pay; a pointless move too
  CHECK(ids(searchRestrictions(*instanceOf("stationary-watch.xml", alpha))) == "one-leg-per-gap,horizon-cap");
  // nothing mobile: no plan has a leg whatever the weights
  CHECK(ids(searchRestrictions(*instanceOf("no-carrier.xml", alpha))) == "horizon-cap");
  ModelOptions small;
  small.horizonMaxSeconds = 100;  // below the 600 s duration minimum plus the gaps
  CHECK(ids(searchRestrictions(*instanceOf("stationary-watch.xml", small))) == "horizon-cap");
  ModelOptions large;
  large.horizonMaxSeconds = 100000;
  CHECK(ids(searchRestrictions(*instanceOf("stationary-watch.xml", large))).empty());
}
}
