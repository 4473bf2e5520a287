// SPDX-License-Identifier: BSD-3-Clause
// agentClasses (cp/model/agent_classes.hpp): who is interchangeable. Agents of one type with one
// start and no docked start coalition form one class; a different start, a different type or a
// <start-coalition/> group separates them.
#include <doctest/doctest.h>

#include <string>

#include "cp/mission/mission_reader.hpp"
#include "cp/model/agent_classes.hpp"
#include "cp/model/model_instance.hpp"
#include "test/search/tiny_mission_generator.hpp"

using namespace redplan;
using namespace redplan::cp;

namespace {

std::shared_ptr<const ModelInstance> instanceOfText(const std::string& xml) {
  LoadOptions load;
  load.catalog = orgmodel::Catalog::fromEnvironment();
  auto result = loadMissionText(xml, "classes.xml", load);
  INFO(result.diagnostics.format());
  REQUIRE(result.mission);
  auto built = buildModelInstance(result.mission, ModelOptions{});
  INFO(built.diagnostics.format());
  REQUIRE(built.instance);
  return built.instance;
}

/// Three SherpaTT and five Payloads: at the depot 2 SherpaTT + 3 Payloads (docked if `dock`), at
/// the site 1 SherpaTT + 2 Payloads; one task at the site.
std::string mission(bool dock) {
  std::string xml = test::tinyMissionHead("classes", 3, 0, 5);
  xml += "  <constants>\n    <location><id>depot</id><x>0</x><y>0</y><z>0</z></location>\n"
         "    <location><id>site</id><x>1000</x><y>0</y><z>0</z></location>\n  </constants>\n  <requirements>\n";
  std::string depot = test::tinyRequirement(0, "depot", "t0", "t1", {{"SherpaTT", 2}, {"Payload", 3}});
  if (dock) {
    const std::string after = "</temporal-requirement>\n";
    depot.insert(depot.find(after) + after.size(), "      <start-coalition/>\n");
  }
  xml += depot;
  xml += test::tinyRequirement(1, "site", "t0", "t1", {{"SherpaTT", 1}, {"Payload", 2}});
  xml += test::tinyRequirement(2, "site", "t2", "t3", {{"Payload", 4}});
  xml += "  </requirements>\n  <constraints>\n    <temporal-constraints>\n      <lessThan lval=\"t1\" rval=\"t2\"/>\n"
         "    </temporal-constraints>\n  </constraints>\n</mission>\n";
  return xml;
}

/// "type@start(size)" per class, in class order, with "+dock" for a docked class.
std::string describe(const ModelInstance& in, const std::vector<AgentClass>& classes) {
  std::string s;
  for (const auto& c : classes) {
    s += (s.empty() ? "" : " ") + in.types[static_cast<std::size_t>(c.type)].name + "@" +
         in.locations[static_cast<std::size_t>(c.start)] + "(" + std::to_string(c.agents.size()) + ")" +
         (c.undocked() ? "" : "+dock");
  }
  return s;
}

}  // namespace

TEST_SUITE("cp/model") {
TEST_CASE("agent classes: one type, one start and no docked group make agents interchangeable") {
  const auto in = instanceOfText(mission(false));
  const auto classes = agentClasses(*in);
  // A different start separates agents of one type.
  CHECK(describe(*in, classes) == "SherpaTT@depot(2) SherpaTT@site(1) Payload@depot(3) Payload@site(2)");
  std::vector<int> seen(static_cast<std::size_t>(in->agentCount()), 0);
  for (const auto& c : classes) {
    CHECK(c.undocked());
    for (std::size_t i = 0; i < c.agents.size(); ++i) {
      const int a = c.agents[i];
      ++seen[static_cast<std::size_t>(a)];
      CHECK(in->agent(a).type == c.type);
      CHECK(in->agent(a).start == c.start);
      if (i > 0) CHECK(c.agents[i - 1] < a);
    }
  }
  for (int n : seen) CHECK(n == 1);  // every agent in exactly one class
}

TEST_CASE("agent classes: a docked start coalition is a class of its own, apart from undocked agents") {
  const auto in = instanceOfText(mission(true));
  const auto classes = agentClasses(*in);
  CHECK(describe(*in, classes) == "SherpaTT@depot(2)+dock SherpaTT@site(1) Payload@depot(3)+dock Payload@site(2)");
}

TEST_CASE("agent classes: hand-made agents with equal type and start but different groups") {
  ModelInstance in;
  in.types.resize(2);
  in.locations = {"a", "b"};
  in.agents = {{"x0", 0, 0, -1}, {"y0", 1, 0, -1}, {"x1", 0, 1, -1}, {"x2", 0, 0, -1}, {"x3", 0, 0, 4}, {"x4", 0, 0, 4}};
  const auto classes = agentClasses(in);
  REQUIRE(classes.size() == 4);
  CHECK(classes[0].agents == std::vector<int>{0, 3});
  CHECK(classes[1].agents == std::vector<int>{1});
  CHECK(classes[2].agents == std::vector<int>{2});
  CHECK(classes[3].agents == std::vector<int>{4, 5});
  CHECK_FALSE(classes[3].undocked());
}
}
