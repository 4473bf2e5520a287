// SPDX-License-Identifier: BSD-3-Clause
// Catalog: the canonical file-name rule, search order, explicit entries from catalog files, and
// the environment search path.
#include <doctest/doctest.h>

#include <cstdlib>
#include <fstream>

#include "orgmodel/loader.hpp"
#include "test_paths.hpp"

using namespace redplan;
using namespace redplan::orgmodel;

namespace {
const auto kBundled = test::kMissionsDir / "orgmodels" / "owl";

std::filesystem::path scratchDir(const char* name) {
  auto dir = std::filesystem::temp_directory_path() / ("redplan-catalog-test-" + std::string(name));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}
}  // namespace

TEST_SUITE("orgmodel") {
  TEST_CASE("catalog: canonical stem replaces / : . and drops one trailing #") {
    CHECK(Catalog::canonicalStem("http://www.rock-robotics.org/2015/12/projects/TransTerrA") ==
          "http___www_rock-robotics_org_2015_12_projects_TransTerrA");
    CHECK(Catalog::canonicalStem("http://www.rock-robotics.org/2017/11/vrp#") ==
          "http___www_rock-robotics_org_2017_11_vrp");
    CHECK(Catalog::canonicalStem("http://www.rock-robotics.org/2014/01/om-schema#") ==
          Catalog::canonicalStem("http://www.rock-robotics.org/2014/01/om-schema"));
    CHECK(Catalog::canonicalStem("http://qudt.org/2.1/schema/qudt") == "http___qudt_org_2_1_schema_qudt");
    CHECK(Catalog::canonicalStem("http://x.org/a##") == "http___x_org_a#");  // only one '#' dropped
  }

  TEST_CASE("catalog: the canonical rule finds the bundled files and lists every candidate") {
    Catalog c{{kBundled}, {}};
    std::vector<std::string> searched;
    auto found = c.find("http://www.rock-robotics.org/2014/01/om-schema#", &searched);
    REQUIRE(found);
    CHECK(found->filename() == "http___www_rock-robotics_org_2014_01_om-schema.owl");
    CHECK(searched.size() == 1);  // .owl is the first suffix tried
    searched.clear();
    CHECK_FALSE(c.find("http://example.org/none", &searched));
    CHECK(searched.size() == 6);  // .owl .ttl .nt .trig .json .nquads
    CHECK(searched.back() == (kBundled / "http___example_org_none.nquads").string());
  }

  TEST_CASE("catalog: directories are searched in the order given, explicit entries first") {
    const auto first = scratchDir("first");
    const auto second = scratchDir("second");
    const std::string stem = Catalog::canonicalStem("http://example.org/o");
    std::ofstream(second / (stem + ".owl")) << "x";
    std::ofstream(first / (stem + ".ttl")) << "x";
    Catalog c{{first, second}, {}};
    CHECK(c.find("http://example.org/o", nullptr) == first / (stem + ".ttl"));
    std::ofstream(second / "explicit.owl") << "x";
    c.explicitMap["http://example.org/o"] = second / "explicit.owl";
    CHECK(c.find("http://example.org/o#", nullptr) == second / "explicit.owl");
  }

  TEST_CASE("catalog: catalog files map IRIs to paths relative to the file") {
    const auto dir = scratchDir("file");
    std::filesystem::create_directories(dir / "sub");
    std::ofstream(dir / "sub" / "model.owl") << "x";
    std::ofstream(dir / "catalog.toml") << "# comment\n\"http://example.org/m#\" = \"sub/model.owl\"\n";
    Catalog c;
    Diagnostics d;
    REQUIRE(c.addCatalogFile(dir / "catalog.toml", d));
    CHECK_FALSE(d.hasErrors());
    CHECK(c.find("http://example.org/m", nullptr) == (dir / "sub" / "model.owl").lexically_normal());
  }

  TEST_CASE("catalog: a bad catalog entry is a positioned error (missions/invalid/orgmodel)") {
    const auto file = test::kMissionsDir / "invalid/orgmodel/bad-catalog.toml";
    Catalog c;
    Diagnostics d;
    CHECK_FALSE(c.addCatalogFile(file, d));
    REQUIRE(d.errorCount() == 1);
    CHECK(d.items().front().pos.line == 4);
    CHECK(d.items().front().message.find("robots/Sherpa") != std::string::npos);
    CHECK(c.explicitMap.size() == 2);  // the good entries are kept
  }

  TEST_CASE("catalog: REDPLAN_ONTOLOGY_PATH directories come before the bundled ones") {
    const auto dir = scratchDir("env");
    ::setenv("REDPLAN_ONTOLOGY_PATH", (dir.string() + "::/nonexistent-redplan").c_str(), 1);
    const auto c = Catalog::fromEnvironment();
    ::unsetenv("REDPLAN_ONTOLOGY_PATH");
    REQUIRE(c.searchPath.size() >= 3);
    CHECK(c.searchPath[0] == dir);
    CHECK(c.searchPath[1] == "/nonexistent-redplan");
    bool bundled = false;
    for (const auto& p : c.searchPath)
      bundled = bundled || std::filesystem::equivalent(p, kBundled);
    CHECK(bundled);
    CHECK(c.find("http://www.rock-robotics.org/2015/12/projects/TransTerrA", nullptr));
  }
}
