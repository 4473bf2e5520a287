// SPDX-License-Identifier: BSD-3-Clause
// Reliability (probability of survival) of a general agent for a requirement (semantics §1):
// R(A,F) = prod_i rsub(req_i, avl_i, p_i), rsub(r,n,p) = 1-(1-p^r)^(n/r) if n >= r else 0.
// p_i is a constant, or the conditional survival S(te)/S(ts) of the component class's failure
// model (constant, exponential, Weibull) over the requirement's interval.
#pragma once

#include <cstdint>
#include <optional>
#include <set>
#include <vector>

#include "common/strong_id.hpp"
#include "orgmodel/agent_pool.hpp"
#include "orgmodel/organization_model.hpp"
#include "orgmodel/support.hpp"

namespace redplan::orgmodel {

/// rsub(r,n,p) = 1-(1-p^r)^(n/r) if n >= r (and r > 0), else 0; r = 0 gives 1.
[[nodiscard]] double rsub(std::uint32_t required, double available, double survival);
/// Survival of one component over [ts,te] (seconds since mission start): Constant 1-p; Exponential
/// exp(-lambda(te-ts)); Weibull S(te)/S(ts) with S(t) = exp(-(t/eta)^beta). te < ts is treated as te = ts.
[[nodiscard]] double survivalProbability(const FailureModel& failure, Duration ts, Duration te);

/// How survival probabilities are chosen.
struct ReliabilityOptions {
  std::optional<double> constantSurvival;  ///< if set, every component survives with this probability (--survival)
  Duration start{0.0};                     ///< interval start [s]
  Duration end{0.0};                       ///< interval end [s]
  /// Model for classes without a failure model in the organisation model (and no ancestor with one);
  /// upstream's default Weibull(eta = 36000 s, beta = 1).
  FailureModel defaultModel{FailureModel::Kind::Weibull, 0.0, 0.0, 36000.0, 1.0, {}};
  /// false (semantics §1): avl_i counts every instance of class i or a subclass, so one instance
  /// may count for two requirements (a Camera for "Camera" and for "Sensor"). true (upstream):
  /// each instance serves one requirement; the most specific requirement classes take theirs first.
  bool exclusiveInstances = false;
};

/// One factor of the product.
struct ReliabilityTerm {
  Iri component;            ///< required component class
  std::uint32_t required = 0;   ///< req_i
  std::uint32_t available = 0;  ///< avl_i (subclass-aware, summed over members)
  double survival = 1.0;    ///< p_i
  double value = 1.0;       ///< rsub(req_i, avl_i, p_i)
};

/// R(A,F) with its factors.
struct ReliabilityResult {
  double value = 1.0;                  ///< product of the terms' values
  std::vector<ReliabilityTerm> terms;  ///< one per required class, ordered by IRI
};

/// The failure model that applies to a component class: its own, else that of its nearest
/// ancestor that has one (IRI order among equals), else nullptr.
[[nodiscard]] const FailureModel* failureModelOf(const OrganizationModel& model, const Iri& componentClass);
/// R(A, requirement).
[[nodiscard]] ReliabilityResult reliability(const OrganizationModel& model, const ModelPool& pool,
                                            const Requirement& requirement, const ReliabilityOptions& options = {});
/// R(A, F) with F's flattened requirement.
[[nodiscard]] ReliabilityResult reliability(const OrganizationModel& model, const ModelPool& pool,
                                            const std::set<Iri>& functionalities,
                                            const ReliabilityOptions& options = {});

}  // namespace redplan::orgmodel
