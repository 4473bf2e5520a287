// SPDX-License-Identifier: BSD-3-Clause
// Functional saturation bound FSB(f,m) (semantics §1): beyond FSB instances of type m, more
// copies add only redundancy, not support. Bounds prune the search for minimal compositions
// and cap per-requirement cardinalities in the solver. Property constraints (e.g.
// TransportProvider with transportCapacity >= 30) scale a bound by the number of copies needed.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include "orgmodel/agent_pool.hpp"
#include "orgmodel/organization_model.hpp"

namespace redplan::orgmodel {

/// FSB(f,m) = ceil(max over classes c with avail(m,c) > 0 of req(f,c)/avail(m,c)); 0 if m
/// contributes to no class f requires.
[[nodiscard]] std::uint32_t saturationBound(const OrganizationModel& model, const Iri& functionality,
                                            const Iri& agentType);
/// Per type of `pool`: max over f in F of FSB(f,m), capped at the pool's count; zero entries dropped.
[[nodiscard]] ModelPool saturationBound(const OrganizationModel& model, const std::set<Iri>& functionalities,
                                        const ModelPool& pool);

/// A constraint on a numeric property of the agents that provide a functionality.
struct PropertyConstraint {
  enum class Op { Equal, Less, LessEqual, GreaterEqual, Greater };
  Iri property;          ///< data property IRI (e.g. vocab::kTransportCapacity)
  Op op = Op::GreaterEqual;
  double value = 0.0;    ///< in the property's unit
};

/// A functionality with property constraints ("TransportProvider with transportCapacity >= 30").
struct ConstrainedFunctionality {
  Iri functionality;                            ///< functionality IRI
  std::vector<PropertyConstraint> constraints;  ///< all must hold
};

/// Closed interval [lo, hi] of admissible values.
struct ValueInterval {
  double lo = 0.0;  ///< lower bound (clamped at 0)
  double hi = std::numeric_limits<double>::infinity();  ///< upper bound (+infinity if unbounded)
};

/// Intersection of the constraints on one property (lower bound clamped at 0; strict bounds are
/// treated as closed); nullopt if empty.
[[nodiscard]] std::optional<ValueInterval> mergeConstraints(const std::vector<PropertyConstraint>& constraints);
/// Smallest k >= 1 such that k copies of `pool` satisfy every constraint of `cf` (a property of
/// k copies is k times the pool's composite value); 0 if impossible (value 0, or above an upper bound).
[[nodiscard]] std::uint32_t scalingFactor(const OrganizationModel& model, const ModelPool& pool,
                                          const ConstrainedFunctionality& cf);
/// Saturation bound of constrained functionalities over a pool: per type max over cf of
/// FSB(f,m) x scalingFactor({m: FSB}, cf) (not capped by the pool: it says how many would be needed).
[[nodiscard]] ModelPool saturationBound(const OrganizationModel& model,
                                        const std::vector<ConstrainedFunctionality>& functionalities,
                                        const ModelPool& pool);

}  // namespace redplan::orgmodel
