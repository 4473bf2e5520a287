// SPDX-License-Identifier: BSD-3-Clause
// Printing infeasibility explanations (see explanation_output.hpp).
#include "app/explanation_output.hpp"

#include <fmt/format.h>

#include <ostream>

namespace redplan::app {

namespace {
std::string where(const SourcePos& p) {
  std::string s = p.file;
  if (p.line > 0) s += fmt::format(":{}", p.line);
  if (p.line > 0 && p.column > 0) s += fmt::format(":{}", p.column);
  return s.empty() ? std::string() : s + ": ";
}
}  // namespace

void printExplanation(const search::Explanation& why, std::ostream& out) {
  out << "why infeasible: " << why.summary << "\n";
  for (const auto& item : why.items) out << "  " << where(item.pos) << item.kind << ": " << item.message << "\n";
}

nlohmann::json explanationJson(const std::vector<cp::InfeasibilityReason>& items) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& item : items)
    list.push_back({{"kind", item.kind}, {"message", item.message}, {"file", item.pos.file}, {"line", item.pos.line}});
  return list;
}

}  // namespace redplan::app
