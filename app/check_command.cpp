// SPDX-License-Identifier: BSD-3-Clause
// `redplan check MISSION [--om MODEL] [--om-path DIR] [--json] [--distance-metric M]`: reads and
// validates a mission and prints what a person needs before planning it: agents by type
// (mobile or not), locations declared/used, timepoints, requirements with their functionalities,
// constraints by kind, temporal consistency and order, overlap groups and the distance matrix.
// Bad input: the diagnostics on stderr and exit code 2, nothing on stdout.
#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

#include "app/command_registry.hpp"
#include "app/explanation_output.hpp"
#include "app/mission_options.hpp"
#include "cp/temporal/instance.hpp"

namespace redplan::app {

namespace {

using nlohmann::json;

struct CheckArgs {
  MissionCliOptions mission;
  bool json = false;
};

std::string reqName(const cp::Requirement& r) { return fmt::format("r{}", r.fileIds.front()); }

std::string typeCounts(const cp::Mission& m, const cp::Requirement& r) {
  std::string out;
  for (const auto& e : m.pool()) {
    const auto lo = r.minCount[e.id.index()], hi = r.maxCount[e.id.index()];
    if (lo == 0 && hi >= e.count) continue;
    if (!out.empty()) out += ", ";
    if (hi >= e.count) out += fmt::format("{} >= {}", e.name, lo);
    else if (lo == hi) out += fmt::format("{} = {}", e.name, lo);
    else out += fmt::format("{} {}..{}", e.name, lo, hi);
  }
  return out.empty() ? "-" : out;
}

std::string functionalities(const cp::Mission& m, const cp::Requirement& r) {
  std::string out;
  for (const auto& f : r.functionalities) out += (out.empty() ? "" : ", ") + m.model()->shortName(f);
  for (const auto& b : r.propertyBounds)
    out += fmt::format("{}{}.{} {} {}", out.empty() ? "" : ", ", m.model()->shortName(b.functionality),
                       m.model()->shortName(b.property), b.isMin ? ">=" : "<=", b.value);
  return out.empty() ? "-" : out;
}

std::map<std::string, int> constraintKinds(const cp::Mission& m) {
  std::map<std::string, int> kinds;
  for (const auto& r : m.temporalRelations())
    if (!r.implied) ++kinds[cp::toString(r.kind)];
  if (!m.durations().empty()) kinds["duration"] = static_cast<int>(m.durations().size());
  for (const auto& c : m.modelConstraints()) ++kinds[cp::toString(c.kind)];
  return kinds;
}

std::string seconds(double s) { return std::isinf(s) ? std::string("inf") : fmt::format("{:.0f}", s); }

void printText(const cp::Instance& inst, std::ostream& out) {
  const auto& m = inst.mission();
  const auto& net = inst.temporal();
  out << fmt::format("mission: {} ({})\n", m.name().empty() ? "(unnamed)" : m.name(), m.sourceFile());
  out << fmt::format("organisation model: {} ({})\n", m.model()->iri, m.model()->source);
  std::size_t available = 0;
  for (const auto& a : m.agents()) available += a.available();
  out << fmt::format("agents: {} ({} mobile, {} immobile; {} available at a start location)\n", m.agents().size(),
                     m.mobileAgentCount(), m.immobileAgentCount(), available);
  for (const auto& e : m.pool())
    out << fmt::format("  {:<20} {:>4}  {:<8}  v = {} m/s\n", e.name, e.count, e.mobile ? "mobile" : "immobile",
                       m.velocity(e.id));
  const auto used = m.usedLocations();
  std::string usedNames, unused;
  for (const auto& l : m.locations()) {
    std::string& list = l.used ? usedNames : unused;
    list += (list.empty() ? "" : ", ") + l.name;
  }
  out << fmt::format("locations: {} declared, {} used ({}){}\n", m.locations().size(), used.size(),
                     usedNames.empty() ? "none" : usedNames,
                     unused.empty() ? "" : "; unused: " + unused);
  out << fmt::format("timepoints: {}{}\n", m.timepoints().size(),
                     net.first().valid() ? " (first: " + m.timepoint(net.first()).name + ")" : "");
  out << fmt::format("requirements: {}{}\n", m.requirements().size(),
                     m.requirements().empty() ? " (nothing to plan)" : "");
  for (const auto& r : m.requirements()) {
    std::string merged;
    if (r.fileIds.size() > 1)
      for (std::size_t i = 1; i < r.fileIds.size(); ++i) merged += fmt::format(" +r{}", r.fileIds[i]);
    out << fmt::format("  {:<5} {:<10} [{}, {}]{}  agents: {}; functionalities: {}{}\n", reqName(r),
                       m.location(r.location).name, m.timepoint(r.from).name, m.timepoint(r.to).name,
                       r.start ? " start" : "", typeCounts(m, r), functionalities(m, r),
                       merged.empty() ? "" : "  (merged:" + merged + ")");
  }
  const auto kinds = constraintKinds(m);
  std::string list;
  for (const auto& [k, n] : kinds) list += fmt::format("{}{} {}", list.empty() ? "" : ", ", k, n);
  out << fmt::format("constraints: {}\n", list.empty() ? "none" : list);
  out << fmt::format("temporal network: consistent; {} of {} ordered pairs fixed ({} labels)\n", net.fixedPairs(),
                     net.size() * (net.size() ? net.size() - 1 : 0), net.labelsMinimal() ? "minimal" : "path-consistent");
  std::string order;
  for (std::size_t i = 0; i < net.order().size(); ++i) {
    const auto t = net.order()[i];
    if (i > 0) order += net.rank(net.order()[i - 1]) == net.rank(t) ? " ~ " : " < ";
    order += m.timepoint(t).name;
  }
  out << "  one order: " << order << "\n";
  std::string windows;
  for (auto t : net.order())
    windows += fmt::format("{}{} [{}, {}]", windows.empty() ? "" : ", ", m.timepoint(t).name,
                           seconds(net.earliest(t).value), seconds(net.latest(t).value));
  out << "  time windows (s): " << windows << "\n";
  const auto& ov = inst.overlap();
  out << fmt::format("overlap groups (maximal cliques of requirements that can overlap): {}{}\n", ov.cliques().size(),
                     ov.truncated() ? " (truncated)" : "");
  for (const auto& c : ov.cliques()) {
    if (c.size() < 2) continue;
    std::string g;
    for (auto r : c) g += (g.empty() ? "" : ", ") + reqName(m.requirement(r));
    out << "  {" << g << "}\n";
  }
  out << fmt::format("distance matrix (m, {}), used locations:\n", cp::toString(m.metric()));
  if (used.size() <= 30) {
    out << fmt::format("  {:<10}", "");
    for (auto b : used) out << fmt::format(" {:>10}", m.location(b).name);
    out << "\n";
    for (auto a : used) {
      out << fmt::format("  {:<10}", m.location(a).name);
      for (auto b : used) out << fmt::format(" {:>10.0f}", m.distance(a, b).value);
      out << "\n";
    }
  } else {
    out << fmt::format("  ({} used locations: too many to print; use --json)\n", used.size());
  }
}

json toJson(const cp::Instance& inst) {
  const auto& m = inst.mission();
  const auto& net = inst.temporal();
  json j;
  j["mission"] = m.name();
  j["file"] = m.sourceFile();
  j["organization_model"] = {{"iri", m.model()->iri}, {"source", m.model()->source}};
  j["agents"] = {{"total", m.agents().size()}, {"mobile", m.mobileAgentCount()}, {"immobile", m.immobileAgentCount()}};
  json pool = json::array();
  for (const auto& e : m.pool())
    pool.push_back({{"type", e.type}, {"name", e.name}, {"count", e.count}, {"mobile", e.mobile},
                    {"velocity", m.velocity(e.id)}});
  j["pool"] = pool;
  json locs = json::array();
  for (const auto& l : m.locations()) locs.push_back({{"name", l.name}, {"used", l.used}});
  j["locations"] = {{"declared", m.locations().size()}, {"used", m.usedLocations().size()}, {"list", locs}};
  json tps = json::array();
  for (auto t : net.order())
    tps.push_back({{"name", m.timepoint(t).name}, {"rank", net.rank(t)}, {"earliest", net.earliest(t).value},
                   {"latest", std::isinf(net.latest(t).value) ? json(nullptr) : json(net.latest(t).value)}});
  j["timepoints"] = tps;
  json reqs = json::array();
  for (const auto& r : m.requirements()) {
    json counts = json::object();
    for (const auto& e : m.pool())
      counts[e.name] = {{"min", r.minCount[e.id.index()]}, {"max", r.maxCount[e.id.index()]}};
    json fs = json::array();
    for (const auto& f : r.functionalities) fs.push_back(f);
    reqs.push_back({{"ids", r.fileIds}, {"location", m.location(r.location).name}, {"from", m.timepoint(r.from).name},
                    {"to", m.timepoint(r.to).name}, {"start", r.start}, {"agents", counts}, {"functionalities", fs}});
  }
  j["requirements"] = reqs;
  j["constraints"] = constraintKinds(m);
  j["temporal"] = {{"consistent", true}, {"fixed_pairs", net.fixedPairs()}, {"minimal_labels", net.labelsMinimal()},
                   {"first", net.first().valid() ? json(m.timepoint(net.first()).name) : json(nullptr)}};
  json cliques = json::array();
  for (const auto& c : inst.overlap().cliques()) {
    json g = json::array();
    for (auto r : c) g.push_back(m.requirement(r).fileIds.front());
    cliques.push_back(g);
  }
  j["overlap_groups"] = cliques;
  j["overlap_truncated"] = inst.overlap().truncated();
  j["distance_metric"] = cp::toString(m.metric());
  json names = json::array(), rows = json::array();
  for (auto a : m.usedLocations()) {
    names.push_back(m.location(a).name);
    json row = json::array();
    for (auto b : m.usedLocations()) row.push_back(m.distance(a, b).value);
    rows.push_back(row);
  }
  j["distances"] = {{"locations", names}, {"metres", rows}};
  return j;
}

ExitCode runCheck(const CheckArgs& args) {
  const auto inst = loadInstanceOrReport(args.mission, std::cerr);
  if (!inst) return ExitCode::BadInput;
  // Requirements nothing can meet are reported here too, so that a mission is not found infeasible
  // only after a search (exit 1: the mission is well-formed, but has no plan).
  const auto reasons = cp::reasonsBeforeSearch(inst->mission());
  for (const auto& r : reasons) std::cerr << Diagnostic{Severity::Error, r.pos, r.message}.format() << "\n";
  if (args.json) {
    auto j = toJson(*inst);
    j["explanation"] = explanationJson(reasons);
    std::cout << j.dump(2) << "\n";
  } else {
    printText(*inst, std::cout);
  }
  return reasons.empty() ? ExitCode::Ok : ExitCode::NegativeResult;
}

const CommandRegistration kRegistration(20, [](CLI::App& root, ExitCode& code) {
  auto args = std::make_shared<CheckArgs>();
  auto* cmd = root.add_subcommand("check", "validate a mission and print its summary (exit 1 if a requirement cannot be met, 2 on bad input)");
  addMissionOptions(*cmd, args->mission);
  cmd->add_flag("--json", args->json, "print the summary as JSON");
  cmd->callback([args, &code] { code = runCheck(*args); });
});

}  // namespace

}  // namespace redplan::app
