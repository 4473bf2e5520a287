// SPDX-License-Identifier: BSD-3-Clause
// The max-access reason before search (cp/mission/infeasibility.hpp, kind too-many-arrivals) is
// sound: on generated tiny missions with a max-access constraint added, whenever the model (posted
// directly, so the reason does not stop it) finds a plan that the verifier accepts, the reason is
// absent; and the reason does fire on some of them.
#include <doctest/doctest.h>
#include <gecode/search.hh>

#include <fmt/format.h>

#include "cp/mission/infeasibility.hpp"
#include "cp/mission/mission_reader.hpp"
#include "cp/model/mission_model.hpp"
#include "cp/plan/verifier.hpp"
#include "test/search/tiny_mission_generator.hpp"

using namespace redplan;
using namespace redplan::cp;

TEST_SUITE("cp/model") {
TEST_CASE("access reason: never fires where the model finds a verified plan, and fires on some missions") {
  int fired = 0, plans = 0;
  for (std::uint32_t seed = 1; seed <= 24; ++seed) {
    for (const char* type : {"SherpaTT", "Payload"}) {
      for (int value : {0, 1}) {
        auto g = test::generateTinyMission(seed);
        const std::string close = "    </temporal-constraints>\n";
        g.xml.insert(g.xml.find(close) + close.size(),
                     fmt::format("    <model-constraints><max-access value=\"{}\"><model>"
                                 "http://www.rock-robotics.org/2014/01/om-schema#{}</model><requirements>a</requirements>"
                                 "</max-access></model-constraints>\n", value, type));
        LoadOptions lo;
        lo.catalog = orgmodel::Catalog::fromEnvironment();
        const auto loaded = loadMissionText(g.xml, fmt::format("tiny-{}.xml", seed), lo);
        CAPTURE(g.xml);
        REQUIRE(loaded.mission);
        bool reason = false;
        for (const auto& r : reasonsBeforeSearch(*loaded.mission)) reason = reason || r.kind == "too-many-arrivals";
        fired += reason ? 1 : 0;
        const auto built = buildModelInstance(loaded.mission, ModelOptions{});
        REQUIRE(built.instance);
        auto root = std::make_unique<MissionModel>(built.instance);
        root->branchDefault();
        Gecode::Search::Options so;
        so.stop = Gecode::Search::Stop::node(20000);
        Gecode::DFS<MissionModel> engine(root.get(), so);
        root.reset();
        std::unique_ptr<MissionModel> s(engine.next());
        if (!s) continue;
        const auto plan = extractPlan(*s);
        if (!verifyPlan(*loaded.mission, plan, plan.options).valid()) continue;
        ++plans;
        CHECK_FALSE(reason);
      }
    }
  }
  CHECK(fired >= 4);
  CHECK(plans >= 20);
  MESSAGE(fired, " missions with the reason, ", plans, " with a verified plan");
}
}
