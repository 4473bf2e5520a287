// SPDX-License-Identifier: BSD-3-Clause
// loadOrganizationModel: one entry point for every model source. A `.toml` file is the TOML
// form (toml_io.hpp); any other existing file is RDF (RDF/XML, or Turtle & co. by extension);
// anything else is taken as an IRI and resolved through the catalog.
#include "orgmodel/loader.hpp"

#include <fmt/format.h>

#include "orgmodel/owl_reader.hpp"
#include "orgmodel/toml_io.hpp"

namespace redplan::orgmodel {

namespace {

bool looksLikeIri(const std::string& s) {
  const auto colon = s.find("://");
  return colon != std::string::npos && colon > 0 && s.find_first_of(" \t\n") == std::string::npos;
}

std::string extensionOf(const std::filesystem::path& p) {
  auto ext = p.extension().string();
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

}  // namespace

LoadResult loadOrganizationModel(const std::string& fileOrIri, const Catalog& catalog) {
  return loadOrganizationModel(fileOrIri, catalog, LoadOptions{});
}

LoadResult loadOrganizationModel(const std::string& fileOrIri, const Catalog& catalog,
                                 const LoadOptions& options) {
  LoadResult result;
  std::error_code ec;
  std::filesystem::path file(fileOrIri);
  if (fileOrIri.empty()) {
    result.diagnostics.error({}, "no organisation model given");
    return result;
  }
  if (!std::filesystem::is_regular_file(file, ec)) {
    if (!looksLikeIri(fileOrIri)) {
      result.diagnostics.error({fileOrIri, 0, 0}, "organisation model file not found");
      return result;
    }
    std::vector<std::string> searched;
    auto found = catalog.find(fileOrIri, &searched);
    if (!found) {
      std::string dirs;
      for (const auto& d : catalog.searchPath) dirs += (dirs.empty() ? "" : ", ") + d.string();
      result.diagnostics.error(
          {}, fmt::format("cannot resolve organisation model <{}>: no catalog entry and no file {}{{.owl,.ttl,.nt,"
                          ".trig,.json,.nquads}} in directories [{}] ({} candidates tried; the network is never used)",
                          fileOrIri, Catalog::canonicalStem(fileOrIri), dirs, searched.size()));
      return result;
    }
    file = *found;
  }
  if (extensionOf(file) == ".toml") {
    result.model = readOrganizationModelToml(file, result.diagnostics);
  } else {
    result.model = readOrganizationModelOwl(file, catalog, options.resolveImports, result.diagnostics);
  }
  if (result.diagnostics.hasErrors()) result.model.reset();
  return result;
}

}  // namespace redplan::orgmodel
