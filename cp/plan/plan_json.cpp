// SPDX-License-Identifier: BSD-3-Clause
// JSON form of the Plan value (docs/plan-format.md). Keys are snake_case; times in seconds;
// arrays keep the order of the value so files diff well.
#include "cp/plan/plan_json.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <unistd.h>

namespace redplan::cp {
namespace {

using nlohmann::ordered_json;
using Json = ordered_json;

// Metric names as cp/mission's CLI spells them; kept local so reading a plan needs no mission code.
const char* metricName(DistanceMetric m) {
  switch (m) {
    case DistanceMetric::Auto: return "auto";
    case DistanceMetric::Euclidean: return "euclidean";
    case DistanceMetric::GreatCircle: return "great-circle";
    case DistanceMetric::LegacySwappedMercator: return "legacy-swapped-mercator";
  }
  return "auto";
}
std::optional<DistanceMetric> metricFromName(const std::string& s) {
  if (s == "auto") return DistanceMetric::Auto;
  if (s == "euclidean" || s == "cartesian") return DistanceMetric::Euclidean;
  if (s == "great-circle") return DistanceMetric::GreatCircle;
  if (s == "legacy-swapped-mercator" || s == "legacy") return DistanceMetric::LegacySwappedMercator;
  return std::nullopt;
}

Json optionsToJson(const SemanticOptions& o) {
  Json j;
  j["min_activity_s"] = o.minActivitySeconds;
  j["rho"] = std::string(toString(o.rho));
  j["templ_compat"] = o.templCompat;
  j["allow_partial"] = o.allowPartial;
  j["alpha"] = o.alpha;
  j["beta"] = o.beta;
  j["epsilon"] = o.epsilon;
  j["e_max_kwh"] = o.eMaxKwh ? Json(*o.eMaxKwh) : Json(nullptr);
  j["distance"] = metricName(o.distance);
  j["leg_policy"] = std::string(toString(o.legPolicy));
  return j;
}

Json optionalNumber(const std::optional<double>& v) { return v ? Json(*v) : Json(nullptr); }

/// Structural reader: walks the JSON and reports the pointer of every bad value.
class Reader {
 public:
  Reader(const std::string& source, Diagnostics& diags) : source_(source), diags_(diags) {}

  bool ok() const { return ok_; }

  void fail(const std::string& where, const std::string& what) {
    ok_ = false;
    diags_.error(SourcePos{source_, 0, 0}, fmt::format("{}: {}", where.empty() ? "/" : where, what));
  }

  const Json* member(const Json& obj, const std::string& where, const char* key, bool required) {
    if (!obj.is_object()) {
      fail(where, "expected an object");
      return nullptr;
    }
    auto it = obj.find(key);
    if (it == obj.end() || (it->is_null() && required)) {
      if (required) fail(where + "/" + key, "missing");
      return nullptr;
    }
    return &*it;
  }

  double number(const Json& obj, const std::string& where, const char* key, bool required,
                double fallback = 0.0) {
    const Json* v = member(obj, where, key, required);
    if (!v || v->is_null()) return fallback;
    if (!v->is_number()) {
      fail(where + "/" + key, "expected a number");
      return fallback;
    }
    return v->get<double>();
  }

  std::optional<double> optNumber(const Json& obj, const std::string& where, const char* key) {
    const Json* v = member(obj, where, key, false);
    if (!v || v->is_null()) return std::nullopt;
    if (!v->is_number()) {
      fail(where + "/" + key, "expected a number or null");
      return std::nullopt;
    }
    return v->get<double>();
  }

  std::uint64_t count(const Json& obj, const std::string& where, const char* key) {
    const Json* v = member(obj, where, key, false);
    if (!v || v->is_null()) return 0;
    if (!v->is_number_unsigned() && !(v->is_number_integer() && v->get<std::int64_t>() >= 0)) {
      fail(where + "/" + key, "expected a non-negative integer");
      return 0;
    }
    return v->get<std::uint64_t>();
  }

  std::string string(const Json& obj, const std::string& where, const char* key, bool required,
                     std::string fallback = {}) {
    const Json* v = member(obj, where, key, required);
    if (!v || v->is_null()) return fallback;
    if (!v->is_string()) {
      fail(where + "/" + key, "expected a string");
      return fallback;
    }
    return v->get<std::string>();
  }

  bool boolean(const Json& obj, const std::string& where, const char* key, bool fallback) {
    const Json* v = member(obj, where, key, false);
    if (!v || v->is_null()) return fallback;
    if (!v->is_boolean()) {
      fail(where + "/" + key, "expected true or false");
      return fallback;
    }
    return v->get<bool>();
  }

  std::vector<std::string> strings(const Json& obj, const std::string& where, const char* key) {
    std::vector<std::string> out;
    const Json* v = member(obj, where, key, false);
    if (!v || v->is_null()) return out;
    if (!v->is_array()) {
      fail(where + "/" + key, "expected an array of strings");
      return out;
    }
    for (std::size_t i = 0; i < v->size(); ++i) {
      if (!(*v)[i].is_string()) {
        fail(fmt::format("{}/{}/{}", where, key, i), "expected a string");
        continue;
      }
      out.push_back((*v)[i].get<std::string>());
    }
    return out;
  }

  const Json* array(const Json& obj, const std::string& where, const char* key, bool required) {
    const Json* v = member(obj, where, key, required);
    if (!v || v->is_null()) return nullptr;
    if (!v->is_array()) {
      fail(where + "/" + key, "expected an array");
      return nullptr;
    }
    return v;
  }

 private:
  std::string source_;
  Diagnostics& diags_;
  bool ok_ = true;
};

SemanticOptions optionsFromJson(Reader& r, const Json& j, const std::string& w) {
  SemanticOptions o;
  o.minActivitySeconds = r.number(j, w, "min_activity_s", false, 0.0);
  if (auto s = r.string(j, w, "rho", false, "paper"); auto v = parseRhoVariant(s)) {
    o.rho = *v;
  } else {
    r.fail(w + "/rho", fmt::format("unknown rho variant '{}' (paper|upstream)", s));
  }
  o.templCompat = r.boolean(j, w, "templ_compat", false);
  o.allowPartial = r.boolean(j, w, "allow_partial", false);
  o.alpha = r.number(j, w, "alpha", false, 1.0);
  o.beta = r.number(j, w, "beta", false, -100.0);
  o.epsilon = r.number(j, w, "epsilon", false, -10.0);
  o.eMaxKwh = r.optNumber(j, w, "e_max_kwh");
  if (auto s = r.string(j, w, "distance", false, "auto"); auto v = metricFromName(s)) {
    o.distance = *v;
  } else {
    r.fail(w + "/distance", fmt::format("unknown distance metric '{}'", s));
  }
  if (auto s = r.string(j, w, "leg_policy", false, "free"); auto v = parseLegPolicy(s)) {
    o.legPolicy = *v;
  } else {
    r.fail(w + "/leg_policy", fmt::format("unknown leg policy '{}'", s));
  }
  return o;
}

}  // namespace

std::string planToJson(const Plan& plan) {
  Json j;
  j["format"] = "redplan-plan";
  j["format_version"] = plan.formatVersion;
  j["generator"] = plan.generator;
  j["mission"] = plan.missionFile;
  if (!plan.modelIri.empty() || !plan.modelFile.empty())
    j["organization_model"] = Json{{"iri", plan.modelIri}, {"file", plan.modelFile}};
  j["options"] = optionsToJson(plan.options);
  j["status"] = std::string(toString(plan.status));
  // What the producing search left out (docs/plan-format.md "restrictions"): always written by
  // this build, so that a reader can tell "none" from "not stated".
  Json restrictions = Json::array();
  for (const auto& x : plan.restrictions) restrictions.push_back(Json{{"id", x.id}, {"text", x.text}});
  j["restrictions"] = restrictions;
  if (plan.caps) j["caps"] = Json{{"psi_mobile", plan.caps->psiMobile}, {"psi_immobile", plan.caps->psiImmobile}};
  if (plan.costReported) j["cost"] = Json{{"cost", plan.cost.cost},           {"sat", plan.cost.sat},
                   {"saf", plan.cost.saf},             {"energy_kwh", plan.cost.energyKwh},
                   {"e_max_kwh", plan.cost.eMaxKwh},   {"bound", optionalNumber(plan.cost.bound)},
                   {"gap", optionalNumber(plan.cost.gap)}};
  Json times = Json::array();
  for (const auto& t : plan.times) times.push_back(Json{{"timepoint", t.name}, {"time", t.time}});
  j["times"] = times;
  Json reqs = Json::array();
  for (const auto& r : plan.requirements) {
    reqs.push_back(Json{{"id", r.id},
                        {"location", r.location},
                        {"from", r.from},
                        {"to", r.to},
                        {"agents", r.agents},
                        {"reliability", r.reliabilityReported ? Json(r.reliability) : Json(nullptr)},
                        {"satisfied", r.satisfied}});
  }
  j["requirements"] = reqs;
  Json agents = Json::array();
  for (const auto& a : plan.agents) {
    Json stays = Json::array();
    for (const auto& s : a.stays) {
      stays.push_back(Json{{"location", s.location},
                           {"arrival", s.arrival},
                           {"departure", optionalNumber(s.departure)}});
    }
    agents.push_back(Json{{"agent", a.agent}, {"type", a.type}, {"route", stays}});
  }
  j["agents"] = agents;
  Json legs = Json::array();
  for (const auto& l : plan.legs) {
    legs.push_back(Json{{"from", l.from},
                        {"to", l.to},
                        {"departure", l.departure},
                        {"arrival", l.arrival},
                        {"carriers", l.carriers},
                        {"carried", l.carried}});
  }
  j["legs"] = legs;
  j["statistics"] = Json{{"nodes", plan.statistics.nodes},
                         {"fails", plan.statistics.fails},
                         {"restarts", plan.statistics.restarts},
                         {"solutions", plan.statistics.solutions},
                         {"time_s", plan.statistics.timeSeconds}};
  return j.dump(2) + "\n";
}

std::optional<Plan> planFromJson(const std::string& text, const std::string& sourceName,
                                 Diagnostics& diags) {
  Json j;
  try {
    j = Json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    const auto offset = static_cast<std::ptrdiff_t>(e.byte > 0 ? e.byte - 1 : 0);
    std::string msg = e.what();
    // nlohmann's message starts with "[json.exception.parse_error.101] parse error at line..."
    if (auto p = msg.find("parse error"); p != std::string::npos) msg = msg.substr(p);
    diags.error(positionOf(sourceName, text, offset), "invalid JSON: " + msg);
    return std::nullopt;
  }
  Reader r(sourceName, diags);
  Plan plan;
  if (!j.is_object()) {
    r.fail("", "a plan file is a JSON object");
    return std::nullopt;
  }
  if (auto fmtName = r.string(j, "", "format", false, "redplan-plan"); fmtName != "redplan-plan") {
    r.fail("/format", fmt::format("expected \"redplan-plan\", found \"{}\"", fmtName));
  }
  plan.formatVersion = static_cast<int>(r.number(j, "", "format_version", true, kPlanFormatVersion));
  if (plan.formatVersion < 1 || plan.formatVersion > kPlanFormatVersion) {
    r.fail("/format_version", fmt::format("unsupported version {} (this build reads 1..{})",
                                          plan.formatVersion, kPlanFormatVersion));
  }
  plan.generator = r.string(j, "", "generator", false);
  plan.missionFile = r.string(j, "", "mission", false);
  if (const Json* om = r.member(j, "", "organization_model", false); om && om->is_object()) {
    plan.modelIri = r.string(*om, "/organization_model", "iri", false);
    plan.modelFile = r.string(*om, "/organization_model", "file", false);
  }
  if (const Json* o = r.member(j, "", "options", false)) plan.options = optionsFromJson(r, *o, "/options");
  {
    const std::string s = r.string(j, "", "status", true, "feasible");
    if (auto st = parsePlanStatus(s)) {
      plan.status = *st;
    } else {
      r.fail("/status", fmt::format("unknown status '{}' (optimal|feasible|infeasible|unknown|"
                                    "optimal-under-restriction|infeasible-under-restriction)", s));
    }
  }
  if (const Json* a = r.array(j, "", "restrictions", false)) {
    for (std::size_t i = 0; i < a->size(); ++i) {
      const std::string w = fmt::format("/restrictions/{}", i);
      plan.restrictions.push_back({r.string((*a)[i], w, "id", true), r.string((*a)[i], w, "text", false)});
    }
  }
  if (const Json* c = r.member(j, "", "caps", false)) {
    RedundancyCaps caps;
    caps.psiMobile = static_cast<int>(r.number(*c, "/caps", "psi_mobile", true));
    caps.psiImmobile = static_cast<int>(r.number(*c, "/caps", "psi_immobile", true));
    plan.caps = caps;
  }
  plan.costReported = false;
  if (const Json* c = r.member(j, "", "cost", false)) {
    plan.costReported = true;
    plan.cost.cost = r.number(*c, "/cost", "cost", true);
    plan.cost.sat = r.number(*c, "/cost", "sat", true);
    plan.cost.saf = r.number(*c, "/cost", "saf", true);
    plan.cost.energyKwh = r.number(*c, "/cost", "energy_kwh", true);
    plan.cost.eMaxKwh = r.number(*c, "/cost", "e_max_kwh", false, 0.0);
    plan.cost.bound = r.optNumber(*c, "/cost", "bound");
    plan.cost.gap = r.optNumber(*c, "/cost", "gap");
  }
  if (const Json* a = r.array(j, "", "times", true)) {
    for (std::size_t i = 0; i < a->size(); ++i) {
      const std::string w = fmt::format("/times/{}", i);
      plan.times.push_back({r.string((*a)[i], w, "timepoint", true), r.number((*a)[i], w, "time", true)});
    }
  }
  if (const Json* a = r.array(j, "", "requirements", false)) {
    for (std::size_t i = 0; i < a->size(); ++i) {
      const std::string w = fmt::format("/requirements/{}", i);
      const Json& e = (*a)[i];
      RequirementAssignment ra;
      ra.id = static_cast<int>(r.number(e, w, "id", true, -1));
      ra.location = r.string(e, w, "location", false);
      ra.from = r.string(e, w, "from", false);
      ra.to = r.string(e, w, "to", false);
      ra.agents = r.strings(e, w, "agents");
      const auto rel = r.optNumber(e, w, "reliability");
      ra.reliabilityReported = rel.has_value();
      ra.reliability = rel.value_or(0.0);
      ra.satisfied = r.boolean(e, w, "satisfied", true);
      plan.requirements.push_back(std::move(ra));
    }
  }
  if (const Json* a = r.array(j, "", "agents", false)) {
    for (std::size_t i = 0; i < a->size(); ++i) {
      const std::string w = fmt::format("/agents/{}", i);
      const Json& e = (*a)[i];
      AgentRoute route;
      route.agent = r.string(e, w, "agent", true);
      route.type = r.string(e, w, "type", false);
      if (const Json* st = r.array(e, w, "route", true)) {
        for (std::size_t k = 0; k < st->size(); ++k) {
          const std::string ws = fmt::format("{}/route/{}", w, k);
          Stay s;
          s.location = r.string((*st)[k], ws, "location", true);
          s.arrival = r.number((*st)[k], ws, "arrival", true);
          s.departure = r.optNumber((*st)[k], ws, "departure");
          route.stays.push_back(std::move(s));
        }
      }
      plan.agents.push_back(std::move(route));
    }
  }
  if (const Json* a = r.array(j, "", "legs", false)) {
    for (std::size_t i = 0; i < a->size(); ++i) {
      const std::string w = fmt::format("/legs/{}", i);
      const Json& e = (*a)[i];
      Leg leg;
      leg.from = r.string(e, w, "from", true);
      leg.to = r.string(e, w, "to", true);
      leg.departure = r.number(e, w, "departure", true);
      leg.arrival = r.number(e, w, "arrival", true);
      leg.carriers = r.strings(e, w, "carriers");
      leg.carried = r.strings(e, w, "carried");
      plan.legs.push_back(std::move(leg));
    }
  }
  if (const Json* s = r.member(j, "", "statistics", false)) {
    plan.statistics.nodes = r.count(*s, "/statistics", "nodes");
    plan.statistics.fails = r.count(*s, "/statistics", "fails");
    plan.statistics.restarts = r.count(*s, "/statistics", "restarts");
    plan.statistics.solutions = r.count(*s, "/statistics", "solutions");
    plan.statistics.timeSeconds = r.number(*s, "/statistics", "time_s", false, 0.0);
  }
  if (!r.ok()) return std::nullopt;
  return plan;
}

std::optional<Plan> readPlanFile(const std::filesystem::path& file, Diagnostics& diags) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    diags.error(SourcePos{file.string(), 0, 0}, "cannot open plan file");
    return std::nullopt;
  }
  std::stringstream buf;
  buf << in.rdbuf();
  return planFromJson(buf.str(), file.string(), diags);
}

bool writeFileAtomically(const std::filesystem::path& file, const std::string& text,
                         Diagnostics& diags) {
  const std::filesystem::path tmp =
      file.parent_path() / fmt::format(".{}.tmp.{}", file.filename().string(), ::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) {
      diags.error(SourcePos{file.string(), 0, 0}, "cannot write file (directory missing or not writable)");
      return false;
    }
    out << text;
    out.flush();
    if (!out) {
      out.close();
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      diags.error(SourcePos{file.string(), 0, 0}, "write failed");
      return false;
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    diags.error(SourcePos{file.string(), 0, 0}, "cannot rename temporary file into place");
    return false;
  }
  return true;
}

bool writePlanFile(const std::filesystem::path& file, const Plan& plan, Diagnostics& diags) {
  return writeFileAtomically(file, planToJson(plan), diags);
}

}  // namespace redplan::cp
