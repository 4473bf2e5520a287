// SPDX-License-Identifier: BSD-3-Clause
// loadOrganizationModel: dispatch by file or IRI, import resolution (missing imports list what
// was searched), import switch-off, and the TemPl copy of the TransTerrA files via a catalog.
#include <doctest/doctest.h>

#include "orgmodel/loader.hpp"
#include "orgmodel/vocabulary.hpp"
#include "test/corpus.hpp"
#include "test_paths.hpp"

using namespace redplan;
using namespace redplan::orgmodel;

namespace {
const auto kBundled = test::kMissionsDir / "orgmodels" / "owl";
const std::string kTransTerrA = "http://www.rock-robotics.org/2015/12/projects/TransTerrA";
}  // namespace

TEST_SUITE("orgmodel") {
  TEST_CASE("loader: a file path and its IRI give the same model") {
    Catalog c{{kBundled}, {}};
    auto byIri = loadOrganizationModel(kTransTerrA, c);
    auto byFile = loadOrganizationModel((kBundled / (Catalog::canonicalStem(kTransTerrA) + ".owl")).string(), c);
    REQUIRE(byIri.model);
    REQUIRE(byFile.model);
    CHECK(byIri.model->iri == kTransTerrA);
    CHECK(byIri.model->imports == byFile.model->imports);
    CHECK(byIri.model->functionalities.size() == byFile.model->functionalities.size());
    CHECK(byIri.model->agentTypes.at(vocab::schema("Sherpa")).resources ==
          byFile.model->agentTypes.at(vocab::schema("Sherpa")).resources);
    CHECK_FALSE(byIri.diagnostics.hasErrors());
  }

  TEST_CASE("loader: an unknown IRI or a missing file is an error, never a network access") {
    Catalog c{{kBundled}, {}};
    auto r = loadOrganizationModel("http://example.org/not-there", c);
    CHECK_FALSE(r.model);
    REQUIRE(r.diagnostics.errorCount() == 1);
    CHECK(r.diagnostics.items().front().message.find(kBundled.string()) != std::string::npos);
    CHECK(r.diagnostics.items().front().message.find("http___example_org_not-there") != std::string::npos);
    auto f = loadOrganizationModel("no/such/model.owl", c);
    CHECK_FALSE(f.model);
    CHECK(f.diagnostics.items().front().message.find("not found") != std::string::npos);
  }

  TEST_CASE("loader: a missing import names the IRI, its line and everything searched") {
    const auto file = test::kMissionsDir / "invalid/orgmodel/missing-import.owl";
    Catalog c{{kBundled, "/nonexistent-redplan-dir"}, {}};
    auto r = loadOrganizationModel(file.string(), c);
    CHECK_FALSE(r.model);
    REQUIRE(r.diagnostics.errorCount() == 1);  // om-schema resolves, the owl import is built in
    const auto& e = r.diagnostics.items().front();
    CHECK(e.pos.file == file.string());
    CHECK(e.pos.line == 10);
    CHECK(e.message.find("<http://example.org/redplan/no-such-ontology>") != std::string::npos);
    CHECK(e.message.find("searched 12 candidate path(s)") != std::string::npos);
    CHECK(e.message.find(kBundled.string()) != std::string::npos);
    CHECK(e.message.find("/nonexistent-redplan-dir") != std::string::npos);
    CHECK(e.message.find("http___example_org_redplan_no-such-ontology{.owl,.ttl") != std::string::npos);
  }

  TEST_CASE("loader: with imports off only the named file is read") {
    Catalog c{{kBundled}, {}};
    LoadOptions off;
    off.resolveImports = false;
    auto r = loadOrganizationModel(kTransTerrA, c, off);
    REQUIRE(r.model);
    CHECK(r.model->imports.empty());
    CHECK(r.model->agentTypes.count(vocab::schema("SherpaTT")) == 0);  // defined in an imported file
    auto missing = loadOrganizationModel((test::kMissionsDir / "invalid/orgmodel/missing-import.owl").string(), c, off);
    CHECK(missing.model);
  }

  TEST_CASE("loader: the TemPl copy of the TransTerrA files through an explicit catalog") {
    REDPLAN_SKIP_WITHOUT_CORPUS();
    const auto dir = test::kCorpusDir / "templ/test/data/solution_simulation/organization_model";
    const std::string rr = "http://www.rock-robotics.org/";
    Catalog templ;  // no search path: everything must come from the explicit map
    templ.explicitMap = {{rr + "2014/01/om-base", dir / "om-base-v0.4.owl"},
                         {rr + "2014/01/om-schema", dir / "om-schema-v0.21.owl"},
                         {rr + "2015/12/robots/BaseCamp", dir / "om-robot-basecamp.owl"},
                         {rr + "2015/12/robots/CoyoteIII", dir / "om-robot-coyote-iii.owl"},
                         {rr + "2015/12/robots/CREX", dir / "om-robot-crex.owl"},
                         {rr + "2015/12/robots/Payload", dir / "om-robot-payload.owl"},
                         {rr + "2015/12/robots/Sherpa", dir / "om-robot-sherpa.owl"},
                         {rr + "2015/12/robots/SherpaTT", dir / "om-robot-sherpa-tt.owl"},
                         {kTransTerrA, dir / "om-project-transterra.owl"}};
    auto copy = loadOrganizationModel(kTransTerrA, templ);
    auto bundled = loadOrganizationModel(kTransTerrA, Catalog{{kBundled}, {}});
    INFO(copy.diagnostics.format());
    REQUIRE(copy.model);
    REQUIRE(bundled.model);
    CHECK(copy.model->imports.size() == 8);
    REQUIRE(copy.model->agentTypes.size() == bundled.model->agentTypes.size());
    for (const auto& [iri, a] : bundled.model->agentTypes) {
      CAPTURE(iri);
      const auto& b = copy.model->agentTypes.at(iri);
      CHECK(a.resources == b.resources);
      CHECK(a.transportLimits == b.transportLimits);
      CHECK(a.properties == b.properties);
    }
    for (const auto& [iri, f] : bundled.model->functionalities)
      CHECK(copy.model->functionalities.at(iri).requirements == f.requirements);
    // The one documented difference of the copy: no PDF on LogisticHubProvider.
    CHECK(bundled.model->failureModels.count(vocab::schema("LogisticHubProvider")) == 1);
    CHECK(copy.model->failureModels.count(vocab::schema("LogisticHubProvider")) == 0);
  }
}
