// SPDX-License-Identifier: BSD-3-Clause
// Legacy names and name suggestions (see mission_names.hpp).
#include "cp/mission/mission_names.hpp"

#include <map>
#include <vector>

#include "common/suggest.hpp"

namespace redplan::cp {

std::string localName(const std::string& name) {
  const auto cut = name.find_last_of("#:/");
  return cut == std::string::npos ? name : name.substr(cut + 1);
}

std::optional<std::string> currentNameOfLegacy(const std::string& iri) {
  static const std::pair<const char*, const char*> kRenamed[] = {
      {"TransportService", "TransportProvider"},
      {"LogisticHub", "LogisticHubProvider"},
  };
  const auto local = localName(iri);
  for (const auto& [old, current] : kRenamed)
    if (local == old) return iri.substr(0, iri.size() - local.size()) + current;
  return std::nullopt;
}

std::optional<std::string> suggestModelName(const orgmodel::OrganizationModel& model, const std::string& name) {
  const auto local = localName(name);
  if (local.empty()) return std::nullopt;
  // A full IRI in the wrong namespace: the class with that short name, if only one has it.
  std::vector<std::string> exact, locals;
  std::map<std::string, std::vector<std::string>> byLocal;
  for (const auto& [iri, info] : model.classes) {
    const auto other = localName(iri);
    if (other == local) exact.push_back(iri);
    byLocal[other].push_back(iri);
  }
  if (exact.size() == 1 && exact.front() != name) return exact.front();
  if (!exact.empty()) return std::nullopt;
  for (const auto& [l, iris] : byLocal) locals.push_back(l);
  const auto guess = suggestName(local, locals);
  if (!guess || byLocal[*guess].size() != 1) return std::nullopt;
  return byLocal[*guess].front();
}

}  // namespace redplan::cp
