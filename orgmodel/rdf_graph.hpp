// SPDX-License-Identifier: BSD-3-Clause
// A small in-memory RDF triple store filled by raptor2 (RDF/XML, Turtle, N-Triples, ...).
//
// The OWL reader needs only a few access patterns (all objects of (s,p), all subjects of (p,o)),
// so this is a flat triple vector with two hash indexes. Blank nodes are renamed per file
// ("_:<file>:<id>") so graphs of several files can be merged without clashes. Every triple keeps
// the file and line raptor reported, so later diagnostics can point into the input.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "common/diagnostic.hpp"

namespace redplan::orgmodel {

/// One RDF term. For IRIs `value` is the IRI, for blank nodes the renamed id ("_:..."), for
/// literals the lexical form (with `datatype` its datatype IRI, possibly empty).
struct RdfTerm {
  enum class Kind { Iri, Blank, Literal };
  Kind kind = Kind::Iri;  ///< what the term is
  std::string value;      ///< IRI, blank id or lexical form
  std::string datatype;   ///< literal datatype IRI ("" for plain literals)

  [[nodiscard]] bool isIri() const { return kind == Kind::Iri; }        ///< named resource?
  [[nodiscard]] bool isBlank() const { return kind == Kind::Blank; }    ///< blank node?
  [[nodiscard]] bool isLiteral() const { return kind == Kind::Literal; }  ///< literal?
  /// The literal as a number (xsd numeric types, or "true"/"false" as 1/0); nullopt otherwise.
  [[nodiscard]] std::optional<double> number() const;
};

/// A statement with where it came from. `subject` uses the same spelling as RdfTerm::value.
struct RdfTriple {
  std::string subject;     ///< IRI or "_:..." blank id
  std::string predicate;   ///< IRI
  RdfTerm object;          ///< object term
  std::uint32_t file = 0;  ///< index into RdfGraph::files()
  int line = 0;            ///< line raptor was at when it emitted the triple (0 = unknown)
};

/// A set of triples from one or more files, indexed by subject and by (predicate, object).
class RdfGraph {
 public:
  /// Adds a file name to the graph and returns its index (used by triples and blank ids).
  std::uint32_t addFile(std::string name);
  /// Adds a triple (the indexes are updated immediately).
  void add(RdfTriple triple);
  /// Appends every triple of `other` (file indexes are remapped).
  void merge(const RdfGraph& other);

  [[nodiscard]] const std::vector<RdfTriple>& triples() const { return triples_; }  ///< all triples
  [[nodiscard]] const std::vector<std::string>& files() const { return files_; }    ///< file names
  /// Triples with this subject, in input order.
  [[nodiscard]] std::vector<const RdfTriple*> about(std::string_view subject) const;
  /// Objects of (subject, predicate), in input order.
  [[nodiscard]] std::vector<const RdfTerm*> objects(std::string_view subject,
                                                    std::string_view predicate) const;
  /// The first object of (subject, predicate), or null.
  [[nodiscard]] const RdfTerm* object(std::string_view subject, std::string_view predicate) const;
  /// Subjects of (predicate, object IRI or blank id), in input order.
  [[nodiscard]] std::vector<const RdfTriple*> withObject(std::string_view predicate,
                                                         std::string_view object) const;
  /// Triples with this predicate, in input order.
  [[nodiscard]] std::vector<const RdfTriple*> withPredicate(std::string_view predicate) const;
  /// The members of an rdf:List starting at `head` (stops at rdf:nil, a cycle or a broken list).
  [[nodiscard]] std::vector<const RdfTerm*> list(std::string_view head) const;
  /// Position of a triple for diagnostics.
  [[nodiscard]] SourcePos position(const RdfTriple& t) const;

 private:
  std::vector<RdfTriple> triples_;
  std::vector<std::string> files_;
  std::unordered_map<std::string, std::vector<std::uint32_t>> bySubject_;
  std::unordered_map<std::string, std::vector<std::uint32_t>> byPredicateObject_;  // key p + '\n' + o
  std::unordered_map<std::string, std::vector<std::uint32_t>> byPredicate_;
};

/// Parses one RDF file into `graph` through raptor2. The syntax follows the extension (.ttl
/// Turtle, .nt N-Triples, .trig, .nquads, .json; anything else RDF/XML). Never touches the
/// network. On a syntax error adds one `file:line:col` error to `diags` and returns false.
bool parseRdfFile(const std::filesystem::path& file, RdfGraph& graph, Diagnostics& diags);

/// Same for text in memory (`sourceName` in diagnostics, `syntax` a raptor parser name such as
/// "rdfxml" or "turtle", `baseIri` for relative references).
bool parseRdfText(const std::string& text, const std::string& sourceName, const std::string& syntax,
                  const std::string& baseIri, RdfGraph& graph, Diagnostics& diags);

}  // namespace redplan::orgmodel
