// SPDX-License-Identifier: BSD-3-Clause
// Shared fixtures of the organisation-model query tests: the bundled TransTerrA model (loaded
// once per test process), corpus models with a loud skip when the corpus is absent, and short
// constructors for pools and IRIs so an oracle row reads like the table in moreorg-oracles.md.
#pragma once

#include <doctest/doctest.h>

#include <initializer_list>
#include <memory>
#include <string>
#include <utility>

#include "orgmodel/agent_pool.hpp"
#include "orgmodel/loader.hpp"
#include "orgmodel/support.hpp"
#include "orgmodel/vocabulary.hpp"
#include "test/corpus.hpp"
#include "test_paths.hpp"

namespace redplan::test {

/// om-schema IRI of a name ("Sherpa" -> ".../om-schema#Sherpa").
inline std::string S(const std::string& name) { return orgmodel::vocab::schema(name); }

/// A pool of om-schema types: pool({{"Sherpa", 1}, {"CREX", 2}}).
inline orgmodel::ModelPool pool(std::initializer_list<std::pair<const char*, std::uint32_t>> items) {
  orgmodel::ModelPool p;
  for (const auto& [name, count] : items) p[S(name)] = count;
  return p;
}

/// Catalog over the bundled ontologies of this repository.
inline orgmodel::Catalog bundledCatalog() {
  orgmodel::Catalog c;
  c.searchPath.push_back(kMissionsDir / "orgmodels" / "owl");
  return c;
}

/// The TransTerrA model (om-schema v0.21) from the bundled copies, loaded once.
inline std::shared_ptr<const orgmodel::OrganizationModel> transterra() {
  static const auto model = [] {
    auto r = orgmodel::loadOrganizationModel("http://www.rock-robotics.org/2015/12/projects/TransTerrA",
                                             bundledCatalog());
    if (!r.model) FAIL(r.diagnostics.format());
    return r.model;
  }();
  return model;
}

/// A model file under ../shared/corpus, imports through the upstream catalog; null if the corpus
/// is absent (the caller skips with a message).
inline std::shared_ptr<const orgmodel::OrganizationModel> corpusModel(const std::string& relative,
                                                                       bool resolveImports = true) {
  if (!corpusAvailable()) return nullptr;
  auto catalog = bundledCatalog();
  Diagnostics diags;
  catalog.addCatalogFile(kMissionsDir / "orgmodels" / "owl" / "corpus-catalog.toml", diags);
  orgmodel::LoadOptions opt;
  opt.resolveImports = resolveImports;
  auto r = orgmodel::loadOrganizationModel((kCorpusDir / relative).string(), catalog, opt);
  if (!r.model) FAIL(r.diagnostics.format());
  return r.model;
}

/// Resolve a short name in a model, failing the test if it is unknown.
inline std::string iriOf(const orgmodel::OrganizationModel& m, const std::string& name) {
  auto iri = m.resolve(name);
  REQUIRE_MESSAGE(iri.has_value(), "unknown name " << name);
  return *iri;
}

}  // namespace redplan::test

namespace doctest {
/// Readable SupportKind in failed checks.
template <>
struct StringMaker<redplan::orgmodel::SupportKind> {
  static String convert(redplan::orgmodel::SupportKind k) { return redplan::orgmodel::supportKindName(k); }
};
}  // namespace doctest

/// Skip the rest of a test case when the corpus is absent (test/corpus.hpp: ctest reports it skipped).
#define REDPLAN_REQUIRE_CORPUS() REDPLAN_SKIP_WITHOUT_CORPUS()
