// SPDX-License-Identifier: BSD-3-Clause
// Waypoint layers (cp/model/waypoints.hpp) and the lone-carrier bound (restrictions.hpp): where
// the layers go, that no plan names them, and the bound recomputed by hand from the mission.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "cp/mission/mission_reader.hpp"
#include "cp/model/model_instance.hpp"
#include "cp/model/restrictions.hpp"
#include "cp/model/waypoints.hpp"
#include "test_paths.hpp"

using namespace redplan;
using namespace redplan::cp;

namespace {
std::shared_ptr<const ModelInstance> tinyInstance(const std::string& file) {
  LoadOptions load;
  load.catalog = orgmodel::Catalog::fromEnvironment();
  auto loaded = loadMission(test::kMissionsDir / "tiny" / file, load);
  REQUIRE(loaded.mission);
  auto built = buildModelInstance(loaded.mission, ModelOptions{});
  REQUIRE(built.instance);
  return built.instance;
}
}  // namespace

TEST_SUITE("cp/model") {
TEST_CASE("waypoints: W layers in every gap before the last requirement start, none after, none named") {
  const auto base = tinyInstance("ferry-three-basecamps.xml");  // t0 < t1 < t2 < t3, last start t2
  REQUIRE(base->layerCount() == 4);
  CHECK(withWaypoints(base, 0) == base);
  const auto w = withWaypoints(base, 3);
  // Gaps t0-t1 and t1-t2 get 3 each; t2-t3 (after the last start) none.
  CHECK(w->layerCount() == 4 + 2 * 3);
  CHECK(w->missionTimepointCount() == 4);
  CHECK(w->waypointsPerGap == 3);
  CHECK(w->layerOf(base->layerOrder[2]) == 2 + 2 * 3);
  for (int k = 0; k < w->layerCount(); ++k) {
    const int t = w->layerOrder[static_cast<std::size_t>(k)];
    const bool mission = t < w->missionTimepointCount();
    CAPTURE(k);
    CHECK(mission == (k == 0 || k == 4 || k == 8 || k == 9));
  }
  // A requirement covers the waypoint layers inside its interval and no other.
  CHECK(w->activeAt(0, 3));   // r0 [t0, t1]: layers 0..4
  CHECK_FALSE(w->activeAt(0, 5));
  // More layers, a larger derived horizon bound.
  CHECK(w->horizonMax > base->horizonMax);
}

TEST_CASE("waypoints: the lone-carrier bound is floor(H_bound / shortest crossing), recomputed from the mission") {
  const auto in = tinyInstance("ferry-three-basecamps.xml");
  const auto& sem = in->options.semantics;
  // Every plan uses the three BaseCamps (the site requirement needs all of them) and the SherpaTT
  // (they must leave the depot); the only crossing is depot-site, 1000 m.
  double watts = 0;
  for (const auto& a : in->agents) watts += in->types[static_cast<std::size_t>(a.type)].powerWatts;
  double velocity = 0;
  for (const auto& t : in->types)
    if (t.mobile) velocity = t.velocity;
  REQUIRE(velocity > 0);
  for (double cost : {-108.417291, -108.9, -109.5}) {
    CAPTURE(cost);
    // The integer cost's rounding: half a SAF weight unit per step, plus the energy floor.
    const double rounding = (0.5 * in->options.safetyResolution + 2.0) / in->options.costResolution;
    const double h = (cost - sem.beta - std::min(0.0, sem.epsilon) + rounding) * in->eMaxKwh * 3.6e6 / (sem.alpha * watts);
    CHECK(loneCarrierWaypoints(*in, cost) == static_cast<int>(std::floor(h / (1000.0 / velocity))));
  }
  CHECK(loneCarrierWaypoints(*in, -120.0) == 0);  // below -110 nothing is cheaper
  // Two mobile agents: the lemma does not apply.
  CHECK(loneCarrierWaypoints(*tinyInstance("two-rovers-image.xml"), 0.0) == -1);
}
}
