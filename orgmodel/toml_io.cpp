// SPDX-License-Identifier: BSD-3-Clause
// The TOML form of an organisation model (format: docs/orgmodel-toml.md). The reader checks
// every reference against the declared classes so a typo in a hand-written model is reported
// with its line and column instead of silently becoming a new class; the writer emits the same
// value back (ancestors only where they differ from the closure of the parents).
#include "orgmodel/toml_io.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <functional>
#include <sstream>
#include <toml++/toml.h>

#include "common/suggest.hpp"
#include "orgmodel/vocabulary.hpp"

namespace redplan::orgmodel {

namespace {

constexpr int kFormatVersion = 1;

std::string namespaceOf(const Iri& iri) {
  auto pos = iri.find_last_of('#');
  if (pos == std::string::npos || pos + 1 == iri.size()) pos = iri.find_last_of('/');
  return pos == std::string::npos ? std::string() : iri.substr(0, pos + 1);
}
std::string fragmentOf(const Iri& iri) { return iri.substr(namespaceOf(iri).size()); }

std::set<Iri> closureOf(const std::map<Iri, ClassInfo>& classes, const Iri& start) {
  std::set<Iri> out;
  std::vector<Iri> todo;
  if (auto it = classes.find(start); it != classes.end()) todo.assign(it->second.parents.begin(), it->second.parents.end());
  while (!todo.empty()) {
    Iri c = todo.back();
    todo.pop_back();
    if (c == start || !out.insert(c).second) continue;
    if (auto it = classes.find(c); it != classes.end())
      for (const auto& p : it->second.parents) todo.push_back(p);
  }
  out.erase(start);
  return out;
}

// ---------------------------------------------------------------- reading

class Reader {
 public:
  Reader(std::string source, Diagnostics& diags) : source_(std::move(source)), diags_(diags) {}

  std::shared_ptr<const OrganizationModel> read(const std::string& text) {
    toml::table root;
    try {
      root = toml::parse(text, source_);
    } catch (const toml::parse_error& err) {
      diags_.error(SourcePos{source_, static_cast<int>(err.source().begin.line), static_cast<int>(err.source().begin.column)},
                   std::string("invalid TOML: ") + std::string(err.description()));
      return nullptr;
    }
    auto model = std::make_shared<OrganizationModel>();
    model->source = source_;
    readHeader(root, *model);
    declareClasses(root, *model);
    if (diags_.hasErrors()) return nullptr;
    readClasses(root, *model);
    readAgents(root, *model);
    readFunctionalities(root, *model);
    readFailureModels(root, *model);
    readCompatibility(root, *model);
    if (diags_.hasErrors()) return nullptr;
    for (auto& [iri, info] : model->classes) {
      if (!explicitAncestors_.count(iri)) info.ancestors = closureOf(model->classes, iri);
      if (info.label.empty()) info.label = fragmentOf(iri);
    }
    return model;
  }

 private:
  SourcePos pos(const toml::node& n) const {
    return SourcePos{source_, static_cast<int>(n.source().begin.line), static_cast<int>(n.source().begin.column)};
  }
  SourcePos pos(const toml::node* n) const { return n ? pos(*n) : SourcePos{source_, 0, 0}; }

  std::optional<Iri> expand(const std::string& name, const toml::node* where) {
    if (name.find("://") != std::string::npos || name.rfind("urn:", 0) == 0) return name;
    if (name.rfind("_:", 0) == 0) return name;  // a blank node of an OWL dump, kept verbatim
    if (auto colon = name.find(':'); colon != std::string::npos) {
      auto it = prefixes_.find(name.substr(0, colon));
      if (it == prefixes_.end()) {
        diags_.error(pos(where), "unknown prefix '" + name.substr(0, colon) + "' in '" + name + "'");
        return std::nullopt;
      }
      return it->second + name.substr(colon + 1);
    }
    if (defaultNamespace_.empty()) {
      diags_.error(pos(where), "bare name '" + name + "' but no default_namespace is set");
      return std::nullopt;
    }
    return defaultNamespace_ + name;
  }

  // A reference to a class that must be declared.
  std::optional<Iri> classRef(const std::string& name, const toml::node* where, const OrganizationModel& m) {
    auto iri = expand(name, where);
    if (!iri) return std::nullopt;
    // Blank nodes (anonymous interface individuals of OWL dumps) are not classes to declare.
    if (!m.classes.count(*iri) && iri->rfind("_:", 0) != 0) {
      diags_.error(pos(where), "unknown class '" + name + "' (declare it under [classes], [agents] or [functionalities])");
      return std::nullopt;
    }
    return iri;
  }

  // Properties in the om-schema namespace must be ones om-schema declares; a user's own
  // properties live in another namespace (a prefix or full IRI) and are kept as written.
  bool knownProperty(const Iri& iri, const std::string& written, const toml::node& where) {
    const std::string_view schema = vocab::kSchema;
    if (iri.rfind(schema, 0) != 0) return true;
    const std::string local = iri.substr(schema.size());
    std::vector<std::string> known;
    for (auto name : vocab::kSchemaDataProperties) {
      if (name == local) return true;
      known.emplace_back(name);
    }
    diags_.error(pos(where), "unknown property '" + written + "'" + didYouMean(local, known) +
                                 " (om-schema declares no such data property; name your own properties with a prefix)");
    return false;
  }

  std::optional<std::string> stringAt(const toml::table& t, const char* key) {
    const toml::node* n = t.get(key);
    if (!n) return std::nullopt;
    if (auto s = n->value<std::string>()) return *s;
    diags_.error(pos(n), std::string("'") + key + "' must be a string");
    return std::nullopt;
  }

  std::optional<double> number(const toml::node& n, const std::string& what) {
    if (auto v = n.value<double>()) return *v;  // integers convert too
    diags_.error(pos(n), what + " must be a number");
    return std::nullopt;
  }

  std::optional<std::uint32_t> count(const toml::node& n, const std::string& what) {
    auto v = n.value<std::int64_t>();
    if (!v || !n.is_integer()) {
      diags_.error(pos(n), what + " must be a non-negative integer");
      return std::nullopt;
    }
    if (*v < 0 || *v > 1000000) {
      diags_.error(pos(n), what + " must be between 0 and 1000000, got " + std::to_string(*v));
      return std::nullopt;
    }
    return static_cast<std::uint32_t>(*v);
  }

  const toml::table* tableAt(const toml::table& root, const char* key) {
    const toml::node* n = root.get(key);
    if (!n) return nullptr;
    if (auto* t = n->as_table()) return t;
    diags_.error(pos(n), std::string("'") + key + "' must be a table");
    return nullptr;
  }

  void readHeader(const toml::table& root, OrganizationModel& m) {
    if (auto* v = root.get("format_version")) {
      if (v->value<std::int64_t>().value_or(-1) != kFormatVersion)
        diags_.error(pos(v), fmt::format("unsupported format_version (this reader knows {})", kFormatVersion));
    }
    if (auto* p = tableAt(root, "prefixes")) {
      for (const auto& [key, node] : *p) {
        if (auto s = node.value<std::string>()) prefixes_[std::string(key.str())] = *s;
        else diags_.error(pos(node), "prefix '" + std::string(key.str()) + "' must be a string");
      }
    }
    if (auto ns = stringAt(root, "default_namespace")) defaultNamespace_ = *ns;
    if (auto iri = stringAt(root, "iri")) m.iri = *iri;
    if (auto* imports = root.get("imports")) {
      if (auto* arr = imports->as_array()) {
        for (const auto& e : *arr) {
          if (auto s = e.value<std::string>()) m.imports.push_back(*s);
          else diags_.error(pos(e), "imports must be strings");
        }
      } else {
        diags_.error(pos(imports), "'imports' must be an array of strings");
      }
    }
  }

  // First pass: every key of [classes], [agents], [functionalities] is a declared class.
  void declareClasses(const toml::table& root, OrganizationModel& m) {
    for (const char* section : {"classes", "agents", "functionalities"}) {
      const toml::table* t = tableAt(root, section);
      if (!t) continue;
      for (const auto& [key, node] : *t) {
        auto iri = expand(std::string(key.str()), &node);
        if (!iri) continue;
        m.classes[*iri].iri = *iri;
        if (!node.is_table())
          diags_.error(pos(node), std::string(section) + " entry '" + std::string(key.str()) + "' must be a table");
      }
    }
  }

  void readClassFields(const toml::table& t, const Iri& iri, OrganizationModel& m) {
    ClassInfo& info = m.classes[iri];
    for (const char* field : {"parents", "ancestors"}) {
      const toml::node* n = t.get(field);
      if (!n) continue;
      const toml::array* arr = n->as_array();
      if (!arr) {
        diags_.error(pos(n), std::string("'") + field + "' must be an array of class names");
        continue;
      }
      std::set<Iri>& target = std::string(field) == "parents" ? info.parents : info.ancestors;
      if (std::string(field) == "ancestors") explicitAncestors_.insert(iri);
      for (const auto& e : *arr) {
        auto s = e.value<std::string>();
        if (!s) {
          diags_.error(pos(e), std::string("'") + field + "' entries must be strings");
          continue;
        }
        if (auto c = classRef(*s, &e, m)) target.insert(*c);
      }
    }
    if (auto label = stringAt(t, "label")) info.label = *label;
  }

  void readClasses(const toml::table& root, OrganizationModel& m) {
    const toml::table* t = tableAt(root, "classes");
    if (!t) return;
    for (const auto& [key, node] : *t) {
      auto iri = expand(std::string(key.str()), &node);
      if (auto* ct = node.as_table(); ct && iri) readClassFields(*ct, *iri, m);
    }
  }

  void readCounts(const toml::table& t, const char* field, std::map<Iri, std::uint32_t>& out, OrganizationModel& m) {
    const toml::node* n = t.get(field);
    if (!n) return;
    const toml::table* ct = n->as_table();
    if (!ct) {
      diags_.error(pos(n), std::string("'") + field + "' must be a table of class = count");
      return;
    }
    for (const auto& [key, value] : *ct) {
      auto cls = classRef(std::string(key.str()), &value, m);
      auto c = count(value, std::string(field) + " of '" + std::string(key.str()) + "'");
      if (cls && c) out[*cls] = *c;
    }
  }

  void readAgents(const toml::table& root, OrganizationModel& m) {
    const toml::table* t = tableAt(root, "agents");
    if (!t) return;
    for (const auto& [key, node] : *t) {
      auto iri = expand(std::string(key.str()), &node);
      const toml::table* at = node.as_table();
      if (!iri || !at) continue;
      readClassFields(*at, *iri, m);
      AgentType agent;
      agent.iri = *iri;
      readCounts(*at, "resources", agent.resources, m);
      readCounts(*at, "transport_limits", agent.transportLimits, m);
      if (const toml::node* p = at->get("properties")) {
        if (const toml::table* pt = p->as_table()) {
          for (const auto& [pkey, pvalue] : *pt) {
            auto prop = expand(std::string(pkey.str()), &pvalue);
            if (prop && !knownProperty(*prop, std::string(pkey.str()), pvalue)) continue;
            auto v = number(pvalue, "property '" + std::string(pkey.str()) + "'");
            if (prop && v) agent.properties[*prop] = *v;
          }
        } else {
          diags_.error(pos(p), "'properties' must be a table of property = number");
        }
      }
      m.agentTypes[*iri] = std::move(agent);
    }
  }

  void readFunctionalities(const toml::table& root, OrganizationModel& m) {
    const toml::table* t = tableAt(root, "functionalities");
    if (!t) return;
    for (const auto& [key, node] : *t) {
      auto iri = expand(std::string(key.str()), &node);
      const toml::table* ft = node.as_table();
      if (!iri || !ft) continue;
      readClassFields(*ft, *iri, m);
      Functionality f;
      f.iri = *iri;
      readCounts(*ft, "requires", f.requirements, m);
      m.functionalities[*iri] = std::move(f);
    }
  }

  void readFailureModels(const toml::table& root, OrganizationModel& m) {
    const toml::table* t = tableAt(root, "failure_models");
    if (!t) return;
    for (const auto& [key, node] : *t) {
      auto cls = classRef(std::string(key.str()), &node, m);
      const toml::table* ft = node.as_table();
      if (!ft) {
        diags_.error(pos(node), "failure model of '" + std::string(key.str()) + "' must be a table");
        continue;
      }
      FailureModel fm;
      const auto kind = stringAt(*ft, "kind").value_or("");
      auto param = [&](const char* name, double& out) {
        const toml::node* n = ft->get(name);
        if (!n) {
          diags_.error(pos(node), "failure model '" + kind + "' of '" + std::string(key.str()) + "' needs '" + name + "'");
          return;
        }
        if (auto v = number(*n, std::string("'") + name + "'")) out = *v;
      };
      if (kind == "constant") {
        fm.kind = FailureModel::Kind::Constant;
        param("p", fm.p);
        if (fm.p < 0.0 || fm.p > 1.0) diags_.error(pos(ft->get("p")), "failure probability p must be in [0, 1]");
      } else if (kind == "exponential") {
        fm.kind = FailureModel::Kind::Exponential;
        param("lambda", fm.lambda);
      } else if (kind == "weibull") {
        fm.kind = FailureModel::Kind::Weibull;
        param("eta", fm.eta);
        param("beta", fm.beta);
      } else {
        diags_.error(pos(ft->get("kind") ? ft->get("kind") : &node),
                     "failure model kind must be \"constant\", \"exponential\" or \"weibull\"");
        continue;
      }
      if (auto s = stringAt(*ft, "source")) {
        if (auto e = expand(*s, ft->get("source"))) fm.source = *e;
      }
      if (cls) m.failureModels[*cls] = fm;
    }
  }

  void readCompatibility(const toml::table& root, OrganizationModel& m) {
    if (auto base = stringAt(root, "interface_base")) {
      if (auto c = classRef(*base, root.get("interface_base"), m)) m.interfaceBase = *c;
    }
    const toml::node* n = root.get("compatible");
    if (!n) return;
    const toml::array* arr = n->as_array();
    if (!arr) {
      diags_.error(pos(n), "'compatible' must be an array of [interface, interface] pairs");
      return;
    }
    for (const auto& e : *arr) {
      const toml::array* pair = e.as_array();
      if (!pair || pair->size() != 2 || !(*pair)[0].is_string() || !(*pair)[1].is_string()) {
        diags_.error(pos(e), "each 'compatible' entry must be a pair of two class names");
        continue;
      }
      auto a = classRef(*(*pair)[0].value<std::string>(), &(*pair)[0], m);
      auto b = classRef(*(*pair)[1].value<std::string>(), &(*pair)[1], m);
      if (a && b) {  // compatibleWith is symmetric: store both directions
        m.compatible.insert({*a, *b});
        m.compatible.insert({*b, *a});
      }
    }
  }

  std::string source_;
  Diagnostics& diags_;
  std::map<std::string, std::string> prefixes_;
  std::string defaultNamespace_;
  std::set<Iri> explicitAncestors_;
};

}  // namespace

std::shared_ptr<const OrganizationModel> parseOrganizationModelToml(const std::string& text,
                                                                    const std::string& sourceName,
                                                                    Diagnostics& diags) {
  return Reader(sourceName, diags).read(text);
}

std::shared_ptr<const OrganizationModel> readOrganizationModelToml(const std::filesystem::path& file,
                                                                   Diagnostics& diags) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    diags.error(SourcePos{file.string(), 0, 0}, "cannot open organisation model file");
    return nullptr;
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  return parseOrganizationModelToml(ss.str(), file.string(), diags);
}

// ---------------------------------------------------------------- writing

namespace {

bool isBareKey(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  });
}

std::string quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20 || u == 0x7f) {
      out += fmt::format("\\u{:04X}", u);
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string number(double v) {
  std::string s = fmt::format("{}", v);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // keep it a TOML float
  return s;
}

class Writer {
 public:
  explicit Writer(const OrganizationModel& m) : m_(m) { choosePrefixes(); }

  std::string write() {
    std::ostringstream out;
    out << "# redplan organisation model, TOML form (docs/orgmodel-toml.md).\n";
    if (!m_.source.empty()) out << "# Converted from: " << m_.source << "\n";
    out << "format_version = " << kFormatVersion << "\n";
    if (!m_.iri.empty()) out << "iri = " << quote(m_.iri) << "\n";
    if (!defaultNs_.empty()) out << "default_namespace = " << quote(defaultNs_) << "\n";
    if (!m_.interfaceBase.empty()) out << "interface_base = " << quote(name(m_.interfaceBase)) << "\n";
    out << "imports = [";
    for (std::size_t i = 0; i < m_.imports.size(); ++i) out << (i ? ", " : "") << quote(m_.imports[i]);
    out << "]\n";
    out << "# interface compatibility (compatibleWith, symmetric: each pair once)\ncompatible = [";
    bool first = true;
    for (const auto& [a, b] : m_.compatible) {
      if (b < a && m_.compatible.count({b, a})) continue;
      out << (first ? "\n" : ",\n") << "  [" << quote(name(a)) << ", " << quote(name(b)) << "]";
      first = false;
    }
    out << (first ? "]\n" : ",\n]\n");
    if (!prefixes_.empty()) {
      out << "\n[prefixes]\n";
      for (const auto& [ns, prefix] : prefixes_) out << prefix << " = " << quote(ns) << "\n";
    }
    out << "\n# classes that are neither agent types nor functionalities\n[classes]\n";
    for (const auto& [iri, info] : m_.classes) {
      if (m_.agentTypes.count(iri) || m_.functionalities.count(iri)) continue;
      out << key(iri) << " = {";
      const std::string fields = classFields(iri, info, ", ");
      out << (fields.empty() ? "" : " " + fields + " ") << "}\n";
    }
    for (const auto& [iri, agent] : m_.agentTypes) {
      out << "\n[agents." << key(iri) << "]\n";
      if (auto it = m_.classes.find(iri); it != m_.classes.end()) out << classFields(iri, it->second, "\n", true);
      out << "resources = " << counts(agent.resources) << "\n";
      out << "properties = {";
      bool f = true;
      for (const auto& [p, v] : agent.properties) {
        out << (f ? " " : ", ") << key(p) << " = " << number(v);
        f = false;
      }
      out << (f ? "}\n" : " }\n");
      out << "transport_limits = " << counts(agent.transportLimits) << "\n";
    }
    for (const auto& [iri, fn] : m_.functionalities) {
      out << "\n[functionalities." << key(iri) << "]\n";
      if (auto it = m_.classes.find(iri); it != m_.classes.end()) out << classFields(iri, it->second, "\n", true);
      out << "requires = " << counts(fn.requirements) << "\n";
    }
    out << "\n# failure model of one component instance (constant p = failure probability)\n[failure_models]\n";
    for (const auto& [cls, fm] : m_.failureModels) {
      out << key(cls) << " = { kind = ";
      switch (fm.kind) {
        case FailureModel::Kind::Constant: out << "\"constant\", p = " << number(fm.p); break;
        case FailureModel::Kind::Exponential: out << "\"exponential\", lambda = " << number(fm.lambda); break;
        case FailureModel::Kind::Weibull:
          out << "\"weibull\", eta = " << number(fm.eta) << ", beta = " << number(fm.beta);
          break;
      }
      if (!fm.source.empty()) out << ", source = " << quote(name(fm.source));
      out << " }\n";
    }
    return out.str();
  }

 private:
  void choosePrefixes() {
    std::map<std::string, std::size_t> uses;
    auto note = [&](const Iri& iri) { ++uses[namespaceOf(iri)]; };
    for (const auto& [iri, info] : m_.classes) {
      note(iri);
      for (const auto& p : info.parents) note(p);
    }
    for (const auto& [iri, a] : m_.agentTypes)
      for (const auto& [p, v] : a.properties) note(p);
    for (const auto& [cls, fm] : m_.failureModels)
      if (!fm.source.empty()) note(fm.source);
    uses.erase("");
    std::size_t best = 0;
    for (const auto& [ns, n] : uses)
      if (n > best) {
        best = n;
        defaultNs_ = ns;
      }
    std::set<std::string> taken;
    const std::map<std::string, std::string> known = {
        {"http://www.rock-robotics.org/2014/01/om-schema#", "S"},
        {"http://www.rock-robotics.org/2014/01/om-base#", "B"},
        {"http://www.rock-robotics.org/2015/12/projects/TransTerrA#", "TT"},
        {"http://www.rock-robotics.org/2017/11/vrp#", "vrp"}};
    for (const auto& [ns, n] : uses) {
      if (ns == defaultNs_) continue;
      std::string prefix;
      if (auto it = known.find(ns); it != known.end()) prefix = it->second;
      if (prefix.empty()) {
        std::string stem = ns.substr(0, ns.size() - 1);
        stem = stem.substr(stem.find_last_of("/#") + 1);
        for (char c : stem)
          if (std::isalnum(static_cast<unsigned char>(c))) prefix += c;
        if (prefix.empty() || !std::isalpha(static_cast<unsigned char>(prefix[0]))) prefix = "ns" + prefix;
      }
      std::string unique = prefix;
      for (int i = 2; taken.count(unique); ++i) unique = prefix + std::to_string(i);
      taken.insert(unique);
      prefixes_[ns] = unique;
    }
  }

  // The shortest name the reader expands back to `iri`.
  std::string name(const Iri& iri) const {
    const std::string ns = namespaceOf(iri);
    const std::string frag = iri.substr(ns.size());
    const bool plainFrag = !frag.empty() && frag.find(':') == std::string::npos;
    if (plainFrag && !ns.empty() && ns == defaultNs_) return frag;
    if (auto it = prefixes_.find(ns); plainFrag && it != prefixes_.end()) return it->second + ":" + frag;
    return iri;
  }
  std::string key(const Iri& iri) const {
    const std::string n = name(iri);
    return isBareKey(n) ? n : quote(n);
  }
  std::string counts(const std::map<Iri, std::uint32_t>& c) const {
    if (c.empty()) return "{}";
    std::string out = "{";
    bool f = true;
    for (const auto& [cls, n] : c) {
      out += (f ? " " : ", ") + key(cls) + " = " + std::to_string(n);
      f = false;
    }
    return out + " }";
  }
  std::string list(const std::set<Iri>& items) const {
    std::string out = "[";
    bool f = true;
    for (const auto& i : items) {
      out += (f ? "" : ", ") + quote(name(i));
      f = false;
    }
    return out + "]";
  }
  // parents / ancestors (if not the closure) / label (if not the fragment)
  std::string classFields(const Iri& iri, const ClassInfo& info, const std::string& sep, bool trailing = false) const {
    std::vector<std::string> fields;
    if (!info.parents.empty()) fields.push_back("parents = " + list(info.parents));
    if (info.ancestors != closureOf(m_.classes, iri)) fields.push_back("ancestors = " + list(info.ancestors));
    if (!info.label.empty() && info.label != fragmentOf(iri)) fields.push_back("label = " + quote(info.label));
    std::string out;
    for (std::size_t i = 0; i < fields.size(); ++i) out += (i ? sep : "") + fields[i];
    if (trailing && !out.empty()) out += sep;
    return out;
  }

  const OrganizationModel& m_;
  std::string defaultNs_;
  std::map<std::string, std::string> prefixes_;  // namespace -> prefix
};

}  // namespace

std::string writeOrganizationModelToml(const OrganizationModel& model) { return Writer(model).write(); }

}  // namespace redplan::orgmodel
