// SPDX-License-Identifier: BSD-3-Clause
// Wilson score interval (statistics.hpp).
#include "sim/statistics.hpp"

#include <algorithm>
#include <cmath>

namespace redplan::sim {

std::pair<double, double> wilsonInterval(std::size_t successes, std::size_t runs, double z) {
  if (runs == 0) return {0.0, 1.0};
  const double n = static_cast<double>(runs);
  const double p = static_cast<double>(successes) / n;
  const double z2 = z * z;
  const double centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
  const double half = z / (1.0 + z2 / n) * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
  // at 0 or all successes the bound is exactly 0 or 1 (the formula gives it up to rounding)
  const double low = successes == 0 ? 0.0 : std::max(0.0, centre - half);
  const double high = successes == runs ? 1.0 : std::min(1.0, centre + half);
  return {low, high};
}

}  // namespace redplan::sim
