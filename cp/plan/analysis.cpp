// SPDX-License-Identifier: BSD-3-Clause
// The analyser's report (text, markdown, JSON) and the DOT export (analysis.hpp).
#include "cp/plan/analysis.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "cp/plan/mission_time.hpp"
#include "cp/plan/plan_index.hpp"
#include "cp/plan/scoring.hpp"
#include "orgmodel/reconfiguration.hpp"

namespace redplan::cp {
namespace {

using Json = nlohmann::ordered_json;

std::string joined(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : ", ") + s;
  return out.empty() ? "-" : out;
}

std::string t(double x) { return fmt::format("{:g}", x); }

/// A reconfiguration: a group that leaves together after arriving separately.
struct Reconfiguration {
  std::string location;
  double departure = 0.0;
  std::size_t coalitions = 0;
  std::vector<std::string> group;
  double rho = 0.0;
};

std::vector<Reconfiguration> reconfigurations(const Plan& plan, const SemanticOptions& options) {
  const auto params = options.rho == RhoVariant::Paper ? orgmodel::ReconfigurationParams::paper()
                                                       : orgmodel::ReconfigurationParams::upstream();
  std::vector<Reconfiguration> out;
  for (const auto& leg : plan.legs) {
    std::map<std::string, orgmodel::Coalition> byArrival;
    orgmodel::Coalition group;
    for (const auto* members : {&leg.carriers, &leg.carried}) {
      for (const auto& n : *members) {
        const auto* route = plan.routeOf(n);
        if (route == nullptr) continue;
        for (std::size_t k = 0; k < route->stays.size(); ++k) {
          const auto& s = route->stays[k];
          if (s.location != leg.from || !s.departure || std::fabs(*s.departure - leg.departure) > 1e-6) continue;
          const std::string key = k == 0 ? "start:" + n : fmt::format("{}@{:.6f}", route->stays[k - 1].location, s.arrival);
          byArrival[key].insert(n);
          group.insert(n);
          break;
        }
      }
    }
    if (byArrival.size() < 2) continue;
    orgmodel::CoalitionStructure cs;
    for (auto& [k, c] : byArrival) cs.push_back(c);
    out.push_back({leg.from, leg.departure, cs.size(), {group.begin(), group.end()},
                   orgmodel::formationTime(group, cs, params).value});
  }
  return out;
}

/// What a requirement asks for, in its own words: "LocationImageProvider; Payload >= 1".
std::string asksFor(const Mission& m, const Requirement& r) {
  std::vector<std::string> parts;
  for (const auto& f : r.functionalities) parts.push_back(m.model()->shortName(f));
  for (const auto& e : m.pool()) {
    const auto lo = r.minCount[e.id.index()], hi = r.maxCount[e.id.index()];
    if (lo == 0 && hi >= e.count) continue;
    if (hi >= e.count) parts.push_back(fmt::format("{} >= {}", e.name, lo));
    else if (lo == hi) parts.push_back(fmt::format("{} = {}", e.name, lo));
    else parts.push_back(fmt::format("{} {}..{}", e.name, lo, hi));
  }
  for (const auto& b : r.propertyBounds)
    parts.push_back(fmt::format("{}.{} {} {}", m.model()->shortName(b.functionality), m.model()->shortName(b.property),
                                b.isMin ? ">=" : "<=", b.value));
  return parts.empty() ? std::string("nothing") : joined(parts);
}

/// The plan's time of a timepoint name, if it has one.
std::optional<double> timeOf(const Plan& plan, const std::string& name) {
  for (const auto& tt : plan.times)
    if (tt.name == name) return tt.time;
  return std::nullopt;
}

/// Facts about a requirement a reader of the plan needs next to its agents.
struct RequirementFacts {
  std::optional<double> duration;  ///< te - ts in the plan
  bool setsSaf = false;            ///< the satisfied non-start requirement whose reliability is SAF
  bool atMinimum = false;          ///< lasts the least the planner allows and no duration asks for more
};

std::vector<RequirementFacts> requirementFacts(const Mission& m, const Plan& plan, const ScoreBreakdown& s,
                                               const SemanticOptions& o) {
  std::vector<RequirementFacts> out(s.requirements.size());
  std::size_t safIndex = s.requirements.size();
  for (std::size_t i = 0; i < s.requirements.size(); ++i) {
    const auto& rs = s.requirements[i];
    const auto& r = m.requirement(rs.requirement);
    const auto a = timeOf(plan, m.timepoint(r.from).name), b = timeOf(plan, m.timepoint(r.to).name);
    if (a && b) out[i].duration = *b - *a;
    if (rs.satisfied && !r.start && (safIndex == s.requirements.size() ||
                                     rs.reliability < s.requirements[safIndex].reliability))
      safIndex = i;
    bool bounded = false;
    for (const auto& d : m.durations()) bounded |= d.from == r.from && d.to == r.to && d.min.has_value();
    const double least = std::max(o.minActivitySeconds, 1.0);
    out[i].atMinimum = !r.start && !bounded && out[i].duration && *out[i].duration <= least + 1e-6;
  }
  if (safIndex < out.size() && std::fabs(s.requirements[safIndex].reliability - s.saf) < 1e-9)
    out[safIndex].setsSaf = true;
  return out;
}

}  // namespace

std::optional<AnalysisFormat> parseAnalysisFormat(std::string_view s) {
  if (s == "text") return AnalysisFormat::Text;
  if (s == "markdown" || s == "md") return AnalysisFormat::Markdown;
  if (s == "json") return AnalysisFormat::Json;
  if (s == "dot") return AnalysisFormat::Dot;
  return std::nullopt;
}

std::string analysePlan(const Mission& m, const Plan& plan, const SemanticOptions& o, AnalysisFormat format) {
  if (format == AnalysisFormat::Dot) return planToDot(m, plan);
  const auto report = verifyPlan(m, plan, o);
  const auto& s = report.score;
  const PlanIndex index(m, plan);
  const auto reconf = reconfigurations(plan, o);
  const double eTerm = s.eMaxKwh > 0 ? o.alpha * s.energyKwh / s.eMaxKwh : 0.0;
  const auto facts = requirementFacts(m, plan, s, o);
  auto sortedTimes = plan.times;
  std::stable_sort(sortedTimes.begin(), sortedTimes.end(),
                   [](const TimepointTime& a, const TimepointTime& b) { return a.time < b.time; });
  if (format == AnalysisFormat::Json) {
    Json j;
    j["mission"] = m.sourceFile();
    j["status"] = std::string(toString(plan.status));
    j["valid"] = report.valid();
    j["efficacy"] = s.sat;
    j["safety"] = s.saf;
    j["energy_kwh"] = s.energyKwh;
    j["e_max_kwh"] = s.eMaxKwh;
    j["e_max_derived"] = s.eMaxDerived;
    j["cost"] = s.cost;
    j["cost_terms"] = Json{{"energy", eTerm}, {"efficacy", o.beta * s.sat}, {"safety", o.epsilon * s.saf}};
    j["horizon_s"] = s.horizonSeconds;
    Json times = Json::array();
    for (const auto& tt : sortedTimes) times.push_back(Json{{"timepoint", tt.name}, {"time", tt.time}});
    j["timepoints"] = times;
    Json reqs = Json::array();
    for (std::size_t i = 0; i < s.requirements.size(); ++i) {
      const auto& rs = s.requirements[i];
      const auto& r = m.requirement(rs.requirement);
      const auto* ra = index.assignment(r.id);
      reqs.push_back(Json{{"requirement", describeRequirement(m, r)},
                          {"asks_for", asksFor(m, r)},
                          {"start", r.start},
                          {"duration_s", facts[i].duration ? Json(*facts[i].duration) : Json(nullptr)},
                          {"satisfied", rs.satisfied},
                          {"agents", ra ? ra->agents : std::vector<std::string>{}},
                          {"reliability", rs.satisfied ? Json(rs.reliability) : Json(nullptr)},
                          {"sets_saf", facts[i].setsSaf}});
    }
    j["requirements"] = reqs;
    Json agents = Json::array();
    for (const auto& route : plan.agents) {
      Json stays = Json::array();
      for (const auto& st : route.stays) {
        stays.push_back(Json{{"location", st.location}, {"arrival", st.arrival},
                             {"departure", st.departure ? Json(*st.departure) : Json(nullptr)}});
      }
      double e = 0.0;
      for (const auto& ae : s.agents) {
        if (ae.agent == route.agent) e = ae.energyKwh;
      }
      agents.push_back(Json{{"agent", route.agent}, {"energy_kwh", e}, {"route", stays}});
    }
    j["agents"] = agents;
    Json legs = Json::array();
    for (const auto& l : plan.legs) {
      legs.push_back(Json{{"from", l.from}, {"to", l.to}, {"departure", l.departure}, {"arrival", l.arrival},
                          {"carriers", l.carriers}, {"cargo", l.carried}});
    }
    j["legs"] = legs;
    Json rc = Json::array();
    for (const auto& r : reconf) {
      rc.push_back(Json{{"location", r.location}, {"departure", r.departure}, {"coalitions", r.coalitions},
                        {"group", r.group}, {"rho_s", r.rho}});
    }
    j["reconfigurations"] = rc;
    Json v = Json::array();
    for (const auto& x : report.violations) v.push_back(Json{{"kind", std::string(toString(x.kind))}, {"message", x.message}});
    j["violations"] = v;
    return j.dump(2) + "\n";
  }
  const bool md = format == AnalysisFormat::Markdown;
  std::ostringstream os;
  auto heading = [&](const std::string& h) { os << (md ? "\n## " + h + "\n\n" : "\n" + h + "\n"); };
  os << (md ? "# " : "") << fmt::format("Plan for {} ({})\n", m.name().empty() ? m.sourceFile() : m.name(), toString(plan.status));
  if (md) os << "\n";
  os << fmt::format("{}verification: {} ({} violations)\n", md ? "- " : "", report.valid() ? "valid" : "INVALID",
                    report.violations.size());
  os << fmt::format("{}options: min-activity {} s, rho {}, templ-compat {}, allow-partial {}, leg policy {}\n", md ? "- " : "",
                    t(o.minActivitySeconds), toString(o.rho), o.templCompat, o.allowPartial, toString(o.legPolicy));
  heading("Cost");
  if (md) {
    os << "| term | value | weighted |\n|---|---|---|\n";
    os << fmt::format("| E / E_max | {:.6g} kWh / {:.6g} kWh ({}) | {:.6g} |\n", s.energyKwh, s.eMaxKwh,
                      s.eMaxDerived ? "derived" : "given", eTerm);
    os << fmt::format("| SAT (efficacy) | {:.6g} | {:.6g} |\n| SAF (safety) | {:.6g} | {:.6g} |\n| **cost** | | **{:.6g}** |\n",
                      s.sat, o.beta * s.sat, s.saf, o.epsilon * s.saf, s.cost);
  } else {
    os << fmt::format("  E    {:.6g} kWh / E_max {:.6g} kWh ({}) x alpha {:g} = {:.6g}\n", s.energyKwh, s.eMaxKwh,
                      s.eMaxDerived ? "derived" : "given", o.alpha, eTerm);
    os << fmt::format("  SAT  {:.6g} x beta {:g} = {:.6g}\n  SAF  {:.6g} x epsilon {:g} = {:.6g}\n  cost {:.6g}\n", s.sat,
                      o.beta, o.beta * s.sat, s.saf, o.epsilon, o.epsilon * s.saf, s.cost);
  }
  os << fmt::format("{}horizon {}\n", md ? "\n" : "  ", secondsAndMissionTime(s.horizonSeconds));
  // The words behind the numbers, so that the report can be read without the definition at hand.
  std::string safBy = "no requirement counts";
  for (std::size_t i = 0; i < facts.size(); ++i)
    if (facts[i].setsSaf) safBy = "set by requirement " + std::to_string(m.requirement(s.requirements[i].requirement).fileIds.front());
  os << (md ? "\n" : "  ") << fmt::format(
      "SAT is the share of the {} requirements the plan meets; SAF the lowest probability that the agents of a "
      "requirement keep working until its end ({}; start requirements do not count); E the energy of every agent "
      "taking part over the mission's length; E_max the reference energy it is divided by ({}); the cost "
      "alpha E/E_max + beta SAT + epsilon SAF is minimised (docs/semantics.md, section 4).\n",
      s.requirements.size(), safBy, s.eMaxDerived ? "derived from the mission alone" : "given by the user");
  heading("Timepoints (by time)");
  if (md) os << "| timepoint | time |\n|---|---|\n";
  for (const auto& tt : sortedTimes)
    os << (md ? fmt::format("| {} | {} |\n", tt.name, secondsAndMissionTime(tt.time))
              : fmt::format("  {:<8} {}\n", tt.name, secondsAndMissionTime(tt.time)));
  heading("Requirements");
  if (md) os << "| requirement | asks for | duration | agents | reliability | satisfied |\n|---|---|---|---|---|---|\n";
  std::vector<int> atMinimum;
  for (std::size_t i = 0; i < s.requirements.size(); ++i) {
    const auto& rs = s.requirements[i];
    const auto& r = m.requirement(rs.requirement);
    const auto* ra = index.assignment(r.id);
    const std::string agents = ra ? joined(ra->agents) : "-";
    const std::string rel = rs.satisfied ? fmt::format("{:.6g}", rs.reliability) : "-";
    const std::string dur = facts[i].duration ? secondsAndMissionTime(*facts[i].duration) : "-";
    const std::string mark = std::string(r.start ? " (start requirement)" : "") + (facts[i].setsSaf ? " (sets SAF)" : "");
    if (facts[i].atMinimum) atMinimum.push_back(r.fileIds.front());
    if (md) {
      os << fmt::format("| {}{} | {} | {} | {} | {} | {} |\n", describeRequirement(m, r), mark, asksFor(m, r), dur, agents,
                        rel, rs.satisfied ? "yes" : "no");
    } else {
      os << fmt::format("  {}{}\n    asks for {}; lasts {}\n    agents {}; R = {}{}\n", describeRequirement(m, r), mark,
                        asksFor(m, r), dur, agents, rel, rs.satisfied ? "" : " (unsatisfied)");
    }
  }
  if (!atMinimum.empty()) {
    std::vector<std::string> ids;
    for (int id : atMinimum) ids.push_back(std::to_string(id));
    os << (md ? "\n" : "  ") << fmt::format(
        "note: requirement{} {} last{} {} s, the least allowed: nothing asks for longer, and a shorter requirement is "
        "never worse for energy or safety. Ask for more with a duration constraint in the mission, or for every "
        "requirement with --min-activity SECONDS.\n",
        ids.size() == 1 ? "" : "s", joined(ids), ids.size() == 1 ? "s" : "", t(std::max(o.minActivitySeconds, 1.0)));
  }
  heading("Agents (route timeline, energy)");
  for (const auto& route : plan.agents) {
    std::string line;
    for (const auto& st : route.stays) {
      line += (line.empty() ? "" : " -> ") + st.location + " " + intervalAndMissionTime(st.arrival, st.departure);
    }
    double e = 0.0;
    for (const auto& ae : s.agents) {
      if (ae.agent == route.agent) e = ae.energyKwh;
    }
    os << fmt::format("{}{}: {}; E {:.6g} kWh\n", md ? "- " : "  ", route.agent, line, e);
  }
  heading("Legs");
  if (md) os << "| from | to | departure | arrival | carriers | cargo |\n|---|---|---|---|---|---|\n";
  for (const auto& l : plan.legs) {
    if (md) {
      os << fmt::format("| {} | {} | {} | {} | {} | {} |\n", l.from, l.to, secondsAndMissionTime(l.departure),
                        secondsAndMissionTime(l.arrival), joined(l.carriers), joined(l.carried));
    } else {
      os << fmt::format("  {} -> {} {} carriers {}; cargo {}\n", l.from, l.to,
                        intervalAndMissionTime(l.departure, l.arrival), joined(l.carriers), joined(l.carried));
    }
  }
  heading("Reconfigurations");
  if (reconf.empty()) os << (md ? "none\n" : "  none\n");
  for (const auto& r : reconf) {
    os << fmt::format("{}{} before {}: {} from {} coalitions, rho {}\n", md ? "- " : "  ", r.location,
                      secondsAndMissionTime(r.departure), joined(r.group), r.coalitions, secondsAndMissionTime(r.rho));
  }
  if (!report.valid()) {
    heading("Violations");
    for (const auto& v : report.violations) os << (md ? "- " : "  ") << v.message << "\n";
  }
  return os.str();
}

std::string planToDot(const Mission& m, const Plan& plan) {
  std::ostringstream os;
  os << "// space-time graph of a redplan plan: x = location, y = time; one node per stay, one edge per leg\n";
  os << "digraph plan {\n  rankdir=TB;\n  node [shape=box, fontsize=10];\n";
  std::map<std::string, std::vector<std::string>> byLocation;
  std::map<std::tuple<std::string, std::string, double>, std::string> stayNode;  // (agent, location, arrival)
  int n = 0;
  for (const auto& route : plan.agents) {
    for (const auto& st : route.stays) {
      const std::string id = fmt::format("s{}", n++);
      stayNode[{route.agent, st.location, st.arrival}] = id;
      byLocation[st.location].push_back(fmt::format(
          "    {} [label=\"{}\\n{} .. {}\"];", id, route.agent, t(st.arrival), st.departure ? t(*st.departure) : "end"));
    }
  }
  int c = 0;
  for (const auto& [loc, nodes] : byLocation) {
    os << fmt::format("  subgraph cluster_{} {{\n    label=\"{}\";\n", c++, loc);
    for (const auto& line : nodes) os << line << "\n";
    os << "  }\n";
  }
  for (const auto& leg : plan.legs) {
    for (const auto* members : {&leg.carriers, &leg.carried}) {
      for (const auto& a : *members) {
        const auto* route = plan.routeOf(a);
        if (route == nullptr) continue;
        std::string from, to;
        for (std::size_t k = 0; k + 1 < route->stays.size(); ++k) {
          const auto& s = route->stays[k];
          if (s.location == leg.from && s.departure && std::fabs(*s.departure - leg.departure) < 1e-6) {
            from = stayNode[{a, s.location, s.arrival}];
            to = stayNode[{a, route->stays[k + 1].location, route->stays[k + 1].arrival}];
          }
        }
        if (from.empty()) continue;
        const bool carrier = members == &leg.carriers;
        os << fmt::format("  {} -> {} [label=\"{} {}..{}\"{}];\n", from, to, carrier ? "drives" : "carried", t(leg.departure),
                          t(leg.arrival), carrier ? "" : ", style=dashed");
      }
    }
  }
  os << "  // timepoints\n  node [shape=plaintext];\n";
  std::vector<TimepointTime> times = plan.times;
  std::sort(times.begin(), times.end(), [](auto& a, auto& b) { return a.time < b.time; });
  for (std::size_t i = 0; i < times.size(); ++i) {
    os << fmt::format("  tp{} [label=\"{} = {} s\"];\n", i, times[i].name, t(times[i].time));
    if (i > 0) os << fmt::format("  tp{} -> tp{} [style=invis];\n", i - 1, i);
  }
  (void)m;
  os << "}\n";
  return os.str();
}

}  // namespace redplan::cp
