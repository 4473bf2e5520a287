// SPDX-License-Identifier: BSD-3-Clause
// `redplan om show MODEL`: prints what the loader inferred from an organisation model (agent
// types with resources, transport limits and properties; functionalities with their flattened
// requirements; interfaces; failure models), as text or, with --json, machine-readable.
#include <fmt/format.h>

#include <iostream>
#include <nlohmann/json.hpp>

#include "app/command_registry.hpp"
#include "orgmodel/loader.hpp"

namespace redplan::app {

namespace {

using orgmodel::OrganizationModel;

struct ShowOptions {
  std::string model;
  std::vector<std::string> omPath;
  std::vector<std::string> catalogFiles;
  bool json = false;
  bool noImports = false;
};

const char* kindName(orgmodel::FailureModel::Kind k) {
  switch (k) {
    case orgmodel::FailureModel::Kind::Constant: return "constant";
    case orgmodel::FailureModel::Kind::Exponential: return "exponential";
    case orgmodel::FailureModel::Kind::Weibull: return "weibull";
  }
  return "constant";
}

std::string describe(const orgmodel::FailureModel& f) {
  switch (f.kind) {
    case orgmodel::FailureModel::Kind::Constant: return fmt::format("constant p={:g}", f.p);
    case orgmodel::FailureModel::Kind::Exponential: return fmt::format("exponential lambda={:g}/s", f.lambda);
    case orgmodel::FailureModel::Kind::Weibull: return fmt::format("weibull eta={:g}s beta={:g}", f.eta, f.beta);
  }
  return {};
}

template <typename Map>
std::string counts(const OrganizationModel& m, const Map& map) {
  std::string out;
  for (const auto& [iri, n] : map) out += fmt::format("{}{} {:g}", out.empty() ? "" : ", ", m.shortName(iri), double(n));
  return out.empty() ? "-" : out;
}

void printText(const OrganizationModel& m, std::ostream& os) {
  os << fmt::format("model {}\n  source: {}\n  imports: {}\n  classes: {}\n", m.iri, m.source,
                    m.imports.empty() ? std::string("-") : fmt::format("{}", fmt::join(m.imports, ", ")),
                    m.classes.size());
  os << fmt::format("\nagent types ({}):\n", m.agentTypes.size());
  for (const auto& [iri, a] : m.agentTypes) {
    os << fmt::format("  {}  <{}>\n", m.shortName(iri), iri);
    os << fmt::format("    resources: {}\n", counts(m, a.resources));
    os << fmt::format("    transport limits: {}\n", counts(m, a.transportLimits));
    os << fmt::format("    properties: {}\n", counts(m, a.properties));
  }
  os << fmt::format("\nfunctionalities ({}), flattened component requirements:\n", m.functionalities.size());
  for (const auto& [iri, f] : m.functionalities)
    os << fmt::format("  {}: {}\n", m.shortName(iri),
                      f.requirements.empty() ? std::string("(no component restriction)") : counts(m, f.requirements));
  os << fmt::format("\ninterfaces (base {}):\n", m.interfaceBase.empty() ? "-" : m.shortName(m.interfaceBase));
  for (const auto& [a, b] : m.compatible)
    if (a <= b) os << fmt::format("  {} <-> {}\n", m.shortName(a), m.shortName(b));
  os << fmt::format("\nfailure models ({}):\n", m.failureModels.size());
  for (const auto& [iri, f] : m.failureModels) os << fmt::format("  {}: {}\n", m.shortName(iri), describe(f));
}

nlohmann::json toJson(const OrganizationModel& m) {
  using nlohmann::json;
  json j;
  j["iri"] = m.iri;
  j["source"] = m.source;
  j["imports"] = m.imports;
  j["class_count"] = m.classes.size();
  j["agent_types"] = json::object();
  for (const auto& [iri, a] : m.agentTypes) {
    json& t = j["agent_types"][iri];
    t["name"] = m.shortName(iri);
    t["resources"] = a.resources;
    t["transport_limits"] = a.transportLimits;
    t["properties"] = a.properties;
    t["ancestors"] = m.classes.count(iri) ? m.classes.at(iri).ancestors : std::set<std::string>{};
  }
  j["functionalities"] = json::object();
  for (const auto& [iri, f] : m.functionalities) {
    json& t = j["functionalities"][iri];
    t["name"] = m.shortName(iri);
    t["requirements"] = f.requirements;
  }
  j["failure_models"] = json::object();
  for (const auto& [iri, f] : m.failureModels) {
    json& t = j["failure_models"][iri];
    t["kind"] = kindName(f.kind);
    if (f.kind == orgmodel::FailureModel::Kind::Constant) t["p"] = f.p;
    if (f.kind == orgmodel::FailureModel::Kind::Exponential) t["lambda"] = f.lambda;
    if (f.kind == orgmodel::FailureModel::Kind::Weibull) {
      t["eta"] = f.eta;
      t["beta"] = f.beta;
    }
    t["source"] = f.source;
  }
  j["compatible"] = json::array();
  for (const auto& [a, b] : m.compatible) j["compatible"].push_back({a, b});
  j["interface_base"] = m.interfaceBase;
  return j;
}

ExitCode runShow(const ShowOptions& opt) {
  auto catalog = orgmodel::Catalog::fromEnvironment();
  std::vector<std::filesystem::path> front(opt.omPath.begin(), opt.omPath.end());
  catalog.searchPath.insert(catalog.searchPath.begin(), front.begin(), front.end());
  Diagnostics diags;
  for (const auto& file : opt.catalogFiles) catalog.addCatalogFile(file, diags);
  if (diags.hasErrors()) {
    std::cerr << diags.format();
    return ExitCode::BadInput;
  }
  orgmodel::LoadOptions load;
  load.resolveImports = !opt.noImports;
  auto result = orgmodel::loadOrganizationModel(opt.model, catalog, load);
  std::cerr << result.diagnostics.format();
  if (!result.model) return ExitCode::BadInput;
  if (opt.json)
    std::cout << toJson(*result.model).dump(2) << "\n";
  else
    printText(*result.model, std::cout);
  return ExitCode::Ok;
}

const CommandRegistration kRegistration(20, [](CLI::App& root, ExitCode& code) {
  auto& om = subcommandGroup(root, "om", "organisation model: show, query, mapping, convert");
  auto* show = om.add_subcommand("show", "print the inferred organisation model (types, resources, functionalities)");
  auto opt = std::make_shared<ShowOptions>();
  show->add_option("MODEL", opt->model, "model file (.owl/.rdf/.ttl/.toml) or ontology IRI")->required();
  show->add_option("--om-path", opt->omPath, "directory searched for ontologies by canonical name (repeatable)");
  show->add_option("--catalog", opt->catalogFiles, "catalog file with `\"IRI\" = \"path\"` entries (repeatable)");
  show->add_flag("--no-imports", opt->noImports, "ignore owl:imports (self-contained dumps, e.g. the 2018 model)");
  show->add_flag("--json", opt->json, "machine-readable output");
  show->callback([opt, &code] { code = runShow(*opt); });
});

}  // namespace

}  // namespace redplan::app
