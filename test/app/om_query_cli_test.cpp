// SPDX-License-Identifier: BSD-3-Clause
// The `om query`, `om mapping` and `om convert` commands end to end: the must-show reliability
// figures of issue 2, JSON keys, and bad input (exit code 2, one clear message, no output file).
#include <doctest/doctest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "orgmodel/toml_io.hpp"
#include "test/corpus.hpp"
#include "test/redplan_process.hpp"
#include "test_paths.hpp"

using namespace redplan;

namespace {

struct Run {
  int code = -1;
  std::string out;  // stderr, then stdout
};

Run run(const std::string& args) {
  const auto r = test::runRedplan(args);
  return Run{r.code, r.err + r.out};
}

std::string q(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

double reliabilityOf(const std::string& args) {
  const Run r = run(args);
  REQUIRE_MESSAGE(r.code == 0, r.out);
  const auto j = nlohmann::json::parse(r.out.substr(r.out.find('{')));
  for (const char* key : {"support", "efficacy", "reliability", "saturation_bound"}) CHECK(j.contains(key));
  return j.at("reliability").get<double>();
}

const std::filesystem::path kPaper = test::kMissionsDir / "orgmodels" / "paper-example.toml";

}  // namespace

TEST_SUITE("app") {
  TEST_CASE("om query cli: paper-example.toml reports 0.8125 and 0.8531") {
    const double r1 = reliabilityOf("om query " + q(kPaper) + " --agents SherpaTT:1 --functions LocationImageProvider --json");
    CHECK(r1 == doctest::Approx(0.8125).epsilon(5e-5));
    const double r2 = reliabilityOf("om query " + q(kPaper) +
                                    " --agents SherpaTT:1,PayloadBattery:1 --functions LocationImageProvider --json");
    CHECK(r2 == doctest::Approx(0.8531).epsilon(5e-5));
    const Run text = run("om query " + q(kPaper) + " --agents SherpaTT:1 --functions LocationImageProvider");
    CHECK(text.code == 0);
    CHECK(text.out.find("reliability: 0.8125") != std::string::npos);
    CHECK(text.out.find("efficacy: 1") != std::string::npos);
  }

  TEST_CASE("om query cli: corpus TransTerrA OWL with --survival 0.95 reports 0.7718 and 0.8104") {
    REDPLAN_SKIP_WITHOUT_CORPUS();
    const auto owl = test::kCorpusDir / "templ/test/data/solution_simulation/organization_model/om-project-transterra.owl";
    CHECK(reliabilityOf("om query " + q(owl) + " --agents SherpaTT:1 --functions LocationImageProvider --survival 0.95 --json") ==
          doctest::Approx(0.7718).epsilon(5e-5));
    CHECK(reliabilityOf("om query " + q(owl) +
                        " --agents SherpaTT:1,PayloadBattery:1 --functions LocationImageProvider --survival 0.95 --json") ==
          doctest::Approx(0.8104).epsilon(5e-5));
  }

  TEST_CASE("om query cli: the bundled model by IRI, support and saturation bounds in JSON") {
    const Run r = run("om query http://www.rock-robotics.org/2015/12/projects/TransTerrA --agents PayloadCamera:2 "
                      "--functions StereoImageProvider,ImageProvider --json");
    REQUIRE_MESSAGE(r.code == 0, r.out);
    const auto j = nlohmann::json::parse(r.out.substr(r.out.find('{')));
    CHECK(j["efficacy"] == 0);
    CHECK(j["support"]["StereoImageProvider"]["kind"] == "none");
    CHECK(j["support"]["StereoImageProvider"]["upstream_kind"] == "partial");
    CHECK(j["support"]["StereoImageProvider"]["resources"]["Camera"]["available"] == 2);
    CHECK(j["saturation_bound"]["StereoImageProvider"]["PayloadCamera"] == 2);
    CHECK(j["reliability"] == 0.0);
  }

  TEST_CASE("om query cli: bad input exits 2 with one clear message") {
    struct Case { std::string args; std::string message; };
    const Case cases[] = {
        {" --agents Nobody:1 --functions MoveTo", "--agents:1:1: error: unknown agent type 'Nobody'"},
        {" --agents SherpaTT:-1 --functions MoveTo", "negative count -1"},
        {" --agents SherpaTT --functions MoveTo", "malformed pool item 'SherpaTT'"},
        {" --agents SherpaTT:1 --functions Teleport", "unknown functionality 'Teleport'"},
        {" --agents SherpaTT:1 --functions MoveTo --survival 1.5", "not in [0, 1]"},
        {" --agents SherpaTT:0 --functions MoveTo", "the agent pool is empty"},
    };
    for (const auto& c : cases) {
      CAPTURE(c.args);
      const Run r = run("om query " + q(kPaper) + c.args);
      CHECK(r.code == 2);
      CHECK_MESSAGE(r.out.find(c.message) != std::string::npos, r.out);
    }
    const Run missing = run("om query " + q(test::kMissionsDir / "nothing.toml") + " --agents SherpaTT:1 --functions MoveTo");
    CHECK(missing.code == 2);
    const Run pool = run("om mapping " + q(kPaper) + " --pool SherpaTT:x");
    CHECK(pool.code == 2);
    CHECK(pool.out.find("malformed count 'x'") != std::string::npos);
  }

  TEST_CASE("om mapping cli: minimal compositions with counts and time") {
    const Run r = run("om mapping http://www.rock-robotics.org/2015/12/projects/TransTerrA "
                      "--pool Sherpa:2,CREX:2,Payload:4 --functions StereoImageProvider,MoveTo --json");
    REQUIRE_MESSAGE(r.code == 0, r.out);
    const auto j = nlohmann::json::parse(r.out.substr(r.out.find('{')));
    CHECK(j["functionalities"]["StereoImageProvider"]["count"] == 1);
    CHECK(j["functionalities"]["MoveTo"]["count"] == 2);
    CHECK(j["functionalities"]["MoveTo"].contains("time_ms"));
    CHECK(j["joint"].size() == 1);
    const Run text = run("om mapping http://www.rock-robotics.org/2015/12/projects/TransTerrA --pool Sherpa:1,CREX:1");
    CHECK(text.code == 0);
    CHECK(text.out.find("MoveTo: 2") != std::string::npos);
  }

  TEST_CASE("om convert cli: OWL to TOML and back, bad input writes nothing") {
    const auto dir = std::filesystem::temp_directory_path() / ("redplan-convert-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const auto out = dir / "transterra.toml";
    const Run r = run("om convert http://www.rock-robotics.org/2015/12/projects/TransTerrA " + q(out));
    REQUIRE_MESSAGE(r.code == 0, r.out);
    Diagnostics d;
    CHECK(orgmodel::readOrganizationModelToml(out, d));
    const Run query = run("om query " + q(out) + " --agents SherpaTT:1 --functions LocationImageProvider --survival 0.95 --json");
    CHECK(query.code == 0);
    CHECK(query.out.find("\"reliability\": 0.77184") != std::string::npos);
    const auto bad = dir / "bad.toml";
    const Run fail = run("om convert " + q(test::kMissionsDir / "nothing.owl") + " " + q(bad));
    CHECK(fail.code == 2);
    CHECK_FALSE(std::filesystem::exists(bad));
    std::filesystem::remove_all(dir);
  }
}
