// SPDX-License-Identifier: BSD-3-Clause
// The infeasibility explanation (search/explain.hpp) on the bundled infeasible tiny missions and
// on generated ones: the explanation is not empty, and it is a certificate in both directions,
// checked here by solver calls of the test's own: the reported elements (with the start
// requirements) still have no plan, and without any one of them the others have one.
#include <doctest/doctest.h>

#include <memory>
#include <set>
#include <string>

#include "cp/mission/mission_reader.hpp"
#include "search/explain.hpp"
#include "search/solve.hpp"
#include "test_paths.hpp"
#include "tiny_mission_generator.hpp"

using namespace redplan;
using cp::MissionElement;

namespace {

std::shared_ptr<const cp::Mission> loadText(const std::string& xml, const std::string& name) {
  cp::LoadOptions options;
  options.catalog = orgmodel::Catalog::fromEnvironment();
  auto r = cp::loadMissionText(xml, name, options);
  INFO(r.diagnostics.format());
  REQUIRE(r.mission);
  return r.mission;
}

std::shared_ptr<const cp::Mission> loadTiny(const std::string& file) {
  cp::LoadOptions options;
  options.catalog = orgmodel::Catalog::fromEnvironment();
  auto r = cp::loadMission(test::kMissionsDir / "tiny" / file, options);
  INFO(r.diagnostics.format());
  REQUIRE(r.mission);
  return r.mission;
}

search::PlannerOptions quick() {
  search::PlannerOptions o;
  o.search.strategy = search::Strategy::Dfs;
  o.search.timeLimitSeconds = 20;
  o.output.progress = false;
  return o;
}

enum class Outcome { Plan, NoPlan, Unknown };

Outcome solveSpec(const cp::Mission& base, const cp::MissionSpec& spec) {
  auto created = cp::Mission::create(spec, base.model(), base.options());
  INFO(created.diagnostics.format());
  REQUIRE(created.mission);
  const auto r = search::solve(created.mission, quick());
  if (r.best) return Outcome::Plan;
  const bool none = r.status == search::SolveStatus::Infeasible || r.status == search::SolveStatus::InfeasibleUnderRestriction;
  return none ? Outcome::NoPlan : Outcome::Unknown;
}

/// The elements of the explanation with the start requirements have no plan, and without any one of
/// them the others have one (except an element without which other requirements would become
/// start requirements: dropping it changes what the mission says, so it is not a relaxation).
void checkCertificate(const cp::Mission& m) {
  const auto why = search::explainInfeasible(m, quick());
  INFO(why.summary);
  REQUIRE_FALSE(why.items.empty());
  CHECK(why.minimal);
  const auto& spec = m.spec();
  std::vector<MissionElement> rest;  // everything the explanation does not name, except start requirements
  for (std::size_t i = 0; i < spec.requirements.size(); ++i) {
    bool named = false, start = false;
    for (const auto& it : why.items) named |= it.element == MissionElement{MissionElement::Kind::Requirement, i};
    for (const auto& r : m.requirements())
      for (int id : r.fileIds) start |= r.start && id == spec.requirements[i].id;
    if (!named && !start) rest.push_back({MissionElement::Kind::Requirement, i});
  }
  auto addUnnamed = [&](MissionElement::Kind kind, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
      bool named = false;
      for (const auto& it : why.items) named |= it.element == MissionElement{kind, i};
      if (!named) rest.push_back({kind, i});
    }
  };
  addUnnamed(MissionElement::Kind::ModelConstraint, spec.modelConstraints.size());
  addUnnamed(MissionElement::Kind::Relation, spec.relations.size());
  addUnnamed(MissionElement::Kind::Duration, spec.durations.size());
  CHECK(solveSpec(m, cp::withoutElements(spec, rest)) == Outcome::NoPlan);
  std::set<int> starts;
  for (const auto& r : m.requirements())
    if (r.start) starts.insert(r.fileIds.begin(), r.fileIds.end());
  for (const auto& it : why.items) {
    CAPTURE(it.message);
    CHECK(it.pos.line > 0);
    auto drop = rest;
    drop.push_back(it.element);
    const auto reduced = cp::withoutElements(spec, drop);
    auto created = cp::Mission::create(reduced, m.model(), m.options());
    REQUIRE(created.mission);
    std::set<int> after;
    for (const auto& r : created.mission->requirements())
      if (r.start) after.insert(r.fileIds.begin(), r.fileIds.end());
    if (after != starts) continue;  // kept because without it other requirements would become start requirements
    CHECK(solveSpec(m, reduced) == Outcome::Plan);
  }
}

}  // namespace

TEST_SUITE("search") {
  TEST_CASE("why infeasible: no-carrier.xml is explained before search, by a requirement that is necessary") {
    const auto m = loadTiny("no-carrier.xml");
    const auto why = search::explainInfeasible(*m, quick());
    CHECK(why.beforeSearch);
    REQUIRE(why.items.size() == 1);
    CHECK(why.items[0].kind == "no-carrier");
    CHECK(why.items[0].message.find("Payload") != std::string::npos);
    checkCertificate(*m);
  }

  TEST_CASE("why infeasible: infeasible-in-time.xml is explained by its site requirement and its duration, each necessary") {
    const auto m = loadTiny("infeasible-in-time.xml");
    const auto why = search::explainInfeasible(*m, quick());
    CHECK_FALSE(why.beforeSearch);
    REQUIRE(why.items.size() == 2);
    CHECK(why.items[0].kind == "requirement");
    CHECK(why.items[1].kind == "duration");
    checkCertificate(*m);
  }

  TEST_CASE("why infeasible: carriers-too-few.xml gets a conflict whose elements are each necessary") {
    checkCertificate(*loadTiny("carriers-too-few.xml"));
  }

  TEST_CASE("why infeasible: generated infeasible missions get conflicts whose elements are each necessary") {
    int infeasible = 0;
    for (std::uint32_t seed = 1; seed <= 40 && infeasible < 6; ++seed) {
      auto g = test::generateTinyMission(seed);
      // A tight window between the start and the tasks: infeasible whenever a task is away from the depot.
      const std::string close = "    </temporal-constraints>";
      g.xml.insert(g.xml.find(close), "      <duration max=\"60\"><from>t1</from><to>t2</to></duration>\n");
      const auto m = loadText(g.xml, "tiny-" + std::to_string(seed) + ".xml");
      const auto status = search::solve(m, quick()).status;
      if (status != search::SolveStatus::Infeasible && status != search::SolveStatus::InfeasibleUnderRestriction) continue;
      CAPTURE(seed);
      ++infeasible;
      checkCertificate(*m);
    }
    CHECK(infeasible >= 4);
  }
}
