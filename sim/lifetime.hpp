// SPDX-License-Identifier: BSD-3-Clause
// Sampling a component's failure time from its failure model (orgmodel::FailureModel). Written
// independently of orgmodel::survivalProbability, which it is meant to check: the samplers invert
// the distribution functions directly (docs/simulation.md, "Sampling").
#pragma once

#include <limits>

#include "orgmodel/organization_model.hpp"
#include "sim/random_stream.hpp"

namespace redplan::sim {

inline constexpr double kNever = std::numeric_limits<double>::infinity();  ///< a component that never fails

/// Failure time [s since mission start] of a component of model `model` that is known to work at
/// time `age`, drawn from the distribution conditioned on survival to `age`:
/// exponential: age + E/lambda; Weibull: eta * ((age/eta)^beta + E)^(1/beta), E ~ Exp(1).
/// A constant model (failure probability p, no time structure) fails with probability p at a time
/// uniform in [age, windowEnd], else never.
[[nodiscard]] double sampleFailureTime(const orgmodel::FailureModel& model, double age, double windowEnd,
                                       RandomStream& rng);

/// The simulator's own probability that a component working at `ts` still works at `te`
/// (S(te)/S(ts); the constant model: 1 - p), used only to weight a fractional redundancy group
/// (docs/simulation.md, "Fractional n/r").
[[nodiscard]] double intervalSurvival(const orgmodel::FailureModel& model, double ts, double te);

}  // namespace redplan::sim
