// SPDX-License-Identifier: BSD-3-Clause
// The organisation model as an immutable, already-inferred value.
//
// Both readers produce it: the OWL reader (owl_reader.hpp) runs the reasoner-free inference of
// docs/design/orgmodel.md over the RDF triples; the TOML reader (toml_io.hpp) reads it as written.
// Everything downstream (queries, mission validation, solver, verifier) reads only this value,
// so "convert OWL to TOML and read back" gives identical answers by construction.
//
// Conventions: every name is a full IRI; counts are cardinalities of the `has` property;
// maps are ordered by IRI so iteration order (and thus every derived vector) is deterministic.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace redplan::orgmodel {

using Iri = std::string;

/// A class of the ontology with its inferred named ancestors.
struct ClassInfo {
  Iri iri;                   ///< full IRI
  std::set<Iri> parents;     ///< told named superclasses (incl. named equivalences, named conjuncts)
  std::set<Iri> ancestors;   ///< transitive closure of parents, without the class itself
  std::string label;         ///< short name for printing (IRI fragment unless rdfs:label says else)
};

/// Failure model of one component class: the probability that one instance survives an interval.
/// Constant: survival 1-p whatever the interval. Exponential(lambda) and Weibull(eta,beta): survival
/// over [ts,te] is S(te)/S(ts) (semantics §1; upstream's inverted exponential is not reproduced).
struct FailureModel {
  enum class Kind { Constant, Exponential, Weibull };
  Kind kind = Kind::Constant;  ///< which distribution
  double p = 0.0;              ///< Constant: failure probability
  double lambda = 0.0;         ///< Exponential: rate [1/s]
  double eta = 0.0;            ///< Weibull: scale [s]
  double beta = 1.0;           ///< Weibull: shape
  Iri source;                  ///< the PDF individual it was read from (empty if synthetic)
};

/// An atomic agent type (SherpaTT, Payload, ...): what it has and its numeric properties.
struct AgentType {
  Iri iri;                                 ///< full IRI
  std::map<Iri, std::uint32_t> resources;  ///< `has` max cardinality per resource class, own + inherited
  std::map<Iri, double> properties;        ///< data properties (IRI -> value), ancestor fallback applied
  std::map<Iri, std::uint32_t> transportLimits;  ///< hasTransportCapacity max per carried class (e.g. BulkyAgent 2)
};

/// A functionality (MoveTo, TransportProvider, ...) with its flattened component requirement.
struct Functionality {
  Iri iri;                                    ///< full IRI
  std::map<Iri, std::uint32_t> requirements;  ///< `has` min cardinality per resource class, flattened
};

/// The whole model. Immutable once built; share it as std::shared_ptr<const OrganizationModel>.
struct OrganizationModel {
  Iri iri;                                   ///< ontology IRI of the loaded top file
  std::string source;                        ///< file it was read from
  std::vector<std::string> imports;          ///< IRIs of the transitively imported ontologies
  std::map<Iri, ClassInfo> classes;          ///< every named class
  std::map<Iri, AgentType> agentTypes;       ///< subclasses of Actor with `has` restrictions or data
  std::map<Iri, Functionality> functionalities;  ///< subclasses of Functionality (minus Service/Capability roots)
  std::map<Iri, FailureModel> failureModels;     ///< per resource class (class-level PDF)
  std::set<std::pair<Iri, Iri>> compatible;  ///< interface compatibility, symmetric closure stored both ways
  Iri interfaceBase;                         ///< interfaces considered for connectivity (S:ElectroMechanicalInterface)

  /// a == b or b is a (transitive, named) ancestor of a.
  [[nodiscard]] bool isSubClassOf(const Iri& a, const Iri& b) const;
  /// Short printable name of an IRI (label of the class if known, else the fragment after '#' or '/').
  [[nodiscard]] std::string shortName(const Iri& iri) const;
  /// Resolve a user-given name: a full IRI, or a short name matched against classes' fragments.
  /// Returns nullopt if unknown or ambiguous.
  [[nodiscard]] std::optional<Iri> resolve(const std::string& name) const;
};

}  // namespace redplan::orgmodel
