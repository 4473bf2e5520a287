// SPDX-License-Identifier: BSD-3-Clause
// Reading upstream TemPl solution networks (GEXF + Boost text archives) and turning them into
// plans (templ_import.hpp). Only the meaning-carrying parts of the archives are read: a tuple's
// location and timepoint (length-prefixed strings after the coordinates) and the roles per tag,
// each serialised as model IRI (two strings: scheme and rest), id, name.
#include "cp/plan/templ_import.hpp"

#include <fmt/format.h>
#include <pugixml.hpp>

#include <algorithm>
#include <map>
#include <set>
#include <sstream>

#include "cp/plan/scoring.hpp"
#include "orgmodel/reconfiguration.hpp"

namespace redplan::cp {
namespace {

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string t; in >> t;) out.push_back(t);
  return out;
}

bool isCount(const std::string& token, std::size_t length) {
  return !token.empty() && std::all_of(token.begin(), token.end(), ::isdigit) && std::stoul(token) == length;
}

/// Roles per tag of a serialised map<string, set<Role>>.
std::map<std::string, std::vector<std::pair<std::string, std::string>>> readTaggedRoles(const std::string& value) {
  std::map<std::string, std::vector<std::pair<std::string, std::string>>> out;
  const auto t = split(value);
  std::string tag;
  for (std::size_t i = 1; i < t.size(); ++i) {
    if ((t[i] == "assigned" || t[i] == "required" || t[i] == "available") && isCount(t[i - 1], t[i].size())) {
      tag = t[i];
      out[tag];
      continue;
    }
    // IRI = "<scheme>:" + rest, then role id, then role name
    if (t[i].size() > 1 && t[i].back() == ':' && isCount(t[i - 1], t[i].size()) && i + 5 < t.size() &&
        isCount(t[i + 1], t[i + 2].size()) && isCount(t[i + 4], t[i + 5].size())) {
      out[tag].emplace_back(t[i] + t[i + 2], t[i + 5]);
      i += 5;
    }
  }
  return out;
}

/// Location and timepoint of a serialised tuple: header, 2 ints, x y z, location, type, 2 ints, timepoint.
bool readTuple(const std::string& value, std::string& location, std::string& timepoint) {
  std::size_t pos = 0;
  auto token = [&]() {
    while (pos < value.size() && value[pos] == ' ') ++pos;
    const std::size_t start = pos;
    while (pos < value.size() && value[pos] != ' ') ++pos;
    return value.substr(start, pos - start);
  };
  auto string = [&](std::string& out) {
    const std::string n = token();
    if (n.empty() || !std::all_of(n.begin(), n.end(), ::isdigit)) return false;
    const std::size_t len = std::stoul(n);
    if (pos >= value.size()) return false;
    ++pos;  // the single separating space
    if (pos + len > value.size()) return false;
    out = value.substr(pos, len);
    pos += len;
    return true;
  };
  std::string header, type;
  if (!string(header) || header != "serialization::archive") return false;
  token();  // archive version
  token();
  token();  // class info
  token();
  token();
  token();  // x y z
  if (!string(location) || !string(type)) return false;
  token();
  token();
  return string(timepoint);
}

}  // namespace

std::optional<TemplSolution> readTemplSolution(const std::filesystem::path& file, Diagnostics& diags) {
  pugi::xml_document doc;
  const auto res = doc.load_file(file.c_str());
  const std::string name = file.string();
  if (!res) {
    diags.error(SourcePos{name, 0, 0}, fmt::format("cannot read GEXF: {} (offset {})", res.description(), res.offset));
    return std::nullopt;
  }
  const auto graph = doc.child("gexf").child("graph");
  if (!graph) {
    diags.error(SourcePos{name, 0, 0}, "not a GEXF file: no <gexf><graph>");
    return std::nullopt;
  }
  std::map<std::string, std::string> nodeTitle, edgeTitle;
  for (auto attrs : graph.children("attributes")) {
    auto& titles = std::string(attrs.attribute("class").value()) == "node" ? nodeTitle : edgeTitle;
    for (auto a : attrs.children("attribute")) titles[a.attribute("id").value()] = a.attribute("title").value();
  }
  TemplSolution sol;
  std::map<std::string, std::size_t> nodeIndex;
  std::map<std::string, std::string> roleModel;
  auto addRoles = [&](const std::vector<std::pair<std::string, std::string>>& roles, std::vector<std::string>& into) {
    for (const auto& [iri, role] : roles) {
      into.push_back(role);
      roleModel.emplace(role, iri);
    }
  };
  for (auto node : graph.child("nodes").children("node")) {
    TemplTuple tuple;
    bool haveTuple = false;
    for (auto av : node.child("attvalues").children("attvalue")) {
      const std::string title = nodeTitle[av.attribute("for").value()];
      const std::string value = av.attribute("value").value();
      if (title == "tuple") {
        haveTuple = readTuple(value, tuple.location, tuple.timepoint);
      } else if (title == "tagged_roles") {
        auto tagged = readTaggedRoles(value);
        addRoles(tagged["assigned"], tuple.assigned);
        addRoles(tagged["required"], tuple.required);
      }
    }
    if (!haveTuple) {
      diags.error(SourcePos{name, 0, 0}, fmt::format("node {}: no readable tuple attribute", node.attribute("id").value()));
      continue;
    }
    nodeIndex[node.attribute("id").value()] = sol.tuples.size();
    sol.tuples.push_back(std::move(tuple));
  }
  for (auto edge : graph.child("edges").children("edge")) {
    auto s = nodeIndex.find(edge.attribute("source").value());
    auto t = nodeIndex.find(edge.attribute("target").value());
    if (s == nodeIndex.end() || t == nodeIndex.end()) {
      diags.error(SourcePos{name, 0, 0}, fmt::format("edge {}: unknown endpoint", edge.attribute("id").value()));
      continue;
    }
    TemplEdge e{s->second, t->second, {}};
    for (auto av : edge.child("attvalues").children("attvalue")) {
      if (edgeTitle[av.attribute("for").value()] == "tagged_roles") {
        auto tagged = readTaggedRoles(av.attribute("value").value());
        addRoles(tagged["assigned"], e.assigned);
      }
    }
    sol.edges.push_back(std::move(e));
  }
  sol.roleModel.assign(roleModel.begin(), roleModel.end());
  if (diags.hasErrors()) return std::nullopt;
  return sol;
}

namespace {

/// Earliest times: longest paths from 0 over lower-bound edges tau(b) >= tau(a) + w.
struct LowerBound {
  std::size_t a, b;
  double w;
};

std::vector<double> earliestTimes(std::size_t n, const std::vector<LowerBound>& edges, bool& consistent) {
  std::vector<double> tau(n, 0.0);
  consistent = true;
  for (std::size_t round = 0; round <= n + 1; ++round) {
    bool changed = false;
    for (const auto& e : edges) {
      if (tau[e.a] + e.w > tau[e.b] + 1e-9) {
        tau[e.b] = tau[e.a] + e.w;
        changed = true;
      }
    }
    if (!changed) return tau;
  }
  consistent = false;  // a positive cycle: some maximum duration cannot be met
  return tau;
}

struct Movement {
  std::size_t fromTuple, toTuple;
};

}  // namespace

std::optional<Plan> importTemplSolution(const Mission& m, const TemplSolution& sol, const SemanticOptions& options,
                                        Diagnostics& diags) {
  const SourcePos here{"import-templ", 0, 0};
  // upstream role "Payload_3" of model ...#Payload -> our agent "Payload#3"
  std::map<std::string, AgentId> agentOf;
  for (const auto& [role, iri] : sol.roleModel) {
    const auto type = m.findType(iri);
    const auto us = role.rfind('_');
    if (!type.valid() || us == std::string::npos) {
      diags.warning(here, fmt::format("role {} ({}) is not in the mission's pool; ignored", role, iri));
      continue;
    }
    const std::string name = fmt::format("{}#{}", m.poolEntry(type).name, role.substr(us + 1));
    bool found = false;
    for (const auto& a : m.agents()) {
      if (a.name == name) {
        agentOf[role] = a.id;
        found = true;
      }
    }
    if (!found) diags.warning(here, fmt::format("role {} has no agent {} in the mission; ignored", role, name));
  }
  std::vector<TimepointIndex> tupleTime(sol.tuples.size());
  std::vector<LocationId> tupleLoc(sol.tuples.size());
  for (std::size_t i = 0; i < sol.tuples.size(); ++i) {
    tupleTime[i] = m.findTimepoint(sol.tuples[i].timepoint);
    tupleLoc[i] = m.findLocation(sol.tuples[i].location);
    if (!tupleTime[i].valid() || !tupleLoc[i].valid()) {
      diags.error(here, fmt::format("solution tuple ({}, {}) is not in the mission", sol.tuples[i].location,
                                    sol.tuples[i].timepoint));
    }
  }
  if (diags.hasErrors()) return std::nullopt;

  // Per agent: its moving edges (location changes) in timepoint order. Upstream tags waiting
  // edges of immobile roles only and may place a flawed role at two tuples at once, so routes are
  // built from the moving edges alone, starting at the agent's start location.
  std::vector<LowerBound> orderBounds;
  for (const auto& r : m.temporalRelations()) {
    if (r.kind == TemporalRelationKind::Less) orderBounds.push_back({r.lhs.index(), r.rhs.index(), 1.0});
    if (r.kind == TemporalRelationKind::LessOrEqual) orderBounds.push_back({r.lhs.index(), r.rhs.index(), 0.0});
    if (r.kind == TemporalRelationKind::Greater) orderBounds.push_back({r.rhs.index(), r.lhs.index(), 1.0});
    if (r.kind == TemporalRelationKind::GreaterOrEqual) orderBounds.push_back({r.rhs.index(), r.lhs.index(), 0.0});
  }
  bool orderOk = true;
  const auto rank = earliestTimes(m.timepoints().size(), orderBounds, orderOk);
  std::map<AgentId, std::vector<std::size_t>> chain;  // per agent: edge indices, each a movement
  for (std::size_t i = 0; i < sol.edges.size(); ++i) {
    const auto& e = sol.edges[i];
    if (tupleLoc[e.source] == tupleLoc[e.target]) continue;
    for (const auto& role : e.assigned) {
      if (auto it = agentOf.find(role); it != agentOf.end()) chain[it->second].push_back(i);
    }
  }
  for (auto& [agent, edges] : chain) {
    std::stable_sort(edges.begin(), edges.end(), [&](std::size_t a, std::size_t b) {
      return rank[tupleTime[sol.edges[a].source].index()] < rank[tupleTime[sol.edges[b].source].index()];
    });
  }
  // Legs = moving edges, identified by (source tuple, target tuple).
  std::map<std::pair<std::size_t, std::size_t>, std::vector<AgentId>> legMembers;
  for (const auto& [agent, edges] : chain) {
    for (auto i : edges) legMembers[{sol.edges[i].source, sol.edges[i].target}].push_back(agent);
  }
  // Reconfiguration per leg: members grouped by the leg they arrived on (start: each alone).
  const auto params = options.rho == RhoVariant::Paper ? orgmodel::ReconfigurationParams::paper()
                                                       : orgmodel::ReconfigurationParams::upstream();
  auto arrivalLegOf = [&](AgentId a, std::size_t tuple) -> std::optional<std::pair<std::size_t, std::size_t>> {
    const auto& edges = chain[a];
    for (std::size_t k = 1; k < edges.size(); ++k) {
      if (sol.edges[edges[k]].source == tuple) return std::make_pair(sol.edges[edges[k - 1]].source, sol.edges[edges[k - 1]].target);
    }
    return std::nullopt;
  };
  std::map<std::pair<std::size_t, std::size_t>, double> legRho, legTravel;
  for (const auto& [key, members] : legMembers) {
    std::map<std::string, orgmodel::Coalition> byArrival;
    orgmodel::Coalition group;
    double travel = 0.0;
    for (auto a : members) {
      const auto& name = m.agent(a).name;
      group.insert(name);
      const auto arr = arrivalLegOf(a, key.first);
      byArrival[arr ? fmt::format("{}-{}", arr->first, arr->second) : "start:" + name].insert(name);
      if (m.agent(a).mobile) travel = std::max(travel, m.travelTime(m.agent(a).type, tupleLoc[key.first], tupleLoc[key.second]).value);
    }
    orgmodel::CoalitionStructure cs;
    for (auto& [k, c] : byArrival) cs.push_back(c);
    legRho[key] = byArrival.size() > 1 ? orgmodel::formationTime(group, cs, params).value : 0.0;
    legTravel[key] = travel;
  }
  // Earliest times (semantics §3).
  std::vector<LowerBound> lb;
  for (const auto& r : m.temporalRelations()) {
    const auto l = r.lhs.index(), h = r.rhs.index();
    switch (r.kind) {
      case TemporalRelationKind::Less: lb.push_back({l, h, 1.0}); break;
      case TemporalRelationKind::LessOrEqual: lb.push_back({l, h, 0.0}); break;
      case TemporalRelationKind::Equal: lb.push_back({l, h, 0.0}); lb.push_back({h, l, 0.0}); break;
      case TemporalRelationKind::GreaterOrEqual: lb.push_back({h, l, 0.0}); break;
      case TemporalRelationKind::Greater: lb.push_back({h, l, 1.0}); break;
      default: break;
    }
  }
  for (const auto& d : m.durations()) {
    if (d.min) lb.push_back({d.from.index(), d.to.index(), d.min->value});
    if (d.max) lb.push_back({d.to.index(), d.from.index(), -d.max->value});
  }
  for (const auto& r : m.requirements()) {
    lb.push_back({r.from.index(), r.to.index(), std::max(1.0, options.minActivitySeconds)});
  }
  for (const auto& [key, members] : legMembers) {
    lb.push_back({tupleTime[key.first].index(), tupleTime[key.second].index(), legRho[key] + legTravel[key]});
  }
  bool consistent = true;
  const auto tau = earliestTimes(m.timepoints().size(), lb, consistent);
  if (!consistent) diags.warning(here, "the solution's times cannot meet every maximum duration; earliest lower bounds used");

  Plan plan;
  plan.generator = "import-templ";
  plan.missionFile = m.sourceFile();
  plan.options = options;
  plan.status = PlanStatus::Feasible;
  for (const auto& t : m.timepoints()) plan.times.push_back({t.name, tau[t.id.index()]});
  // Leg times in departure order: depart when rho after the last arrival is over, and not
  // before the departure tuple's time (the agents are needed there until then).
  std::vector<std::pair<std::size_t, std::size_t>> order;
  for (const auto& [key, members] : legMembers) order.push_back(key);
  std::sort(order.begin(), order.end(), [&](const auto& a, const auto& b) {
    return tau[tupleTime[a.first].index()] < tau[tupleTime[b.first].index()];
  });
  std::map<std::pair<std::size_t, std::size_t>, std::pair<double, double>> legTimes;
  for (const auto& key : order) {
    double latest = 0.0;
    for (auto a : legMembers[key]) {
      if (auto arr = arrivalLegOf(a, key.first)) latest = std::max(latest, legTimes[*arr].second);
    }
    const double dep = std::max(tau[tupleTime[key.first].index()], latest + legRho[key]);
    legTimes[key] = {dep, dep + legTravel[key]};
    Leg leg{m.location(tupleLoc[key.first]).name, m.location(tupleLoc[key.second]).name, dep, dep + legTravel[key], {}, {}};
    for (auto a : legMembers[key]) (m.agent(a).mobile ? leg.carriers : leg.carried).push_back(m.agent(a).name);
    plan.legs.push_back(std::move(leg));
  }
  for (const auto& agent : m.agents()) {
    if (!agent.available()) continue;
    AgentRoute route{agent.name, m.poolEntry(agent.type).type, {}};
    route.stays.push_back({m.location(agent.start).name, 0.0, std::nullopt});
    for (auto i : chain[agent.id]) {
      const auto& e = sol.edges[i];
      const auto [dep, arr] = legTimes[{e.source, e.target}];
      route.stays.back().departure = dep;
      route.stays.push_back({m.location(tupleLoc[e.target]).name, arr, std::nullopt});
    }
    plan.agents.push_back(std::move(route));
  }
  // A_s: agents present at l_s over the whole interval (upstream's "required" roles, if tagged).
  for (const auto& r : m.requirements()) {
    const double ts = tau[r.from.index()], te = tau[r.to.index()];
    const auto& loc = m.location(r.location).name;
    std::set<AgentId> required;
    for (std::size_t i = 0; i < sol.tuples.size(); ++i) {
      if (tupleLoc[i] != r.location || tupleTime[i] != r.from) continue;
      for (const auto& role : sol.tuples[i].required) {
        if (auto it = agentOf.find(role); it != agentOf.end()) required.insert(it->second);
      }
    }
    // upstream's "required" tag may merge or omit roles; use it only if it meets every minimum
    std::vector<std::uint32_t> requiredCount(m.pool().size(), 0);
    for (auto a : required) ++requiredCount[m.agent(a).type.index()];
    for (std::size_t t = 0; t < m.pool().size(); ++t) {
      if (requiredCount[t] < r.minCount[t]) required.clear();
    }
    RequirementAssignment ra;
    ra.id = *std::min_element(r.fileIds.begin(), r.fileIds.end());
    ra.location = loc;
    ra.from = m.timepoint(r.from).name;
    ra.to = m.timepoint(r.to).name;
    std::vector<std::uint32_t> taken(m.pool().size(), 0);
    for (const auto& route : plan.agents) {
      AgentId a;
      for (const auto& ag : m.agents()) {
        if (ag.name == route.agent) a = ag.id;
      }
      if (!required.empty() && !required.count(a)) continue;
      const bool present = std::any_of(route.stays.begin(), route.stays.end(), [&](const Stay& s) {
        return s.location == loc && s.arrival <= ts + 1e-6 && (!s.departure || *s.departure >= te - 1e-6);
      });
      const auto t = m.agent(a).type.index();
      if (present && taken[t] < r.maxCount[t]) {
        ++taken[t];
        ra.agents.push_back(route.agent);
      }
    }
    plan.requirements.push_back(std::move(ra));
  }
  const auto score = scorePlan(m, plan, options);
  plan.cost = {score.cost, score.sat, score.saf, score.energyKwh, score.eMaxKwh, std::nullopt, std::nullopt};
  for (std::size_t i = 0; i < score.requirements.size(); ++i) plan.requirements[i].reliability = score.requirements[i].reliability;
  return plan;
}

}  // namespace redplan::cp
