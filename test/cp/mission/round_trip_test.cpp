// SPDX-License-Identifier: BSD-3-Clause
// Writer: read -> write -> read gives the same Mission, over every corpus mission that loads and
// over the bundled missions; the written form is the current format (ids, no services).
#include <doctest/doctest.h>

#include <filesystem>

#include "cp/mission/mission_reader.hpp"
#include "cp/mission/mission_writer.hpp"
#include "test/corpus.hpp"
#include "test_paths.hpp"

using namespace redplan;
using namespace redplan::cp;

namespace {
std::vector<std::filesystem::path> missionFiles(const std::filesystem::path& root) {
  std::vector<std::filesystem::path> out;
  if (!std::filesystem::is_directory(root)) return out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(root))
    if (e.path().extension() == ".xml" && e.path().string().find("invalid") == std::string::npos)
      out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

// read -> write -> read; returns the number of missions checked
int checkRoundTrips(const std::vector<std::filesystem::path>& files) {
  LoadOptions options;
  options.catalog = orgmodel::Catalog::fromEnvironment();
  int checked = 0;
  for (const auto& file : files) {
    const auto first = loadMission(file, options);
    if (!first.mission) continue;  // not a mission, or a negative test: nothing to round-trip
    CAPTURE(file.string());
    const std::string xml = writeMissionXml(*first.mission);
    const auto second = loadMissionText(xml, file.string() + " (written)", options);
    INFO(second.diagnostics.format());
    REQUIRE(second.mission);
    CHECK(first.mission->sameContent(*second.mission));
    const Mission &a = *first.mission, &b = *second.mission;
    CHECK(a.agents().size() == b.agents().size());
    CHECK(a.requirements().size() == b.requirements().size());
    CHECK(a.timepoints().size() == b.timepoints().size());
    CHECK(a.modelConstraints().size() == b.modelConstraints().size());
    CHECK(a.distanceMatrix().isApprox(b.distanceMatrix()));
    for (std::size_t i = 0; i < a.agents().size(); ++i) CHECK(a.agents()[i].start == b.agents()[i].start);
    // the written text is the current format: a fixed point of writing
    CHECK(writeMissionXml(b) == xml);
    CHECK(xml.find("service-requirement") == std::string::npos);
    ++checked;
  }
  return checked;
}
}  // namespace

TEST_SUITE("cp/mission") {
  TEST_CASE("writer: read -> write -> read is the identity on the bundled missions") {
    CHECK(checkRoundTrips(missionFiles(test::kMissionsDir)) >= 8);
  }

  TEST_CASE("writer: read -> write -> read is the identity on every corpus mission that loads") {
    REDPLAN_SKIP_WITHOUT_CORPUS();
    // 39 since the four VRP benchmarks without a vehicle velocity are rejected (docs/semantics-notes.md C2).
    CHECK(checkRoundTrips(missionFiles(test::kCorpusDir / "templ")) >= 39);
  }

  TEST_CASE("reader: legacy missions are normalised with a warning for each tolerance") {
    const std::string legacy = R"(<mission>
  <resources><resource><model>http://www.rock-robotics.org/2014/01/om-schema#Sherpa</model><maxCardinality>1</maxCardinality></resource></resources>
  <constants><location><id>l0</id><x>0</x><y>0</y><z>0</z></location></constants>
  <requirements>
    <requirement>
      <spatial-requirement><location><id>l0</id></location></spatial-requirement>
      <temporal-requirement><from>t0</from><to>t1</to></temporal-requirement>
      <service-requirement><service>http://www.rock-robotics.org/2014/01/om-schema#TransportService</service></service-requirement>
      <resource-requirement><resource><model>http://www.rock-robotics.org/2014/01/om-schema#Sherpa</model><minCardinality>1</minCardinality></resource></resource-requirement>
    </requirement>
  </requirements>
</mission>)";
    LoadOptions options;
    options.catalog = orgmodel::Catalog::fromEnvironment();
    const auto r = loadMissionText(legacy, "legacy.xml", options);
    INFO(r.diagnostics.format());
    REQUIRE(r.mission);
    const auto text = r.diagnostics.format();
    CHECK(text.find("have no id") != std::string::npos);
    CHECK(text.find("legacy <service>") != std::string::npos);
    CHECK(text.find("names no organisation model") != std::string::npos);
    CHECK(text.find("'TransportService' read as 'TransportProvider'") != std::string::npos);
    const auto& req = r.mission->requirements().at(0);
    CHECK(req.fileIds == std::vector<int>{0});
    REQUIRE(req.functionalities.size() == 1);
    CHECK(req.functionalities[0] == "http://www.rock-robotics.org/2014/01/om-schema#TransportProvider");
    CHECK(r.mission->model()->iri.find("TransTerrA") != std::string::npos);
  }
}
