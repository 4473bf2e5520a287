// SPDX-License-Identifier: BSD-3-Clause
// Coalition feasibility (see coalition.hpp).
//
// Carrying is checked in aggregate: total transport demand of the immobile members against the
// mobile members' total capacity, and per limited class the number of immobile members of that
// class against the carriers' summed limits (a carrier without a limit on the class contributes
// its capacity). With unit demands and nested limit classes (TransTerrA: Actor > BulkyAgent)
// this equals the existence of an assignment of carried agents to carriers.
#include "orgmodel/coalition.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "orgmodel/agent_properties.hpp"
#include "orgmodel/mobility.hpp"

namespace redplan::orgmodel {

bool canCarry(const OrganizationModel& model, const ModelPool& group, const CoalitionOptions& options) {
  if (!options.checkCapacity && !options.checkClassLimits) return true;
  double demand = 0.0, capacity = 0.0;
  std::vector<std::pair<Iri, std::uint32_t>> carried, carriers;
  for (const auto& [type, count] : group) {
    if (count == 0) continue;
    if (isMobileType(model, type)) {
      carriers.emplace_back(type, count);
      capacity += count * atomicProperties(model, type).transportCapacity;
    } else {
      carried.emplace_back(type, count);
      demand += count * atomicProperties(model, type).transportDemand;
    }
  }
  if (carried.empty()) return true;
  if (carriers.empty()) return false;
  if (options.checkCapacity && demand > capacity + 1e-9) return false;
  if (options.checkClassLimits) {
    std::set<Iri> limited;
    for (const auto& [type, count] : carriers) {
      auto it = model.agentTypes.find(type);
      if (it == model.agentTypes.end()) continue;
      for (const auto& [cls, n] : it->second.transportLimits) limited.insert(cls);
    }
    for (const auto& cls : limited) {
      std::uint64_t members = 0;
      for (const auto& [type, count] : carried)
        if (model.isSubClassOf(type, cls)) members += count;
      if (members == 0) continue;
      std::uint64_t room = 0;
      for (const auto& [type, count] : carriers) {
        const auto& limits = model.agentTypes.at(type).transportLimits;
        auto it = limits.find(cls);
        const double tcap = std::max(0.0, atomicProperties(model, type).transportCapacity);
        const std::uint64_t own = it != limits.end() ? std::min<std::uint64_t>(it->second, static_cast<std::uint64_t>(tcap + 1e-9))
                                                      : static_cast<std::uint64_t>(tcap + 1e-9);
        room += own * count;
      }
      if (members > room) return false;
    }
  }
  return true;
}

bool isFeasibleCoalition(const OrganizationModel& model, const ModelPool& group, const CoalitionOptions& options) {
  return isMobile(model, group) && canCarry(model, group, options);
}

namespace {

struct Partitioner {
  const OrganizationModel& model;
  const CoalitionOptions& options;
  std::map<ModelPool, bool> groupOk;
  std::set<ModelPool> failed;

  bool ok(const ModelPool& g) {
    auto it = groupOk.find(g);
    if (it != groupOk.end()) return it->second;
    const bool v = isFeasibleCoalition(model, g, options);
    groupOk.emplace(g, v);
    return v;
  }

  bool solve(const ModelPool& remaining, std::vector<ModelPool>& out) {
    if (remaining.empty()) return true;
    if (failed.count(remaining)) return false;
    if (ok(remaining)) {
      out.push_back(remaining);
      return true;
    }
    // The rarest type must be in some group: branch over the groups containing one of it.
    auto anchor = std::min_element(remaining.begin(), remaining.end(),
                                   [](const auto& a, const auto& b) { return a.second < b.second; })->first;
    auto candidates = subPools(remaining);
    // larger groups first: fewer levels before a structure is found
    std::stable_sort(candidates.begin(), candidates.end(),
                     [](const ModelPool& a, const ModelPool& b) { return poolSize(a) > poolSize(b); });
    for (const auto& g : candidates) {
      if (!g.count(anchor) || g == remaining) continue;
      if (!ok(g)) continue;
      ModelPool rest;
      for (const auto& [type, count] : remaining) {
        auto it = g.find(type);
        const std::uint32_t left = count - (it == g.end() ? 0 : it->second);
        if (left > 0) rest.emplace(type, left);
      }
      out.push_back(g);
      if (solve(rest, out)) return true;
      out.pop_back();
    }
    failed.insert(remaining);
    return false;
  }
};

}  // namespace

CoalitionResult findCoalitionStructure(const OrganizationModel& model, const ModelPool& pool,
                                       const CoalitionOptions& options) {
  CoalitionResult result;
  const ModelPool p = compact(pool);
  if (p.empty()) {
    result.feasible = true;
    return result;
  }
  Partitioner part{model, options, {}, {}};
  result.feasible = part.solve(p, result.coalitions);
  if (!result.feasible) result.coalitions.clear();
  return result;
}

}  // namespace redplan::orgmodel
