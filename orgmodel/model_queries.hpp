// SPDX-License-Identifier: BSD-3-Clause
// ModelQueries: one object per loaded model that answers the organisation-model queries and
// caches repeated ones (connectivity, mobility, coalition structures, compositions, bounds).
// No global state: two models never share a cache; nothing is written to disk. Thread-safe
// (one mutex), so parallel search workers may share one instance.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <tuple>
#include <utility>
#include <vector>

#include "orgmodel/agent_pool.hpp"
#include "orgmodel/agent_properties.hpp"
#include "orgmodel/coalition.hpp"
#include "orgmodel/minimal_compositions.hpp"
#include "orgmodel/organization_model.hpp"
#include "orgmodel/reliability.hpp"
#include "orgmodel/support.hpp"

namespace redplan::orgmodel {

/// Cached queries over one immutable model.
class ModelQueries {
 public:
  /// `model` must not be null.
  explicit ModelQueries(std::shared_ptr<const OrganizationModel> model);

  /// The model queried.
  [[nodiscard]] const OrganizationModel& model() const { return *model_; }
  /// Shared handle of the model.
  [[nodiscard]] const std::shared_ptr<const OrganizationModel>& modelPtr() const { return model_; }

  /// Flattened requirement of a set (cached).
  [[nodiscard]] Requirement requirement(const std::set<Iri>& functionalities) const;
  /// efficacy(pool, F) (cached).
  [[nodiscard]] bool efficacy(const ModelPool& pool, const std::set<Iri>& functionalities) const;
  /// support(pool, f).
  [[nodiscard]] double support(const ModelPool& pool, const Iri& functionality) const;
  /// FSB(f, m) (cached).
  [[nodiscard]] std::uint32_t saturationBound(const Iri& functionality, const Iri& agentType) const;
  /// Saturation bound of a set over a pool.
  [[nodiscard]] ModelPool saturationBound(const std::set<Iri>& functionalities, const ModelPool& pool) const;
  /// isConnectable(pool) (cached).
  [[nodiscard]] bool isConnectable(const ModelPool& pool) const;
  /// isMobile(pool) (cached).
  [[nodiscard]] bool isMobile(const ModelPool& pool) const;
  /// isMobileType(type) (cached).
  [[nodiscard]] bool isMobileType(const Iri& agentType) const;
  /// compositeProperties(pool) (cached).
  [[nodiscard]] AgentProperties properties(const ModelPool& pool) const;
  /// transportLimit(carrier, target) (cached).
  [[nodiscard]] std::uint32_t transportLimit(const Iri& carrier, const Iri& target) const;
  /// findCoalitionStructure(pool) with the given options (cached per options).
  [[nodiscard]] CoalitionResult coalitionStructure(const ModelPool& pool, const CoalitionOptions& options = {}) const;
  /// minimalCompositions(pool, F) (cached per options).
  [[nodiscard]] std::vector<ModelPool> minimalCompositions(const ModelPool& pool, const std::set<Iri>& functionalities,
                                                           const MappingOptions& options = {}) const;
  /// reliability(pool, requirement, options) (not cached; cheap).
  [[nodiscard]] ReliabilityResult reliability(const ModelPool& pool, const Requirement& requirement,
                                              const ReliabilityOptions& options = {}) const;

  /// Number of answers served from the caches so far (for tests and statistics).
  [[nodiscard]] std::size_t cacheHits() const;

 private:
  std::shared_ptr<const OrganizationModel> model_;
  mutable std::mutex mutex_;
  mutable std::size_t hits_ = 0;
  mutable std::map<std::set<Iri>, Requirement> requirements_;
  mutable std::map<std::pair<ModelPool, std::set<Iri>>, bool> efficacy_;
  mutable std::map<std::pair<Iri, Iri>, std::uint32_t> bounds_;
  mutable std::map<ModelPool, bool> connectable_;
  mutable std::map<ModelPool, bool> mobile_;
  mutable std::map<Iri, bool> mobileType_;
  mutable std::map<ModelPool, AgentProperties> properties_;
  mutable std::map<std::pair<Iri, Iri>, std::uint32_t> limits_;
  mutable std::map<std::tuple<ModelPool, bool, bool>, CoalitionResult> coalitions_;
  mutable std::map<std::tuple<ModelPool, std::set<Iri>, bool, std::uint32_t>, std::vector<ModelPool>> compositions_;
};

}  // namespace redplan::orgmodel
