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
#include "first_plan.hpp"
#include "test/corpus.hpp"
#include "test_paths.hpp"

using namespace redplan;
using namespace redplan::cp;

namespace {

void checkTransport(const std::filesystem::path& file) {
  INFO(file.string());
  const auto r = test::firstPlan(file, 30000);
  REQUIRE(r.plan);
  const Mission& m = *r.mission;
  const Plan& plan = *r.plan;
  const auto report = verifyPlan(m, plan, plan.options);
  INFO(test::violationText(report));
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
    REDPLAN_SKIP_WITHOUT_CORPUS();
    const auto dir = test::kCorpusDir / "templ/test/data/scenarios/should_succeed";
    for (const char* f : {"2.xml", "3.xml", "3_test-immobile-10.xml", "3_test-one-immobile.xml",
                          "3_test-one-immobile-complete.xml", "4.xml", "5.xml"})
      checkTransport(dir / f);
  }

  TEST_CASE("carrier legs: the paper mission's first plan names one carrier per carried group") {
    checkTransport(test::kMissionsDir / "paper" / "lunar-transterra.xml");
  }
}
