// SPDX-License-Identifier: BSD-3-Clause
// Import closure for OWL files. An import is looked for beside the importing file first (a file
// with the IRI's canonical name, or the one RDF/XML file there that declares that ontology), so
// that a user who copies and edits a set of ontology files gets the edited ones; then through the
// Catalog. The network is never used.
#include "orgmodel/owl_reader.hpp"

#include <fmt/format.h>

#include <deque>
#include <fstream>
#include <optional>
#include <set>

#include "orgmodel/inference.hpp"

namespace redplan::orgmodel {

namespace {

constexpr std::string_view kRdfType = "http://www.w3.org/1999/02/22-rdf-syntax-ns#type";
constexpr std::string_view kOwlOntology = "http://www.w3.org/2002/07/owl#Ontology";
constexpr std::string_view kOwlImports = "http://www.w3.org/2002/07/owl#imports";

std::string withoutHash(std::string iri) {
  if (!iri.empty() && iri.back() == '#') iri.pop_back();
  return iri;
}

struct PendingImport {
  std::string iri;
  SourcePos where;
};

std::string describeSearch(const std::string& iri, const Catalog& catalog,
                           const std::vector<std::string>& searched) {
  std::vector<std::string> entries;
  for (const auto& s : searched)
    if (s.find(" (catalog entry)") != std::string::npos) entries.push_back(s);
  std::string dirs;
  for (const auto& d : catalog.searchPath) dirs += (dirs.empty() ? "" : ", ") + d.string();
  return fmt::format(
      "searched {} candidate path(s): {}file names {}{{.owl,.ttl,.nt,.trig,.json,.nquads}} in directories [{}] "
      "(the network is never used)",
      searched.size(), entries.empty() ? std::string("no catalog entry; ") : fmt::format("catalog entries [{}]; ", fmt::join(entries, ", ")),
      Catalog::canonicalStem(iri), dirs);
}

/// The file beside `importer` that answers `iri`: the canonical name, or the only RDF/XML file of
/// the directory that declares the ontology (several: none, the catalog decides).
std::optional<std::filesystem::path> findBeside(const std::filesystem::path& importer, const std::string& iri) {
  std::error_code ec;
  const auto dir = importer.parent_path().empty() ? std::filesystem::path(".") : importer.parent_path();
  Catalog local;
  local.searchPath.push_back(dir);
  std::vector<std::string> ignored;
  if (auto found = local.find(iri, &ignored)) return found;
  const std::string key = withoutHash(iri);
  std::optional<std::filesystem::path> match;
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    const auto ext = e.path().extension().string();
    if (ext != ".owl" && ext != ".rdf") continue;
    if (++files > 200) break;  // a directory of ontologies, not a file system
    std::ifstream in(e.path());
    std::string head(64 * 1024, '\0');
    in.read(head.data(), static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<std::size_t>(in.gcount()));
    const auto at = head.find("Ontology rdf:about=\"" + key);
    if (at == std::string::npos) continue;
    const auto end = at + std::string("Ontology rdf:about=\"").size() + key.size();
    if (end < head.size() && head[end] != '"' && head[end] != '#') continue;
    if (match) return std::nullopt;
    match = e.path();
  }
  return match;
}

}  // namespace

bool isBuiltinVocabulary(const std::string& iri) {
  for (std::string_view ns : {"http://www.w3.org/2002/07/owl", "http://www.w3.org/1999/02/22-rdf-syntax-ns",
                              "http://www.w3.org/2000/01/rdf-schema"})
    if (std::string_view(iri).substr(0, ns.size()) == ns) return true;
  return false;
}

bool readOwlDocuments(const std::filesystem::path& file, const Catalog& catalog, bool resolveImports,
                      OwlDocumentSet& out, Diagnostics& diags) {
  std::set<std::string> declared;  // ontology IRIs (without '#') of every file read
  std::set<std::string> requested;
  std::set<std::filesystem::path> readFiles;
  std::deque<std::pair<std::filesystem::path, std::string>> queue{{file, {}}};
  bool ok = true;
  bool top = true;
  while (!queue.empty()) {
    auto [path, viaIri] = queue.front();
    queue.pop_front();
    std::error_code ec;
    auto canonical = std::filesystem::weakly_canonical(path, ec);
    if (ec) canonical = path;
    if (!readFiles.insert(canonical).second) continue;
    const auto first = out.graph.triples().size();
    Diagnostics local;
    if (!parseRdfFile(path, out.graph, local)) {
      diags.append(local);
      return false;
    }
    diags.append(local);
    if (top && out.graph.triples().size() == first) {
      // raptor accepts any well-formed XML; a file without one statement is no ontology.
      diags.error({path.string(), 0, 0}, "no RDF statements found: not an RDF/XML or Turtle ontology");
      return false;
    }
    out.files.push_back(path);
    if (!viaIri.empty()) out.imports.push_back(viaIri);
    const auto& triples = out.graph.triples();
    std::vector<std::string> ontologies;
    std::vector<PendingImport> imports;
    for (auto i = first; i < triples.size(); ++i) {
      const auto& t = triples[i];
      if (t.predicate == kRdfType && t.object.value == kOwlOntology) ontologies.push_back(t.subject);
      if (t.predicate == kOwlImports && !t.object.isLiteral())
        imports.push_back({t.object.value, out.graph.position(t)});
    }
    for (const auto& o : ontologies) declared.insert(withoutHash(o));
    if (top) {
      // The model's IRI: the declared ontology no other declaration of this file imports.
      std::set<std::string> importedHere;
      for (const auto& imp : imports) importedHere.insert(withoutHash(imp.iri));
      for (const auto& o : ontologies)
        if (!importedHere.count(withoutHash(o))) {
          out.iri = o;
          break;
        }
      if (out.iri.empty() && !ontologies.empty()) out.iri = ontologies.front();
      top = false;
      if (!resolveImports) break;
    }
    for (const auto& imp : imports) {
      const auto key = withoutHash(imp.iri);
      if (isBuiltinVocabulary(imp.iri) || declared.count(key) || !requested.insert(key).second) continue;
      std::vector<std::string> searched;
      if (auto beside = findBeside(path, imp.iri)) {
        queue.emplace_back(*beside, imp.iri);
      } else if (auto found = catalog.find(imp.iri, &searched)) {
        queue.emplace_back(*found, imp.iri);
      } else {
        diags.error(imp.where, fmt::format("cannot resolve owl:imports <{}>: {}", imp.iri,
                                           describeSearch(imp.iri, catalog, searched)));
        ok = false;
      }
    }
  }
  // Imports satisfied later by a file that declares them (several ontologies in one dump).
  return ok;
}

std::shared_ptr<const OrganizationModel> readOrganizationModelOwl(const std::filesystem::path& file,
                                                                  const Catalog& catalog, bool resolveImports,
                                                                  Diagnostics& diags) {
  OwlDocumentSet docs;
  if (!readOwlDocuments(file, catalog, resolveImports, docs, diags)) return nullptr;
  ModelHeader header{docs.iri, file.string(), docs.imports};
  return inferOrganizationModel(docs.graph, header, diags);
}

}  // namespace redplan::orgmodel
