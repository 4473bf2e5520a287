// SPDX-License-Identifier: BSD-3-Clause
// Instance: the derived, immutable structure that the model, the verifier and the analyser share
// (conventions §2): the mission, its temporal network (timepoint order, earliest/latest times)
// and the requirement overlap relation with its maximal cliques. Creating one is the last
// validation step: a mission whose temporal constraints cannot hold yields no Instance.
#pragma once

#include <filesystem>
#include <memory>

#include "common/diagnostic.hpp"
#include "cp/mission/mission.hpp"
#include "cp/mission/mission_reader.hpp"
#include "cp/temporal/overlap.hpp"
#include "cp/temporal/temporal_network.hpp"

namespace redplan::cp {

/// Options of the derived structure.
struct InstanceOptions {
  TemporalOptions temporal;  ///< min-activity etc.
};

class Instance;
/// An instance, or none plus the errors of every stage (reading, mission, temporal).
struct InstanceResult {
  std::shared_ptr<const Instance> instance;  ///< null iff diagnostics has errors
  Diagnostics diagnostics;                   ///< all stages, in order
};

/// Mission + temporal network + overlap.
class Instance {
 public:
  /// Derive from a valid mission.
  [[nodiscard]] static InstanceResult create(std::shared_ptr<const Mission> mission,
                                             const InstanceOptions& options = {});

  [[nodiscard]] const Mission& mission() const { return *mission_; }                          ///< the mission
  [[nodiscard]] const std::shared_ptr<const Mission>& missionPtr() const { return mission_; }  ///< shared handle
  [[nodiscard]] const TemporalNetwork& temporal() const { return *temporal_; }                 ///< timepoints
  [[nodiscard]] const RequirementOverlap& overlap() const { return overlap_; }                 ///< requirement pairs
  [[nodiscard]] const InstanceOptions& options() const { return options_; }

 private:
  Instance() = default;
  std::shared_ptr<const Mission> mission_;
  std::optional<TemporalNetwork> temporal_;
  RequirementOverlap overlap_;
  InstanceOptions options_;
};

/// Read a mission file, validate it and derive the instance: the one call subcommands use.
[[nodiscard]] InstanceResult loadInstance(const std::filesystem::path& file, const LoadOptions& load,
                                          const InstanceOptions& options = {});

}  // namespace redplan::cp
