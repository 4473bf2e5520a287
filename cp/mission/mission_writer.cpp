// SPDX-License-Identifier: BSD-3-Clause
// MissionSpec -> mission XML in the current upstream format. Numbers are printed in their
// shortest round-trip form so that read -> write -> read is exact; the document is built with
// pugixml so that names are escaped correctly.
#include "cp/mission/mission_writer.hpp"

#include <fmt/format.h>
#include <pugixml.hpp>

#include <fstream>
#include <sstream>

#include "cp/mission/mission.hpp"

namespace redplan::cp {

namespace {
void textChild(pugi::xml_node parent, const char* name, const std::string& value) {
  parent.append_child(name).append_child(pugi::node_pcdata).set_value(value.c_str());
}
std::string num(double v) { return fmt::format("{}", v); }
}  // namespace

std::string writeMissionXml(const MissionSpec& spec) {
  pugi::xml_document doc;
  auto decl = doc.append_child(pugi::node_declaration);
  decl.append_attribute("version") = "1.0";
  auto root = doc.append_child("mission");
  if (!spec.name.empty()) textChild(root, "name", spec.name);
  if (!spec.description.empty()) textChild(root, "description", spec.description);
  if (!spec.organizationModel.empty()) textChild(root, "organization_model", spec.organizationModel);
  auto pool = root.append_child("resources");
  for (const auto& p : spec.pool) {
    auto r = pool.append_child("resource");
    textChild(r, "model", p.model);
    textChild(r, "maxCardinality", std::to_string(p.count));
  }
  if (!spec.overrides.empty()) {
    auto os = root.append_child("overrides");
    for (const auto& o : spec.overrides) {
      auto e = os.append_child("override");
      textChild(e, "subject", o.subject);
      textChild(e, "property", o.property);
      textChild(e, "value", num(o.value));
    }
  }
  auto constants = root.append_child("constants");
  for (const auto& l : spec.locations) {
    auto e = constants.append_child("location");
    textChild(e, "id", l.name);
    if (l.kind == CoordinateKind::LatLong) {
      textChild(e, "radius", l.radiusName);
      textChild(e, "latitude", num(l.latitude));
      textChild(e, "longitude", num(l.longitude));
    } else {
      textChild(e, "x", num(l.x));
      textChild(e, "y", num(l.y));
      textChild(e, "z", num(l.z));
    }
  }
  auto reqs = root.append_child("requirements");
  for (const auto& r : spec.requirements) {
    auto e = reqs.append_child("requirement");
    e.append_attribute("id") = r.id;
    if (!r.active) e.append_attribute("active") = "false";
    textChild(e.append_child("spatial-requirement").append_child("location"), "id", r.location);
    auto t = e.append_child("temporal-requirement");
    textChild(t, "from", r.from);
    textChild(t, "to", r.to);
    auto rr = e.append_child("resource-requirement");
    for (const auto& res : r.resources) {
      auto x = rr.append_child("resource");
      textChild(x, "model", res.model);
      textChild(x, "minCardinality", std::to_string(res.minCount));
      if (res.maxCount) textChild(x, "maxCardinality", std::to_string(*res.maxCount));
    }
    if (r.startCoalition) e.append_child("start-coalition");
  }
  auto constraints = root.append_child("constraints");
  auto temporal = constraints.append_child("temporal-constraints");
  for (const auto& r : spec.relations) {
    auto e = temporal.append_child(toString(r.kind));
    e.append_attribute("lval") = r.lhs.c_str();
    e.append_attribute("rval") = r.rhs.c_str();
  }
  for (const auto& d : spec.durations) {
    auto e = temporal.append_child("duration");
    if (d.min) e.append_attribute("min") = num(*d.min).c_str();
    if (d.max) e.append_attribute("max") = num(*d.max).c_str();
    textChild(e, "from", d.from);
    textChild(e, "to", d.to);
  }
  auto model = constraints.append_child("model-constraints");
  for (const auto& c : spec.modelConstraints) {
    auto e = model.append_child(toString(c.kind));
    if (c.hasValue) e.append_attribute("value") = num(c.value).c_str();
    textChild(e, "model", c.model);
    std::string refs;
    for (const auto& ref : c.references) refs += (refs.empty() ? "" : ",") + ref;
    textChild(e, "requirements", refs);
    if (!c.property.empty()) textChild(e, "property", c.property);
  }
  std::ostringstream out;
  doc.save(out, "  ", pugi::format_default, pugi::encoding_utf8);
  return out.str();
}

bool writeMissionFile(const MissionSpec& spec, const std::filesystem::path& file, Diagnostics& diags) {
  const std::string text = writeMissionXml(spec);
  const auto tmp = file.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out || !(out << text) || !out.flush()) {
      diags.error({file.string(), 0, 0}, fmt::format("cannot write mission file '{}'", file.string()));
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      return false;
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);
  if (ec) {
    diags.error({file.string(), 0, 0}, fmt::format("cannot write mission file '{}': {}", file.string(), ec.message()));
    std::filesystem::remove(tmp, ec);
    return false;
  }
  return true;
}

}  // namespace redplan::cp
