// SPDX-License-Identifier: BSD-3-Clause
// ModelPool algebra and the "Type:count,..." parser (see agent_pool.hpp).
#include "orgmodel/agent_pool.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>

namespace redplan::orgmodel {

std::uint32_t poolSize(const ModelPool& pool) {
  std::uint32_t n = 0;
  for (const auto& [type, count] : pool) n += count;
  return n;
}

ModelPool compact(const ModelPool& pool) {
  ModelPool out;
  for (const auto& [type, count] : pool)
    if (count > 0) out.emplace(type, count);
  return out;
}

ModelPool poolSum(const ModelPool& a, const ModelPool& b) {
  ModelPool out = a;
  for (const auto& [type, count] : b) out[type] += count;
  return compact(out);
}

ModelPool poolMax(const ModelPool& a, const ModelPool& b) {
  ModelPool out = a;
  for (const auto& [type, count] : b) {
    auto [it, inserted] = out.emplace(type, count);
    if (!inserted) it->second = std::max(it->second, count);
  }
  return out;
}

ModelPool poolMin(const ModelPool& a, const ModelPool& b) {
  ModelPool out = a;
  for (const auto& [type, count] : b) {
    auto [it, inserted] = out.emplace(type, count);
    if (!inserted) it->second = std::min(it->second, count);
  }
  return out;
}

ModelPool poolMax(const std::vector<ModelPool>& pools) {
  ModelPool out;
  for (const auto& p : pools) out = poolMax(out, p);
  return out;
}

ModelPool poolMin(const std::vector<ModelPool>& pools) {
  if (pools.empty()) return {};
  ModelPool out = pools.front();
  for (std::size_t i = 1; i < pools.size(); ++i) out = poolMin(out, pools[i]);
  return out;
}

bool isSubPool(const ModelPool& a, const ModelPool& b) {
  for (const auto& [type, count] : a) {
    if (count == 0) continue;
    auto it = b.find(type);
    if (it == b.end() || it->second < count) return false;
  }
  return true;
}

ModelPool applyUpperBound(const ModelPool& pool, const ModelPool& bound) {
  ModelPool out;
  for (const auto& [type, count] : pool) {
    auto it = bound.find(type);
    if (it == bound.end()) continue;
    const auto c = std::min(count, it->second);
    if (c > 0) out.emplace(type, c);
  }
  return out;
}

std::vector<ModelPool> maxCompositions(const std::vector<ModelPool>& a, const std::vector<ModelPool>& b) {
  if (a.empty()) return b;
  if (b.empty()) return a;
  std::set<ModelPool> out;
  for (const auto& x : a)
    for (const auto& y : b) out.insert(compact(poolMax(x, y)));
  return {out.begin(), out.end()};
}

std::vector<ModelPool> subPools(const ModelPool& pool) {
  const ModelPool base = compact(pool);
  std::vector<std::pair<Iri, std::uint32_t>> entries(base.begin(), base.end());
  std::vector<std::uint32_t> counter(entries.size(), 0);
  std::vector<ModelPool> out;
  // odometer over the per-type counts 0..max
  while (true) {
    std::size_t i = 0;
    while (i < entries.size() && counter[i] == entries[i].second) counter[i++] = 0;
    if (i == entries.size()) break;
    ++counter[i];
    ModelPool p;
    for (std::size_t k = 0; k < entries.size(); ++k)
      if (counter[k] > 0) p.emplace(entries[k].first, counter[k]);
    out.push_back(std::move(p));
  }
  return out;
}

namespace {

std::string trim(const std::string& s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return s.substr(b, e - b);
}

// Splits at ',' and reports each item with its 1-based column.
std::vector<std::pair<std::string, int>> splitItems(const std::string& text) {
  std::vector<std::pair<std::string, int>> items;
  std::size_t start = 0;
  while (true) {
    const auto comma = text.find(',', start);
    const auto end = comma == std::string::npos ? text.size() : comma;
    items.emplace_back(text.substr(start, end - start), static_cast<int>(start) + 1);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return items;
}

SourcePos at(const std::string& source, int column) { return SourcePos{source, 1, column}; }

}  // namespace

std::optional<ModelPool> parseModelPool(const std::string& text, const OrganizationModel& model,
                                        const std::string& source, Diagnostics& diags) {
  ModelPool pool;
  bool ok = true;
  if (trim(text).empty()) {
    diags.error(at(source, 1), "empty agent pool: expected \"Type:count[,Type:count...]\"");
    return std::nullopt;
  }
  for (const auto& [raw, column] : splitItems(text)) {
    const std::string item = trim(raw);
    const auto colon = item.rfind(':');
    // A full IRI contains ':' itself; the count is after the last one.
    if (item.empty() || colon == std::string::npos || colon == 0 || colon + 1 == item.size()) {
      diags.error(at(source, column), "malformed pool item '" + item + "': expected Type:count");
      ok = false;
      continue;
    }
    const std::string name = trim(item.substr(0, colon));
    const std::string countText = trim(item.substr(colon + 1));
    long long count = 0;
    const auto* first = countText.data();
    const auto* last = countText.data() + countText.size();
    const auto res = std::from_chars(first, last, count);
    if (res.ec != std::errc() || res.ptr != last) {
      diags.error(at(source, column), "malformed count '" + countText + "' for '" + name + "': expected a non-negative integer");
      ok = false;
      continue;
    }
    if (count < 0) {
      diags.error(at(source, column), "negative count " + countText + " for agent type '" + name + "'");
      ok = false;
      continue;
    }
    if (count > 100000) {
      diags.error(at(source, column), "count " + countText + " for '" + name + "' is too large (at most 100000)");
      ok = false;
      continue;
    }
    const auto iri = model.resolve(name);
    if (!iri || !model.agentTypes.count(*iri)) {
      diags.error(at(source, column), "unknown agent type '" + name + "' in model " + model.iri);
      ok = false;
      continue;
    }
    if (pool.count(*iri)) {
      diags.error(at(source, column), "agent type '" + name + "' given twice");
      ok = false;
      continue;
    }
    pool.emplace(*iri, static_cast<std::uint32_t>(count));
  }
  if (!ok) return std::nullopt;
  return compact(pool);
}

std::optional<std::set<Iri>> parseFunctionalities(const std::string& text, const OrganizationModel& model,
                                                  const std::string& source, Diagnostics& diags) {
  std::set<Iri> out;
  bool ok = true;
  if (trim(text).empty()) {
    diags.error(at(source, 1), "empty functionality list: expected \"F[,F...]\"");
    return std::nullopt;
  }
  for (const auto& [raw, column] : splitItems(text)) {
    const std::string name = trim(raw);
    if (name.empty()) {
      diags.error(at(source, column), "empty functionality name");
      ok = false;
      continue;
    }
    const auto iri = model.resolve(name);
    if (!iri || !model.functionalities.count(*iri)) {
      diags.error(at(source, column), "unknown functionality '" + name + "' in model " + model.iri);
      ok = false;
      continue;
    }
    out.insert(*iri);
  }
  if (!ok) return std::nullopt;
  return out;
}

std::string formatModelPool(const ModelPool& pool, const OrganizationModel& model) {
  std::string out = "{";
  bool first = true;
  for (const auto& [type, count] : pool) {
    if (count == 0) continue;
    if (!first) out += ", ";
    first = false;
    out += model.shortName(type) + " " + std::to_string(count);
  }
  return out + "}";
}

}  // namespace redplan::orgmodel
