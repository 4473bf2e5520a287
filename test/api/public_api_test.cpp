// SPDX-License-Identifier: BSD-3-Clause
// The public API (include/redplan/): a host space that derives from no redplan class (only from
// Gecode::IntMinimizeSpace) posts the mission model into its own Home, keeps the handles and
// updates them in its copy constructor; with redplan's branchings it reaches the same first plan
// as `redplan solve --strategy dfs` (search::solve, the solve command's driver) with the same
// seed on the paper mission, and the plan verifies; a side constraint of the host changes the
// plan and is respected; loading bad input reports diagnostics instead of throwing.
#include <doctest/doctest.h>

#include <gecode/search.hh>

#include <memory>

#include <redplan/redplan.hpp>

#include "search/solve.hpp"
#include "test_paths.hpp"

namespace {

/// A host of its own (a plain Gecode space) with no constraint of its own, or with one agent kept
/// away from one location. Its own variable `marker` (a copy of the cost) checks that the
/// host's update and redplan's update live side by side.
class Host : public Gecode::IntMinimizeSpace {
 public:
  explicit Host(std::shared_ptr<const redplan::ModelInstance> in, int agent = -1, int location = -1)
      : vars(redplan::post(*this, std::move(in))),
        marker(*this, Gecode::Int::Limits::min, Gecode::Int::Limits::max) {
    Gecode::rel(*this, marker, Gecode::IRT_EQ, vars.cost());
    if (agent < 0) return;
    for (int k = 0; k < static_cast<int>(vars.instance().layerOrder.size()); ++k)
      Gecode::rel(*this, vars.position(agent, k), Gecode::IRT_NQ, location);
  }
  Host(Host& other) : Gecode::IntMinimizeSpace(other) {
    vars.update(*this, other.vars);
    marker.update(*this, other.marker);
  }
  Gecode::Space* copy() override { return new Host(*this); }
  Gecode::IntVar cost() const override { return vars.cost(); }

  redplan::MissionVars vars;
  Gecode::IntVar marker;
};

/// The plan as JSON without what differs between producers of the same plan (statistics,
/// status, bound, gap, and the run's restrictions, caps and organisation model, which
/// search::solve records).
std::string comparable(redplan::Plan plan) {
  plan.statistics = {};
  plan.modelIri.clear();
  plan.modelFile.clear();
  plan.restrictions.clear();
  plan.caps.reset();
  plan.status = redplan::cp::PlanStatus::Feasible;
  plan.cost.bound.reset();
  plan.cost.gap.reset();
  return redplan::cp::planToJson(plan);
}

redplan::Loaded load(const std::string& relative, redplan::PlannerOptions options) {
  redplan::LoadRequest request;
  request.mission = redplan::test::kMissionsDir / relative;
  request.options = options;
  auto loaded = redplan::loadMission(request);
  INFO(loaded.diagnostics.format());
  REQUIRE(loaded.ok());
  return loaded;
}

}  // namespace

TEST_SUITE("api") {
  TEST_CASE("paper mission: the host's first DFS plan is redplan solve's --strategy dfs plan, same seed") {
    redplan::PlannerOptions options;
    options.search.strategy = redplan::search::Strategy::Dfs;
    options.search.timeLimitSeconds = 120;
    options.seed = 7;
    const auto loaded = load("paper/lunar-transterra.xml", options);

    Host root(loaded.instance);
    redplan::postBranching(root, &Host::vars, options.search, options.seed);
    Gecode::DFS<Host> dfs(&root);
    std::unique_ptr<Host> first(dfs.next());
    REQUIRE(first);
    CHECK(first->marker.val() == first->vars.cost().val());
    const redplan::Plan hostPlan = redplan::extractPlan(first->vars);
    const auto report = redplan::verify(*loaded.mission, hostPlan);
    CHECK(report.valid());

    const auto solved = redplan::search::solve(loaded.mission, options);
    REQUIRE(solved.best);
    CHECK(comparable(hostPlan) == comparable(*solved.best));
    CHECK(hostPlan.cost.cost == doctest::Approx(solved.best->cost.cost).epsilon(1e-12));
  }

  TEST_CASE("every branching: the host's first DFS plan is the one of redplan's own space") {
    // The value functions of the branchings read the handles of the space they branch in
    // (through the host's locator): each variant must choose as on redplan's MissionSpace.
    struct Variant {
      const char* name;
      redplan::search::Branching branching;
      bool affinity;
    };
    for (const Variant& v : {Variant{"staged", redplan::search::Branching::Staged, false},
                             Variant{"staged + payload affinity", redplan::search::Branching::Staged, true},
                             Variant{"model-default", redplan::search::Branching::ModelDefault, false},
                             Variant{"staged-agent-routes", redplan::search::Branching::StagedAgentRoutes, false}}) {
      CAPTURE(v.name);
      redplan::PlannerOptions options;
      options.search.branching = v.branching;
      options.search.payloadAffinity = v.affinity;
      options.search.randomTieBreak = v.affinity;
      options.seed = 11;
      const auto loaded = load("paper/lunar-transterra.xml", options);
      Host host(loaded.instance);
      redplan::postBranching(host, &Host::vars, options.search, options.seed);
      redplan::MissionSpace own(loaded.instance);
      redplan::postBranching(own, options.search, options.seed);
      Gecode::Search::Options so;
      so.stop = Gecode::Search::Stop::node(20000);  // a first plan takes ~1400 nodes today
      Gecode::DFS<Host> hostDfs(&host, so);
      Gecode::DFS<redplan::MissionSpace> ownDfs(&own, so);
      std::unique_ptr<Host> h(hostDfs.next());
      std::unique_ptr<redplan::MissionSpace> o(ownDfs.next());
      REQUIRE(h);  // every variant finds a plan of the paper mission within the limit
      REQUIRE(o);
      CHECK(hostDfs.statistics().node == ownDfs.statistics().node);
      CHECK(comparable(redplan::extractPlan(h->vars)) == comparable(redplan::extractPlan(*o)));
    }
  }

  TEST_CASE("a host's side constraint changes the optimum and the plan respects it") {
    redplan::PlannerOptions options;
    const auto loaded = load("tiny/two-rovers-image.xml", options);
    const int coyote = redplan::agentIndex(*loaded.instance, "CoyoteIII#0");
    const int siteA = redplan::locationIndex(*loaded.instance, "siteA");
    REQUIRE(coyote >= 0);
    REQUIRE(siteA >= 0);
    auto best = [&](Host& root) {
      redplan::postBranching(root, &Host::vars, options.search, options.seed);
      Gecode::BAB<Host> bab(&root);
      std::unique_ptr<Host> last;
      while (Host* s = bab.next()) last.reset(s);
      REQUIRE(last);
      return redplan::extractPlan(last->vars);
    };
    auto visits = [](const redplan::Plan& plan, const std::string& agent, const std::string& location) {
      for (const auto& route : plan.agents)
        if (route.agent == agent)
          for (const auto& stay : route.stays)
            if (stay.location == location) return true;
      return false;
    };
    Host free(loaded.instance);
    const auto freePlan = best(free);
    REQUIRE(visits(freePlan, "CoyoteIII#0", "siteA"));  // otherwise the constraint below is vacuous
    Host kept(loaded.instance, coyote, siteA);
    const auto keptPlan = best(kept);
    CHECK(redplan::verify(*loaded.mission, keptPlan).valid());
    CHECK_FALSE(visits(keptPlan, "CoyoteIII#0", "siteA"));
    CHECK(keptPlan.cost.cost >= freePlan.cost.cost - 1e-9);
  }

  TEST_CASE("propagators.hpp: a post function works on a host's own variables and refuses misuse by name") {
    struct Vars : Gecode::Space {
      Gecode::IntVarArray x;
      Vars() : x(*this, 2, 0, 2) {}
      Vars(Vars& o) : Gecode::Space(o) { x.update(*this, o.x); }
      Gecode::Space* copy() override { return new Vars(*this); }
    };
    namespace rp = redplan::propagators;
    // The nogood "x0 = 1 and x1 = 2": once x0 = 1, x1 = 2 is pruned.
    auto store = std::make_shared<rp::NogoodStore>();
    REQUIRE(store->add({{false, 0, true, 1}, {false, 1, true, 2}}));
    Vars s;
    rp::nogoodCheck(s, Gecode::IntVarArgs(s.x), Gecode::BoolVarArgs(), store);
    Gecode::rel(s, s.x[0], Gecode::IRT_EQ, 1);
    REQUIRE(s.status() != Gecode::SS_FAILED);
    CHECK(s.x[1].max() == 1);
    // Misuse: a typed error that names the post function, nothing posted.
    auto message = [](auto post) -> std::string {
      try {
        post();
      } catch (const rp::ArgumentError& e) {
        return e.what();
      }
      return "no ArgumentError";
    };
    Vars t;
    CHECK(message([&] { rp::nogoodCheck(t, Gecode::IntVarArgs(t.x), Gecode::BoolVarArgs(), nullptr); })
              .rfind("nogoodCheck: ", 0) == 0);
    auto wide = std::make_shared<rp::NogoodStore>();
    REQUIRE(wide->add({{false, 5, true, 0}}));  // names x5 of a 2-variable array
    CHECK(message([&] { rp::nogoodCheck(t, Gecode::IntVarArgs(t.x), Gecode::BoolVarArgs(), wide); })
              .rfind("nogoodCheck: ", 0) == 0);
    CHECK(message([&] { rp::legTiming(t, Gecode::IntVarArgs(t.x), t.x[0], rp::LegTimingData{}); })
              .rfind("legTiming: ", 0) == 0);
  }

  TEST_CASE("bad input is a diagnostic, not an exception") {
    redplan::LoadRequest request;
    request.mission = redplan::test::kMissionsDir / "no-such-mission.xml";
    const auto loaded = redplan::loadMission(request);
    CHECK_FALSE(loaded.ok());
    CHECK(loaded.diagnostics.hasErrors());
    CHECK(loaded.diagnostics.format().find("no-such-mission.xml") != std::string::npos);
  }
}
