// SPDX-License-Identifier: BSD-3-Clause
// The start timepoints of a mission (docs/semantics-notes.md M1): the minimal elements of the
// order that the <, <=, =, >=, > relations (file and implied) force. Computed in cp/mission, left
// of the temporal network, because agents' start locations are part of the Mission value.
#pragma once

#include <cstddef>
#include <vector>

#include "cp/mission/mission.hpp"

namespace redplan::cp {

/// minimal[t] != 0 iff every timepoint forced before-or-equal to t is also forced after-or-equal
/// to it (t is in a source component of the "<=" graph). `distinct`/`universal` do not order.
[[nodiscard]] std::vector<char> minimalTimepoints(std::size_t count, const std::vector<TemporalRelation>& relations);

}  // namespace redplan::cp
