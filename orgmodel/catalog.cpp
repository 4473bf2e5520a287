// SPDX-License-Identifier: BSD-3-Clause
// Catalog: how an ontology IRI becomes a local file. Explicit entries first, then upstream's
// canonical file-name rule over the search directories in the order given (not sorted, unlike
// upstream's std::set). The network is never used.
#include <toml++/toml.h>

#include <cstdlib>
#include <system_error>

#include "orgmodel/loader.hpp"

namespace redplan::orgmodel {

namespace {

constexpr const char* kSuffixes[] = {".owl", ".ttl", ".nt", ".trig", ".json", ".nquads"};

std::string withoutHash(const std::string& iri) {
  if (!iri.empty() && iri.back() == '#') return iri.substr(0, iri.size() - 1);
  return iri;
}

/// The bundled ontologies: next to the executable's source tree if it runs from a build dir,
/// else the source tree this file was compiled from (CMake passes absolute source paths), else
/// missions/orgmodels/owl under the working directory.
std::vector<std::filesystem::path> bundledDirs() {
  std::vector<std::filesystem::path> out;
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    for (const auto& rel : {"../missions/orgmodels/owl", "../share/redplan/orgmodels/owl"}) {
      auto dir = (exe.parent_path() / rel).lexically_normal();
      if (std::filesystem::is_directory(dir, ec)) out.push_back(dir);
    }
  }
  const std::filesystem::path self(__FILE__);
  if (self.is_absolute()) {
    auto dir = (self.parent_path().parent_path() / "missions" / "orgmodels" / "owl").lexically_normal();
    if (std::filesystem::is_directory(dir, ec)) {
      bool known = false;
      for (const auto& d : out) known = known || std::filesystem::equivalent(d, dir, ec);
      if (!known) out.push_back(dir);
    }
  }
  // Last resort: run from a source tree (relative to the working directory).
  const auto local = std::filesystem::absolute("missions/orgmodels/owl", ec).lexically_normal();
  if (!ec && std::filesystem::is_directory(local, ec)) {
    bool known = false;
    for (const auto& d : out) known = known || std::filesystem::equivalent(d, local, ec);
    if (!known) out.push_back(local);
  }
  return out;
}

}  // namespace

std::string Catalog::canonicalStem(const std::string& iri) {
  std::string stem = iri;
  for (auto& c : stem)
    if (c == '/' || c == ':' || c == '.') c = '_';
  if (!stem.empty() && stem.back() == '#') stem.pop_back();
  return stem;
}

Catalog Catalog::fromEnvironment() {
  Catalog catalog;
  if (const char* env = std::getenv("REDPLAN_ONTOLOGY_PATH")) {
    std::string value(env);
    std::size_t start = 0;
    while (start <= value.size()) {
      const auto end = value.find(':', start);
      const auto part = value.substr(start, end == std::string::npos ? std::string::npos : end - start);
      if (!part.empty()) catalog.searchPath.emplace_back(part);
      if (end == std::string::npos) break;
      start = end + 1;
    }
  }
  for (auto& dir : bundledDirs()) catalog.searchPath.push_back(std::move(dir));
  return catalog;
}

bool Catalog::addCatalogFile(const std::filesystem::path& file, Diagnostics& diags) {
  toml::table table;
  try {
    table = toml::parse_file(file.string());
  } catch (const toml::parse_error& err) {
    const auto& begin = err.source().begin;
    diags.error({file.string(), static_cast<int>(begin.line), static_cast<int>(begin.column)},
                std::string("malformed catalog file: ") + std::string(err.description()));
    return false;
  }
  bool ok = true;
  const auto dir = file.parent_path();
  for (const auto& [key, node] : table) {
    const auto& where = node.source().begin;
    SourcePos pos{file.string(), static_cast<int>(where.line), static_cast<int>(where.column)};
    const auto* value = node.as_string();
    if (!value) {
      diags.error(pos, "catalog entry '" + std::string(key.str()) +
                           "' must be a string (the path of the ontology file)");
      ok = false;
      continue;
    }
    std::filesystem::path target(value->get());
    if (target.is_relative()) target = dir / target;
    explicitMap[withoutHash(std::string(key.str()))] = target.lexically_normal();
  }
  return ok;
}

std::optional<std::filesystem::path> Catalog::find(const std::string& iri,
                                                   std::vector<std::string>* searched) const {
  std::error_code ec;
  const auto key = withoutHash(iri);
  for (const auto& candidate : {key, iri, key + "#"}) {
    if (auto it = explicitMap.find(candidate); it != explicitMap.end()) {
      if (searched) searched->push_back(it->second.string() + " (catalog entry)");
      if (std::filesystem::is_regular_file(it->second, ec)) return it->second;
    }
  }
  const auto stem = canonicalStem(iri);
  for (const auto& dir : searchPath) {
    for (const char* suffix : kSuffixes) {
      auto path = dir / (stem + suffix);
      if (searched) searched->push_back(path.string());
      if (std::filesystem::is_regular_file(path, ec)) return path;
    }
  }
  return std::nullopt;
}

}  // namespace redplan::orgmodel
