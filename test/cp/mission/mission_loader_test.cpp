// SPDX-License-Identifier: BSD-3-Clause
// The organisation-model cache of loadMission (cp/mission/mission_loader.cpp): a model is read
// once per process while its file is unchanged, and read again after the file is edited (an
// embedding host may load, edit the model and load again).
#include <doctest/doctest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

#include "cp/mission/mission_reader.hpp"
#include "test_paths.hpp"

using namespace redplan;
namespace fs = std::filesystem;

namespace {

std::string readText(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void writeText(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

const char* kMission = R"(<?xml version="1.0"?>
<mission>
  <name>cache</name>
  <resources>
    <resource><model>http://www.rock-robotics.org/2014/01/om-schema#SherpaTT</model><maxCardinality>1</maxCardinality></resource>
  </resources>
  <constants><location><id>a</id><x>0</x><y>0</y><z>0</z></location></constants>
  <requirements>
    <requirement id="0">
      <spatial-requirement><location><id>a</id></location></spatial-requirement>
      <temporal-requirement><from>t0</from><to>t1</to></temporal-requirement>
      <resource-requirement>
        <resource><model>http://www.rock-robotics.org/2014/01/om-schema#SherpaTT</model><minCardinality>1</minCardinality></resource>
      </resource-requirement>
    </requirement>
  </requirements>
</mission>
)";

bool hasClassEndingIn(const orgmodel::OrganizationModel& m, const std::string& suffix) {
  for (const auto& [iri, info] : m.classes)
    if (iri.size() >= suffix.size() && iri.compare(iri.size() - suffix.size(), suffix.size(), suffix) == 0) return true;
  return false;
}

}  // namespace

TEST_CASE("mission loader: the model cache rereads an edited model file and serves an unchanged one") {
  const fs::path dir = fs::temp_directory_path() / ("redplan-cache-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path model = dir / "model.toml";
  const std::string original = readText(test::kMissionsDir / "orgmodels" / "paper-example.toml");
  const std::string line = "Mapping = { parents = [\"Functionality\"] }";
  REQUIRE(original.find(line) != std::string::npos);
  auto withClass = [&](const std::string& name) {
    std::string t = original;
    t.replace(t.find(line), line.size(), line + "\n" + name + " = { parents = [\"Functionality\"] }");
    return t;
  };
  cp::LoadOptions lo;
  lo.om = model.string();
  auto load = [&] {
    auto r = cp::loadMissionText(kMission, (dir / "m.xml").string(), lo);
    REQUIRE_MESSAGE(r.mission, r.diagnostics.format());
    return r.mission->model();
  };
  writeText(model, original);
  CHECK_FALSE(hasClassEndingIn(*load(), "#MappingTwo"));
  // Edited (another size, another time): read again.
  writeText(model, withClass("MappingTwo"));
  CHECK(hasClassEndingIn(*load(), "#MappingTwo"));
  // Same size and the same modification time: the cache serves the model it has (this is what
  // identifies a file; it shows the cache is used at all) ...
  const auto stamp = fs::last_write_time(model);
  writeText(model, withClass("MappingTwa"));
  fs::last_write_time(model, stamp);
  auto cached = load();
  CHECK(hasClassEndingIn(*cached, "#MappingTwo"));
  CHECK_FALSE(hasClassEndingIn(*cached, "#MappingTwa"));
  // ... and a new modification time alone makes it read the file again.
  fs::last_write_time(model, stamp + std::chrono::seconds(2));
  auto fresh = load();
  CHECK(hasClassEndingIn(*fresh, "#MappingTwa"));
  fs::remove_all(dir);
}
