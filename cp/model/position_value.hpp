// SPDX-License-Identifier: BSD-3-Clause
// The value order of a position variable, shared by every brancher on positions (the model's
// default branching, search/'s layer-major order and both route branchers): stay where the agent
// was at the previous layer (a cheap plan mostly waits: energy counts the horizon, not the
// distance), else the location nearest to it (short legs keep the temporal constraints
// satisfiable). Branching x = v / x != v on it is complete whatever v is.
#pragma once

#include <gecode/int.hh>

#include <limits>

namespace redplan::cp {

/// Stay at `prev` if `x` still holds it; else the value of `x` nearest to `prev` in `distance`
/// (row-major locations x locations, any unit; ties: the lower index). Without a previous
/// location (prev < 0) or without a table (distance == nullptr: the layer-major orders, which
/// were measured with "else the smallest"), the smallest value.
inline int stayElseNearest(const Gecode::Int::IntView& x, int prev, const int* distance, int locations) {
  if (prev < 0) return x.min();
  if (x.in(prev)) return prev;
  if (distance == nullptr) return x.min();
  int best = x.min();
  int bestDist = std::numeric_limits<int>::max();
  for (Gecode::Int::ViewValues<Gecode::Int::IntView> v(x); v(); ++v) {
    const int d = (prev < locations && v.val() >= 0 && v.val() < locations) ? distance[prev * locations + v.val()]
                                                                            : std::numeric_limits<int>::max() - 1;
    if (d < bestDist) {
      bestDist = d;
      best = v.val();
    }
  }
  return best;
}

}  // namespace redplan::cp
