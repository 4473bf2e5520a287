// SPDX-License-Identifier: BSD-3-Clause
// The verifier accepts every hand-written plan of missions/tiny/ and, for each class of
// violation, a plan broken in exactly one way gets exactly that violation.
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <functional>

#include "cp/mission/mission_reader.hpp"
#include "cp/plan/plan_json.hpp"
#include "cp/plan/plan_loading.hpp"
#include "cp/plan/scoring.hpp"
#include "cp/plan/verifier.hpp"
#include "test/violations.hpp"
#include "orgmodel/vocabulary.hpp"
#include "test_paths.hpp"

using namespace redplan;
using namespace redplan::cp;

namespace {

std::shared_ptr<const Mission> loadTiny(const std::string& name, const SemanticOptions& options = {}) {
  MissionSource src;
  src.missionFile = (test::kMissionsDir / "tiny" / (name + ".xml")).string();
  auto r = loadMissionFor(src, options);
  INFO(r.diagnostics.format());
  REQUIRE(r.mission);
  return r.mission;
}

Plan loadTinyPlan(const std::string& name) {
  Diagnostics d;
  auto p = readPlanFile(test::kMissionsDir / "tiny" / (name + ".plan.json"), d);
  INFO(d.format());
  REQUIRE(p);
  return *p;
}

/// A mission built from a tiny mission's spec after `edit`.
std::shared_ptr<const Mission> editedMission(const std::string& name, const std::function<void(MissionSpec&)>& edit) {
  auto base = loadTiny(name);
  MissionSpec spec = base->spec();
  edit(spec);
  // the base model has no overrides applied when the tiny mission has none
  auto r = Mission::create(spec, base->model());
  INFO(r.diagnostics.format());
  REQUIRE(r.mission);
  return r.mission;
}

/// All violations are of `kind` and there is at least one.
void expectOnly(const VerificationReport& r, ViolationKind kind) {
  INFO(test::violationText(r));
  CHECK(r.count(kind) >= 1);
  CHECK(r.count(kind) == r.violations.size());
}

Stay& stay(Plan& p, const std::string& agent, std::size_t k) {
  for (auto& a : p.agents) {
    if (a.agent == agent) return a.stays.at(k);
  }
  FAIL("no route for " << agent);
  throw 0;
}

void setTime(Plan& p, const std::string& tp, double t) {
  for (auto& x : p.times) {
    if (x.name == tp) x.time = t;
  }
}

RequirementAssignment& req(Plan& p, int id) {
  for (auto& r : p.requirements) {
    if (r.id == id) return r;
  }
  FAIL("no requirement " << id);
  throw 0;
}

}  // namespace

TEST_SUITE("cp/plan") {
  TEST_CASE("verifier: every tiny mission has a hand-written plan that verifies") {
    std::size_t seen = 0;
    for (const auto& e : std::filesystem::directory_iterator(test::kMissionsDir / "tiny")) {
      if (e.path().extension() != ".xml") continue;
      const std::string name = e.path().stem().string();
      CAPTURE(name);
      REQUIRE(std::filesystem::exists(e.path().parent_path() / (name + ".plan.json")));
      const Plan plan = loadTinyPlan(name);
      const auto mission = loadTiny(name, plan.options);
      const auto report = verifyPlan(*mission, plan, plan.options);
      INFO(test::violationText(report));
      CHECK(report.valid());
      ++seen;
    }
    CHECK(seen >= 4);
  }

  TEST_CASE("verifier: a plan with its recomputed score verifies, a wrong cost is a score mismatch") {
    auto mission = loadTiny("relay-three-sites");
    Plan plan = loadTinyPlan("relay-three-sites");
    const auto s = scorePlan(*mission, plan, plan.options);
    plan.costReported = true;
    plan.cost.sat = s.sat;
    plan.cost.saf = s.saf;
    plan.cost.energyKwh = s.energyKwh;
    plan.cost.eMaxKwh = s.eMaxKwh;
    plan.cost.cost = s.cost;
    for (std::size_t i = 0; i < s.requirements.size(); ++i) {
      auto& ra = req(plan, mission->requirement(s.requirements[i].requirement).fileIds.front());
      ra.reliability = s.requirements[i].reliability;
      ra.reliabilityReported = true;
    }
    CHECK(verifyPlan(*mission, plan, plan.options).valid());
    // semantics §4 by hand: 4 of 4 satisfied; E = (2*120 + 3*25) W * 9000 s
    CHECK(s.sat == doctest::Approx(1.0));
    CHECK(s.energyKwh == doctest::Approx((2 * 120.0 + 3 * 25.0) * 9000.0 / 3.6e6));
    CHECK(s.cost == doctest::Approx(s.energyKwh / s.eMaxKwh - 100.0 - 10.0 * s.saf));
    plan.cost.cost += 1.0;
    expectOnly(verifyPlan(*mission, plan, plan.options), ViolationKind::ScoreMismatch);
  }

  TEST_CASE("verifier: unknown agent name") {
    auto mission = loadTiny("relay-three-sites");
    Plan plan = loadTinyPlan("relay-three-sites");
    req(plan, 1).agents.push_back("Payload#7");
    expectOnly(verifyPlan(*mission, plan, plan.options), ViolationKind::UnknownName);
  }

  TEST_CASE("verifier: missing time") {
    auto mission = loadTiny("relay-three-sites");
    Plan plan = loadTinyPlan("relay-three-sites");
    plan.times.erase(std::remove_if(plan.times.begin(), plan.times.end(), [](auto& t) { return t.name == "t6"; }),
                     plan.times.end());
    expectOnly(verifyPlan(*mission, plan, plan.options), ViolationKind::MissingTime);
  }

  TEST_CASE("verifier: the earliest time must be 0") {
    auto mission = loadTiny("relay-three-sites");
    Plan plan = loadTinyPlan("relay-three-sites");
    setTime(plan, "t0", 5);
    expectOnly(verifyPlan(*mission, plan, plan.options), ViolationKind::TimeOrigin);
  }

  TEST_CASE("verifier: `<` means at least 1 s") {
    auto mission = loadTiny("relay-three-sites");
    Plan plan = loadTinyPlan("relay-three-sites");
    setTime(plan, "t4", 5200.5);  // t3 = 5200 < t4 by only 0.5 s
    const auto r = verifyPlan(*mission, plan, plan.options);
    expectOnly(r, ViolationKind::TemporalRelation);
    CHECK(r.violations.size() == 1);
  }

  TEST_CASE("verifier: duration bounds") {
    auto mission = editedMission("one-rover-one-payload", [](MissionSpec& s) {
      s.durations.push_back({"t2", "t3", std::nullopt, 1000.0, {}});
    });
    Plan plan = loadTinyPlan("one-rover-one-payload");  // t3 - t2 = 1600 s
    const auto r = verifyPlan(*mission, plan, plan.options);
    expectOnly(r, ViolationKind::DurationBound);
    CHECK(r.violations.front().message == "duration(t2,t3) = 1600 s, at most 1000 s allowed");
  }

  TEST_CASE("verifier: minimum activity time") {
    SemanticOptions o;
    o.minActivitySeconds = 1800;
    auto mission = loadTiny("one-rover-one-payload", o);
    Plan plan = loadTinyPlan("one-rover-one-payload");  // [0,1400] and [3400,5000]
    const auto r = verifyPlan(*mission, plan, o);
    expectOnly(r, ViolationKind::MinActivity);
    CHECK(r.violations.size() == 2);
  }

  TEST_CASE("verifier: a missing requirement is unsatisfied unless allow-partial") {
    auto mission = loadTiny("one-rover-one-payload");
    Plan plan = loadTinyPlan("one-rover-one-payload");
    plan.requirements.pop_back();
    expectOnly(verifyPlan(*mission, plan, plan.options), ViolationKind::Unsatisfied);
    SemanticOptions partial = plan.options;
    partial.allowPartial = true;
    const auto r = verifyPlan(*mission, plan, partial);
    CHECK(r.valid());
    CHECK(r.score.sat == doctest::Approx(0.5));
  }

  TEST_CASE("verifier: cardinality, in the issue's message style") {
    auto mission = loadTiny("relay-three-sites");
    Plan plan = loadTinyPlan("relay-three-sites");
    auto& a = req(plan, 1).agents;
    a.erase(std::find(a.begin(), a.end(), "Payload#1"));
    const auto r = verifyPlan(*mission, plan, plan.options);
    expectOnly(r, ViolationKind::Cardinality);
    REQUIRE(r.violations.size() == 1);
    CHECK(r.violations.front().message == "requirement 1 at siteA [t2,t3]: 1 Payload assigned, at least 2 required");
  }

  TEST_CASE("verifier: functional support") {
    auto mission = loadTiny("two-rovers-image");
    Plan plan = loadTinyPlan("two-rovers-image");
    req(plan, 2).agents.clear();  // nobody provides LocationImageProvider at siteB
    expectOnly(verifyPlan(*mission, plan, plan.options), ViolationKind::FunctionalSupport);
  }

  TEST_CASE("verifier: min-property on the providers of a functionality") {
    const std::string s = std::string(orgmodel::vocab::kSchema);
    auto mission = editedMission("two-rovers-image", [&](MissionSpec& spec) {
      MissionSpec::ModelConstraintItem c;
      c.kind = ModelConstraintKind::MinProperty;
      c.model = s + "LocationImageProvider";
      c.property = s + "nominalVelocity";
      c.value = 0.3;  // SherpaTT 0.5 passes at siteA, CoyoteIII 0.2 fails at siteB
      c.hasValue = true;
      c.references = {"1", "2"};
      spec.modelConstraints.push_back(c);
    });
    Plan plan = loadTinyPlan("two-rovers-image");
    const auto r = verifyPlan(*mission, plan, plan.options);
    expectOnly(r, ViolationKind::PropertyBound);
    CHECK(r.violations.size() == 1);
  }

  TEST_CASE("verifier: presence over the whole interval") {
    auto mission = loadTiny("one-rover-one-payload");
    Plan plan = loadTinyPlan("one-rover-one-payload");
    setTime(plan, "t2", 3300);  // the payload arrives at 3400
    expectOnly(verifyPlan(*mission, plan, plan.options), ViolationKind::Presence);
  }

  TEST_CASE("verifier: route must start at the start location at time 0") {
    auto mission = loadTiny("two-rovers-image");
    Plan plan = loadTinyPlan("two-rovers-image");
    stay(plan, "SherpaTT#0", 0).location = "siteB";
    const auto r = verifyPlan(*mission, plan, plan.options);
    INFO(test::violationText(r));
    CHECK(r.count(ViolationKind::RouteStart) == 1);
    // the start stay is also where requirement 0 needs the agent, and the leg leaves from depot:
    CHECK(r.count(ViolationKind::RouteStart) + r.count(ViolationKind::Presence) + r.count(ViolationKind::LegMismatch) ==
          r.violations.size());
  }

  TEST_CASE("verifier: stays must be time-ordered") {
    auto mission = loadTiny("one-rover-one-payload");
    Plan plan = loadTinyPlan("one-rover-one-payload");
    stay(plan, "SherpaTT#0", 1).departure = 3300;  // leaves the site before arriving there
    expectOnly(verifyPlan(*mission, plan, plan.options), ViolationKind::RouteOrder);
  }

  TEST_CASE("verifier: an available agent without a route stays at its start location") {
    auto mission = loadTiny("two-sites-two-payloads");
    Plan plan = loadTinyPlan("two-sites-two-payloads");
    auto dropRoute = [](Plan& p, const std::string& agent) {
      std::erase_if(p.agents, [&](const AgentRoute& r) { return r.agent == agent; });
      for (auto& leg : p.legs) std::erase(leg.carried, agent);
    };
    SUBCASE("an agent that never leaves its start may omit its route") {
      // a fourth Payload, named by the start requirement at the depot and used nowhere else
      auto bigger = editedMission("relay-three-sites", [](MissionSpec& spec) {
        for (auto& item : spec.pool)
          if (item.model.find("Payload") != std::string::npos) item.count = 4;
        for (auto& r : spec.requirements)
          for (auto& res : r.resources)
            if (r.id == 0 && res.model.find("Payload") != std::string::npos) res.minCount = 4;
      });
      Plan relay = loadTinyPlan("relay-three-sites");
      req(relay, 0).agents.push_back("Payload#3");
      const auto r = verifyPlan(*bigger, relay, relay.options);
      INFO(test::violationText(r));
      CHECK(r.valid());
    }
    SUBCASE("an agent without a route is not where a non-start requirement needs it") {
      dropRoute(plan, "Payload#1");
      const auto r = verifyPlan(*mission, plan, plan.options);
      expectOnly(r, ViolationKind::Presence);
      CHECK(r.violations.size() == 1);
      CHECK(r.violations.front().message.find("Payload#1") != std::string::npos);
    }
  }

  TEST_CASE("verifier: an agent no start requirement names is not available") {
    // three SherpaTT in the pool, the start requirement names two: SherpaTT#2 exists but is not available
    auto mission = editedMission("relay-three-sites", [](MissionSpec& spec) {
      for (auto& item : spec.pool)
        if (item.model.find("SherpaTT") != std::string::npos) item.count = 3;
    });
    Plan plan = loadTinyPlan("relay-three-sites");
    REQUIRE(verifyPlan(*mission, plan, plan.options).valid());
    SUBCASE("assigned without a route") {
      req(plan, 3).agents.push_back("SherpaTT#2");
      const auto r = verifyPlan(*mission, plan, plan.options);
      INFO(test::violationText(r));
      CHECK(r.count(ViolationKind::UnavailableAgent) == 1);
      // it has no start location either, so it is nowhere: presence fails too, nothing else
      CHECK(r.count(ViolationKind::UnavailableAgent) + r.count(ViolationKind::Presence) == r.violations.size());
    }
    SUBCASE("given a route") {
      AgentRoute extra;
      extra.agent = "SherpaTT#2";
      extra.type = plan.agents.front().type;
      extra.stays.push_back({"depot", 0.0, std::nullopt});
      plan.agents.push_back(extra);
      expectOnly(verifyPlan(*mission, plan, plan.options), ViolationKind::UnavailableAgent);
    }
  }

  TEST_CASE("verifier: every movement lies on a leg that lists the agent") {
    auto mission = loadTiny("one-rover-one-payload");
    Plan plan = loadTinyPlan("one-rover-one-payload");
    plan.legs.front().carried.clear();
    expectOnly(verifyPlan(*mission, plan, plan.options), ViolationKind::LegMismatch);
  }

  TEST_CASE("verifier: an immobile agent cannot move itself") {
    auto mission = loadTiny("one-rover-one-payload");
    Plan plan = loadTinyPlan("one-rover-one-payload");
    auto& leg = plan.legs.front();
    leg.carried.clear();
    leg.carriers.push_back("Payload#0");
    expectOnly(verifyPlan(*mission, plan, plan.options), ViolationKind::SelfMobility);
  }

  TEST_CASE("verifier: carried demand within the carriers' transport capacity") {
    const std::string s = std::string(orgmodel::vocab::kSchema);
    auto mission = editedMission("two-sites-two-payloads", [&](MissionSpec& spec) {
      spec.overrides.push_back({s + "CoyoteIII", s + "transportCapacity", 1.0, {}});
    });
    Plan plan = loadTinyPlan("two-sites-two-payloads");  // two payloads on the first leg
    const auto r = verifyPlan(*mission, plan, plan.options);
    expectOnly(r, ViolationKind::TransportCapacity);
    CHECK(r.violations.size() == 1);
  }

  TEST_CASE("verifier: travel time at the slowest carrier") {
    auto mission = loadTiny("one-rover-one-payload");
    Plan plan = loadTinyPlan("one-rover-one-payload");  // 1000 m at 0.5 m/s = 2000 s
    for (const char* a : {"SherpaTT#0", "Payload#0"}) stay(plan, a, 1).arrival = 2000;  // 600 s leg
    plan.legs.front().arrival = 2000;
    setTime(plan, "t2", 2000);
    const auto r = verifyPlan(*mission, plan, plan.options);
    expectOnly(r, ViolationKind::TravelTime);
    CHECK(r.violations.size() == 1);
  }

  TEST_CASE("verifier: departure after reconfiguration (paper rho)") {
    auto mission = loadTiny("one-rover-one-payload");
    Plan plan = loadTinyPlan("one-rover-one-payload");  // rho = 600*2 + 100*2 = 1400 s
    for (const char* a : {"SherpaTT#0", "Payload#0"}) {
      stay(plan, a, 0).departure = 1000;
      stay(plan, a, 1).arrival = 3000;
    }
    plan.legs.front().departure = 1000;
    plan.legs.front().arrival = 3000;
    setTime(plan, "t1", 1000);
    setTime(plan, "t2", 3000);
    const auto r = verifyPlan(*mission, plan, plan.options);
    expectOnly(r, ViolationKind::Reconfiguration);
    // with upstream rho (t_b = 180 s) 1000 s is still too early: 600*2 + 180*2 = 1560 s
    SemanticOptions up = plan.options;
    up.rho = RhoVariant::Upstream;
    expectOnly(verifyPlan(*mission, plan, up), ViolationKind::Reconfiguration);
  }

  TEST_CASE("verifier: per-class carrying limit (at most 2 BulkyAgent on a SherpaTT)") {
    const std::string s = std::string(orgmodel::vocab::kSchema);
    auto mission = editedMission("two-rovers-image", [&](MissionSpec& spec) {
      for (auto& p : spec.pool) {
        if (p.model == s + "CoyoteIII") p.count = 3;
      }
      for (auto& r : spec.requirements.front().resources) {
        if (r.model == s + "CoyoteIII") r.minCount = 3;
      }
    });
    Plan plan;
    plan.costReported = false;
    plan.options.allowPartial = true;
    plan.times = {{"t0", 0}, {"t1", 2800}, {"t2", 3800}, {"t3", 4000}};
    plan.requirements = {{0, "depot", "t0", "t1", {"SherpaTT#0", "CoyoteIII#0", "CoyoteIII#1", "CoyoteIII#2"}, 0, true, false},
                         {1, "siteA", "t2", "t3", {"SherpaTT#0"}, 0, true, false}};
    for (const char* a : {"SherpaTT#0", "CoyoteIII#0", "CoyoteIII#1", "CoyoteIII#2"}) {
      plan.agents.push_back({a, "", {{"depot", 0, 2800}, {"siteA", 3800, std::nullopt}}});
    }
    // 4 coalitions join: rho = 600*4 + 100*4 = 2800 s; 500 m at 0.5 m/s = 1000 s
    plan.legs = {{"depot", "siteA", 2800, 3800, {"SherpaTT#0"}, {"CoyoteIII#0", "CoyoteIII#1", "CoyoteIII#2"}}};
    const auto r = verifyPlan(*mission, plan, plan.options);
    expectOnly(r, ViolationKind::ClassLimit);
    plan.legs.front().carried.pop_back();  // two bulky agents are fine...
    plan.agents.pop_back();                // ...if the third one stays at the depot
    plan.requirements.front().agents.pop_back();
    auto r2 = verifyPlan(*mission, plan, plan.options);
    INFO(test::violationText(r2));
    CHECK(r2.count(ViolationKind::ClassLimit) == 0);
  }

  TEST_CASE("verifier: a carried agent must dock to a carrier (interfaces)") {
    // CoyoteIII has only passive EMI slots, so it cannot be docked to another CoyoteIII
    // (which also violates CoyoteIII's BulkyAgent limit 0 in TransTerrA).
    const std::string s = std::string(orgmodel::vocab::kSchema);
    auto mission = editedMission("two-rovers-image", [&](MissionSpec& spec) {
      for (auto& p : spec.pool) {
        if (p.model == s + "CoyoteIII") p.count = 2;
      }
      for (auto& r : spec.requirements.front().resources) {
        if (r.model == s + "CoyoteIII") r.minCount = 2;
      }
    });
    Plan plan;
    plan.costReported = false;
    plan.options.allowPartial = true;
    plan.times = {{"t0", 0}, {"t1", 1400}, {"t2", 5000}, {"t3", 6000}};
    for (const char* a : {"CoyoteIII#0", "CoyoteIII#1"}) {
      plan.agents.push_back({a, "", {{"depot", 0, 1400}, {"siteB", 3900, std::nullopt}}});
    }
    plan.legs = {{"depot", "siteB", 1400, 3900, {"CoyoteIII#0"}, {"CoyoteIII#1"}}};
    const auto r = verifyPlan(*mission, plan, plan.options);
    INFO(test::violationText(r));
    CHECK(r.count(ViolationKind::Connectivity) == 1);
    CHECK(r.count(ViolationKind::Connectivity) + r.count(ViolationKind::ClassLimit) == r.violations.size());
  }

  TEST_CASE("verifier: a leg's whole group must be connectable, not only each carried agent to a carrier") {
    // Payloads with a passive interface only: each one docks to the SherpaTT (active-passive),
    // but three of them need three active slots in one connected group and the SherpaTT has two.
    // The same plan with TransTerrA's Payload (one active, one passive slot: they chain) is fine.
    const std::string s = std::string(orgmodel::vocab::kSchema);
    auto threePayloads = [&](MissionSpec& spec) {
      for (auto& p : spec.pool) {
        if (p.model == s + "Payload") p.count = 3;
      }
      for (auto& req : spec.requirements) {
        for (auto& r : req.resources) {
          if (r.model == s + "Payload") r.minCount = 3;
        }
      }
    };
    auto chaining = editedMission("one-rover-one-payload", threePayloads);
    auto passiveOnly = std::make_shared<orgmodel::OrganizationModel>(*chaining->model());
    REQUIRE(passiveOnly->agentTypes.at(s + "Payload").resources.erase(s + "EmiActive") == 1);
    auto r = Mission::create(chaining->spec(), passiveOnly);
    INFO(r.diagnostics.format());
    REQUIRE(r.mission);
    Plan plan;
    plan.costReported = false;
    plan.times = {{"t0", 0}, {"t1", 1}, {"t2", 20000}, {"t3", 21000}};
    plan.agents.push_back({"SherpaTT#0", "", {{"depot", 0, 10000}, {"site", 12000, std::nullopt}}});
    for (const char* a : {"Payload#0", "Payload#1", "Payload#2"}) {
      plan.agents.push_back({a, "", {{"depot", 0, 10000}, {"site", 12000, std::nullopt}}});
    }
    plan.legs = {{"depot", "site", 10000, 12000, {"SherpaTT#0"}, {"Payload#0", "Payload#1", "Payload#2"}}};
    const auto withChains = verifyPlan(*chaining, plan, plan.options);
    INFO(test::violationText(withChains));
    CHECK(withChains.count(ViolationKind::Connectivity) == 0);
    const auto withoutChains = verifyPlan(*r.mission, plan, plan.options);
    INFO(test::violationText(withoutChains));
    CHECK(withoutChains.count(ViolationKind::Connectivity) == 1);
  }

  TEST_CASE("verifier: leg policy one-per-timepoint-slot") {
    auto mission = loadTiny("relay-three-sites");
    Plan plan = loadTinyPlan("relay-three-sites");  // SherpaTT#1 leaves depot and siteB within [t1,t2)
    SemanticOptions o = plan.options;
    o.legPolicy = LegPolicy::OnePerTimepointSlot;
    const auto r = verifyPlan(*mission, plan, o);
    expectOnly(r, ViolationKind::LegPolicy);
    CHECK(r.violations.size() == 1);
  }

  TEST_CASE("verifier: model constraints, paper and templ-compat readings") {
    const std::string s = std::string(orgmodel::vocab::kSchema);
    auto withConstraint = [&](ModelConstraintKind kind, double value, std::vector<std::string> refs) {
      return editedMission("relay-three-sites", [&](MissionSpec& spec) {
        MissionSpec::ModelConstraintItem c;
        c.kind = kind;
        c.model = s + "Payload";
        c.value = value;
        c.hasValue = kind != ModelConstraintKind::AllDistinct && kind != ModelConstraintKind::AllEqual;
        c.references = std::move(refs);
        spec.modelConstraints.push_back(c);
      });
    };
    const Plan plan = loadTinyPlan("relay-three-sites");  // req 1: Payload 0,1; req 2: Payload 2
    SemanticOptions compat = plan.options;
    compat.templCompat = true;
    // all-distinct over 1,2 holds; over 0,1 it does not (req 0 holds every payload)
    CHECK(verifyPlan(*withConstraint(ModelConstraintKind::AllDistinct, 0, {"1", "2"}), plan, plan.options).valid());
    expectOnly(verifyPlan(*withConstraint(ModelConstraintKind::AllDistinct, 0, {"0", "1"}), plan, plan.options),
               ViolationKind::ModelConstraint);
    // min-card 2 over 1,2: paper (per requirement) fails at req 2; upstream (union of 3) holds
    auto minCard = withConstraint(ModelConstraintKind::MinCard, 2, {"1", "2"});
    expectOnly(verifyPlan(*minCard, plan, plan.options), ViolationKind::ModelConstraint);
    CHECK(verifyPlan(*minCard, plan, compat).valid());
    // min-distinct 2 over 1,2: sizes differ by 1 (paper fails); symmetric difference 3 (upstream holds)
    auto minDistinct = withConstraint(ModelConstraintKind::MinDistinct, 2, {"1", "2"});
    expectOnly(verifyPlan(*minDistinct, plan, plan.options), ViolationKind::ModelConstraint);
    CHECK(verifyPlan(*minDistinct, plan, compat).valid());
    // min-equal 2 over 0,1: Payload 0 and 1 are in both
    CHECK(verifyPlan(*withConstraint(ModelConstraintKind::MinEqual, 2, {"0", "1"}), plan, plan.options).valid());
    expectOnly(verifyPlan(*withConstraint(ModelConstraintKind::MaxEqual, 1, {"0", "1"}), plan, plan.options),
               ViolationKind::ModelConstraint);
    // max-access 0 at siteA: two payloads arrive there
    expectOnly(verifyPlan(*withConstraint(ModelConstraintKind::MaxAccess, 0, {"siteA"}), plan, plan.options),
               ViolationKind::ModelConstraint);
  }
}
