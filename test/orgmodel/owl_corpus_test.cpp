// SPDX-License-Identifier: BSD-3-Clause
// Every OWL/TTL file of ../shared/corpus either loads or fails with the precise reason that
// corpus/ontology-catalog.md §8 gives for it. Imports resolve through the upstream catalog
// (missions/orgmodels/owl/corpus-catalog.toml) and the bundled files.
#include <doctest/doctest.h>

#include <algorithm>
#include <map>
#include <vector>

#include "orgmodel/loader.hpp"
#include "test/corpus.hpp"
#include "test_paths.hpp"

using namespace redplan;
using namespace redplan::orgmodel;

namespace {

/// Files the catalog marks broken, with a text every error message of theirs must contain.
const std::map<std::string, std::vector<std::string>>& brokenFiles() {
  static const std::map<std::string, std::vector<std::string>> broken = [] {
    std::map<std::string, std::vector<std::string>> m{
        {"moreorg/test/data/know-rob-testing.owl",
         {"<http://ias.cs.tum.edu/kb/srdl2-action.owl>", "<http://ias.cs.tum.edu/kb/srdl2-cap.owl>"}},
        {"moreorg/test/data/qudt/http___qudt_org_2_1_schema_extensions_functions.ttl", {"<http://spinrdf.org/spl>"}},
        {"moreorg/test/data/qudt/qudt.ttl",
         {"<http://qudt.org/2.1/schema/extensions/imports>", "<http://www.linkedmodel.org/schema/dtype>",
          "<http://www.linkedmodel.org/schema/vaem>", "<http://www.w3.org/2004/02/skos/core>"}}};
    for (const char* run : {"test1", "test4", "test5", "actualTest"})
      m[std::string("templ/test/data/solution_simulation/sample_mission/") + run + "/specs/moreorg.owl"] = {
          "57 cardinality restriction(s) have no owl:onClass"};
    return m;
  }();
  return broken;
}

}  // namespace

TEST_SUITE("orgmodel") {
  TEST_CASE("owl corpus: every ontology file loads or fails with the documented reason") {
    REDPLAN_SKIP_WITHOUT_CORPUS();
    Catalog catalog{{test::kMissionsDir / "orgmodels" / "owl"}, {}};
    Diagnostics catalogDiags;
    REQUIRE(catalog.addCatalogFile(test::kMissionsDir / "orgmodels/owl/corpus-catalog.toml", catalogDiags));

    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(test::kCorpusDir)) {
      const auto ext = entry.path().extension();
      if (entry.is_regular_file() && (ext == ".owl" || ext == ".ttl")) files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    CHECK(files.size() == 64);  // ontology-catalog.md: 61 RDF/XML + 3 Turtle

    std::size_t loaded = 0, rejected = 0;
    for (const auto& file : files) {
      const auto rel = file.lexically_relative(test::kCorpusDir).string();
      CAPTURE(rel);
      auto r = loadOrganizationModel(file.string(), catalog);
      const auto it = brokenFiles().find(rel);
      if (it == brokenFiles().end()) {
        INFO(r.diagnostics.format());
        CHECK(r.model);
        loaded += r.model ? 1 : 0;
        continue;
      }
      CHECK_FALSE(r.model);
      ++rejected;
      const auto text = r.diagnostics.format();
      INFO(text);
      for (const auto& expected : it->second) CHECK(text.find(expected) != std::string::npos);
      for (const auto& d : r.diagnostics.items())
        if (d.severity == Severity::Error) CHECK(d.pos.line > 0);  // every error points into the file
    }
    CHECK(loaded == 57);
    CHECK(rejected == brokenFiles().size());
  }
}
