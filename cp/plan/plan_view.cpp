// SPDX-License-Identifier: BSD-3-Clause
#include "cp/plan/plan_view.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>

#include "cp/plan/plan_index.hpp"

namespace redplan::cp {
namespace {

using nlohmann::json;

int planRequirementId(const Requirement& r) {
  return r.fileIds.empty() ? static_cast<int>(r.id.value) : *std::min_element(r.fileIds.begin(), r.fileIds.end());
}

/// Words of a message: runs of characters that may occur in names (ids, `Type#i`, timepoints).
/// Brackets, commas, colons, `->` and blanks separate them; a trailing '.' or ')' never belongs.
std::vector<std::string> words(std::string_view text) {
  std::vector<std::string> found;
  std::string cur;
  auto flush = [&] {
    while (!cur.empty() && (cur.back() == '.' || cur.back() == ')')) cur.pop_back();
    if (!cur.empty()) found.push_back(cur);
    cur.clear();
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '-' && i + 1 < text.size() && text[i + 1] == '>') {
      flush();
      ++i;
    } else if (std::isspace(static_cast<unsigned char>(c)) || c == '[' || c == ']' || c == ',' || c == ':' ||
               c == '(' || c == '=' || c == ';') {
      flush();
    } else {
      cur += c;
    }
  }
  flush();
  return found;
}

template <class T>
void addOnce(std::vector<T>& v, const T& x) {
  if (std::find(v.begin(), v.end(), x) == v.end()) v.push_back(x);
}

/// Seconds as the verifier prints them ({:g}, 6 significant digits) match a plan time.
bool sameSeconds(double printed, double exact) {
  return std::abs(printed - exact) <= std::max(1e-6, 1e-5 * std::abs(exact));
}

json stayJson(const Stay& s) {
  return {{"location", s.location}, {"arrival", s.arrival},
          {"departure", s.departure ? json(*s.departure) : json(nullptr)}};
}

json missionJson(const Mission& m, const Plan& plan) {
  json locations = json::array();
  bool anyCartesian = false, anyLatLong = false;
  std::set<std::string> visited;
  for (const auto& a : plan.agents)
    for (const auto& s : a.stays) visited.insert(s.location);
  for (const auto& l : m.locations()) {
    const bool latlong = l.kind == CoordinateKind::LatLong;
    (latlong ? anyLatLong : anyCartesian) = true;
    json j = {{"name", l.name}, {"kind", latlong ? "latlong" : "cartesian"}, {"used", l.used || visited.count(l.name) > 0}};
    if (latlong) {
      j["latitude"] = l.latitude;
      j["longitude"] = l.longitude;
    } else {
      j["x"] = l.x;
      j["y"] = l.y;
    }
    locations.push_back(std::move(j));
  }
  json timepoints = json::array();
  for (const auto& t : m.timepoints()) timepoints.push_back(t.name);
  json types = json::array();
  for (const auto& p : m.pool()) types.push_back({{"name", p.name}, {"count", p.count}, {"mobile", p.mobile}});
  return {{"name", m.name()},
          {"file", m.sourceFile()},
          {"coordinates", anyLatLong && anyCartesian ? "mixed" : anyLatLong ? "latlong" : "cartesian"},
          {"locations", std::move(locations)},
          {"timepoints", std::move(timepoints)},
          {"types", std::move(types)}};
}

json agentsJson(const Mission& m, const Plan& plan) {
  json agents = json::array();
  std::set<std::string> seen;
  for (const auto& a : m.agents()) {
    const AgentRoute* route = plan.routeOf(a.name);
    if (!a.available() && !route) continue;
    json stays = json::array();
    if (route) {
      for (const auto& s : route->stays) stays.push_back(stayJson(s));
    } else {  // docs/plan-format.md: an available agent without a route stays at its start
      stays.push_back(stayJson(Stay{m.location(a.start).name, 0.0, std::nullopt}));
    }
    agents.push_back({{"name", a.name}, {"type", m.poolEntry(a.type).name}, {"mobile", a.mobile},
                      {"available", a.available()}, {"listed", route != nullptr}, {"stays", std::move(stays)}});
    seen.insert(a.name);
  }
  for (const auto& r : plan.agents) {  // agents the mission lacks: shown; the verifier's violation says why
    if (seen.count(r.agent)) continue;
    json stays = json::array();
    for (const auto& s : r.stays) stays.push_back(stayJson(s));
    agents.push_back({{"name", r.agent}, {"type", "unknown"}, {"mobile", false}, {"available", false},
                      {"listed", true}, {"unknown", true}, {"stays", std::move(stays)}});
  }
  return agents;
}

json requirementsJson(const Mission& m, const Plan& plan, const VerificationReport& report) {
  const PlanIndex index(m, plan);
  const auto& model = *m.model();
  json found = json::array();
  std::set<const RequirementAssignment*> matched;
  for (const auto& r : m.requirements()) {
    const RequirementAssignment* a = index.assignment(r.id);
    if (a) matched.insert(a);
    json functionalities = json::array();
    for (const auto& f : r.functionalities) functionalities.push_back(model.shortName(f));
    json counts = json::array();
    for (const auto& p : m.pool()) {
      const auto lo = r.minCount.at(p.id.index()), hi = r.maxCount.at(p.id.index());
      if (lo > 0 || hi < p.count) counts.push_back({{"type", p.name}, {"min", lo}, {"max", hi}});
    }
    const RequirementScore* score = nullptr;
    for (const auto& s : report.score.requirements)
      if (s.requirement == r.id) score = &s;
    found.push_back({{"id", planRequirementId(r)},
                     {"location", m.location(r.location).name},
                     {"from", m.timepoint(r.from).name},
                     {"to", m.timepoint(r.to).name},
                     {"start", r.start},
                     {"functionalities", std::move(functionalities)},
                     {"counts", std::move(counts)},
                     {"inPlan", a != nullptr},
                     {"agents", a ? json(a->agents) : json::array()},
                     {"reliability", a && a->reliabilityReported ? json(a->reliability) : json(nullptr)},
                     {"satisfied", a ? a->satisfied : false},
                     {"recomputedReliability", score ? json(score->reliability) : json(nullptr)}});
  }
  for (const auto& a : plan.requirements) {  // entries naming no mission requirement
    if (matched.count(&a)) continue;
    found.push_back({{"id", a.id}, {"location", a.location}, {"from", a.from}, {"to", a.to}, {"start", false},
                     {"functionalities", json::array()}, {"counts", json::array()}, {"inPlan", true},
                     {"unknown", true}, {"agents", a.agents},
                     {"reliability", a.reliabilityReported ? json(a.reliability) : json(nullptr)},
                     {"satisfied", a.satisfied}, {"recomputedReliability", nullptr}});
  }
  return found;
}

json planJson(const Plan& plan, const std::string& planFile) {
  json times = json::array();
  for (const auto& t : plan.times) times.push_back({{"timepoint", t.name}, {"time", t.time}});
  json legs = json::array();
  for (const auto& l : plan.legs)
    legs.push_back({{"from", l.from}, {"to", l.to}, {"departure", l.departure}, {"arrival", l.arrival},
                    {"carriers", l.carriers}, {"carried", l.carried}});
  const auto& c = plan.cost;
  json cost = nullptr;
  if (plan.costReported)
    cost = {{"cost", c.cost}, {"sat", c.sat}, {"saf", c.saf}, {"energy_kwh", c.energyKwh}, {"e_max_kwh", c.eMaxKwh},
            {"bound", c.bound ? json(*c.bound) : json(nullptr)}, {"gap", c.gap ? json(*c.gap) : json(nullptr)}};
  const auto& o = plan.options;
  json restrictions = json::array();
  for (const auto& x : plan.restrictions) restrictions.push_back({{"id", x.id}, {"text", x.text}});
  json caps = nullptr;
  if (plan.caps) caps = {{"psi_mobile", plan.caps->psiMobile}, {"psi_immobile", plan.caps->psiImmobile}};
  return {{"file", planFile},
          {"generator", plan.generator},
          {"status", std::string(toString(plan.status))},
          {"restrictions", std::move(restrictions)},
          {"caps", std::move(caps)},
          {"cost", std::move(cost)},
          {"weights", {{"alpha", o.alpha}, {"beta", o.beta}, {"epsilon", o.epsilon}}},
          {"times", std::move(times)},
          {"legs", std::move(legs)},
          {"statistics", {{"nodes", plan.statistics.nodes}, {"fails", plan.statistics.fails},
                          {"solutions", plan.statistics.solutions}, {"time_s", plan.statistics.timeSeconds}}}};
}

}  // namespace

ViolationTargets violationTargets(const Mission& mission, const Plan& plan, std::string_view message) {
  ViolationTargets t;
  const std::string text(message);
  static const std::regex requirementRe(R"(requirement (-?\d+))");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), requirementRe); it != std::sregex_iterator(); ++it) {
    const int fileId = std::stoi((*it)[1].str());
    const RequirementId r = mission.requirementOfFileId(fileId);
    addOnce(t.requirements, r.valid() ? planRequirementId(mission.requirement(r)) : fileId);
  }
  static const std::regex legRe(R"(leg (\S+)->(\S+) \[(-?[0-9.e+-]+) s, (-?[0-9.e+-]+) s\])");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), legRe); it != std::sregex_iterator(); ++it) {
    const auto& mt = *it;
    const double dep = std::stod(mt[3].str()), arr = std::stod(mt[4].str());
    for (std::size_t i = 0; i < plan.legs.size(); ++i) {
      const Leg& l = plan.legs[i];
      if (l.from == mt[1].str() && l.to == mt[2].str() && sameSeconds(dep, l.departure) && sameSeconds(arr, l.arrival))
        addOnce(t.legs, i);
    }
  }
  std::set<std::string> agentNames, locationNames, timepointNames;
  for (const auto& a : mission.agents()) agentNames.insert(a.name);
  for (const auto& l : mission.locations()) locationNames.insert(l.name);
  for (const auto& tp : mission.timepoints()) timepointNames.insert(tp.name);
  for (const auto& w : words(text)) {
    if (agentNames.count(w)) addOnce(t.agents, w);
    if (locationNames.count(w)) addOnce(t.locations, w);
    if (timepointNames.count(w)) addOnce(t.timepoints, w);
  }
  return t;
}

std::string planViewJson(const Mission& mission, const Plan& plan, const VerificationReport& report,
                         const std::string& planFile) {
  json violations = json::array();
  for (const auto& v : report.violations) {
    const auto t = violationTargets(mission, plan, v.message);
    violations.push_back({{"kind", std::string(toString(v.kind))}, {"message", v.message},
                          {"requirements", t.requirements}, {"agents", t.agents}, {"legs", t.legs},
                          {"locations", t.locations}, {"timepoints", t.timepoints}});
  }
  const auto& s = report.score;
  json doc = {{"format", "redplan-view"},
              {"format_version", 1},
              {"mission", missionJson(mission, plan)},
              {"agents", agentsJson(mission, plan)},
              {"requirements", requirementsJson(mission, plan, report)},
              {"plan", planJson(plan, planFile)},
              {"verification",
               {{"valid", report.valid()},
                {"violations", std::move(violations)},
                {"score", {{"sat", s.sat}, {"saf", s.saf}, {"energy_kwh", s.energyKwh}, {"e_max_kwh", s.eMaxKwh},
                           {"e_max_derived", s.eMaxDerived}, {"cost", s.cost}, {"horizon_s", s.horizonSeconds}}}}}};
  // "</" or "<!--" would end or confuse the <script> element the page embeds this in; '<' occurs
  // only inside JSON strings, where \u003c is the same character.
  const std::string text = doc.dump(-1, ' ', false, json::error_handler_t::replace);
  std::string escaped;
  escaped.reserve(text.size() + 64);
  for (const char c : text) {
    if (c == '<')
      escaped += "\\u003c";
    else
      escaped += c;
  }
  return escaped;
}

}  // namespace redplan::cp
