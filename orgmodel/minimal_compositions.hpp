// SPDX-License-Identifier: BSD-3-Clause
// Minimal supporting compositions ("functionality mapping"): for a functionality (or a set)
// the sub-pools of a given pool that have efficacy, are physically connectable and from which no
// single agent can be removed without losing that. Bounded mode enumerates only within the
// functional saturation bound (plus up to `neighbourhood` helper agents for connectivity), the
// unbounded mode lists every supporting connectable sub-pool (no minimality), as upstream.
#pragma once

#include <cstdint>
#include <map>
#include <set>
#include <vector>

#include "orgmodel/agent_pool.hpp"
#include "orgmodel/organization_model.hpp"
#include "orgmodel/saturation_bound.hpp"

namespace redplan::orgmodel {

/// How compositions are searched.
struct MappingOptions {
  bool applySaturationBound = true;  ///< bounded (minimal) vs unbounded (every supporting sub-pool)
  std::uint32_t neighbourhood = 3;   ///< max helper agents added to make a candidate connectable
};

/// Functionality -> its supporting compositions, each list sorted.
using FunctionalityMapping = std::map<Iri, std::vector<ModelPool>>;

/// efficacy(pool,F) and connectable, and removing any one agent loses one of the two.
[[nodiscard]] bool isMinimal(const OrganizationModel& model, const ModelPool& pool,
                             const std::set<Iri>& functionalities);
/// Compositions for the set F jointly, within `pool`.
[[nodiscard]] std::vector<ModelPool> minimalCompositions(const OrganizationModel& model, const ModelPool& pool,
                                                         const std::set<Iri>& functionalities,
                                                         const MappingOptions& options = {});
/// Compositions per functionality, within `pool`.
[[nodiscard]] FunctionalityMapping functionalityMapping(const OrganizationModel& model, const ModelPool& pool,
                                                        const std::set<Iri>& functionalities,
                                                        const MappingOptions& options = {});
/// Every functionality of the model (all subclasses of Functionality in model.functionalities).
[[nodiscard]] std::set<Iri> allFunctionalities(const OrganizationModel& model);
/// Resource support of F from a mapping: maxCompositions over f in F of mapping[f] (empty if some
/// f has no composition). With `boundedPool` set, keep only minimal pools within the saturation
/// bound of F over that pool (upstream's bounded resource support).
[[nodiscard]] std::vector<ModelPool> resourceSupport(const OrganizationModel& model,
                                                     const FunctionalityMapping& mapping,
                                                     const std::set<Iri>& functionalities,
                                                     const ModelPool* boundedPool = nullptr);
/// Resource support of constrained functionalities: each composition scaled by its scaling
/// factor (dropped if 0 or if the scaled pool exceeds `pool`), then combined as above.
[[nodiscard]] std::vector<ModelPool> resourceSupport(const OrganizationModel& model,
                                                     const FunctionalityMapping& mapping,
                                                     const std::vector<ConstrainedFunctionality>& functionalities,
                                                     const ModelPool& pool);
/// Functionalities of `mapping` with some composition that is a sub-pool of `query`.
[[nodiscard]] std::set<Iri> supportedFunctionalities(const FunctionalityMapping& mapping, const ModelPool& query);

}  // namespace redplan::orgmodel
