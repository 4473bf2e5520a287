// SPDX-License-Identifier: BSD-3-Clause
// loadMission: read the XML, find the organisation model (explicit model, --om, the file's IRI,
// or TransTerrA for legacy files that name none), and create the validated Mission. Models are
// cached per (name, search path) for the process, because a corpus walk loads the same model
// dozens of times and the model value is immutable.
#include <fmt/format.h>

#include <filesystem>
#include <map>
#include <mutex>

#include "cp/mission/mission_reader.hpp"

namespace redplan::cp {

namespace {

orgmodel::LoadResult loadModelCached(const std::string& name, const orgmodel::Catalog& catalog) {
  static std::mutex mutex;
  static std::map<std::string, orgmodel::LoadResult> cache;
  std::string key = name;
  for (const auto& p : catalog.searchPath) key += fmt::format("\n{}", p.string());
  for (const auto& [iri, p] : catalog.explicitMap) key += fmt::format("\n{}={}", iri, p.string());
  std::lock_guard lock(mutex);
  auto it = cache.find(key);
  if (it != cache.end()) return it->second;
  auto result = orgmodel::loadOrganizationModel(name, catalog);
  if (result.model) cache.emplace(key, result);
  return result;
}

MissionResult loadFromSpec(SpecResult read, const LoadOptions& options) {
  MissionResult out;
  out.diagnostics.append(read.diagnostics);
  if (!read.spec) return out;
  MissionSpec& spec = *read.spec;
  std::shared_ptr<const orgmodel::OrganizationModel> model = options.model;
  if (!model) {
    std::string name = options.om;
    SourcePos where{"--om", 0, 0};
    if (name.empty()) {
      name = spec.organizationModel;
      where = spec.organizationModelPos;
      // A relative model path in the file is relative to the mission file (bundled missions name
      // their TOML model this way, e.g. missions/sim/), like any path inside a document.
      std::error_code ec;
      const std::filesystem::path beside = std::filesystem::path(spec.file).parent_path() / name;
      if (!name.empty() && name.find("://") == std::string::npos && std::filesystem::path(name).is_relative() &&
          std::filesystem::is_regular_file(beside, ec))
        name = beside.lexically_normal().string();
    }
    if (name.empty()) {
      name = std::string(kDefaultOrganizationModel);
      where = {spec.file, 0, 0};
      out.diagnostics.warning(where, fmt::format("the mission names no organisation model; assuming {} "
                                                 "(legacy default; use --om to choose another)", name));
    }
    auto loaded = loadModelCached(name, options.catalog);
    for (const auto& d : loaded.diagnostics.items()) {
      Diagnostic copy = d;
      if (copy.pos.file.empty()) copy.pos = where;
      out.diagnostics.add(copy);
    }
    if (!loaded.model) {
      if (!loaded.diagnostics.hasErrors())
        out.diagnostics.error(where, fmt::format("cannot load organisation model '{}'", name));
      return out;
    }
    model = loaded.model;
  }
  auto created = Mission::create(spec, model, options.mission);
  out.diagnostics.append(created.diagnostics);
  out.mission = created.mission;
  return out;
}

}  // namespace

MissionResult loadMission(const std::filesystem::path& file, const LoadOptions& options) {
  return loadFromSpec(readMissionSpec(file), options);
}

MissionResult loadMissionText(std::string_view text, const std::string& fileName, const LoadOptions& options) {
  return loadFromSpec(parseMissionSpec(text, fileName), options);
}

}  // namespace redplan::cp
