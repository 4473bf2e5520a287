// SPDX-License-Identifier: BSD-3-Clause
// Physical connectability of a pool through interface links (see connectivity.hpp).
//
// Why closed forms: a tree over n agents has n-1 links. If the only compatible pair is X-Y
// (active/passive), each link uses one X and one Y slot, and any out/in-degree sequence within
// the slot counts with every agent touched is realisable as a tree, so feasibility is
// "every agent has a slot, sum X >= n-1, sum Y >= n-1". If one self-compatible class is used,
// a tree with degrees 1 <= d_i <= s_i exists iff sum min(s_i, n-1) >= 2(n-1). Anything else
// goes to a memoised leaf-attachment search (every tree can be grown leaf by leaf).
#include "orgmodel/connectivity.hpp"

#include <algorithm>
#include <set>
#include <vector>

#include "orgmodel/vocabulary.hpp"

namespace redplan::orgmodel {

std::map<Iri, std::uint32_t> interfaceSlots(const OrganizationModel& model, const Iri& agentType) {
  std::map<Iri, std::uint32_t> out;
  const Iri& base = model.interfaceBase.empty() ? vocab::kElectroMechanicalInterface : model.interfaceBase;
  auto it = model.agentTypes.find(agentType);
  if (it == model.agentTypes.end()) return out;
  for (const auto& [cls, n] : it->second.resources)
    if (n > 0 && model.isSubClassOf(cls, base)) out[cls] += n;
  return out;
}

bool interfacesCompatible(const OrganizationModel& model, const Iri& a, const Iri& b) {
  if (model.compatible.count({a, b})) return true;
  for (const auto& [x, y] : model.compatible)
    if (model.isSubClassOf(a, x) && model.isSubClassOf(b, y)) return true;
  return false;
}

namespace {

struct Search {
  // compat[i][j] over interface class indices
  std::vector<std::vector<bool>> compat;
  std::vector<std::vector<std::uint32_t>> typeSlots;  // per type index: slots per class index
  std::set<std::pair<std::vector<std::vector<std::uint32_t>>, std::vector<std::uint32_t>>> failed;

  // placed: remaining slots of placed agents that still have a free slot (sorted); remaining: per type
  bool grow(std::vector<std::vector<std::uint32_t>> placed, std::vector<std::uint32_t> remaining) {
    bool any = false;
    for (auto r : remaining) any = any || r > 0;
    if (!any) return true;
    std::sort(placed.begin(), placed.end());
    auto key = std::make_pair(placed, remaining);
    if (failed.count(key)) return false;
    for (std::size_t t = 0; t < remaining.size(); ++t) {
      if (remaining[t] == 0) continue;
      for (std::size_t h = 0; h < placed.size(); ++h) {
        if (h > 0 && placed[h] == placed[h - 1]) continue;  // same signature: symmetric
        for (std::size_t i = 0; i < compat.size(); ++i) {
          if (placed[h][i] == 0) continue;
          for (std::size_t j = 0; j < compat.size(); ++j) {
            if (typeSlots[t][j] == 0 || !compat[i][j]) continue;
            auto nextPlaced = placed;
            auto nextRemaining = remaining;
            --nextRemaining[t];
            --nextPlaced[h][i];
            auto child = typeSlots[t];
            --child[j];
            nextPlaced.push_back(child);
            std::vector<std::vector<std::uint32_t>> kept;
            for (auto& p : nextPlaced)
              if (std::any_of(p.begin(), p.end(), [](std::uint32_t v) { return v > 0; })) kept.push_back(p);
            if (grow(std::move(kept), std::move(nextRemaining))) return true;
          }
        }
      }
    }
    failed.insert(std::move(key));
    return false;
  }
};

}  // namespace

bool isConnectable(const OrganizationModel& model, const ModelPool& pool) {
  const ModelPool p = compact(pool);
  const std::uint32_t n = poolSize(p);
  if (n <= 1) return true;

  std::vector<Iri> classes;
  std::vector<std::map<Iri, std::uint32_t>> slots;
  std::vector<std::uint32_t> counts;
  for (const auto& [type, count] : p) {
    auto s = interfaceSlots(model, type);
    std::uint32_t total = 0;
    for (const auto& [cls, k] : s) {
      total += k;
      if (std::find(classes.begin(), classes.end(), cls) == classes.end()) classes.push_back(cls);
    }
    if (total == 0) return false;  // an agent without interfaces cannot be joined
    slots.push_back(std::move(s));
    counts.push_back(count);
  }
  const std::size_t k = classes.size();
  std::vector<std::vector<bool>> compat(k, std::vector<bool>(k, false));
  for (std::size_t i = 0; i < k; ++i)
    for (std::size_t j = 0; j < k; ++j) compat[i][j] = interfacesCompatible(model, classes[i], classes[j]);
  auto slotSum = [&](const Iri& cls, bool capDegree) {
    std::uint64_t sum = 0;
    for (std::size_t t = 0; t < slots.size(); ++t) {
      auto it = slots[t].find(cls);
      if (it == slots[t].end()) continue;
      std::uint64_t v = it->second;
      if (capDegree) v = std::min<std::uint64_t>(v, n - 1);
      sum += v * counts[t];
    }
    return sum;
  };

  if (k == 1) {
    if (!compat[0][0]) return false;
    return slotSum(classes[0], true) >= 2ull * (n - 1);
  }
  if (k == 2 && compat[0][1] && !compat[0][0] && !compat[1][1]) {
    return slotSum(classes[0], false) >= n - 1 && slotSum(classes[1], false) >= n - 1;
  }

  Search search;
  search.compat = compat;
  for (const auto& s : slots) {
    std::vector<std::uint32_t> v(k, 0);
    for (std::size_t i = 0; i < k; ++i) {
      auto it = s.find(classes[i]);
      if (it != s.end()) v[i] = it->second;
    }
    search.typeSlots.push_back(v);
  }
  for (std::size_t root = 0; root < counts.size(); ++root) {
    auto remaining = counts;
    --remaining[root];
    if (search.grow({search.typeSlots[root]}, remaining)) return true;
  }
  return false;
}

}  // namespace redplan::orgmodel
