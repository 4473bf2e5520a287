// SPDX-License-Identifier: BSD-3-Clause
// Campaign files (bench_campaign.hpp): toml++ for the syntax, glob(3) for mission patterns, the
// option table (search/planner_options.hpp) for the `[options]` table, so a campaign accepts
// exactly the options `redplan solve --config` accepts and rejects the same mistakes.
#include "app/bench_campaign.hpp"

#include <fmt/format.h>
#include <glob.h>
#include <unistd.h>

#include <toml++/toml.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <set>
#include <sstream>

#include "search/planner_options.hpp"

namespace redplan::app::bench {
namespace {

namespace fs = std::filesystem;

/// Keys a campaign sets for every run itself; [options] may not override them.
const std::set<std::string> kCampaignOwned = {"search.strategy", "seed", "model.psi-mobile",
                                             "search.time-limit", "output.plan-file", "output.json"};

/// The top-level keys a campaign file may have.
const std::set<std::string> kKeys = {"missions", "strategies", "seeds", "psi_mobile", "time_limit",
                                     "memory_limit_mb", "kill_grace", "executable", "om_path", "options",
                                     "generate"};

SourcePos posOf(const std::string& file, const toml::node& n) {
  const auto& b = n.source().begin;
  return {file, static_cast<int>(b.line), static_cast<int>(b.column)};
}

std::string scalarText(const toml::node& n) {
  if (auto v = n.as_boolean()) return v->get() ? "true" : "false";
  if (auto v = n.as_integer()) return fmt::format("{}", v->get());
  if (auto v = n.as_floating_point()) return fmt::format("{}", v->get());
  if (auto v = n.as_string()) return v->get();
  return {};
}

/// A list of strings (or one string) at `key`; errors name the element.
std::vector<std::string> stringList(const std::string& file, const toml::table& t, const char* key,
                                    Diagnostics& diags) {
  std::vector<std::string> out;
  const toml::node* n = t.get(key);
  if (n == nullptr) return out;
  if (auto s = n->as_string()) return {s->get()};
  const auto* a = n->as_array();
  if (a == nullptr) {
    diags.error(posOf(file, *n), fmt::format("'{}' must be a list of strings", key));
    return out;
  }
  for (const auto& e : *a) {
    if (auto s = e.as_string()) out.push_back(s->get());
    else diags.error(posOf(file, e), fmt::format("'{}' must be a list of strings", key));
  }
  return out;
}

/// A list of integers (or one) at `key` within [lo, hi]; empty when absent.
std::vector<long long> intList(const std::string& file, const toml::table& t, const char* key, long long lo,
                               long long hi, Diagnostics& diags) {
  std::vector<long long> out;
  const toml::node* n = t.get(key);
  if (n == nullptr) return out;
  auto take = [&](const toml::node& e) {
    auto v = e.as_integer();
    if (v == nullptr || v->get() < lo || v->get() > hi) {
      diags.error(posOf(file, e), fmt::format("'{}' must hold integers in [{}, {}]", key, lo, hi));
      return;
    }
    out.push_back(v->get());
  };
  if (const auto* a = n->as_array()) {
    for (const auto& e : *a) take(e);
    if (a->empty()) diags.error(posOf(file, *n), fmt::format("'{}' is empty", key));
  } else {
    take(*n);
  }
  return out;
}

/// A number at `key` within [lo, hi], or `fallback` when absent.
double number(const std::string& file, const toml::table& t, const char* key, double lo, double hi,
              double fallback, Diagnostics& diags) {
  const toml::node* n = t.get(key);
  if (n == nullptr) return fallback;
  std::optional<double> v;
  if (auto i = n->as_integer()) v = static_cast<double>(i->get());
  if (auto f = n->as_floating_point()) v = f->get();
  if (!v || *v < lo || *v > hi) {
    diags.error(posOf(file, *n), fmt::format("'{}' must be a number in [{}, {}]", key, lo, hi));
    return fallback;
  }
  return *v;
}

/// Flatten `[options]` (nested tables or dotted keys) and check every entry with the table.
void readOptions(const std::string& file, const toml::table& tbl, const std::string& prefix, Campaign& c,
                 Diagnostics& diags) {
  for (const auto& [key, node] : tbl) {
    const std::string name = prefix.empty() ? std::string(key.str()) : prefix + "." + std::string(key.str());
    if (const auto* sub = node.as_table()) {
      readOptions(file, *sub, name, c, diags);
      continue;
    }
    const search::OptionSpec* spec = search::findOption(name);
    if (spec == nullptr || spec->name != name) {
      diags.error(posOf(file, node), fmt::format("unknown option '{}' (see redplan solve --print-options)", name));
      continue;
    }
    if (kCampaignOwned.count(name)) {
      diags.error(posOf(file, node), fmt::format("option {} is set by the campaign itself (strategies, seeds, "
                                                 "psi_mobile, time_limit)", name));
      continue;
    }
    search::PlannerOptions probe;
    if (search::applyOption(probe, name, scalarText(node), posOf(file, node), diags))
      c.options.emplace_back(name, scalarText(node));
  }
}

/// Expand mission patterns relative to the campaign's directory; names keep that relative form.
void expandMissions(const std::string& file, const toml::table& t, Campaign& c, Diagnostics& diags) {
  const toml::node* node = t.get("missions");
  const fs::path base = c.file.parent_path();
  std::set<std::string> seen;
  std::vector<std::pair<std::string, std::string>> found;  // name, path
  for (std::size_t i = 0; i < c.missionPatterns.size(); ++i) {
    const std::string& pattern = c.missionPatterns[i];
    const bool absolute = fs::path(pattern).is_absolute();
    const std::string prefix = absolute || base.empty() ? std::string() : base.string() + "/";
    glob_t g{};
    const int rc = glob((prefix + pattern).c_str(), 0, nullptr, &g);
    std::vector<std::string> hits;
    if (rc == 0)
      for (std::size_t k = 0; k < g.gl_pathc; ++k) hits.emplace_back(g.gl_pathv[k]);
    globfree(&g);
    if (hits.empty()) {
      const toml::node* at = node;
      if (const auto* a = node->as_array(); a != nullptr && i < a->size()) at = a->get(i);
      diags.error(posOf(file, *at), fmt::format("mission pattern '{}' matches no file", pattern));
      continue;
    }
    for (const auto& h : hits) {
      const std::string name = h.substr(prefix.size());
      if (seen.insert(name).second) found.emplace_back(name, h);
    }
  }
  std::sort(found.begin(), found.end());
  for (auto& [name, path] : found) {
    c.missions.push_back(name);
    c.missionPaths.push_back(path);
  }
}

/// `[[generate]]` tables: name, seeds and the size keys of `redplan generate`.
void readGenerated(const std::string& file, const toml::node& node, Campaign& c, Diagnostics& diags) {
  const auto* families = node.as_array();
  if (families == nullptr) {
    diags.error(posOf(file, node), "'generate' must be an array of tables ([[generate]])");
    return;
  }
  static const std::set<std::string> kInts = {"mobile", "payloads", "sites", "requirements", "concurrency"};
  std::set<std::string> names;
  for (const auto& f : *families) {
    const auto* t = f.as_table();
    if (t == nullptr) {
      diags.error(posOf(file, f), "'generate' must be an array of tables ([[generate]])");
      continue;
    }
    GeneratedFamily g;
    for (const auto& [key, value] : *t) {
      const std::string k(key.str());
      if (k == "name" && value.is_string()) {
        g.name = value.as_string()->get();
      } else if (k == "seeds") {
        continue;
      } else if (kInts.count(k) && value.is_integer()) {
        g.args.insert(g.args.end(), {"--" + k, fmt::format("{}", value.as_integer()->get())});
      } else if (k == "coords" && value.is_string()) {
        g.args.insert(g.args.end(), {"--coords", value.as_string()->get()});
      } else if (k == "functionalities" && value.is_boolean()) {
        if (value.as_boolean()->get()) g.args.push_back("--functionalities");
      } else {
        diags.error(posOf(file, value), fmt::format("generate: unknown key or wrong type '{}' (expected name, seeds, "
                                                    "mobile, payloads, sites, requirements, concurrency, coords, "
                                                    "functionalities)", k));
      }
    }
    g.seeds = intList(file, *t, "seeds", 0, 4294967295LL, diags);
    if (g.seeds.empty()) g.seeds = {1};
    bool safe = !g.name.empty();
    for (char ch : g.name) safe = safe && (std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' || ch == '_');
    if (!safe) diags.error(posOf(file, f), "generate: 'name' must be letters, digits, '-' or '_'");
    else if (!names.insert(g.name).second) diags.error(posOf(file, f), fmt::format("generate: name '{}' is used twice", g.name));
    c.generated.push_back(std::move(g));
  }
}

}  // namespace

std::string BenchRun::key() const { return fmt::format("{}|{}|{}|{}", mission, strategy, psiMobile, seed); }

std::string BenchRun::id() const {
  std::string stem = fs::path(mission).stem().string();
  for (char& ch : stem)
    if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '-' && ch != '_') ch = '_';
  return fmt::format("{:05d}-{}-{}-psi{}-seed{}", index, stem, strategy, psiMobile, seed);
}

void Campaign::addGenerated(const fs::path& dir) {
  for (const auto& g : generated)
    for (long long seed : g.seeds) {
      const std::string name = fmt::format("generated/{}-seed{}.xml", g.name, seed);
      missions.push_back(name);
      missionPaths.push_back((dir / name).string());
    }
}

std::vector<BenchRun> Campaign::runs() const {
  std::vector<BenchRun> out;
  for (std::size_t m = 0; m < missions.size(); ++m)
    for (int psi : psiMobile)
      for (const auto& s : strategies)
        for (long long seed : seeds) {
          BenchRun r;
          r.index = static_cast<int>(out.size());
          r.mission = missions[m];
          r.missionPath = missionPaths[m];
          r.strategy = s;
          r.seed = seed;
          r.psiMobile = psi;
          out.push_back(r);
        }
  return out;
}

std::optional<Campaign> readCampaign(const fs::path& path, Diagnostics& diags) {
  const std::string file = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    diags.error({file, 0, 0}, "cannot read campaign file");
    return std::nullopt;
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  Campaign c;
  c.file = path;
  c.text = ss.str();
  toml::table t;
  try {
    t = toml::parse(c.text, file);
  } catch (const toml::parse_error& err) {
    diags.error({file, static_cast<int>(err.source().begin.line), static_cast<int>(err.source().begin.column)},
                std::string(err.description()));
    return std::nullopt;
  }
  for (const auto& [key, node] : t) {
    if (!kKeys.count(std::string(key.str())))
      diags.error(posOf(file, node), fmt::format("unknown campaign key '{}'", key.str()));
  }
  if (const toml::node* g = t.get("generate")) readGenerated(file, *g, c, diags);
  c.missionPatterns = stringList(file, t, "missions", diags);
  if (c.missionPatterns.empty() && c.generated.empty())
    diags.error({file, 1, 1}, "the campaign names no 'missions' and no 'generate' family");
  c.strategies = stringList(file, t, "strategies", diags);
  if (c.strategies.empty()) c.strategies = {"lns"};
  const search::OptionSpec* strategy = search::findOption("search.strategy");
  for (const auto& s : c.strategies) {
    if (std::find(strategy->choices.begin(), strategy->choices.end(), s) == strategy->choices.end())
      diags.error(posOf(file, *t.get("strategies")),
                  fmt::format("unknown strategy '{}' (expected {})", s, fmt::join(strategy->choices, ", ")));
  }
  if (auto v = intList(file, t, "seeds", 0, 4294967295LL, diags); !v.empty()) c.seeds = v;
  if (auto v = intList(file, t, "psi_mobile", 0, 64, diags); !v.empty())
    c.psiMobile.assign(v.begin(), v.end());
  c.timeLimit = number(file, t, "time_limit", 0.001, 1e9, c.timeLimit, diags);
  c.memoryLimitMb = static_cast<long long>(number(file, t, "memory_limit_mb", 0, 1e9, 4096, diags));
  c.killGrace = number(file, t, "kill_grace", 0, 1e9, c.killGrace, diags);
  if (const toml::node* e = t.get("executable")) {
    if (auto s = e->as_string()) {
      const fs::path p = fs::path(s->get()).is_absolute() ? fs::path(s->get()) : c.file.parent_path() / s->get();
      c.executable = p.string();
      if (access(c.executable.c_str(), X_OK) != 0)
        diags.error(posOf(file, *e), fmt::format("executable '{}' is not an executable file", c.executable));
    } else {
      diags.error(posOf(file, *e), "'executable' must be a string");
    }
  }
  for (const auto& d : stringList(file, t, "om_path", diags)) {
    const fs::path p = fs::path(d).is_absolute() ? fs::path(d) : c.file.parent_path() / d;
    c.omPath.push_back(p.string());
  }
  if (const toml::node* o = t.get("options")) {
    if (const auto* tbl = o->as_table()) {
      readOptions(file, *tbl, "", c, diags);
      std::ostringstream os;
      os << *tbl;
      c.optionsToml = os.str();
    } else {
      diags.error(posOf(file, *o), "'options' must be a table of option-table keys");
    }
  }
  if (!c.missionPatterns.empty()) expandMissions(file, t, c, diags);
  if (diags.hasErrors()) return std::nullopt;
  return c;
}

std::optional<Shard> parseShard(const std::string& text, Diagnostics& diags) {
  Shard s;
  char slash = 0;
  std::istringstream in(text);
  if (!(in >> s.k >> slash >> s.m) || slash != '/' || !in.eof() || s.m < 1 || s.k < 1 || s.k > s.m) {
    diags.error({"--shard", 0, 0}, fmt::format("expected K/M with 1 <= K <= M, got '{}'", text));
    return std::nullopt;
  }
  return s;
}

}  // namespace redplan::app::bench
