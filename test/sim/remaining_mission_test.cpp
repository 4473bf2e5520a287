// SPDX-License-Identifier: BSD-3-Clause
// State -> remaining mission: at moments throughout a plan (during stays, legs and requirements),
// the remainder written as XML reads back and validates, and with nothing damaged the rest of the
// plan verifies against it; damaged agents are withdrawn; requirements in progress resume and
// broken ones are dropped.
#include <doctest/doctest.h>

#include "cp/mission/mission_reader.hpp"
#include "cp/mission/mission_writer.hpp"
#include "cp/plan/plan_index.hpp"
#include "cp/plan/verifier.hpp"
#include "sim/remaining_mission.hpp"
#include "sim_test_support.hpp"

using namespace redplan;
using namespace redplan::sim;

namespace {

// Moments spread over the plan: every stay arrival/departure and leg, just after and midway.
std::vector<double> momentsOf(const cp::Plan& plan) {
  std::vector<double> events;
  for (const auto& t : plan.times) events.push_back(t.time);
  for (const auto& l : plan.legs) {
    events.push_back(l.departure);
    events.push_back(l.arrival);
  }
  std::sort(events.begin(), events.end());
  std::vector<double> out;
  for (std::size_t i = 0; i + 1 < events.size(); ++i) {
    if (events[i + 1] - events[i] < 10.0) continue;
    out.push_back(events[i] + 2.5);                      // just after an event
    out.push_back(0.5 * (events[i] + events[i + 1]));    // between two events
  }
  return out;
}

// Writes the remainder, reads it back with the same model and checks that it validates.
void checkRoundTrip(const RemainingMission& rem, const cp::Mission& original) {
  REQUIRE(rem.mission);
  const std::string xml = cp::writeMissionXml(rem.spec);
  cp::LoadOptions lo;
  lo.model = original.model();
  lo.mission = original.options();
  auto back = cp::loadMissionText(xml, "remainder.xml", lo);
  INFO(back.diagnostics.format());
  REQUIRE(back.mission);
  CHECK(back.mission->sameContent(*rem.mission));
}

void checkRestOfPlan(const cp::Mission& mission, const cp::Plan& plan, bool exact) {
  int moments = 0;
  for (double t : momentsOf(plan)) {
    ExecutionState state;
    state.time = t;
    const auto rem = remainingMission(mission, plan, state);
    INFO("t = " << t << "\n" << rem.diagnostics.format());
    REQUIRE(rem.mission);
    checkRoundTrip(rem, mission);
    // every available agent of the plan is still there, under a matched name
    std::size_t available = 0;
    for (const auto& a : mission.agents()) available += a.available() ? 1 : 0;
    CHECK(rem.agentOrigin.size() == available);
    const auto report = cp::verifyPlan(*rem.mission, rem.rest, rem.rest.options);
    INFO(test::violationText(report));
    if (exact) {
      CHECK(report.valid());
    } else {
      CHECK(report.violations.size() == report.count(cp::ViolationKind::Reconfiguration));
    }
    ++moments;
  }
  CHECK(moments >= 6);
}

}  // namespace

TEST_CASE("remaining mission: with nothing failed the rest of the plan is a plan of it (rovers moving alone)") {
  const auto mission = test::loadMissionFile(test::kMissionsDir / "tiny" / "two-rovers-image.xml");
  const auto plan = test::loadVerifiedPlan(*mission, test::kMissionsDir / "tiny" / "two-rovers-image.plan.json");
  checkRestOfPlan(*mission, plan, true);
}

TEST_CASE("remaining mission: carried payloads, only the reconfiguration of groups formed before t is charged again") {
  const auto mission = test::loadMissionFile(test::kMissionsDir / "tiny" / "relay-three-sites.xml");
  const auto plan = test::loadVerifiedPlan(*mission, test::kMissionsDir / "tiny" / "relay-three-sites.plan.json");
  checkRestOfPlan(*mission, plan, false);
}

TEST_CASE("remaining mission: the bundled simulation plans") {
  for (const char* name : {"sim-spread", "sim-spare"}) {
    INFO(name);
    const auto mission = test::loadMissionFile(test::kMissionsDir / "sim" / (std::string(name) + ".xml"));
    const auto plan = test::loadVerifiedPlan(*mission, test::kMissionsDir / "sim" / (std::string(name) + ".plan.json"));
    checkRestOfPlan(*mission, plan, false);
  }
}

TEST_CASE("remaining mission: damaged agents are withdrawn, in-progress requirements resume, broken ones go") {
  const auto mission = test::loadMissionFile(test::kMissionsDir / "sim" / "sim-spread.xml");
  const auto plan = test::loadVerifiedPlan(*mission, test::kMissionsDir / "sim" / "sim-spread.plan.json");
  const cp::PlanIndex index(*mission, plan);
  // the middle of the last requirement
  const cp::Requirement* last = nullptr;
  for (const auto& r : mission->requirements())
    if (!last || index.time(r.to).value() > index.time(last->to).value()) last = &r;
  REQUIRE(last);
  const double mid = 0.5 * (index.time(last->from).value() + index.time(last->to).value());
  const auto* assigned = index.assignment(last->id);
  REQUIRE(assigned);
  REQUIRE(!assigned->agents.empty());

  SUBCASE("in progress, not broken: resumes at replan-resume, everything else finished is gone") {
    ExecutionState state;
    state.time = mid;
    const auto rem = remainingMission(*mission, plan, state);
    REQUIRE(rem.mission);
    std::size_t tasks = 0;
    for (const auto& r : rem.mission->requirements()) {
      if (r.start) continue;
      ++tasks;
      CHECK(rem.mission->timepoint(r.from).name == kResumeTimepoint);
      CHECK(r.fileIds == last->fileIds);
    }
    CHECK(tasks == 1);
    CHECK(cp::verifyPlan(*rem.mission, rem.rest, rem.rest.options).valid());
  }
  SUBCASE("broken while in progress: dropped; a damaged agent is no longer available") {
    ExecutionState state;
    state.time = mid;
    state.broken.insert(last->id);
    state.damaged.insert(assigned->agents.front());
    const auto rem = remainingMission(*mission, plan, state);
    REQUIRE(rem.mission);
    checkRoundTrip(rem, *mission);
    for (const auto& r : rem.mission->requirements()) CHECK(r.start);
    CHECK(rem.dropped.count(last->id) == 1);
    std::size_t available = 0, before = 0;
    for (const auto& a : rem.mission->agents()) available += a.available() ? 1 : 0;
    for (const auto& a : mission->agents()) before += a.available() ? 1 : 0;
    CHECK(available == rem.agentOrigin.size());
    CHECK(available + 1 == before);
    for (const auto& [now, old] : rem.agentOrigin) CHECK(old != assigned->agents.front());
    CHECK(rem.mission->agents().size() == mission->agents().size());  // still in the pool
  }
}
