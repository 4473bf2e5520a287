// SPDX-License-Identifier: BSD-3-Clause
// The model on the tiny missions: solvable ones give a plan the independent verifier accepts,
// infeasible ones are proved infeasible by exhausting the search (default branching, BAB).
#include <doctest/doctest.h>
#include <gecode/search.hh>

#include <memory>
#include <optional>

#include "cp/mission/mission_reader.hpp"
#include "cp/model/mission_model.hpp"
#include "cp/plan/verifier.hpp"
#include "test/violations.hpp"
#include "test_paths.hpp"

using namespace redplan;
using namespace redplan::cp;

namespace {

struct Outcome {
  std::shared_ptr<const Mission> mission;
  std::optional<Plan> plan;       // best plan, if any
  bool exhausted = false;         // search space exhausted (optimal / infeasible proved)
  double lastCost = 0.0;          // the model's cost of the best plan
  unsigned long solutions = 0;
};

std::shared_ptr<const Mission> load(const std::string& file) {
  LoadOptions options;
  options.catalog = orgmodel::Catalog::fromEnvironment();
  auto result = loadMission(test::kMissionsDir / "tiny" / file, options);
  INFO(result.diagnostics.format());
  REQUIRE(result.mission);
  return result.mission;
}

Outcome solve(const std::string& file, ModelOptions options = {}, double seconds = 60) {
  Outcome out;
  out.mission = load(file);
  auto built = buildModelInstance(out.mission, options);
  INFO(built.diagnostics.format());
  REQUIRE(built.instance);
  auto* root = new MissionModel(built.instance);
  root->branchDefault();
  Gecode::Search::Options so;
  so.stop = Gecode::Search::Stop::time(static_cast<unsigned long>(seconds * 1000));
  Gecode::BAB<MissionModel> engine(root, so);
  delete root;
  while (MissionModel* s = engine.next()) {
    out.plan = extractPlan(*s);
    out.lastCost = s->realCost();
    ++out.solutions;
    delete s;
  }
  out.exhausted = !engine.stopped();
  return out;
}

void requireVerified(const Outcome& o) {
  REQUIRE(o.plan);
  const auto report = verifyPlan(*o.mission, *o.plan, o.plan->options);
  INFO(test::violationText(report));
  CHECK(report.valid());
  // The model's integer cost agrees with the verifier's recomputation up to its resolution.
  CHECK(report.score.cost == doctest::Approx(o.plan->cost.cost).epsilon(1e-6));
  CHECK(o.lastCost == doctest::Approx(report.score.cost).epsilon(1e-4));
}

}  // namespace

TEST_SUITE("cp/model") {
  TEST_CASE("mission model: one rover carries one payload, verified and optimal") {
    const auto o = solve("one-rover-one-payload.xml");
    requireVerified(o);
    CHECK(o.exhausted);
    CHECK(o.plan->cost.sat == 1.0);
    REQUIRE(o.plan->legs.size() >= 1);
    CHECK(o.plan->legs[0].carried.size() == 1);
  }

  TEST_CASE("mission model: one carrier makes two deliveries in sequence") {
    const auto o = solve("two-sites-two-payloads.xml");
    requireVerified(o);
    CHECK(o.exhausted);
  }

  TEST_CASE("mission model: two rovers serve two sites at the same time") {
    const auto o = solve("two-rovers-image.xml");
    requireVerified(o);
    CHECK(o.exhausted);
  }

  TEST_CASE("mission model: relay over three sites with a return to the depot") {
    const auto o = solve("relay-three-sites.xml", {}, 5);  // first plan at once; the proof takes longer
    requireVerified(o);
  }

  TEST_CASE("mission model: too few carriers, no carrier, too little time are proved infeasible") {
    for (const char* f : {"carriers-too-few.xml", "no-carrier.xml", "infeasible-in-time.xml"}) {
      INFO(f);
      const auto o = solve(f);
      CHECK_FALSE(o.plan);
      CHECK(o.exhausted);
    }
  }

  TEST_CASE("mission model: allow-partial satisfies what it can") {
    ModelOptions options;
    options.semantics.allowPartial = true;
    const auto o = solve("carriers-too-few.xml", options);
    requireVerified(o);
    CHECK(o.exhausted);
    CHECK(o.plan->cost.sat < 1.0);
  }

  TEST_CASE("mission model: psi-mobile 1 never lowers the best safety") {
    ModelOptions tight, loose;
    loose.psiMobile = 1;
    const auto a = solve("two-rovers-image.xml", tight);
    const auto b = solve("two-rovers-image.xml", loose);
    REQUIRE(a.plan);
    requireVerified(b);
    CHECK(b.plan->cost.cost <= a.plan->cost.cost + 1e-6);
  }
}
