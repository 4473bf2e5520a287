// SPDX-License-Identifier: BSD-3-Clause
// Loading an organisation model from a file path or an IRI, through a local catalog.
// Never touches the network. A missing import is an error that lists every place searched.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "common/diagnostic.hpp"
#include "orgmodel/organization_model.hpp"

namespace redplan::orgmodel {

/// Where IRIs are looked up: explicit IRI -> file entries first, then the canonical file-name
/// rule (corpus/ontology-catalog.md) over the search directories, in the order given.
struct Catalog {
  std::vector<std::filesystem::path> searchPath;           ///< --om-path dirs, then REDPLAN_ONTOLOGY_PATH
  std::map<std::string, std::filesystem::path> explicitMap;  ///< IRI -> file (catalog file entries)

  /// Search path from the REDPLAN_ONTOLOGY_PATH environment variable (colon-separated) plus
  /// the bundled missions/orgmodels/owl/ directory (found next to the executable, else in the
  /// source tree the library was built from; docs/design/orgmodel.md "Catalog").
  static Catalog fromEnvironment();
  /// Add entries of a catalog file (docs/design/orgmodel.md: one `IRI = path` per line, TOML).
  bool addCatalogFile(const std::filesystem::path& file, Diagnostics& diags);
  /// The canonical file stem of an IRI: '/', ':' and '.' become '_', one trailing '#' dropped.
  static std::string canonicalStem(const std::string& iri);
  /// Find the file of an IRI; fills `searched` with every candidate path tried.
  [[nodiscard]] std::optional<std::filesystem::path> find(const std::string& iri,
                                                          std::vector<std::string>* searched) const;
};

/// A loaded model, or nothing plus the errors that explain why.
struct LoadResult {
  std::shared_ptr<const OrganizationModel> model;  ///< null on error
  Diagnostics diagnostics;                         ///< errors and warnings
};

/// How a model is loaded (added by the OWL reader; defaults give the behaviour above).
struct LoadOptions {
  /// false: read only the named file and ignore its owl:imports (needed for self-contained
  /// flattened dumps such as the 2018 paper model, whose imports would pull in newer files).
  bool resolveImports = true;
};

/// Load a model from a file (.owl/.rdf/.xml: RDF/XML; .toml: TOML form) or from an IRI resolved
/// through the catalog. Imports are resolved through the catalog.
LoadResult loadOrganizationModel(const std::string& fileOrIri, const Catalog& catalog);
/// Same with explicit options.
LoadResult loadOrganizationModel(const std::string& fileOrIri, const Catalog& catalog,
                                 const LoadOptions& options);

}  // namespace redplan::orgmodel
