// SPDX-License-Identifier: BSD-3-Clause
// Legacy names and name suggestions (see mission_names.hpp).
#include "cp/mission/mission_names.hpp"

#include <algorithm>
#include <vector>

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

namespace {
// Levenshtein distance, capped: we only care whether it is <= 1.
std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}
}  // namespace

std::optional<std::string> suggestModelName(const orgmodel::OrganizationModel& model, const std::string& name) {
  const auto local = localName(name);
  if (local.empty()) return std::nullopt;
  std::vector<std::string> exact, close;
  for (const auto& [iri, info] : model.classes) {
    const auto other = localName(iri);
    if (other == local) exact.push_back(iri);
    else if (local.size() > 3 && editDistance(other, local) <= 1) close.push_back(iri);
  }
  if (exact.size() == 1 && exact.front() != name) return exact.front();
  if (exact.empty() && close.size() == 1) return close.front();
  return std::nullopt;
}

}  // namespace redplan::cp
