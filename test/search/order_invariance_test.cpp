// SPDX-License-Identifier: BSD-3-Clause
// Issue 10: the proved optimum does not depend on how a mission names its timepoints or numbers
// its requirements. Generated tiny missions with two unordered task intervals after the start
// interval ([t2,t3] and [t4,t5], both after t1) are solved as written and with the timepoint
// names permuted and the requirement ids (and their order in the file) permuted; every timepoint
// order is searched, so both must give the same optimum (1e-6), and neither may claim an order
// restriction. The bundled pair partial-order-visits-a/-b is the issue's own example.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cp/mission/mission_reader.hpp"
#include "cp/plan/verifier.hpp"
#include "search/solve.hpp"
#include "test_paths.hpp"
#include "tiny_mission_generator.hpp"

using namespace redplan;

namespace {

constexpr std::uint32_t kMissions = 20;

/// A requirement of the generated mission (before renaming).
struct Task {
  int id;
  std::string location, from, to;
  std::vector<std::pair<std::string, int>> resources;
};

/// The mission of `seed`; `names` maps t0..t5 to the names written, `ids` the requirement ids
/// (index 0 is the start requirement), and requirements are written in the order of their ids.
std::string partialOrderMission(std::uint32_t seed, const std::vector<std::string>& names, const std::vector<int>& ids) {
  static const std::string kSchema = "http://www.rock-robotics.org/2014/01/om-schema#";
  std::mt19937 rng(seed);
  auto draw = [&](int lo, int hi) { return lo + static_cast<int>(rng() % static_cast<std::uint32_t>(hi - lo + 1)); };
  const int sherpa = draw(1, 2), coyote = draw(0, 1), payload = draw(0, 1);
  std::string xml = test::tinyMissionHead(fmt::format("partial-order-{}", seed), sherpa, coyote, payload);
  xml += "  <constants>\n";
  xml += "    <location><id>depot</id><x>0</x><y>0</y><z>0</z></location>\n";
  for (const char* l : {"a", "b"})
    xml += fmt::format("    <location><id>{}</id><x>{}</x><y>{}</y><z>0</z></location>\n", l, draw(2, 40) * 100, draw(0, 20) * 100);
  xml += "  </constants>\n  <requirements>\n";
  const auto t = [&](int i) { return names[static_cast<std::size_t>(i)]; };
  std::vector<Task> tasks;
  std::vector<std::pair<std::string, int>> start;
  if (sherpa) start.push_back({"SherpaTT", sherpa});
  if (coyote) start.push_back({"CoyoteIII", coyote});
  if (payload) start.push_back({"Payload", payload});
  tasks.push_back({ids[0], "depot", t(0), t(1), start});
  auto resources = [&]() -> std::vector<std::pair<std::string, int>> {
    switch (draw(0, 3)) {
      case 0: return {{"SherpaTT", 1}};
      case 1: return {{"LocationImageProvider", 1}};
      case 2: return payload ? std::vector<std::pair<std::string, int>>{{"Payload", 1}} : std::vector<std::pair<std::string, int>>{{"SherpaTT", 1}};
      default: return coyote ? std::vector<std::pair<std::string, int>>{{"CoyoteIII", 1}} : std::vector<std::pair<std::string, int>>{{"LocationImageProvider", 1}};
    }
  };
  tasks.push_back({ids[1], "a", t(2), t(3), resources()});
  tasks.push_back({ids[2], "b", t(4), t(5), resources()});
  std::sort(tasks.begin(), tasks.end(), [](const Task& x, const Task& y) { return x.id < y.id; });
  for (const auto& task : tasks) {
    xml += fmt::format("    <requirement id=\"{}\">\n      <spatial-requirement><location><id>{}</id></location></spatial-requirement>\n"
                       "      <temporal-requirement><from>{}</from><to>{}</to></temporal-requirement>\n      <resource-requirement>\n",
                       task.id, task.location, task.from, task.to);
    for (const auto& [model, n] : task.resources)
      xml += fmt::format("        <resource><model>{}{}</model><minCardinality>{}</minCardinality></resource>\n", kSchema, model, n);
    xml += "      </resource-requirement>\n    </requirement>\n";
  }
  xml += "  </requirements>\n  <constraints>\n    <temporal-constraints>\n";
  for (auto [a, b] : {std::pair{0, 1}, std::pair{1, 2}, std::pair{2, 3}, std::pair{1, 4}, std::pair{4, 5}})
    xml += fmt::format("      <lessThan lval=\"{}\" rval=\"{}\"/>\n", t(a), t(b));
  xml += "    </temporal-constraints>\n  </constraints>\n</mission>\n";
  return xml;
}

bool namesOrder(const search::SolveResult& r) {
  return std::any_of(r.restrictions.begin(), r.restrictions.end(), [](const cp::SearchRestriction& x) { return x.id == "timepoint-order"; });
}

search::PlannerOptions babOptions() {
  search::PlannerOptions o;
  o.search.strategy = search::Strategy::Bab;
  o.search.timeLimitSeconds = 60;
  return o;
}

}  // namespace

TEST_SUITE("search") {
TEST_CASE("order invariance: renaming timepoints and renumbering requirements leaves the proved optimum unchanged") {
  cp::LoadOptions load;
  load.catalog = orgmodel::Catalog::fromEnvironment();
  int compared = 0;
  for (std::uint32_t seed = 1; seed <= kMissions; ++seed) {
    std::mt19937 shuffle(1000 + seed);
    std::vector<std::string> renamed = {"t0", "t1", "t2", "t3", "t4", "t5"};
    std::shuffle(renamed.begin(), renamed.end(), shuffle);
    std::vector<int> ids = {0, 1, 2};
    std::shuffle(ids.begin(), ids.end(), shuffle);
    const std::string original = partialOrderMission(seed, {"t0", "t1", "t2", "t3", "t4", "t5"}, {0, 1, 2});
    const std::string permuted = partialOrderMission(seed, renamed, ids);
    CAPTURE(seed);
    INFO(original, "\n", permuted);
    auto a = cp::loadMissionText(original, fmt::format("po-{}.xml", seed), load);
    auto b = cp::loadMissionText(permuted, fmt::format("po-{}-permuted.xml", seed), load);
    REQUIRE(a.mission);
    REQUIRE(b.mission);
    const auto ra = search::solve(a.mission, babOptions());
    const auto rb = search::solve(b.mission, babOptions());
    // Every order is searched: no order restriction, and the search is exhausted either way.
    CHECK_FALSE(namesOrder(ra));
    CHECK_FALSE(namesOrder(rb));
    CHECK((ra.status == search::exhaustedStatus(ra.best.has_value(), ra.restrictions)));
    CHECK((rb.status == search::exhaustedStatus(rb.best.has_value(), rb.restrictions)));
    REQUIRE(ra.best.has_value() == rb.best.has_value());
    if (!ra.best) continue;
    CHECK(cp::verifyPlan(*a.mission, *ra.best, ra.best->options).valid());
    CHECK(cp::verifyPlan(*b.mission, *rb.best, rb.best->options).valid());
    CHECK(std::abs(ra.best->cost.cost - rb.best->cost.cost) <= 1e-6);
    ++compared;
  }
  CHECK(compared >= 15);
}

TEST_CASE("order invariance: the issue's two renumbered partial-order missions give the same optimum") {
  cp::LoadOptions load;
  load.catalog = orgmodel::Catalog::fromEnvironment();
  std::vector<double> costs;
  for (const char* file : {"partial-order-visits-a.xml", "partial-order-visits-b.xml"}) {
    CAPTURE(file);
    auto loaded = cp::loadMission(test::kMissionsDir / "tiny" / file, load);
    REQUIRE(loaded.mission);
    const auto r = search::solve(loaded.mission, babOptions());
    REQUIRE(r.best);
    CHECK_FALSE(namesOrder(r));
    // The lone-mover lemma holds in every order, so the answer is exact (issue 10, must show).
    CHECK(r.restrictions.empty());
    CHECK((r.status == search::SolveStatus::Optimal));
    CHECK(cp::verifyPlan(*loaded.mission, *r.best, r.best->options).valid());
    // C (1 km) first, then B: the Sherpa's 20002 s route of the hand-written plan.
    CHECK(r.best->cost.energyKwh == doctest::Approx(0.667).epsilon(2e-3));
    costs.push_back(r.best->cost.cost);
  }
  CHECK(std::abs(costs[0] - costs[1]) <= 1e-6);
}
}
