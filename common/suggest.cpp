// SPDX-License-Identifier: BSD-3-Clause
// Name suggestions (see suggest.hpp).
#include "common/suggest.hpp"

#include <algorithm>
#include <cctype>

namespace redplan {

namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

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

std::optional<std::string> suggestName(std::string_view name, const std::vector<std::string>& candidates) {
  if (name.empty()) return std::nullopt;
  const std::string key = lower(name);
  // Short names (t1, r2) are one edit away from almost everything: only case differences count.
  const std::size_t allowed = key.size() >= 8 ? 2 : key.size() > 3 ? 1 : 0;
  std::optional<std::string> best;
  std::size_t bestDistance = allowed + 1;
  bool tie = false;
  for (const auto& c : candidates) {
    if (c == name) continue;
    const std::size_t d = editDistance(key, lower(c));
    if (d < bestDistance) {
      best = c;
      bestDistance = d;
      tie = false;
    } else if (d == bestDistance && best && *best != c) {
      tie = true;
    }
  }
  if (!best || tie) return std::nullopt;
  return best;
}

std::string didYouMean(std::string_view name, const std::vector<std::string>& candidates) {
  const auto s = suggestName(name, candidates);
  return s ? " (did you mean '" + *s + "'?)" : std::string();
}

}  // namespace redplan
