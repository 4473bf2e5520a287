// SPDX-License-Identifier: BSD-3-Clause
// Reasoner-free inference: from the merged RDF triples of an ontology and its imports to the
// already-inferred OrganizationModel value (docs/design/orgmodel.md "Inference"). Told axioms only:
// named subclass closure (incl. named equivalences and named conjuncts of intersections),
// inherited and flattened cardinality restrictions, punned data values with ancestor fallback,
// symmetric compatibleWith, transport limits and class-level failure models.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "common/diagnostic.hpp"
#include "orgmodel/organization_model.hpp"
#include "orgmodel/rdf_graph.hpp"

namespace redplan::orgmodel {

/// What the loader knows about the model besides its triples.
struct ModelHeader {
  Iri iri;                           ///< ontology IRI of the top file
  std::string source;                ///< top file path
  std::vector<std::string> imports;  ///< transitively imported ontology IRIs, in load order
};

/// Runs the inference over `graph`. Returns null (and fills `diags`) when the ontology cannot be
/// used as an organisation model, e.g. cardinality restrictions without owl:onClass.
std::shared_ptr<const OrganizationModel> inferOrganizationModel(const RdfGraph& graph,
                                                                const ModelHeader& header,
                                                                Diagnostics& diags);

/// The fragment of an IRI (after the last '#', else after the last '/').
std::string iriFragment(const std::string& iri);

}  // namespace redplan::orgmodel
