// SPDX-License-Identifier: BSD-3-Clause
// Lookups on the inferred model: subclass test, printable names and name resolution.
#include "orgmodel/organization_model.hpp"

namespace redplan::orgmodel {

namespace {
std::string fragmentOf(const std::string& iri) {
  auto pos = iri.find_last_of('#');
  if (pos == std::string::npos || pos + 1 == iri.size()) pos = iri.find_last_of('/');
  return pos == std::string::npos ? iri : iri.substr(pos + 1);
}
}  // namespace

bool OrganizationModel::isSubClassOf(const Iri& a, const Iri& b) const {
  if (a == b) return true;
  const auto it = classes.find(a);
  return it != classes.end() && it->second.ancestors.count(b) > 0;
}

std::string OrganizationModel::shortName(const Iri& iri) const {
  if (const auto it = classes.find(iri); it != classes.end() && !it->second.label.empty())
    return it->second.label;
  return fragmentOf(iri);
}

std::optional<Iri> OrganizationModel::resolve(const std::string& name) const {
  if (name.empty()) return std::nullopt;
  if (classes.count(name) || agentTypes.count(name) || functionalities.count(name)) return name;
  if (name.find("://") != std::string::npos) return std::nullopt;  // a full IRI we do not know
  std::optional<Iri> found;
  for (const auto& [iri, info] : classes) {
    if (fragmentOf(iri) != name) continue;
    if (found) return std::nullopt;  // ambiguous short name
    found = iri;
  }
  return found;
}

}  // namespace redplan::orgmodel
