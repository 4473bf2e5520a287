// SPDX-License-Identifier: BSD-3-Clause
// Config-file readers driven by the option table: TOML (one table per options section) and the
// keys of an upstream TemPl configuration XML that have a meaning in redplan. Both report every
// problem as a positioned diagnostic and never throw.
#include <fmt/format.h>

#include <pugixml.hpp>
#include <toml++/toml.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include "search/planner_options.hpp"

namespace redplan::search {
namespace {

std::optional<std::string> readFile(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

SourcePos tomlPos(const std::string& file, const toml::node& n) {
  const auto& b = n.source().begin;
  return {file, static_cast<int>(b.line), static_cast<int>(b.column)};
}

std::string tomlScalarText(const toml::node& n) {
  if (auto v = n.as_boolean()) return v->get() ? "true" : "false";
  if (auto v = n.as_integer()) return fmt::format("{}", v->get());
  if (auto v = n.as_floating_point()) return fmt::format("{}", v->get());
  if (auto v = n.as_string()) return v->get();
  return {};
}

void walkToml(const std::string& file, const toml::table& tbl, const std::string& prefix,
              PlannerOptions& options, Diagnostics& diags) {
  for (const auto& [key, node] : tbl) {
    std::string name = prefix.empty() ? std::string(key.str()) : prefix + "." + std::string(key.str());
    if (const auto* sub = node.as_table()) {
      walkToml(file, *sub, name, options, diags);
      continue;
    }
    const OptionSpec* spec = findOption(name);
    if (spec == nullptr || spec->name != name) {  // aliases are for the command line only
      diags.error(tomlPos(file, node), fmt::format("unknown option '{}'", name));
      continue;
    }
    if (node.is_array() || node.is_date() || node.is_time() || node.is_date_time()) {
      diags.error(tomlPos(file, node), fmt::format("option {} needs a scalar value", name));
      continue;
    }
    const bool wantsString = spec->kind == OptionKind::Choice || spec->kind == OptionKind::Text;
    if (wantsString != node.is_string() && spec->kind != OptionKind::OptionalReal) {
      diags.error(tomlPos(file, node),
                  fmt::format("option {} needs a {} value", name, wantsString ? "string" : "non-string"));
      continue;
    }
    if (spec->kind == OptionKind::Real && !(node.is_floating_point() || node.is_integer())) {
      diags.error(tomlPos(file, node), fmt::format("option {} needs a number", name));
      continue;
    }
    applyOption(options, name, tomlScalarText(node), tomlPos(file, node), diags);
  }
}

/// Keys of TemPl's configuration that redplan knows and deliberately ignores, with the reason.
const std::map<std::string, std::string>& ignoredTemplKeys() {
  static const std::map<std::string, std::string> m = {
      {"search/options/epoch_timeout_in_s", "redplan runs one engine, no epochs; use search.time-limit"},
      {"search/options/allow-flaws", "redplan never accepts plans with transport flaws"},
      {"search/options/cost-function/efficacy/weight",
       "upstream weights multiply unnormalised terms; use model.beta"},
      {"search/options/cost-function/efficiency/weight",
       "upstream weights multiply unnormalised terms; use model.alpha"},
      {"search/options/cost-function/safety/weight",
       "upstream weights multiply unnormalised terms; use model.epsilon"},
  };
  return m;
}

/// A key of an upstream configuration that redplan does not apply: where it is and why.
struct IgnoredKey {
  SourcePos pos;
  std::string text;  ///< "'key' ignored: reason" or "'key' has no meaning in redplan"
};

void walkTempl(const std::string& file, const std::string& text, const pugi::xml_node& node,
               const std::string& path, PlannerOptions& options, Diagnostics& diags,
               std::map<std::string, bool>& bounded, std::vector<IgnoredKey>& ignoredKeys) {
  bool hasElementChild = false;
  for (auto child : node.children())
    if (child.type() == pugi::node_element) hasElementChild = true;
  if (!hasElementChild) {
    SourcePos pos = positionOf(file, text, node.offset_debug());
    std::string value = node.child_value();
    // Trim: upstream files put values on their own lines at times.
    auto b = value.find_first_not_of(" \t\r\n");
    auto e = value.find_last_not_of(" \t\r\n");
    value = b == std::string::npos ? std::string() : value.substr(b, e - b + 1);
    if (path == "search/options/role-usage/mobile/bounded" ||
        path == "search/options/role-usage/immobile/bounded") {
      bounded[path] = value == "true" || value == "1";
      return;
    }
    for (const auto& s : optionTable()) {
      if (!s.templKey.empty() && s.templKey == path) {
        applyOption(options, s.name, value, pos, diags);
        return;
      }
    }
    auto ignored = ignoredTemplKeys().find(path);
    if (ignored != ignoredTemplKeys().end())
      ignoredKeys.push_back({pos, fmt::format("'{}' ignored: {}", path, ignored->second)});
    else
      ignoredKeys.push_back({pos, fmt::format("'{}' has no meaning in redplan", path)});
    return;
  }
  for (auto child : node.children()) {
    if (child.type() != pugi::node_element) continue;
    walkTempl(file, text, child, path.empty() ? child.name() : path + "/" + child.name(), options,
              diags, bounded, ignoredKeys);
  }
}

}  // namespace

void loadTomlConfig(const std::filesystem::path& file, PlannerOptions& options, Diagnostics& diags) {
  const std::string name = file.string();
  auto text = readFile(file);
  if (!text) {
    diags.error({name, 0, 0}, "cannot read config file");
    return;
  }
  auto report = [&](const toml::parse_error& err) {
    diags.error({name, static_cast<int>(err.source().begin.line),
                 static_cast<int>(err.source().begin.column)},
                std::string(err.description()));
  };
#if TOML_EXCEPTIONS
  try {
    toml::table table = toml::parse(*text, name);
    walkToml(name, table, "", options, diags);
  } catch (const toml::parse_error& err) {
    report(err);
  }
#else
  toml::parse_result result = toml::parse(*text, name);
  if (!result) {
    report(result.error());
    return;
  }
  walkToml(name, result.table(), "", options, diags);
#endif
}

void loadTemplConfig(const std::filesystem::path& file, PlannerOptions& options, Diagnostics& diags) {
  const std::string name = file.string();
  auto text = readFile(file);
  if (!text) {
    diags.error({name, 0, 0}, "cannot read config file");
    return;
  }
  pugi::xml_document doc;
  pugi::xml_parse_result parsed = doc.load_buffer(text->data(), text->size());
  if (!parsed) {
    diags.error(positionOf(name, *text, parsed.offset), parsed.description());
    return;
  }
  pugi::xml_node root = doc.document_element();
  pugi::xml_node tn = root.child("TransportNetwork");
  const std::string rootName = root.name();
  // Two upstream layouts: the solver's <templ-configuration> always has a <TransportNetwork>;
  // the GUI's <qxcfg> (its settings store) may be empty or hold only GUI sections.
  const bool qxcfg = rootName == "qxcfg";
  if (!qxcfg && (rootName != "templ-configuration" || !tn)) {
    diags.error(positionOf(name, *text, root.offset_debug()),
                "not a TemPl configuration (expected <templ-configuration><TransportNetwork> or <qxcfg>)");
    return;
  }
  std::map<std::string, bool> bounded;
  std::vector<IgnoredKey> ignoredKeys;
  if (tn) walkTempl(name, *text, tn, "", options, diags, bounded, ignoredKeys);
  if (qxcfg) {
    // Sections beside <TransportNetwork> (templ-gui, ...) configure other upstream programs.
    for (auto section : root.children()) {
      if (section.type() != pugi::node_element || section == tn) continue;
      walkTempl(name, *text, section, section.name(), options, diags, bounded, ignoredKeys);
    }
  }
  // One warning for all keys not applied, at the first of them, so a full upstream file does
  // not bury the other diagnostics under a line per key.
  std::stable_sort(ignoredKeys.begin(), ignoredKeys.end(), [](const IgnoredKey& a, const IgnoredKey& b) {
    return a.pos.line != b.pos.line ? a.pos.line < b.pos.line : a.pos.column < b.pos.column;
  });
  if (!ignoredKeys.empty()) {
    std::string message = fmt::format("{} upstream TemPl key{} not applied:", ignoredKeys.size(),
                                      ignoredKeys.size() == 1 ? "" : "s");
    for (const auto& k : ignoredKeys) message += fmt::format("\n  line {}: {}", k.pos.line, k.text);
    diags.warning(ignoredKeys.front().pos, message);
  }
  // `bounded = false` means upstream posts equality (no redundancy), whatever the offset says.
  if (auto it = bounded.find("search/options/role-usage/mobile/bounded"); it != bounded.end() && !it->second)
    options.model.psiMobile = 0;
  if (auto it = bounded.find("search/options/role-usage/immobile/bounded"); it != bounded.end() && !it->second)
    options.model.psiImmobile = 0;
}

void loadConfigFile(const std::filesystem::path& file, PlannerOptions& options, Diagnostics& diags) {
  auto text = readFile(file);
  if (!text) {
    diags.error({file.string(), 0, 0}, "cannot read config file");
    return;
  }
  auto first = text->find_first_not_of(" \t\r\n");
  if (first != std::string::npos && (*text)[first] == '<')
    loadTemplConfig(file, options, diags);
  else
    loadTomlConfig(file, options, diags);
}

}  // namespace redplan::search
