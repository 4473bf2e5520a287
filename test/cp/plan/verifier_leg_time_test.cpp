// SPDX-License-Identifier: BSD-3-Clause
// Issue 17 item 1, last bullet: the verifier rejects a leg whose travel time exceeds any horizon
// the mission allows. A SherpaTT slowed to 1e-7 m/s needs 1e10 s (317 years) for the 1 km of
// missions/tiny/one-rover-one-payload.xml, more than the 2^29 s the solver's model can represent
// (the value a clamped model would give the leg): a plan whose leg is shorter is rejected for its
// travel time, and when the mission bounds its length, a plan whose leg does take 1e10 s is
// rejected for that bound. Without a bound the honest 1e10 s plan is accepted: the rule is the
// travel time, not a cap on large numbers.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

#include "cp/plan/plan_json.hpp"
#include "cp/plan/plan_loading.hpp"
#include "cp/plan/verifier.hpp"
#include "test/cp/plan/tiny_plans.hpp"
#include "test/violations.hpp"
#include "test_paths.hpp"

using namespace redplan;
using namespace redplan::cp;
namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// one-rover-one-payload with the SherpaTT at `velocity` m/s and `extraConstraint` added.
std::shared_ptr<const Mission> slowMission(const std::string& velocity, const std::string& extraConstraint) {
  std::string xml = slurp(test::kMissionsDir / "tiny" / "one-rover-one-payload.xml");
  const std::string schema = "http://www.rock-robotics.org/2014/01/om-schema#";
  xml.insert(xml.find("  <resources>"), "  <overrides><override><subject>" + schema +
                                            "SherpaTT</subject><property>" + schema +
                                            "nominalVelocity</property><value>" + velocity +
                                            "</value></override></overrides>\n");
  xml.insert(xml.find("    </temporal-constraints>"), extraConstraint);
  const fs::path file = fs::temp_directory_path() / ("redplan_leg_time_" + std::to_string(::getpid()) + ".xml");
  std::ofstream(file) << xml;
  MissionSource src;
  src.missionFile = file.string();
  src.omPath = {(test::kMissionsDir / "orgmodels").string()};
  auto r = loadMissionFor(src, SemanticOptions{});
  fs::remove(file);
  INFO(r.diagnostics.format());
  REQUIRE(r.mission);
  return r.mission;
}

Plan tinyPlan() { return test::loadTinyPlan("one-rover-one-payload"); }

/// The plan with its one leg lasting `seconds`; everything from the leg's arrival on moves with it.
Plan withLegSeconds(Plan p, double seconds) {
  REQUIRE(p.legs.size() == 1);
  const double oldArrival = p.legs[0].arrival;
  const double delta = p.legs[0].departure + seconds - oldArrival;
  auto shift = [&](double& t) {
    if (t >= oldArrival) t += delta;
  };
  for (auto& t : p.times) shift(t.time);
  for (auto& a : p.agents)
    for (auto& s : a.stays) {
      shift(s.arrival);
      if (s.departure) shift(*s.departure);
    }
  for (auto& l : p.legs) shift(l.arrival);
  return p;
}

}  // namespace

TEST_SUITE("cp/plan") {
TEST_CASE("verifier: a leg whose travel time exceeds any horizon the mission allows is rejected") {
  const SemanticOptions options;
  const double need = 1000.0 / 1e-7;  // 1 km at 1e-7 m/s
  const double modelHorizon = double(1 << 29);
  REQUIRE(need > modelHorizon);
  const auto free = slowMission("0.0000001", "");
  // As written (2000 s) and as a model clamped at 2^29 s would write it: too fast for the rover.
  for (double seconds : {2000.0, modelHorizon}) {
    CAPTURE(seconds);
    const auto r = verifyPlan(*free, withLegSeconds(tinyPlan(), seconds), options);
    INFO(redplan::test::violationText(r));
    CHECK(r.count(ViolationKind::TravelTime) == 1);
    CHECK(r.violations.size() == 1);
    CHECK(r.violations.front().message.find("at least 1e+10 s needed at 1e-07 m/s (SherpaTT#0)") != std::string::npos);
  }
  // The leg taking its full 1e10 s breaks no rule of this mission.
  {
    const auto r = verifyPlan(*free, withLegSeconds(tinyPlan(), need), options);
    INFO(redplan::test::violationText(r));
    CHECK(r.valid());
  }
  // A mission that allows at most one day from t0 to t3 has no horizon for that leg: the short
  // plans break the travel time, the honest one the mission's bound.
  const auto bounded = slowMission("0.0000001", "      <duration max=\"86400\"><from>t0</from><to>t3</to></duration>\n");
  for (double seconds : {2000.0, modelHorizon, need}) {
    CAPTURE(seconds);
    const auto r = verifyPlan(*bounded, withLegSeconds(tinyPlan(), seconds), options);
    INFO(redplan::test::violationText(r));
    CHECK_FALSE(r.valid());
    CHECK(r.count(ViolationKind::TravelTime) + r.count(ViolationKind::DurationBound) >= 1);
    if (seconds == need) CHECK(r.count(ViolationKind::DurationBound) == 1);
    else CHECK(r.count(ViolationKind::TravelTime) == 1);
  }
  // Control: at the model's own 0.5 m/s the bundled plan is valid under the one-day bound.
  CHECK(verifyPlan(*slowMission("0.5", "      <duration max=\"86400\"><from>t0</from><to>t3</to></duration>\n"),
                   tinyPlan(), options)
            .valid());
}
}
