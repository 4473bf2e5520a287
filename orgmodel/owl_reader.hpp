// SPDX-License-Identifier: BSD-3-Clause
// Reading an organisation model from OWL (RDF/XML or Turtle): parse the top file, resolve its
// owl:imports transitively through the Catalog (each IRI once, cycles broken, OWL/RDF/RDFS
// vocabulary imports built in, imports declared by an already loaded file satisfied by it),
// merge the triples and run the reasoner-free inference (inference.hpp).
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "common/diagnostic.hpp"
#include "orgmodel/loader.hpp"
#include "orgmodel/organization_model.hpp"
#include "orgmodel/rdf_graph.hpp"

namespace redplan::orgmodel {

/// The files read for one model and their merged triples.
struct OwlDocumentSet {
  RdfGraph graph;                           ///< merged triples of all files
  std::vector<std::filesystem::path> files; ///< files read, top file first
  Iri iri;                                  ///< ontology IRI declared by the top file
  std::vector<std::string> imports;         ///< imported ontology IRIs, in load order
};

/// Reads `file` and (if `resolveImports`) everything it imports. Returns false with diagnostics
/// (malformed RDF, missing import with every path searched).
bool readOwlDocuments(const std::filesystem::path& file, const Catalog& catalog, bool resolveImports,
                      OwlDocumentSet& out, Diagnostics& diags);

/// readOwlDocuments + inference. Null on error.
std::shared_ptr<const OrganizationModel> readOrganizationModelOwl(const std::filesystem::path& file,
                                                                  const Catalog& catalog,
                                                                  bool resolveImports,
                                                                  Diagnostics& diags);

/// Whether an import IRI names the OWL, RDF or RDFS vocabulary (or a term in it): built in.
bool isBuiltinVocabulary(const std::string& iri);

}  // namespace redplan::orgmodel
