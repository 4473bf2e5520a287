// SPDX-License-Identifier: BSD-3-Clause
// `redplan om query`, `om mapping` and `om convert`: the organisation-model queries on the
// command line. query: support per functionality and resource, efficacy, reliability and
// saturation bounds of a general agent; mapping: the minimal supporting compositions of
// functionalities within a pool, with counts and time taken; convert: any model to TOML form.
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/command_registry.hpp"
#include "orgmodel/agent_properties.hpp"
#include "orgmodel/loader.hpp"
#include "orgmodel/minimal_compositions.hpp"
#include "orgmodel/model_queries.hpp"
#include "orgmodel/reliability.hpp"
#include "orgmodel/saturation_bound.hpp"
#include "orgmodel/support.hpp"
#include "orgmodel/toml_io.hpp"

namespace redplan::app {

namespace {

using nlohmann::json;
using orgmodel::Iri;
using orgmodel::ModelPool;
using orgmodel::OrganizationModel;

struct ModelArgs {
  std::string model;
  std::vector<std::string> omPath;
  std::vector<std::string> catalogFiles;
  bool noImports = false;
};

void addModelOptions(CLI::App* cmd, ModelArgs& args) {
  cmd->add_option("MODEL", args.model, "model file (.owl/.rdf/.ttl/.toml) or ontology IRI")->required();
  cmd->add_option("--om-path", args.omPath, "directory searched for ontologies by canonical name (repeatable)");
  cmd->add_option("--catalog", args.catalogFiles, "catalog file with `\"IRI\" = \"path\"` entries (repeatable)");
  cmd->add_flag("--no-imports", args.noImports, "ignore owl:imports (self-contained dumps, e.g. the 2018 model)");
}

std::shared_ptr<const OrganizationModel> loadModel(const ModelArgs& args) {
  auto catalog = orgmodel::Catalog::fromEnvironment();
  catalog.searchPath.insert(catalog.searchPath.begin(), args.omPath.begin(), args.omPath.end());
  Diagnostics diags;
  for (const auto& file : args.catalogFiles) catalog.addCatalogFile(file, diags);
  if (diags.hasErrors()) {
    std::cerr << diags.format();
    return nullptr;
  }
  orgmodel::LoadOptions load;
  load.resolveImports = !args.noImports;
  auto result = orgmodel::loadOrganizationModel(args.model, catalog, load);
  std::cerr << result.diagnostics.format();
  return result.model;
}

// JSON has no infinity: an unbounded ratio (nothing required) is reported as null.
json ratio(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

// ------------------------------------------------------------------ om query

struct QueryArgs {
  ModelArgs model;
  std::string agents;
  std::string functions;
  std::optional<double> survival;
  double start = 0.0;
  double end = 0.0;
  bool json = false;
};

ExitCode runQuery(const QueryArgs& args) {
  auto modelPtr = loadModel(args.model);
  if (!modelPtr) return ExitCode::BadInput;
  const OrganizationModel& m = *modelPtr;
  Diagnostics diags;
  auto pool = orgmodel::parseModelPool(args.agents, m, "--agents", diags);
  auto functions = orgmodel::parseFunctionalities(args.functions, m, "--functions", diags);
  if (args.survival && !(*args.survival >= 0.0 && *args.survival <= 1.0))
    diags.error(SourcePos{"--survival", 1, 1}, fmt::format("survival probability {} is not in [0, 1]", *args.survival));
  if (args.end < args.start || args.start < 0.0)
    diags.error(SourcePos{"--interval", 1, 1}, "the interval must satisfy 0 <= start <= end");
  if (!diags.hasErrors() && pool && pool->empty())
    diags.error(SourcePos{"--agents", 1, 1}, "the agent pool is empty (all counts are 0)");
  if (diags.hasErrors() || !pool || !functions) {
    std::cerr << diags.format();
    return ExitCode::BadInput;
  }
  orgmodel::ModelQueries q(modelPtr);
  orgmodel::ReliabilityOptions ropt;
  ropt.constantSurvival = args.survival;
  ropt.start = Duration{args.start};
  ropt.end = Duration{args.end};
  const auto rel = q.reliability(*pool, q.requirement(*functions), ropt);
  const bool efficacy = q.efficacy(*pool, *functions);

  json out;
  out["model"] = m.iri;
  out["agents"] = json::object();
  for (const auto& [t, c] : *pool) out["agents"][m.shortName(t)] = c;
  out["support"] = json::object();
  out["saturation_bound"] = json::object();
  for (const auto& f : *functions) {
    json s;
    const double value = q.support(*pool, f);
    s["value"] = ratio(value);
    s["kind"] = orgmodel::supportKindName(orgmodel::supportKind(m, *pool, f));
    s["upstream_kind"] = orgmodel::supportKindName(orgmodel::upstreamSupportKind(m, *pool, {f}));
    s["resources"] = json::object();
    for (const auto& [cls, req] : q.requirement({f})) {
      const auto avail = orgmodel::availability(m, *pool, cls);
      s["resources"][m.shortName(cls)] = {{"required", req}, {"available", avail},
                                          {"support", static_cast<double>(avail) / req}};
    }
    out["support"][m.shortName(f)] = s;
    json b = json::object();
    for (const auto& [t, c] : *pool) b[m.shortName(t)] = q.saturationBound(f, t);
    out["saturation_bound"][m.shortName(f)] = b;
  }
  out["efficacy"] = efficacy ? 1 : 0;
  out["reliability"] = rel.value;
  out["reliability_terms"] = json::array();
  for (const auto& t : rel.terms)
    out["reliability_terms"].push_back({{"component", m.shortName(t.component)}, {"required", t.required},
                                        {"available", t.available}, {"survival", t.survival}, {"rsub", t.value}});
  out["mobile"] = q.isMobile(*pool);
  out["connectable"] = q.isConnectable(*pool);
  const auto props = q.properties(*pool);
  out["properties"] = {{"velocity_m_per_s", props.velocity},        {"transport_capacity", props.transportCapacity},
                       {"transport_demand", props.transportDemand}, {"power_w", props.powerConsumption},
                       {"energy_capacity_wh", props.energyCapacity}, {"mass_kg", props.mass}};
  if (args.json) {
    std::cout << out.dump(2) << "\n";
    return ExitCode::Ok;
  }
  std::cout << fmt::format("agent {} in {}\n", orgmodel::formatModelPool(*pool, m), m.iri);
  for (const auto& f : *functions) {
    const auto& s = out["support"][m.shortName(f)];
    std::cout << fmt::format("  {}: support {} ({})\n", m.shortName(f),
                             s["value"].is_null() ? std::string("inf") : fmt::format("{:.4g}", s["value"].get<double>()),
                             s["kind"].get<std::string>());
    for (const auto& [name, r] : s["resources"].items())
      std::cout << fmt::format("    {:<28} required {:>3}  available {:>3}  support {:.4g}\n", name,
                               r["required"].get<unsigned>(), r["available"].get<unsigned>(), r["support"].get<double>());
    std::cout << "    saturation bound:";
    for (const auto& [name, b] : out["saturation_bound"][m.shortName(f)].items())
      std::cout << fmt::format(" {} {}", name, b.get<unsigned>());
    std::cout << "\n";
  }
  std::cout << fmt::format("efficacy: {}\n", efficacy ? 1 : 0);
  std::cout << fmt::format("reliability: {:.4f}", rel.value)
            << (args.survival ? fmt::format(" (every component survives with p = {})\n", *args.survival)
                              : fmt::format(" (failure models over [{}, {}] s)\n", args.start, args.end));
  for (const auto& t : rel.terms)
    std::cout << fmt::format("    {:<28} req {:>3}  avl {:>3}  p {:.6g}  rsub {:.6f}\n", m.shortName(t.component),
                             t.required, t.available, t.survival, t.value);
  std::cout << fmt::format("mobile: {}, connectable: {}, velocity {} m/s, transport capacity {}\n",
                           out["mobile"].get<bool>() ? "yes" : "no", out["connectable"].get<bool>() ? "yes" : "no",
                           props.velocity, props.transportCapacity);
  return ExitCode::Ok;
}

// ---------------------------------------------------------------- om mapping

struct MappingArgs {
  ModelArgs model;
  std::string pool;
  std::string functions;
  bool unbounded = false;
  unsigned neighbourhood = 3;
  bool json = false;
};

ExitCode runMapping(const MappingArgs& args) {
  auto modelPtr = loadModel(args.model);
  if (!modelPtr) return ExitCode::BadInput;
  const OrganizationModel& m = *modelPtr;
  Diagnostics diags;
  auto pool = orgmodel::parseModelPool(args.pool, m, "--pool", diags);
  std::optional<std::set<Iri>> functions = orgmodel::allFunctionalities(m);
  if (!args.functions.empty()) functions = orgmodel::parseFunctionalities(args.functions, m, "--functions", diags);
  if (diags.hasErrors() || !pool || !functions) {
    std::cerr << diags.format();
    return ExitCode::BadInput;
  }
  orgmodel::MappingOptions opt;
  opt.applySaturationBound = !args.unbounded;
  opt.neighbourhood = args.neighbourhood;
  json out;
  out["model"] = m.iri;
  out["pool"] = json::object();
  for (const auto& [t, c] : *pool) out["pool"][m.shortName(t)] = c;
  out["bounded"] = opt.applySaturationBound;
  out["functionalities"] = json::object();
  const auto t0 = std::chrono::steady_clock::now();
  std::size_t total = 0;
  for (const auto& f : *functions) {
    const auto s = std::chrono::steady_clock::now();
    const auto comps = orgmodel::minimalCompositions(m, *pool, {f}, opt);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - s).count();
    json entry;
    entry["count"] = comps.size();
    entry["time_ms"] = ms;
    entry["compositions"] = json::array();
    for (const auto& c : comps) {
      json p = json::object();
      for (const auto& [t, n] : c) p[m.shortName(t)] = n;
      entry["compositions"].push_back(p);
    }
    total += comps.size();
    out["functionalities"][m.shortName(f)] = entry;
  }
  if (functions->size() > 1 && !args.functions.empty()) {
    const auto joint = orgmodel::minimalCompositions(m, *pool, *functions, opt);
    out["joint"] = json::array();
    for (const auto& c : joint) {
      json p = json::object();
      for (const auto& [t, n] : c) p[m.shortName(t)] = n;
      out["joint"].push_back(p);
    }
  }
  const double totalMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  out["total_count"] = total;
  out["time_ms"] = totalMs;
  if (args.json) {
    std::cout << out.dump(2) << "\n";
    return ExitCode::Ok;
  }
  std::cout << fmt::format("{} compositions within {} ({}), {} functionalities, {:.2f} ms\n",
                           opt.applySaturationBound ? "minimal" : "all supporting", orgmodel::formatModelPool(*pool, m),
                           opt.applySaturationBound ? "saturation bound on" : "unbounded", functions->size(), totalMs);
  for (const auto& [name, e] : out["functionalities"].items()) {
    std::cout << fmt::format("  {}: {} ({:.2f} ms)\n", name, e["count"].get<std::size_t>(), e["time_ms"].get<double>());
    for (const auto& c : e["compositions"]) {
      std::string line;
      for (const auto& [t, n] : c.items()) line += fmt::format("{}{} {}", line.empty() ? "" : ", ", t, n.get<unsigned>());
      std::cout << "    {" << line << "}\n";
    }
  }
  if (out.contains("joint")) {
    std::cout << fmt::format("  jointly ({}): {}\n", args.functions, out["joint"].size());
    for (const auto& c : out["joint"]) {
      std::string line;
      for (const auto& [t, n] : c.items()) line += fmt::format("{}{} {}", line.empty() ? "" : ", ", t, n.get<unsigned>());
      std::cout << "    {" << line << "}\n";
    }
  }
  return ExitCode::Ok;
}

// ---------------------------------------------------------------- om convert

struct ConvertArgs {
  ModelArgs model;
  std::string output;
};

ExitCode runConvert(const ConvertArgs& args) {
  auto modelPtr = loadModel(args.model);
  if (!modelPtr) return ExitCode::BadInput;
  const std::string text = orgmodel::writeOrganizationModelToml(*modelPtr);
  Diagnostics check;
  if (!orgmodel::parseOrganizationModelToml(text, args.output, check)) {
    std::cerr << "redplan: internal error: the TOML written does not read back:\n" << check.format();
    return ExitCode::InternalError;
  }
  // Written to a sibling file first so a failed write leaves no partial output.
  const std::filesystem::path out(args.output);
  const std::filesystem::path tmp = out.string() + ".tmp";
  {
    std::ofstream os(tmp, std::ios::binary);
    os << text;
    if (!os) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      std::cerr << fmt::format("{}: error: cannot write output file\n", args.output);
      return ExitCode::BadInput;
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, out, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    std::cerr << fmt::format("{}: error: cannot write output file\n", args.output);
    return ExitCode::BadInput;
  }
  std::cerr << fmt::format("wrote {} ({} agent types, {} functionalities, {} classes)\n", args.output,
                           modelPtr->agentTypes.size(), modelPtr->functionalities.size(), modelPtr->classes.size());
  return ExitCode::Ok;
}

const CommandRegistration kRegistration(21, [](CLI::App& root, ExitCode& code) {
  auto& om = subcommandGroup(root, "om", "organisation model: show, query, mapping, convert");

  auto* query = om.add_subcommand("query", "support, efficacy, reliability and saturation bounds of a general agent");
  auto qa = std::make_shared<QueryArgs>();
  addModelOptions(query, qa->model);
  query->add_option("--agents", qa->agents, "the general agent, e.g. \"SherpaTT:1,PayloadBattery:1\"")->required();
  query->add_option("--functions", qa->functions, "functionalities, e.g. LocationImageProvider[,MoveTo]")->required();
  query->add_option("--survival", qa->survival, "every component survives with probability P (constant failure 1-P)");
  query->add_option("--start", qa->start, "interval start [s] for the failure models (default 0)");
  query->add_option("--end", qa->end, "interval end [s] for the failure models (default 0)");
  query->add_flag("--json", qa->json, "machine-readable output (keys support, efficacy, reliability, saturation_bound)");
  query->callback([qa, &code] { code = runQuery(*qa); });

  auto* mapping = om.add_subcommand("mapping", "minimal supporting compositions of functionalities within a pool");
  auto ma = std::make_shared<MappingArgs>();
  addModelOptions(mapping, ma->model);
  mapping->add_option("--pool", ma->pool, "available agents, e.g. \"Sherpa:5,Payload:25\"")->required();
  mapping->add_option("--functions", ma->functions, "functionalities (default: all of the model)");
  mapping->add_flag("--unbounded", ma->unbounded, "every supporting connectable sub-pool, no saturation bound");
  mapping->add_option("--neighbourhood", ma->neighbourhood, "max helper agents added for connectivity (default 3)");
  mapping->add_flag("--json", ma->json, "machine-readable output");
  mapping->callback([ma, &code] { code = runMapping(*ma); });

  auto* convert = om.add_subcommand("convert", "write a model (OWL or TOML) in TOML form");
  auto ca = std::make_shared<ConvertArgs>();
  addModelOptions(convert, ca->model);
  convert->add_option("OUT", ca->output, "output .toml file")->required();
  convert->callback([ca, &code] { code = runConvert(*ca); });
});

}  // namespace

}  // namespace redplan::app
