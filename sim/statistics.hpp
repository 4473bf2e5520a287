// SPDX-License-Identifier: BSD-3-Clause
// Binomial confidence intervals for observed success frequencies.
#pragma once

#include <cstddef>
#include <utility>

namespace redplan::sim {

/// Normal quantiles of the two-sided 95 % and 99 % intervals.
inline constexpr double kZ95 = 1.959963984540054;
inline constexpr double kZ99 = 2.5758293035489004;

/// Wilson score interval [low, high] of a success probability from `successes` of `runs` at
/// normal quantile z. Chosen over the normal (Wald) interval because it stays inside [0, 1] and
/// keeps its coverage for frequencies near 0 or 1, where the predicted reliabilities of
/// well-planned requirements lie. runs = 0 gives [0, 1].
[[nodiscard]] std::pair<double, double> wilsonInterval(std::size_t successes, std::size_t runs, double z);

}  // namespace redplan::sim
