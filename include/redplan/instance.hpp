// SPDX-License-Identifier: BSD-3-Clause
// redplan public API (docs/embedding.md): from a mission file and an organisation model to the
// immutable model instance that post() turns into constraints. The instance holds everything the
// model and the propagators read (flat integer tables, travel times, admissible compositions), so
// a host can post it into as many spaces as it likes; it is shared, never copied, by clones.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "common/diagnostic.hpp"
#include "cp/mission/mission.hpp"
#include "cp/model/model_instance.hpp"
#include "search/planner_options.hpp"

namespace redplan {

using ModelInstance = cp::ModelInstance;
using PlannerOptions = search::PlannerOptions;

/// What to load: the mission file, the organisation model and the options (the same table as
/// `redplan solve`; only options.model shapes the instance, options.search the branchings).
struct LoadRequest {
  std::filesystem::path mission;                 ///< TemPl mission XML
  std::string om;                                ///< organisation model file or IRI ("" = the mission's own)
  std::vector<std::filesystem::path> omPath;     ///< directories searched first for ontology files
  PlannerOptions options;                        ///< defaults = `redplan solve`'s defaults
};

/// The loaded mission and its model instance, or null pointers plus the errors.
struct Loaded {
  std::shared_ptr<const cp::Mission> mission;         ///< the validated mission (verifier input)
  std::shared_ptr<const ModelInstance> instance;      ///< what post() reads
  Diagnostics diagnostics;                            ///< every stage's errors and warnings
  [[nodiscard]] bool ok() const { return instance != nullptr; }
};

/// Read and validate the mission, resolve its organisation model (LoadRequest::omPath, then
/// REDPLAN_ONTOLOGY_PATH, then the bundled models) and build the model instance, exactly as
/// `redplan solve` does. Bad input is reported in diagnostics, never thrown.
[[nodiscard]] Loaded loadMission(const LoadRequest& request);

/// Build the model instance of an already loaded mission under `options` (options.model, which
/// holds the flow options too), as `redplan solve` does. Errors in the result's diagnostics.
[[nodiscard]] cp::ModelInstanceResult buildInstance(std::shared_ptr<const cp::Mission> mission,
                                                    const PlannerOptions& options);

}  // namespace redplan
