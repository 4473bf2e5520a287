// SPDX-License-Identifier: BSD-3-Clause
// `redplan om show` end to end: JSON output on the bundled TransTerrA model, and bad input
// (malformed RDF, missing import) giving a positioned message and exit code 2.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "orgmodel/vocabulary.hpp"
#include "test/redplan_process.hpp"
#include "test_paths.hpp"

namespace {

struct Run {
  int exitCode = -1;
  std::string out;  // stdout, after stderr if withStderr
};

Run run(const std::string& args, bool withStderr) {
  const auto r = redplan::test::runRedplan(args);
  return Run{r.code, withStderr ? r.err + r.out : r.out};
}
}  // namespace

TEST_SUITE("app") {
  TEST_CASE("owl cli: om show --json prints the inferred TransTerrA model") {
    REQUIRE(std::filesystem::exists(redplan::test::kRedplanExe));  // a build dependency of every test binary
    const auto r = run("om show http://www.rock-robotics.org/2015/12/projects/TransTerrA --json --om-path '" +
                           (redplan::test::kMissionsDir / "orgmodels/owl").string() + "'",
                       false);
    REQUIRE(r.exitCode == 0);
    const auto j = nlohmann::json::parse(r.out);
    using redplan::orgmodel::vocab::schema;
    CHECK(j["iri"] == "http://www.rock-robotics.org/2015/12/projects/TransTerrA");
    CHECK(j["agent_types"].size() == 9);
    CHECK(j["agent_types"][schema("SherpaTT")]["resources"][schema("Camera")] == 2);
    CHECK(j["agent_types"][schema("SherpaTT")]["transport_limits"]
           ["http://www.rock-robotics.org/2015/12/projects/TransTerrA#BulkyAgent"] == 2);
    CHECK(j["functionalities"][schema("TransportProvider")]["requirements"].size() == 6);
    CHECK(j["failure_models"][schema("Camera")]["kind"] == "weibull");
    const auto text = run("om show http://www.rock-robotics.org/2015/12/projects/TransTerrA", false);
    CHECK(text.exitCode == 0);
    CHECK(text.out.find("agent types (9)") != std::string::npos);
    CHECK(text.out.find("LocationImageProvider: Camera 1, Locomotion 1") != std::string::npos);
  }

  TEST_CASE("owl cli: bad OWL input exits 2 with file:line: error") {
    REQUIRE(std::filesystem::exists(redplan::test::kRedplanExe));  // a build dependency of every test binary
    const auto bad = (redplan::test::kMissionsDir / "invalid/orgmodel/malformed-rdf.owl").string();
    auto r = run("om show '" + bad + "'", true);
    CHECK(r.exitCode == 2);
    CHECK(r.out.find(bad + ":11: error: malformed RDF") != std::string::npos);
    const auto missing = (redplan::test::kMissionsDir / "invalid/orgmodel/missing-import.owl").string();
    r = run("om show '" + missing + "' --json", true);
    CHECK(r.exitCode == 2);
    CHECK(r.out.find(missing + ":10: error: cannot resolve owl:imports <http://example.org/redplan/no-such-ontology>") !=
          std::string::npos);
    CHECK(r.out.find("\"agent_types\"") == std::string::npos);  // no partial output
    r = run("om show http://example.org/unknown-model", true);
    CHECK(r.exitCode == 2);
  }
}
