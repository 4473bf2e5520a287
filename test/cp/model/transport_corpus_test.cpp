// SPDX-License-Identifier: BSD-3-Clause
// Corpus missions whose requirements force payload transport (../shared/corpus/README.md: 2, 3,
// 3_test-immobile-10, 3_test-one-immobile(-complete), 4, 5; and the paper mission in missions/):
// the first plan of DFS with the default branching passes the verifier, carries somebody, and
// writes per-carrier legs: every leg with carried agents has one carrier, and on every leg the
// carried demand is within that carrier's capacity, computed here from the organisation model
// (not through the verifier). Loud skip without the corpus (the paper mission always runs).
#include <doctest/doctest.h>
#include <gecode/search.hh>

#include <string>
#include <vector>

#include "cp/mission/mission_reader.hpp"
#include "cp/model/mission_model.hpp"
#include "cp/plan/verifier.hpp"
#include "orgmodel/agent_properties.hpp"
#include "test_paths.hpp"

using namespace redplan;
using namespace redplan::cp;

namespace {

void checkTransport(const std::filesystem::path& file) {
  INFO(file.string());
  LoadOptions lo;
  lo.catalog = orgmodel::Catalog::fromEnvironment();
  const auto loaded = loadMission(file, lo);
  INFO(loaded.diagnostics.format());
  REQUIRE(loaded.mission);
  const Mission& m = *loaded.mission;
  const auto built = buildModelInstance(loaded.mission, ModelOptions{});
  INFO(built.diagnostics.format());
  REQUIRE(built.instance);
  auto* root = new MissionModel(built.instance);
  root->branchDefault();
  Gecode::Search::Options so;
  so.stop = Gecode::Search::Stop::time(30000);
  Gecode::DFS<MissionModel> engine(root, so);
  delete root;
  MissionModel* s = engine.next();
  REQUIRE(s != nullptr);
  const Plan plan = extractPlan(*s);
  delete s;
  const auto report = verifyPlan(m, plan, plan.options);
  std::string all;
  for (const auto& v : report.violations) all += std::string(toString(v.kind)) + ": " + v.message + "\n";
  INFO(all);
  CHECK(report.valid());
  // Capacity on the plan itself: per leg, sum of tcon of the carried <= sum of tcap of carriers.
  const auto& model = *m.model();
  auto typeOf = [&](const std::string& agent) {
    for (const auto& a : m.agents())
      if (a.name == agent) return m.poolEntry(a.type).type;
    FAIL("unknown agent " << agent);
    return orgmodel::Iri{};
  };
  int carriedLegs = 0, rides = 0;
  for (const auto& leg : plan.legs) {
    INFO(leg.from << " -> " << leg.to << " at " << leg.departure);
    double capacity = 0.0, demand = 0.0;
    for (const auto& c : leg.carriers) capacity += orgmodel::atomicProperties(model, typeOf(c)).transportCapacity;
    for (const auto& c : leg.carried) demand += orgmodel::atomicProperties(model, typeOf(c)).transportDemand;
    CHECK(demand <= capacity + 1e-9);
    if (!leg.carried.empty()) {
      ++carriedLegs;
      rides += static_cast<int>(leg.carried.size());
      CHECK(leg.carriers.size() == 1);  // per-carrier legs: who carries whom is explicit
    }
  }
  MESSAGE(file.filename().string() << ": " << plan.legs.size() << " legs, " << carriedLegs << " with carried agents, "
                                   << rides << " rides");
  CHECK(carriedLegs > 0);  // these missions cannot be served without carrying a payload
}

}  // namespace

TEST_SUITE("cp/model") {
  TEST_CASE("carrier legs: corpus transport missions ride within each carrier's capacity") {
    if (!test::corpusAvailable()) {
      MESSAGE("SKIPPED: corpus not found at " << test::kCorpusDir.string());
      return;
    }
    const auto dir = test::kCorpusDir / "templ/test/data/scenarios/should_succeed";
    for (const char* f : {"2.xml", "3.xml", "3_test-immobile-10.xml", "3_test-one-immobile.xml",
                          "3_test-one-immobile-complete.xml", "4.xml", "5.xml"})
      checkTransport(dir / f);
  }

  TEST_CASE("carrier legs: the paper mission's first plan names one carrier per carried group") {
    checkTransport(test::kMissionsDir / "paper" / "lunar-transterra.xml");
  }
}
