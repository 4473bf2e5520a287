// SPDX-License-Identifier: BSD-3-Clause
// The mission generator (cp/generator): every witness plan passes the independent verifier on
// the mission as written and read back, over the benchmark's sizes (up to (8, 64, 12, 64)),
// five seeds each and both coordinate families; the same seed gives the same files; bad sizes
// are errors, not missions.
#include <doctest/doctest.h>

#include <array>

#include <fmt/format.h>

#include "cp/generator/generator.hpp"
#include "cp/mission/mission_reader.hpp"
#include "cp/mission/mission_writer.hpp"
#include "cp/plan/plan_json.hpp"
#include "cp/plan/verifier.hpp"
#include "orgmodel/loader.hpp"
#include "test/violations.hpp"

using namespace redplan;
using namespace redplan::cp;

namespace {

std::shared_ptr<const orgmodel::OrganizationModel> transterra() {
  static const auto model = [] {
    auto r = orgmodel::loadOrganizationModel(std::string(kDefaultOrganizationModel), orgmodel::Catalog::fromEnvironment());
    INFO(r.diagnostics.format());
    REQUIRE(r.model);
    return r.model;
  }();
  return model;
}

GeneratorOptions sized(int n, int p, int l, int r, std::uint32_t seed) {
  GeneratorOptions o;
  o.mobile = n;
  o.payloads = p;
  o.sites = l;
  o.requirements = r;
  o.seed = seed;
  return o;
}

}  // namespace

TEST_SUITE("cp/generator") {

TEST_CASE("generator: the witness verifies on the written mission over sizes, seeds and families") {
  const std::array<std::array<int, 4>, 5> sizes{{{2, 4, 3, 4}, {3, 8, 4, 8}, {4, 16, 6, 16}, {6, 32, 8, 32}, {8, 64, 12, 64}}};
  LoadOptions load;
  load.model = transterra();
  int checked = 0;
  for (const auto& s : sizes) {
    for (std::uint32_t seed = 1; seed <= 5; ++seed) {
      auto o = sized(s[0], s[1], s[2], s[3], seed);
      o.coordinates = seed % 2 ? GeneratorCoordinates::Cartesian : GeneratorCoordinates::Moon;
      o.functionalities = seed % 3 == 0;
      CAPTURE(s[0]);
      CAPTURE(seed);
      const auto g = generateMission(o, transterra());
      INFO(g.diagnostics.format());
      REQUIRE(g.generated);
      // Read back what -o writes and the plan as --plan writes it.
      const auto back = loadMissionText(writeMissionXml(g.generated->spec), "generated.xml", load);
      INFO(back.diagnostics.format());
      REQUIRE(back.mission);
      CHECK(back.mission->sameContent(*g.generated->mission));
      CHECK(back.mission->agents().size() == static_cast<std::size_t>(s[0] + s[1]));
      CHECK(back.mission->mobileAgentCount() == static_cast<std::size_t>(s[0]));
      CHECK(back.mission->requirements().size() == static_cast<std::size_t>(s[3] + 1));
      Diagnostics d;
      const auto plan = planFromJson(planToJson(g.generated->witness), "witness.json", d);
      REQUIRE(plan);
      const auto report = verifyPlan(*back.mission, *plan, plan->options);
      INFO(test::violationText(report));
      CHECK(report.valid());
      CHECK(report.score.sat == doctest::Approx(1.0));
      CHECK(report.score.cost == doctest::Approx(plan->cost.cost));
      ++checked;
    }
  }
  CHECK(checked == 25);
}

TEST_CASE("generator: the same seed gives the same mission and witness, another seed another mission") {
  auto o = sized(4, 16, 6, 16, 7);
  o.coordinates = GeneratorCoordinates::Moon;
  const auto a = generateMission(o, transterra());
  const auto b = generateMission(o, transterra());
  REQUIRE(a.generated);
  REQUIRE(b.generated);
  CHECK(writeMissionXml(a.generated->spec) == writeMissionXml(b.generated->spec));
  CHECK(planToJson(a.generated->witness) == planToJson(b.generated->witness));
  o.seed = 8;
  const auto c = generateMission(o, transterra());
  REQUIRE(c.generated);
  CHECK(writeMissionXml(a.generated->spec) != writeMissionXml(c.generated->spec));
}

TEST_CASE("generator: concurrency K puts K requirements on one interval") {
  auto o = sized(6, 12, 5, 9, 3);
  o.concurrency = 3;
  const auto g = generateMission(o, transterra());
  REQUIRE(g.generated);
  const auto& m = *g.generated->mission;
  // 3 waves of 3 tasks: t0..t7, each wave's interval holds three requirements at distinct sites.
  CHECK(m.timepoints().size() == 8);
  for (int w = 0; w < 3; ++w) {
    int onInterval = 0;
    for (const auto& r : m.requirements())
      if (m.timepoint(r.from).name == fmt::format("t{}", 2 * w + 2)) ++onInterval;
    CHECK(onInterval == 3);
  }
}

TEST_CASE("generator: bad sizes are errors and give no mission") {
  auto o = sized(0, 4, 3, 4, 1);
  auto g = generateMission(o, transterra());
  CHECK_FALSE(g.generated);
  CHECK(g.diagnostics.format().find("--mobile") != std::string::npos);
  o = sized(2, 4, 3, 4, 1);
  o.concurrency = 3;  // more than min(N, L) = 2
  g = generateMission(o, transterra());
  CHECK_FALSE(g.generated);
  CHECK(g.diagnostics.format().find("--concurrency") != std::string::npos);
}

}  // TEST_SUITE
