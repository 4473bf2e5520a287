// SPDX-License-Identifier: BSD-3-Clause
// Per-model query cache (see model_queries.hpp). Each method looks up its cache under the
// mutex, computes outside it on a miss (queries are pure functions of the immutable model),
// and stores the answer; a race only computes the same value twice.
#include "orgmodel/model_queries.hpp"

#include <stdexcept>

#include "orgmodel/connectivity.hpp"
#include "orgmodel/mobility.hpp"
#include "orgmodel/saturation_bound.hpp"

namespace redplan::orgmodel {

ModelQueries::ModelQueries(std::shared_ptr<const OrganizationModel> model) : model_(std::move(model)) {
  if (!model_) throw std::invalid_argument("ModelQueries: null model");
}

namespace {
template <class Map, class Key, class Compute>
auto cached(std::mutex& mutex, std::size_t& hits, Map& map, const Key& key, Compute&& compute) {
  {
    std::lock_guard lock(mutex);
    auto it = map.find(key);
    if (it != map.end()) {
      ++hits;
      return it->second;
    }
  }
  auto value = compute();
  std::lock_guard lock(mutex);
  return map.emplace(key, std::move(value)).first->second;
}
}  // namespace

Requirement ModelQueries::requirement(const std::set<Iri>& functionalities) const {
  return cached(mutex_, hits_, requirements_, functionalities,
                [&] { return requirementOf(*model_, functionalities); });
}

bool ModelQueries::efficacy(const ModelPool& pool, const std::set<Iri>& functionalities) const {
  const ModelPool p = compact(pool);
  return cached(mutex_, hits_, efficacy_, std::make_pair(p, functionalities),
                [&] { return orgmodel::support(*model_, p, requirement(functionalities)) >= 1.0; });
}

double ModelQueries::support(const ModelPool& pool, const Iri& functionality) const {
  return orgmodel::support(*model_, pool, requirement({functionality}));
}

std::uint32_t ModelQueries::saturationBound(const Iri& functionality, const Iri& agentType) const {
  return cached(mutex_, hits_, bounds_, std::make_pair(functionality, agentType),
                [&] { return orgmodel::saturationBound(*model_, functionality, agentType); });
}

ModelPool ModelQueries::saturationBound(const std::set<Iri>& functionalities, const ModelPool& pool) const {
  ModelPool out;
  for (const auto& [type, count] : pool) {
    if (count == 0) continue;
    std::uint32_t b = 0;
    for (const auto& f : functionalities) b = std::max(b, saturationBound(f, type));
    b = std::min(b, count);
    if (b > 0) out.emplace(type, b);
  }
  return out;
}

bool ModelQueries::isConnectable(const ModelPool& pool) const {
  const ModelPool p = compact(pool);
  return cached(mutex_, hits_, connectable_, p, [&] { return orgmodel::isConnectable(*model_, p); });
}

bool ModelQueries::isMobile(const ModelPool& pool) const {
  const ModelPool p = compact(pool);
  return cached(mutex_, hits_, mobile_, p, [&] { return orgmodel::isMobile(*model_, p); });
}

bool ModelQueries::isMobileType(const Iri& agentType) const {
  return cached(mutex_, hits_, mobileType_, agentType, [&] { return orgmodel::isMobileType(*model_, agentType); });
}

AgentProperties ModelQueries::properties(const ModelPool& pool) const {
  const ModelPool p = compact(pool);
  return cached(mutex_, hits_, properties_, p, [&] { return compositeProperties(*model_, p); });
}

std::uint32_t ModelQueries::transportLimit(const Iri& carrier, const Iri& target) const {
  return cached(mutex_, hits_, limits_, std::make_pair(carrier, target),
                [&] { return orgmodel::transportLimit(*model_, carrier, target); });
}

CoalitionResult ModelQueries::coalitionStructure(const ModelPool& pool, const CoalitionOptions& options) const {
  const ModelPool p = compact(pool);
  return cached(mutex_, hits_, coalitions_, std::make_tuple(p, options.checkCapacity, options.checkClassLimits),
                [&] { return findCoalitionStructure(*model_, p, options); });
}

std::vector<ModelPool> ModelQueries::minimalCompositions(const ModelPool& pool, const std::set<Iri>& functionalities,
                                                         const MappingOptions& options) const {
  const ModelPool p = compact(pool);
  return cached(mutex_, hits_, compositions_,
                std::make_tuple(p, functionalities, options.applySaturationBound, options.neighbourhood),
                [&] { return orgmodel::minimalCompositions(*model_, p, functionalities, options); });
}

ReliabilityResult ModelQueries::reliability(const ModelPool& pool, const Requirement& requirement,
                                            const ReliabilityOptions& options) const {
  return orgmodel::reliability(*model_, pool, requirement, options);
}

std::size_t ModelQueries::cacheHits() const {
  std::lock_guard lock(mutex_);
  return hits_;
}

}  // namespace redplan::orgmodel
