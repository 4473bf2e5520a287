// SPDX-License-Identifier: BSD-3-Clause
// Mission XML -> MissionSpec (templ-solver.md §7.1/7.2). Structure only: names are resolved and
// checked by Mission::create. Tolerant of the 2015/16 legacy format, each tolerance announced by a
// warning: requirements without id are numbered, <service-requirement> becomes functionality
// resources, a trailing '#' of the model IRI is dropped. Element prefixes (namespaces) are ignored.
#include "cp/mission/mission_reader.hpp"

#include <fmt/format.h>
#include <pugixml.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>

namespace redplan::cp {

namespace {

std::string_view local(const char* name) {
  std::string_view s(name);
  const auto colon = s.find(':');
  return colon == std::string_view::npos ? s : s.substr(colon + 1);
}

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t\r\n");
  return std::string(s.substr(b, e - b + 1));
}

class Reader {
 public:
  Reader(std::string_view text, std::string file) : text_(text), file_(std::move(file)) { spec_.file = file_; }

  SpecResult run() {
    pugi::xml_document doc;
    const auto res = doc.load_buffer(text_.data(), text_.size(), pugi::parse_default, pugi::encoding_utf8);
    if (!res) {
      diags_.error(posOfOffset(res.offset), fmt::format("XML syntax error: {}", res.description()));
      return {std::nullopt, std::move(diags_)};
    }
    pugi::xml_node root;
    for (auto n : doc.children())
      if (n.type() == pugi::node_element) { root = n; break; }
    if (!root || local(root.name()) != "mission") {
      diags_.error(root ? pos(root) : SourcePos{file_, 1, 1}, "the root element is not <mission>");
      return {std::nullopt, std::move(diags_)};
    }
    for (auto child : elements(root)) {
      const auto n = local(child.name());
      if (n == "name") spec_.name = text(child);
      else if (n == "description") spec_.description = text(child);
      else if (n == "organization_model") readModelIri(child);
      else if (n == "resources") readPool(child);
      else if (n == "overrides") readOverrides(child);
      else if (n == "constants") readConstants(child);
      else if (n == "requirements") readRequirements(child);
      else if (n == "constraints") readConstraints(child);
      else ignored(child);
    }
    if (numbered_ > 0)
      diags_.warning({file_, 0, 0}, fmt::format("{} requirements have no id (legacy format); numbered in file order",
                                                numbered_));
    if (diags_.hasErrors()) return {std::nullopt, std::move(diags_)};
    return {std::move(spec_), std::move(diags_)};
  }

 private:
  static std::vector<pugi::xml_node> elements(pugi::xml_node n) {
    std::vector<pugi::xml_node> out;
    for (auto c : n.children())
      if (c.type() == pugi::node_element) out.push_back(c);
    return out;
  }
  static pugi::xml_node child(pugi::xml_node n, std::string_view name) {
    for (auto c : n.children())
      if (c.type() == pugi::node_element && local(c.name()) == name) return c;
    return {};
  }
  static std::string text(pugi::xml_node n) { return n ? trim(n.child_value()) : std::string(); }

  SourcePos posOfOffset(std::ptrdiff_t offset) const { return positionOf(file_, std::string(text_), offset); }
  SourcePos pos(pugi::xml_node n) const {
    // positionOf on the whole text per node would be quadratic; keep a line index instead.
    if (lineStarts_.empty()) {
      lineStarts_.push_back(0);
      for (std::size_t i = 0; i < text_.size(); ++i)
        if (text_[i] == '\n') lineStarts_.push_back(i + 1);
    }
    auto off = static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, n.offset_debug()));
    // offset_debug points at the name; step back to the '<' for a caret on the tag
    if (off > 0 && off <= text_.size() && text_[off - 1] == '<') --off;
    const auto it = std::upper_bound(lineStarts_.begin(), lineStarts_.end(), off);
    const auto line = static_cast<int>(it - lineStarts_.begin());
    return {file_, line, static_cast<int>(off - lineStarts_[static_cast<std::size_t>(line - 1)]) + 1};
  }

  void ignored(pugi::xml_node n) {
    diags_.warning(pos(n), fmt::format("element <{}> is not part of the mission format and is ignored", n.name()));
  }

  std::optional<double> number(pugi::xml_node n, std::string_view what, const std::string& raw) {
    double v = 0;
    const auto* b = raw.data();
    const auto r = std::from_chars(b, b + raw.size(), v);
    if (raw.empty() || r.ec != std::errc() || r.ptr != b + raw.size() || !std::isfinite(v)) {
      diags_.error(pos(n), fmt::format("{} '{}' is not a number", what, raw));
      return std::nullopt;
    }
    return v;
  }
  std::optional<std::int64_t> integer(pugi::xml_node n, std::string_view what, const std::string& raw) {
    std::int64_t v = 0;
    const auto* b = raw.data();
    const auto r = std::from_chars(b, b + raw.size(), v);
    if (raw.empty() || r.ec != std::errc() || r.ptr != b + raw.size()) {
      diags_.error(pos(n), fmt::format("{} '{}' is not an integer", what, raw));
      return std::nullopt;
    }
    return v;
  }

  void readModelIri(pugi::xml_node n) {
    std::string iri = text(n);
    if (iri.size() > 1 && iri.back() == '#') {
      diags_.warning(pos(n), fmt::format("organisation model IRI '{}' ends in '#'; read as '{}'", iri,
                                         iri.substr(0, iri.size() - 1)));
      iri.pop_back();
    }
    spec_.organizationModel = iri;
    spec_.organizationModelPos = pos(n);
  }

  void readPool(pugi::xml_node n) {
    for (auto r : elements(n)) {
      if (local(r.name()) != "resource") { ignored(r); continue; }
      MissionSpec::PoolItem item;
      item.pos = pos(r);
      item.model = text(child(r, "model"));
      if (item.model.empty()) { diags_.error(item.pos, "pool entry has no <model>"); continue; }
      const auto c = child(r, "maxCardinality");
      if (!c) { diags_.error(item.pos, fmt::format("pool entry '{}' has no <maxCardinality>", item.model)); continue; }
      auto v = integer(c, fmt::format("pool count of '{}'", item.model), text(c));
      if (!v) continue;
      item.count = *v;
      spec_.pool.push_back(item);
    }
  }

  void readOverrides(pugi::xml_node n) {
    for (auto o : elements(n)) {
      if (local(o.name()) != "override") { ignored(o); continue; }
      MissionSpec::Override item;
      item.pos = pos(o);
      item.subject = text(child(o, "subject"));
      item.property = text(child(o, "property"));
      if (item.subject.empty()) { diags_.error(item.pos, "override has no <subject>"); continue; }
      const auto v = child(o, "value");
      if (!v) { diags_.error(item.pos, fmt::format("override of '{}' has no <value>", item.subject)); continue; }
      auto value = number(v, fmt::format("override value of '{}'", item.subject), text(v));
      if (!value) continue;
      item.value = *value;
      spec_.overrides.push_back(item);
    }
  }

  void readConstants(pugi::xml_node n) {
    for (auto l : elements(n)) {
      if (local(l.name()) != "location") { ignored(l); continue; }
      MissionSpec::LocationItem item;
      item.pos = pos(l);
      item.name = text(child(l, "id"));
      if (item.name.empty()) { diags_.error(item.pos, "location has no <id>"); continue; }
      const bool latlong = child(l, "latitude") || child(l, "longitude");
      bool ok = true;
      auto coord = [&](const char* name, double& out, bool required) {
        const auto c = child(l, name);
        if (!c) {
          if (required) {
            diags_.error(item.pos, fmt::format("location '{}' has no <{}>", item.name, name));
            ok = false;
          }
          return;
        }
        auto v = number(c, fmt::format("coordinate <{}> of location '{}'", name, item.name), text(c));
        if (v) out = *v;
        else ok = false;
      };
      if (latlong) {
        item.kind = CoordinateKind::LatLong;
        coord("latitude", item.latitude, true);
        coord("longitude", item.longitude, true);
        item.radiusName = text(child(l, "radius"));
        if (item.radiusName.empty()) {
          diags_.error(item.pos, fmt::format("location '{}' has latitude/longitude but no <radius> (moon or earth)",
                                             item.name));
          ok = false;
        }
      } else {
        item.kind = CoordinateKind::Cartesian;
        coord("x", item.x, true);
        coord("y", item.y, true);
        coord("z", item.z, false);
      }
      if (ok) spec_.locations.push_back(item);
    }
  }

  void readResource(pugi::xml_node r, MissionSpec::RequirementItem& req) {
    MissionSpec::ResourceItem item;
    item.pos = pos(r);
    item.model = text(child(r, "model"));
    if (item.model.empty()) { diags_.error(item.pos, fmt::format("requirement {} has a <resource> without <model>", req.id)); return; }
    const auto mn = child(r, "minCardinality");
    if (!mn) {
      diags_.error(item.pos, fmt::format("requirement {} resource '{}' has no <minCardinality>", req.id, item.model));
      return;
    }
    auto v = integer(mn, fmt::format("minCardinality of '{}' in requirement {}", item.model, req.id), text(mn));
    if (!v) return;
    item.minCount = *v;
    if (const auto mx = child(r, "maxCardinality")) {
      auto w = integer(mx, fmt::format("maxCardinality of '{}' in requirement {}", item.model, req.id), text(mx));
      if (!w) return;
      item.maxCount = *w;
    }
    if (const auto a = child(r, "attributes"))
      diags_.warning(pos(a), fmt::format("requirement {}: <attributes> of '{}' are not supported and are ignored",
                                         req.id, item.model));
    req.resources.push_back(item);
  }

  void readRequirements(pugi::xml_node n) {
    std::set<int> used;
    for (auto r : elements(n))
      if (auto a = r.attribute("id")) {
        std::int64_t v = 0;
        const std::string raw = trim(a.value());
        if (std::from_chars(raw.data(), raw.data() + raw.size(), v).ec == std::errc()) used.insert(static_cast<int>(v));
      }
    int nextFree = 0;
    for (auto r : elements(n)) {
      if (local(r.name()) != "requirement") { ignored(r); continue; }
      MissionSpec::RequirementItem req;
      req.pos = pos(r);
      if (auto a = r.attribute("id")) {
        auto v = integer(r, "requirement id", trim(a.value()));
        if (!v) continue;
        if (*v < 0 || *v > 1000000000) { diags_.error(req.pos, fmt::format("requirement id {} is negative or too large", *v)); continue; }
        req.id = static_cast<int>(*v);
      } else {
        while (used.count(nextFree)) ++nextFree;
        req.id = nextFree;
        used.insert(nextFree);
        ++numbered_;
      }
      if (auto a = r.attribute("active")) {
        const std::string v = trim(a.value());
        if (v == "false" || v == "0") req.active = false;
        else if (v != "true" && v != "1")
          diags_.error(req.pos, fmt::format("requirement {} has active=\"{}\", expected true or false", req.id, v));
      }
      for (auto part : elements(r)) {
        const auto pn = local(part.name());
        if (pn == "spatial-requirement") {
          if (auto l = child(part, "location")) {
            req.location = text(child(l, "id"));
            req.locationPos = pos(l);
          } else if (auto at = child(part, "at")) {
            req.location = text(at);
            req.locationPos = pos(at);
          } else if (child(part, "from") || child(part, "to")) {
            diags_.warning(pos(part), fmt::format("requirement {}: transport requirements (<from>/<to> locations) are "
                                                  "not supported and are ignored", req.id));
          }
        } else if (pn == "temporal-requirement") {
          const auto f = child(part, "from"), t = child(part, "to");
          req.from = text(f);
          req.to = text(t);
          req.fromPos = f ? pos(f) : pos(part);
          req.toPos = t ? pos(t) : pos(part);
        } else if (pn == "resource-requirement") {
          for (auto res : elements(part)) {
            if (local(res.name()) == "resource") readResource(res, req);
            else ignored(res);
          }
        } else if (pn == "start-coalition") {
          req.startCoalition = true;
          req.startCoalitionPos = pos(part);
        } else if (pn == "service-requirement") {
          for (auto s : elements(part)) {
            if (local(s.name()) != "service") { ignored(s); continue; }
            diags_.warning(pos(s), fmt::format("requirement {}: legacy <service> '{}' read as a functionality "
                                               "requirement", req.id, text(s)));
            req.resources.push_back({text(s), 1, std::nullopt, pos(s)});
          }
        } else {
          ignored(part);
        }
      }
      if (req.locationPos.line == 0) req.locationPos = req.pos;
      spec_.requirements.push_back(std::move(req));
    }
  }

  void readTemporal(pugi::xml_node n) {
    static const std::pair<const char*, TemporalRelationKind> kKinds[] = {
        {"lessThan", TemporalRelationKind::Less},          {"lessOrEqual", TemporalRelationKind::LessOrEqual},
        {"equals", TemporalRelationKind::Equal},           {"greaterOrEqual", TemporalRelationKind::GreaterOrEqual},
        {"greaterThan", TemporalRelationKind::Greater},    {"distinct", TemporalRelationKind::Distinct},
        {"universal", TemporalRelationKind::Universal}};
    for (auto c : elements(n)) {
      const auto name = local(c.name());
      if (name == "duration") {
        MissionSpec::DurationItem d;
        d.pos = pos(c);
        d.from = text(child(c, "from"));
        d.to = text(child(c, "to"));
        if (auto a = c.attribute("min")) d.min = number(c, "duration min", trim(a.value()));
        if (auto a = c.attribute("max")) d.max = number(c, "duration max", trim(a.value()));
        if (!d.min && !d.max)
          diags_.warning(d.pos, fmt::format("duration constraint {}..{} has neither min nor max; only {} < {} is kept",
                                            d.from, d.to, d.from, d.to));
        spec_.durations.push_back(d);
        continue;
      }
      bool known = false;
      for (const auto& [tag, kind] : kKinds) {
        if (name != tag) continue;
        known = true;
        spec_.relations.push_back({trim(c.attribute("lval").value()), trim(c.attribute("rval").value()), kind, pos(c)});
      }
      if (!known) ignored(c);
    }
  }

  void readModelConstraints(pugi::xml_node n) {
    static const std::pair<const char*, ModelConstraintKind> kKinds[] = {
        {"min", ModelConstraintKind::MinCard},           {"max", ModelConstraintKind::MaxCard},
        {"all-distinct", ModelConstraintKind::AllDistinct}, {"min-distinct", ModelConstraintKind::MinDistinct},
        {"max-distinct", ModelConstraintKind::MaxDistinct}, {"all-equal", ModelConstraintKind::AllEqual},
        {"min-equal", ModelConstraintKind::MinEqual},    {"max-equal", ModelConstraintKind::MaxEqual},
        {"min-function", ModelConstraintKind::MinFunction}, {"max-function", ModelConstraintKind::MaxFunction},
        {"min-property", ModelConstraintKind::MinProperty}, {"max-property", ModelConstraintKind::MaxProperty},
        {"min-access", ModelConstraintKind::MinAccess},  {"max-access", ModelConstraintKind::MaxAccess}};
    for (auto c : elements(n)) {
      const auto name = local(c.name());
      const ModelConstraintKind* kind = nullptr;
      for (const auto& [tag, k] : kKinds)
        if (name == tag) kind = &k;
      if (!kind) { ignored(c); continue; }
      MissionSpec::ModelConstraintItem item;
      item.kind = *kind;
      item.pos = pos(c);
      item.model = text(child(c, "model"));
      item.property = text(child(c, "property"));
      if (auto a = c.attribute("value")) {
        auto v = number(c, fmt::format("value of {}", tag(c)), trim(a.value()));
        if (!v) continue;
        item.value = *v;
        item.hasValue = true;
      }
      std::string refs = text(child(c, "requirements"));
      std::replace(refs.begin(), refs.end(), ';', ',');
      std::stringstream ss(refs);
      for (std::string part; std::getline(ss, part, ',');)
        if (auto t = trim(part); !t.empty()) item.references.push_back(t);
      spec_.modelConstraints.push_back(std::move(item));
    }
  }
  static std::string tag(pugi::xml_node n) { return std::string(local(n.name())); }

  void readConstraints(pugi::xml_node n) {
    for (auto c : elements(n)) {
      const auto name = local(c.name());
      if (name == "temporal-constraints") readTemporal(c);
      else if (name == "model-constraints") readModelConstraints(c);
      else ignored(c);
    }
  }

  std::string_view text_;
  std::string file_;
  MissionSpec spec_;
  Diagnostics diags_;
  int numbered_ = 0;
  mutable std::vector<std::size_t> lineStarts_;
};

}  // namespace

SpecResult parseMissionSpec(std::string_view text, const std::string& fileName) {
  return Reader(text, fileName).run();
}

SpecResult readMissionSpec(const std::filesystem::path& file) {
  // A directory opens as an empty stream on Linux, which the XML parser would report as a syntax
  // error ("No document element found"); say what it is instead.
  if (std::error_code ec; std::filesystem::is_directory(file, ec)) {
    SpecResult r;
    r.diagnostics.error({file.string(), 0, 0},
                        fmt::format("'{}' is a directory, not a mission file (give the path of a mission XML file)",
                                    file.string()));
    return r;
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    SpecResult r;
    r.diagnostics.error({file.string(), 0, 0}, fmt::format("cannot open mission file '{}'", file.string()));
    return r;
  }
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parseMissionSpec(buffer.str(), file.string());
}

}  // namespace redplan::cp
