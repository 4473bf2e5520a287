// SPDX-License-Identifier: BSD-3-Clause
// The corpus CVRP conversion test-golden1.xml (40 customers, 800 Commodity agents, 10 Vehicles;
// issue 11 item 5). As written it names no Vehicle velocity (rejected when loaded, corpus table
// test); with one, solve proves it infeasible before search, without restriction, because each
// customer needs at least 10 commodities and its max-access constraint allows one Commodity
// arrival. The variant that gets past this is measured in benchmarks/golden1.py.
#include <doctest/doctest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "cp/mission/mission_reader.hpp"
#include "search/solve.hpp"
#include "test/corpus.hpp"
#include "test_paths.hpp"

using namespace redplan;

TEST_SUITE("search") {
TEST_CASE("test-golden1 with a Vehicle velocity: infeasible before search by the max-access reason") {
  REDPLAN_SKIP_WITHOUT_CORPUS();
  std::ifstream in(test::kCorpusDir / "templ/test/data/benchmarks/test-golden1.xml");
  REQUIRE(in);
  std::stringstream text;
  text << in.rdbuf();
  std::string xml = text.str();
  const std::string close = "  </overrides>";
  REQUIRE(xml.find(close) != std::string::npos);
  xml.insert(xml.find(close), "    <override><subject>http://www.rock-robotics.org/2017/11/vrp#Vehicle</subject>"
                              "<property>http://www.rock-robotics.org/2014/01/om-schema#nominalVelocity</property>"
                              "<value>1</value></override>\n");
  cp::LoadOptions lo;
  lo.catalog = orgmodel::Catalog::fromEnvironment();
  const auto loaded = cp::loadMissionText(xml, "test-golden1-velocity.xml", lo);
  INFO(loaded.diagnostics.format());
  REQUIRE(loaded.mission);
  search::PlannerOptions options;
  options.search.timeLimitSeconds = 5;
  const auto result = search::solve(loaded.mission, options);
  CHECK((result.status == search::SolveStatus::Infeasible));
  CHECK(result.restrictions.empty());
  int arrivals = 0;
  for (const auto& r : result.reasons) arrivals += r.kind == "too-many-arrivals" ? 1 : 0;
  CHECK(arrivals == 40);  // every customer: demand 10 or 30, one arrival allowed
}
}
