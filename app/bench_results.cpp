// SPDX-License-Identifier: BSD-3-Clause
// Reading and rewriting results.jsonl (bench_results.hpp).
#include "app/bench_results.hpp"

#include <fstream>

namespace redplan::app::bench {

std::vector<nlohmann::json> readResults(const std::filesystem::path& file, int* malformed) {
  std::vector<nlohmann::json> out;
  int bad = 0;
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    auto j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_discarded() || !j.is_object() || !j.contains("key") || !j["key"].is_string()) {
      ++bad;
      continue;
    }
    out.push_back(std::move(j));
  }
  if (malformed != nullptr) *malformed = bad;
  return out;
}

bool writeResults(const std::filesystem::path& file, const std::vector<nlohmann::json>& records) {
  const std::filesystem::path tmp = file.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    if (!out) return false;
    for (const auto& r : records) out << r.dump() << "\n";
    if (!out.flush()) return false;
  }
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);
  return !ec;
}

bool isProved(const std::string& status) { return status == "optimal" || status == "infeasible"; }

std::string text(const nlohmann::json& r, const char* key, const std::string& fallback) {
  auto it = r.find(key);
  return it != r.end() && it->is_string() ? it->get<std::string>() : fallback;
}

double number(const nlohmann::json& r, const char* key, double fallback) {
  auto it = r.find(key);
  return it != r.end() && it->is_number() ? it->get<double>() : fallback;
}

}  // namespace redplan::app::bench
