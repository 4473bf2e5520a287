// SPDX-License-Identifier: BSD-3-Clause
// Waypoint layers (docs/design/model.md, "Several legs per gap"): free layers between two
// consecutive timepoint layers, whose times are not tied to any mission timepoint, so that an
// agent can make several legs between two timepoints (a rover ferrying three base camps in two
// trips). They are extra timepoints of the ModelInstance, after the mission's own ones, that no
// plan names: the Gecode model needs no change, and extractPlan writes only mission timepoints.
#pragma once

#include <memory>

#include "cp/model/model_instance.hpp"

namespace redplan::cp {

/// A copy of `in` with `perGap` waypoint layers in every gap between two layers of different
/// timepoint classes before the last layer at which a requirement starts (later legs never help
/// a plan: docs/design/model.md, lemma "lone mover"). The horizon bound is derived again for the
/// larger number of layers unless the user fixed it. perGap = 0 returns `in` unchanged.
[[nodiscard]] std::shared_ptr<const ModelInstance> withWaypoints(std::shared_ptr<const ModelInstance> in, int perGap);

/// The last layer at which some requirement starts (its `from` timepoint).
[[nodiscard]] int lastStartLayer(const ModelInstance& in);

}  // namespace redplan::cp
