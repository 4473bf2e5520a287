// SPDX-License-Identifier: BSD-3-Clause
// Which requirements can overlap in time, and the maximal groups that can all overlap. Two
// requirements [a,b] and [c,d] can overlap unless b < c or d < a holds in every plan (closed
// intervals: sharing a timepoint counts as overlap, since an agent cannot be at two locations at
// that instant). Overlapping requirements at different locations are mutually exclusive for an
// agent (semantics §3.3); the solver's pool constraints are posted per maximal clique.
#pragma once

#include <vector>

#include "common/strong_id.hpp"
#include "cp/mission/mission.hpp"
#include "cp/temporal/temporal_network.hpp"

namespace redplan::cp {

/// Overlap relation of a mission's requirements.
class RequirementOverlap {
 public:
  /// Compute from the temporal network; at most `cliqueCap` maximal cliques are enumerated.
  [[nodiscard]] static RequirementOverlap compute(const Mission& mission, const TemporalNetwork& network,
                                                  std::size_t cliqueCap = 100000);

  /// Whether the two requirements' intervals can intersect in some plan (true for a == b).
  [[nodiscard]] bool canOverlap(RequirementId a, RequirementId b) const { return at(a, b); }
  /// canOverlap and at different locations: no agent may serve both.
  [[nodiscard]] bool mutuallyExclusive(RequirementId a, RequirementId b) const {
    return a != b && at(a, b) && differentLocation_[a.index() * n_ + b.index()];
  }
  /// Maximal cliques of the overlap graph (each sorted; list in lexicographic order).
  [[nodiscard]] const std::vector<std::vector<RequirementId>>& cliques() const { return cliques_; }
  /// Whether enumeration stopped at the cap.
  [[nodiscard]] bool truncated() const { return truncated_; }
  [[nodiscard]] std::size_t size() const { return n_; }  ///< number of requirements

 private:
  bool at(RequirementId a, RequirementId b) const { return overlap_[a.index() * n_ + b.index()] != 0; }
  std::size_t n_ = 0;
  std::vector<char> overlap_, differentLocation_;
  std::vector<std::vector<RequirementId>> cliques_;
  bool truncated_ = false;
};

}  // namespace redplan::cp
