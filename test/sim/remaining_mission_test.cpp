// SPDX-License-Identifier: BSD-3-Clause
// State -> remaining mission: at moments throughout a plan (during stays, legs and requirements),
// the remainder written as XML reads back and validates, and with nothing damaged the rest of the
// plan verifies against it with no exception (groups travelling on together start docked,
// <start-coalition/>); damaged agents are withdrawn; requirements in progress resume and
// broken ones are dropped.
#include <doctest/doctest.h>

#include "cp/mission/mission_reader.hpp"
#include "cp/mission/mission_writer.hpp"
#include "cp/plan/plan_index.hpp"
#include "cp/plan/verifier.hpp"
#include "search/solve.hpp"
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

void checkRestOfPlan(const cp::Mission& mission, const cp::Plan& plan) {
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
    CHECK(report.valid());  // with no exception: groups travelling on together start docked
    ++moments;
  }
  CHECK(moments >= 6);
}

}  // namespace

TEST_CASE("remaining mission: with nothing failed the rest of the plan is a plan of it (rovers moving alone)") {
  const auto mission = test::loadMissionFile(test::kMissionsDir / "tiny" / "two-rovers-image.xml");
  const auto plan = test::loadVerifiedPlan(*mission, test::kMissionsDir / "tiny" / "two-rovers-image.plan.json");
  checkRestOfPlan(*mission, plan);
}

TEST_CASE("remaining mission: carried payloads, groups travelling on together start docked and the rest verifies exactly") {
  const auto mission = test::loadMissionFile(test::kMissionsDir / "tiny" / "relay-three-sites.xml");
  const auto plan = test::loadVerifiedPlan(*mission, test::kMissionsDir / "tiny" / "relay-three-sites.plan.json");
  checkRestOfPlan(*mission, plan);
  // Both kinds of docked group, 10 s before SherpaTT#0 leaves the depot with Payload#0 and #1
  // (its rho of 2100 s is under way: docked, held 10 s) while SherpaTT#1 is on its way to siteB
  // with Payload#2 (arriving docked).
  const auto& docking = plan.legs[0];
  const auto& moving = plan.legs[1];
  REQUIRE(docking.carried.size() == 2);
  REQUIRE(moving.carried.size() == 1);
  ExecutionState state;
  state.time = docking.departure - 10.0;
  REQUIRE(state.time > moving.departure);
  REQUIRE(state.time < moving.arrival);
  const auto rem = remainingMission(*mission, plan, state);
  REQUIRE(rem.mission);
  std::map<std::string, std::size_t> dockedAt;  // location -> agents of its docked start requirement
  for (const auto& r : rem.mission->requirements()) {
    if (!r.startCoalition) continue;
    CHECK(r.start);
    for (const auto& a : rem.mission->agents()) dockedAt[rem.mission->location(r.location).name] += a.startRequirement == r.id;
  }
  CHECK(dockedAt.size() == 2);
  CHECK(dockedAt[docking.from] == 3);
  CHECK(dockedAt[moving.to] == 2);
  // Without the marks the rest of the plan pays the docking group's rho again from t.
  cp::MissionSpec undocked = rem.spec;
  for (auto& r : undocked.requirements) r.startCoalition = false;
  auto plain = cp::Mission::create(undocked, mission->model(), mission->options());
  REQUIRE(plain.mission);
  const auto report = cp::verifyPlan(*plain.mission, rem.rest, rem.rest.options);
  CHECK(report.count(cp::ViolationKind::Reconfiguration) >= 1);
  const auto restReport = cp::verifyPlan(*rem.mission, rem.rest, rem.rest.options);
  CHECK(restReport.valid());
  // The solver reads the marks as the verifier does: re-solved without a warm start, the
  // remainder's optimum is no worse than the rest of the plan, and strictly better than that of
  // the unmarked remainder, which pays the docking again.
  search::PlannerOptions o;
  o.search.strategy = search::Strategy::Bab;
  o.search.timeLimitSeconds = 60;
  const auto docked = search::solve(rem.mission, o);
  REQUIRE(docked.best);
  CHECK(cp::verifyPlan(*rem.mission, *docked.best, docked.best->options).valid());
  CHECK(docked.best->cost.cost <= restReport.score.cost + 1e-6);
  const auto loose = search::solve(plain.mission, o);
  REQUIRE(loose.best);
  CHECK(docked.best->cost.cost < loose.best->cost.cost - 1e-6);
}

TEST_CASE("remaining mission: the bundled simulation plans") {
  for (const char* name : {"sim-spread", "sim-spare"}) {
    INFO(name);
    const auto mission = test::loadMissionFile(test::kMissionsDir / "sim" / (std::string(name) + ".xml"));
    const auto plan = test::loadVerifiedPlan(*mission, test::kMissionsDir / "sim" / (std::string(name) + ".plan.json"));
    checkRestOfPlan(*mission, plan);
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
