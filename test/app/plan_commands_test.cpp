// SPDX-License-Identifier: BSD-3-Clause
// The plan subcommands end to end (exit codes 0/1/2, one line per violation, no partial output
// on bad input), and upstream's logged energy reproduced from our model's power values.
#include <doctest/doctest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "cp/plan/plan_json.hpp"
#include "cp/plan/plan_loading.hpp"
#include "orgmodel/agent_properties.hpp"
#include "orgmodel/vocabulary.hpp"
#include "test/corpus.hpp"
#include "test/redplan_process.hpp"
#include "test_paths.hpp"

using namespace redplan;
namespace fs = std::filesystem;

namespace {

std::string tiny(const std::string& f) { return (test::kMissionsDir / "tiny" / f).string(); }

}  // namespace

TEST_SUITE("app") {
  TEST_CASE("plan commands: verify exit codes and violation lines") {
    auto ok = test::runRedplan("verify " + tiny("relay-three-sites.xml") + " " + tiny("relay-three-sites.plan.json"));
    CHECK(ok.code == 0);
    // break the plan on disk: one payload fewer at siteA
    Diagnostics d;
    auto plan = cp::readPlanFile(tiny("relay-three-sites.plan.json"), d);
    REQUIRE(plan);
    plan->requirements[1].agents.pop_back();
    const auto broken = fs::temp_directory_path() / "redplan-broken.plan.json";
    REQUIRE(cp::writePlanFile(broken, *plan, d));
    auto bad = test::runRedplan("verify -q " + tiny("relay-three-sites.xml") + " " + broken.string());
    CHECK(bad.code == 1);
    CHECK(bad.out == "requirement 1 at siteA [t2,t3]: 1 Payload assigned, at least 2 required\n");
    // bad input: malformed JSON is a positioned error and exit 2
    const auto junk = fs::temp_directory_path() / "redplan-junk.plan.json";
    std::ofstream(junk) << "{\n  \"status\": \n";
    auto in = test::runRedplan("verify " + tiny("relay-three-sites.xml") + " " + junk.string());
    CHECK(in.code == 2);
    CHECK(in.err.find(junk.string() + ":3:1: error:") != std::string::npos);
    CHECK(test::runRedplan("verify " + tiny("relay-three-sites.xml") + " " + broken.string() + " --rho nonsense").code == 2);
    fs::remove(broken);
    fs::remove(junk);
  }

  TEST_CASE("plan commands: analyse formats and import-templ writes nothing on bad input") {
    const std::string args = tiny("two-rovers-image.xml") + " " + tiny("two-rovers-image.plan.json");
    auto json = test::runRedplan("analyse " + args + " --format json");
    CHECK(json.code == 0);
    for (const char* key : {"\"efficacy\"", "\"safety\"", "\"energy_kwh\"", "\"cost\""}) CHECK(json.out.find(key) != std::string::npos);
    auto md = test::runRedplan("analyse " + args + " --format markdown");
    CHECK(md.out.find("| requirement |") != std::string::npos);
    auto dot = test::runRedplan("analyse " + args + " --format dot");
    CHECK(dot.out.find("digraph plan") != std::string::npos);
    CHECK(test::runRedplan("analyse " + args + " --format pdf").code == 2);
    const auto out = fs::temp_directory_path() / "redplan-never-written.json";
    fs::remove(out);
    auto imp = test::runRedplan("import-templ " + tiny("two-rovers-image.xml") + " " + tiny("two-rovers-image.xml") + " -o " + out.string());
    CHECK(imp.code == 2);
    CHECK_FALSE(fs::exists(out));
  }

  TEST_CASE("upstream energy: logged kWh = sum of our model's nominal power x upstream horizon") {
    REDPLAN_SKIP_WITHOUT_CORPUS();
    cp::MissionSource src;
    src.missionFile = (test::kCorpusDir / "templ/test/data/solution_simulation/sample_mission/test4/specs/mission.xml").string();
    auto m = cp::loadMissionFor(src, cp::SemanticOptions::upstreamCompatible());
    REQUIRE(m.mission);
    const auto& model = *m.mission->model();
    const std::string s(orgmodel::vocab::kSchema);
    const double sherpa = orgmodel::atomicProperty(model, s + "Sherpa", orgmodel::vocab::kNominalPowerConsumption);
    const double payload = orgmodel::atomicProperty(model, s + "Payload", orgmodel::vocab::kNominalPowerConsumption);
    // solution_analysis.log rows (corpus README): test4 4 agents / 2 mobile; test5/1 3 / 2
    CHECK((2 * sherpa + 2 * payload) * 16096.9 / 3.6e6 == doctest::Approx(1.29669).epsilon(1e-5));
    CHECK((2 * sherpa + 1 * payload) * 14720.0 / 3.6e6 == doctest::Approx(1.08356).epsilon(1e-5));
    CHECK((3 * sherpa + 1 * payload) * 22425.3 / 3.6e6 == doctest::Approx(2.39826).epsilon(1e-5));
  }
}
