// SPDX-License-Identifier: BSD-3-Clause
// Reconfiguration time rho (see reconfiguration.hpp).
#include "orgmodel/reconfiguration.hpp"

#include <algorithm>

namespace redplan::orgmodel {

namespace {
std::size_t overlap(const Coalition& a, const Coalition& b) {
  std::size_t n = 0;
  for (const auto& x : a) n += b.count(x);
  return n;
}
Coalition members(const CoalitionStructure& cs) {
  Coalition all;
  for (const auto& c : cs) all.insert(c.begin(), c.end());
  return all;
}
}  // namespace

Duration formationTime(const Coalition& target, const CoalitionStructure& from, const ReconfigurationParams& params) {
  if (std::find(from.begin(), from.end(), target) != from.end()) return Duration{0.0};
  if (params.upstreamFormula) {
    double t = 0.0;
    for (const auto& s : from)
      if (s != target) t += params.coalitionTime.value + params.perAgentTime.value * overlap(target, s);
    return Duration{t};
  }
  std::size_t contributing = 0;
  for (const auto& s : from)
    if (overlap(target, s) > 0) ++contributing;
  return Duration{params.coalitionTime.value * contributing + params.perAgentTime.value * target.size()};
}

std::optional<Duration> reconfigurationTime(const CoalitionStructure& from, const CoalitionStructure& to,
                                            const ReconfigurationParams& params) {
  if (params.upstreamFormula && members(from) != members(to)) return std::nullopt;
  std::vector<Coalition> a = from, b = to;
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  if (a == b) return Duration{0.0};
  double total = 0.0;
  for (const auto& target : to) total += formationTime(target, from, params).value;
  return Duration{total};
}

}  // namespace redplan::orgmodel
