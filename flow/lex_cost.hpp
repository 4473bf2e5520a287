// SPDX-License-Identifier: BSD-3-Clause
// A lexicographic cost (primary, secondary): the fast path minimises the secondary objective
// among primary optima in one pass, since shortest-path algorithms only need an ordered group.
// Comparison tolerates rounding in the primary part so that sums of equal costs compare equal.
#pragma once

#include <cmath>

namespace redplan::flow {

/// A pair of costs ordered lexicographically.
struct LexCost {
  double primary = 0.0;    ///< compared first
  double secondary = 0.0;  ///< breaks primary ties
  constexpr LexCost operator+(LexCost o) const { return {primary + o.primary, secondary + o.secondary}; }
  constexpr LexCost operator-(LexCost o) const { return {primary - o.primary, secondary - o.secondary}; }
  constexpr LexCost operator*(double k) const { return {primary * k, secondary * k}; }
};

/// Relative tolerance under which two primary (or secondary) costs count as equal.
inline constexpr double kLexTolerance = 1e-9;

/// Whether a and b are equal within kLexTolerance (relative to their magnitude).
[[nodiscard]] inline bool nearlyEqual(double a, double b) {
  return std::fabs(a - b) <= kLexTolerance * (1.0 + std::fabs(a) + std::fabs(b));
}

/// Lexicographic a < b, with tolerance.
[[nodiscard]] inline bool lexLess(LexCost a, LexCost b) {
  if (!nearlyEqual(a.primary, b.primary)) return a.primary < b.primary;
  if (!nearlyEqual(a.secondary, b.secondary)) return a.secondary < b.secondary;
  return false;
}

}  // namespace redplan::flow
