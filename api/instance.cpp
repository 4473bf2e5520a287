// SPDX-License-Identifier: BSD-3-Clause
// loadMission / buildInstance of the public API: the same stages as `redplan solve` (app/).
#include "redplan/instance.hpp"

#include "cp/mission/mission_reader.hpp"

namespace redplan {

cp::ModelInstanceResult buildInstance(std::shared_ptr<const cp::Mission> mission, const PlannerOptions& options) {
  return cp::buildModelInstance(std::move(mission), options.model);
}

Loaded loadMission(const LoadRequest& request) {
  Loaded out;
  cp::LoadOptions load;
  load.om = request.om;
  load.catalog = orgmodel::Catalog::fromEnvironment();
  load.catalog.searchPath.insert(load.catalog.searchPath.begin(), request.omPath.begin(), request.omPath.end());
  load.mission.metric = request.options.model.semantics.distance;
  auto loaded = cp::loadMission(request.mission, load);
  out.diagnostics = loaded.diagnostics;
  if (!loaded.mission) return out;
  out.mission = loaded.mission;
  auto built = buildInstance(out.mission, request.options);
  out.diagnostics.append(built.diagnostics);
  out.instance = built.instance;
  return out;
}

}  // namespace redplan
