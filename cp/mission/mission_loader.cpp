// SPDX-License-Identifier: BSD-3-Clause
// loadMission: read the XML, find the organisation model (explicit model, --om, the file's IRI,
// or TransTerrA for legacy files that name none), and create the validated Mission. Models are
// cached per (name, search path) for the process, because a corpus walk loads the same model
// dozens of times and the model value is immutable; an entry is used only while every file it was
// read from (the model file and its imports) still has the size and modification time it had,
// so a host that edits a model file and loads again gets the edited model (an edit that keeps
// the size within the file system's timestamp granularity, a few ms, can go unseen).
#include <fmt/format.h>

#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <vector>

#include "cp/mission/mission_reader.hpp"

namespace redplan::cp {

namespace {

/// What identifies the content of one file cheaply: its path, size and modification time.
struct FileStamp {
  std::filesystem::path path;
  std::uintmax_t size = 0;
  std::filesystem::file_time_type modified{};
  bool operator==(const FileStamp&) const = default;
};

std::optional<FileStamp> stampOf(const std::filesystem::path& path) {
  std::error_code ec;
  FileStamp s{path, std::filesystem::file_size(path, ec), {}};
  if (ec) return std::nullopt;
  s.modified = std::filesystem::last_write_time(path, ec);
  if (ec) return std::nullopt;
  return s;
}

/// The files a loaded model was read from, as they are now: the file `name` resolves to, the
/// model's source file, and the file of every import the catalog resolves (missing files leave
/// an empty stamp, so that their appearance also invalidates).
std::vector<FileStamp> stampsOf(const std::string& name, const orgmodel::OrganizationModel* model,
                                const orgmodel::Catalog& catalog) {
  std::vector<std::filesystem::path> files;
  std::error_code ec;
  if (std::filesystem::is_regular_file(name, ec)) files.emplace_back(name);
  else if (auto f = catalog.find(name, nullptr)) files.push_back(*f);
  if (model != nullptr) {
    if (!model->source.empty()) files.emplace_back(model->source);
    for (const auto& iri : model->imports)
      if (auto f = catalog.find(iri, nullptr)) files.push_back(*f);
  }
  std::vector<FileStamp> out;
  for (const auto& f : files) out.push_back(stampOf(f).value_or(FileStamp{f, 0, {}}));
  return out;
}

orgmodel::LoadResult loadModelCached(const std::string& name, const orgmodel::Catalog& catalog) {
  struct Entry {
    orgmodel::LoadResult result;
    std::vector<FileStamp> stamps;  // of the files it was read from, when it was read
  };
  static std::mutex mutex;
  static std::map<std::string, Entry> cache;
  std::string key = name;
  for (const auto& p : catalog.searchPath) key += fmt::format("\n{}", p.string());
  for (const auto& [iri, p] : catalog.explicitMap) key += fmt::format("\n{}={}", iri, p.string());
  std::lock_guard lock(mutex);
  if (auto it = cache.find(key); it != cache.end()) {
    if (stampsOf(name, it->second.result.model.get(), catalog) == it->second.stamps) return it->second.result;
    cache.erase(it);  // a file changed since: read it again
  }
  auto result = orgmodel::loadOrganizationModel(name, catalog);
  if (result.model) cache.emplace(key, Entry{result, stampsOf(name, result.model.get(), catalog)});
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
