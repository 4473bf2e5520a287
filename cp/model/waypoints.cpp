// SPDX-License-Identifier: BSD-3-Clause
// Waypoint layers as extra, unnamed timepoints between consecutive timepoint layers (waypoints.hpp).
#include "cp/model/waypoints.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "cp/model/timepoint_order.hpp"

namespace redplan::cp {

int lastStartLayer(const ModelInstance& in) {
  int last = 0;
  for (const auto& r : in.requirements) last = std::max(last, in.layerOf(r.from));
  return last;
}

std::shared_ptr<const ModelInstance> withWaypoints(std::shared_ptr<const ModelInstance> base, int perGap) {
  if (perGap <= 0 || !base) return base;
  ModelInstance in = *base;
  if (in.missionTimepoints < 0) in.missionTimepoints = static_cast<int>(in.timepoints.size());
  const TimepointOrder order = timepointOrderOf(*base);  // classes of equal timepoints (gap 0)
  const int lastStart = lastStartLayer(*base);
  std::vector<int> layers;
  const auto& old = base->layerOrder;
  for (std::size_t k = 0; k < old.size(); ++k) {
    layers.push_back(old[k]);
    if (k + 1 >= old.size() || static_cast<int>(k) >= lastStart) continue;
    const int a = old[k], b = old[k + 1];
    if (order.classOf[static_cast<std::size_t>(a)] == order.classOf[static_cast<std::size_t>(b)]) continue;
    int prev = a;
    for (int i = 0; i < perGap; ++i) {
      const int w = static_cast<int>(in.timepoints.size());
      in.timepoints.push_back(fmt::format("~waypoint {}.{}", k, i + 1));
      in.relations.push_back({prev, ModelRelation::Kind::LessEqual, w});
      layers.push_back(w);
      prev = w;
    }
    in.relations.push_back({prev, ModelRelation::Kind::LessEqual, b});
  }
  in.layerOrder = std::move(layers);
  in.waypointsPerGap = perGap;
  in.horizonMax = in.options.horizonMaxSeconds > 0 ? in.options.horizonMaxSeconds : 0;  // derived again for the new layers
  return finalizeInstance(std::move(in));
}

}  // namespace redplan::cp
