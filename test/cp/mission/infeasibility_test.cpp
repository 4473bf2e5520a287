// SPDX-License-Identifier: BSD-3-Clause
// reasonsBeforeSearch, the max-access reason: agents that serve a requirement at a location without
// starting there must arrive there, so a max-access constraint below their number has no plan
// (the corpus CVRP conversions ask for at most one Commodity arrival at customers that need 10).
#include <doctest/doctest.h>

#include "cp/mission/infeasibility.hpp"
#include "cp/mission/mission.hpp"
#include "rover_box_model.hpp"

using namespace redplan;
using namespace redplan::cp;

namespace {
using test::kBox;
using test::kRover;

const auto req = test::requirementItem;

// Two boxes at the depot, `atSite` more start at the site; the task at the site needs `need` boxes;
// max-access `maxArrivals` of Box at the site.
std::shared_ptr<const Mission> mission(int atSite, int need, int maxArrivals) {
  MissionSpec s;
  s.file = "code.xml";
  s.pool = {{kRover, 1, {}}, {kBox, 2 + atSite, {}}};
  s.locations = {{"depot", CoordinateKind::Cartesian, 0, 0, 0, 0, 0, "", {}},
                 {"site", CoordinateKind::Cartesian, 30, 40, 0, 0, 0, "", {}}};
  s.requirements = {req(0, "depot", "t0", "t1", {{kRover, 1, std::nullopt, {}}, {kBox, 2, std::nullopt, {}}}),
                    req(2, "site", "t2", "t3", {{kBox, need, std::nullopt, {}}})};
  if (atSite > 0) s.requirements.push_back(req(1, "site", "t0", "t1", {{kBox, atSite, std::nullopt, {}}}));
  s.relations = {{"t1", "t2", TemporalRelationKind::Less, {}}};
  MissionSpec::ModelConstraintItem c;
  c.kind = ModelConstraintKind::MaxAccess;
  c.model = kBox;
  c.value = maxArrivals;
  c.hasValue = true;
  c.references = {"site"};
  c.pos = {"code.xml", 7, 3};
  s.modelConstraints = {c};
  auto r = Mission::create(s, test::roverBoxModel(10.0));
  REQUIRE_MESSAGE(r.mission, r.diagnostics.format());
  return r.mission;
}

int arrivalReasons(const Mission& m) {
  int n = 0;
  for (const auto& r : reasonsBeforeSearch(m)) {
    if (r.kind != "too-many-arrivals") continue;
    ++n;
    CHECK((r.element.kind == MissionElement::Kind::ModelConstraint));
    CHECK(r.element.index == 0);
    CHECK(r.pos.line == 7);
    CHECK(r.message.find("Box") != std::string::npos);
  }
  return n;
}
}  // namespace

TEST_SUITE("cp") {
  TEST_CASE("reasons before search: more agents must arrive than max-access allows") {
    CHECK(arrivalReasons(*mission(0, 2, 1)) == 1);  // two boxes come from the depot, one arrival allowed
    CHECK(arrivalReasons(*mission(0, 2, 2)) == 0);  // two allowed: the reason does not apply
    CHECK(arrivalReasons(*mission(0, 1, 1)) == 0);
    CHECK(arrivalReasons(*mission(1, 2, 1)) == 0);  // one box starts at the site: one arrival is enough
    CHECK(arrivalReasons(*mission(1, 3, 1)) == 1);  // one starts there, two must come
    CHECK(arrivalReasons(*mission(1, 3, 0)) == 1);
  }
}
