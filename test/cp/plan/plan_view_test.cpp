// SPDX-License-Identifier: BSD-3-Clause
// The viewer's data (cp/plan/plan_view.hpp): every violation the verifier reports on a broken
// plan is tied to the elements its message names, and the document is safe to inline in a page.
#include <doctest/doctest.h>

#include <fmt/format.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "cp/plan/plan_json.hpp"
#include "cp/plan/plan_loading.hpp"
#include "cp/plan/plan_view.hpp"
#include "cp/plan/verifier.hpp"
#include "test_paths.hpp"

using namespace redplan;

namespace {

struct Loaded {
  std::shared_ptr<const cp::Mission> mission;
  cp::Plan plan;
};

Loaded relay() {
  const std::string dir = (test::kMissionsDir / "tiny").string();
  Diagnostics d;
  auto plan = cp::readPlanFile(dir + "/relay-three-sites.plan.json", d);
  REQUIRE(plan);
  cp::MissionSource source;
  source.missionFile = dir + "/relay-three-sites.xml";
  auto m = cp::loadMissionFor(source, plan->options);
  REQUIRE(m.mission);
  return {m.mission, *plan};
}

template <class T, class U>
bool has(const std::vector<T>& v, const U& x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

}  // namespace

TEST_SUITE("cp/plan") {
  TEST_CASE("plan view: violation messages point at their requirement, agents, leg and locations") {
    auto [mission, plan] = relay();
    const auto& m = *mission;
    // the verifier's own forms
    auto t = cp::violationTargets(m, plan, "requirement 1 at siteA [t2,t3]: Payload#0 is not at siteA during the whole [5100 s, 5200 s]");
    CHECK(t.requirements == std::vector<int>{1});
    CHECK(t.agents == std::vector<std::string>{"Payload#0"});
    CHECK(t.locations == std::vector<std::string>{"siteA"});
    CHECK(t.timepoints == std::vector<std::string>{"t2", "t3"});
    REQUIRE(!plan.legs.empty());
    const auto& leg = plan.legs.front();
    const std::string legText = "leg " + leg.from + "->" + leg.to + " [" + fmt::format("{:g}", leg.departure) + " s, " +
                                fmt::format("{:g}", leg.arrival) + " s]: takes 1 s";
    t = cp::violationTargets(m, plan, legText);
    CHECK(t.legs == std::vector<std::size_t>{0});
    CHECK(has(t.locations, leg.from));
    CHECK(has(t.locations, leg.to));
    // names the mission lacks are not targets
    t = cp::violationTargets(m, plan, "agent Rover#7 moves nowhere->siteZ [1 s, 2 s] on no leg that lists it");
    CHECK(t.agents.empty());
    CHECK(t.locations.empty());
    CHECK(t.legs.empty());
  }

  TEST_CASE("plan view: each violation of a broken plan names at least one element, and the document has no raw '<'") {
    auto [mission, plan] = relay();
    // one Payload fewer at siteA, and the first leg made far too fast
    plan.requirements.at(1).agents.erase(plan.requirements.at(1).agents.begin());
    plan.legs.at(0).arrival = plan.legs.at(0).departure + 1;
    const auto report = cp::verifyPlan(*mission, plan, plan.options);
    REQUIRE(report.violations.size() >= 2);
    for (const auto& v : report.violations) {
      const auto t = cp::violationTargets(*mission, plan, v.message);
      CHECK_MESSAGE(t.requirements.size() + t.agents.size() + t.legs.size() + t.locations.size() > 0, v.message);
    }
    plan.generator = "</script><script>alert(1)</script>";
    const std::string text = cp::planViewJson(*mission, plan, report, "plan.json");
    CHECK(text.find('<') == std::string::npos);
    const auto doc = nlohmann::json::parse(text);
    CHECK(doc["plan"]["generator"] == plan.generator);  // the same string after parsing
    CHECK(doc["verification"]["violations"].size() == report.violations.size());
    CHECK(doc["verification"]["valid"] == false);
    CHECK(doc["requirements"].size() == mission->requirements().size());
  }
}
