// SPDX-License-Identifier: BSD-3-Clause
// Minimal supporting compositions and resource support (see minimal_compositions.hpp).
//
// Efficacy of many candidate pools is checked against one requirement, so each type's
// availability per required class is computed once and candidates are integer dot products.
#include "orgmodel/minimal_compositions.hpp"

#include <algorithm>

#include "orgmodel/connectivity.hpp"
#include "orgmodel/support.hpp"

namespace redplan::orgmodel {

namespace {

// Efficacy and connectivity of candidate pools for one fixed functionality set.
class Evaluator {
 public:
  Evaluator(const OrganizationModel& model, const std::set<Iri>& functionalities)
      : model_(model), empty_(functionalities.empty()) {
    for (const auto& [cls, n] : requirementOf(model, functionalities)) required_.emplace_back(cls, n);
  }

  bool efficacy(const ModelPool& pool) {
    if (empty_) return true;
    std::vector<std::uint64_t> sum(required_.size(), 0);
    for (const auto& [type, count] : pool) {
      const auto& a = perType(type);
      for (std::size_t i = 0; i < a.size(); ++i) sum[i] += static_cast<std::uint64_t>(a[i]) * count;
    }
    for (std::size_t i = 0; i < required_.size(); ++i)
      if (sum[i] < required_[i].second) return false;
    return true;
  }

  bool connectable(const ModelPool& pool) {
    auto it = connectable_.find(pool);
    if (it != connectable_.end()) return it->second;
    const bool v = isConnectable(model_, pool);
    connectable_.emplace(pool, v);
    return v;
  }

  bool good(const ModelPool& pool) { return !pool.empty() && efficacy(pool) && connectable(pool); }

  bool minimal(const ModelPool& pool) {
    if (!good(pool)) return false;
    for (const auto& [type, count] : pool) {
      ModelPool smaller = pool;
      if (count == 1) smaller.erase(type);
      else smaller[type] = count - 1;
      if (good(smaller)) return false;
    }
    return true;
  }

 private:
  const std::vector<std::uint32_t>& perType(const Iri& type) {
    auto it = avail_.find(type);
    if (it != avail_.end()) return it->second;
    std::vector<std::uint32_t> a;
    const ModelPool one{{type, 1}};
    for (const auto& [cls, n] : required_) a.push_back(availability(model_, one, cls));
    return avail_.emplace(type, std::move(a)).first->second;
  }

  const OrganizationModel& model_;
  bool empty_;
  std::vector<std::pair<Iri, std::uint32_t>> required_;
  std::map<Iri, std::vector<std::uint32_t>> avail_;
  std::map<ModelPool, bool> connectable_;
};

// Sub-pools of `pool` with at most `maxSize` agents, smallest first (includes the empty pool).
std::vector<ModelPool> smallAdditions(const ModelPool& pool, std::uint32_t maxSize) {
  std::vector<ModelPool> out{ModelPool{}};
  for (const auto& p : subPools(pool))
    if (poolSize(p) <= maxSize) out.push_back(p);
  std::stable_sort(out.begin(), out.end(),
                   [](const ModelPool& a, const ModelPool& b) { return poolSize(a) < poolSize(b); });
  return out;
}

std::vector<ModelPool> compositionsFor(const OrganizationModel& model, const ModelPool& poolIn,
                                       const std::set<Iri>& functionalities, const MappingOptions& options) {
  const ModelPool pool = compact(poolIn);
  Evaluator eval(model, functionalities);
  std::set<ModelPool> found;
  if (!options.applySaturationBound) {
    for (const auto& c : subPools(pool))
      if (eval.good(c)) found.insert(c);
    return {found.begin(), found.end()};
  }
  const ModelPool bound = saturationBound(model, functionalities, pool);
  // Helpers for connectivity come from what the bound leaves over.
  ModelPool rest;
  for (const auto& [type, count] : pool) {
    auto it = bound.find(type);
    const std::uint32_t left = count - (it == bound.end() ? 0 : it->second);
    if (left > 0) rest.emplace(type, left);
  }
  std::vector<ModelPool> helpers;
  bool helpersBuilt = false;
  for (const auto& c : subPools(bound)) {
    if (!eval.efficacy(c)) continue;
    if (eval.connectable(c)) {
      if (eval.minimal(c)) found.insert(c);
      continue;
    }
    if (options.neighbourhood == 0) continue;
    if (!helpersBuilt) {
      helpers = smallAdditions(rest, options.neighbourhood);
      helpersBuilt = true;
    }
    for (const auto& d : helpers) {
      if (d.empty()) continue;
      const ModelPool candidate = poolSum(c, d);
      if (eval.minimal(candidate)) found.insert(candidate);
    }
  }
  return {found.begin(), found.end()};
}

}  // namespace

bool isMinimal(const OrganizationModel& model, const ModelPool& pool, const std::set<Iri>& functionalities) {
  Evaluator eval(model, functionalities);
  return eval.minimal(compact(pool));
}

std::vector<ModelPool> minimalCompositions(const OrganizationModel& model, const ModelPool& pool,
                                           const std::set<Iri>& functionalities, const MappingOptions& options) {
  return compositionsFor(model, pool, functionalities, options);
}

FunctionalityMapping functionalityMapping(const OrganizationModel& model, const ModelPool& pool,
                                          const std::set<Iri>& functionalities, const MappingOptions& options) {
  FunctionalityMapping mapping;
  for (const auto& f : functionalities) mapping[f] = compositionsFor(model, pool, {f}, options);
  return mapping;
}

std::set<Iri> allFunctionalities(const OrganizationModel& model) {
  std::set<Iri> out;
  for (const auto& [iri, f] : model.functionalities) out.insert(iri);
  return out;
}

namespace {
std::vector<ModelPool> combine(const std::vector<std::vector<ModelPool>>& lists) {
  std::vector<ModelPool> acc;
  for (const auto& l : lists) {
    if (l.empty()) return {};
    acc = maxCompositions(acc, l);
  }
  return acc;
}
}  // namespace

std::vector<ModelPool> resourceSupport(const OrganizationModel& model, const FunctionalityMapping& mapping,
                                       const std::set<Iri>& functionalities, const ModelPool* boundedPool) {
  std::vector<std::vector<ModelPool>> lists;
  for (const auto& f : functionalities) {
    auto it = mapping.find(f);
    lists.push_back(it == mapping.end() ? std::vector<ModelPool>{} : it->second);
  }
  auto pools = combine(lists);
  if (!boundedPool) return pools;
  const ModelPool bound = saturationBound(model, functionalities, *boundedPool);
  std::vector<ModelPool> out;
  for (const auto& p : pools) {
    bool within = true;
    for (const auto& [type, count] : p) {
      auto it = bound.find(type);
      if (it != bound.end() && count > it->second) within = false;
    }
    if (within && isMinimal(model, p, functionalities)) out.push_back(p);
  }
  return out;
}

std::vector<ModelPool> resourceSupport(const OrganizationModel& model, const FunctionalityMapping& mapping,
                                       const std::vector<ConstrainedFunctionality>& functionalities,
                                       const ModelPool& pool) {
  std::vector<std::vector<ModelPool>> lists;
  for (const auto& cf : functionalities) {
    std::set<ModelPool> scaled;
    auto it = mapping.find(cf.functionality);
    if (it != mapping.end()) {
      for (const auto& p : it->second) {
        const std::uint32_t k = cf.constraints.empty() ? 1 : scalingFactor(model, p, cf);
        if (k == 0) continue;
        ModelPool q;
        for (const auto& [type, count] : p) q.emplace(type, count * k);
        if (isSubPool(q, pool)) scaled.insert(q);
      }
    }
    lists.emplace_back(scaled.begin(), scaled.end());
  }
  return combine(lists);
}

std::set<Iri> supportedFunctionalities(const FunctionalityMapping& mapping, const ModelPool& query) {
  std::set<Iri> out;
  for (const auto& [f, pools] : mapping)
    for (const auto& p : pools)
      if (!p.empty() && isSubPool(p, query)) {
        out.insert(f);
        break;
      }
  return out;
}

}  // namespace redplan::orgmodel
