// SPDX-License-Identifier: BSD-3-Clause
// Instance creation and the one-call loader (see instance.hpp).
#include "cp/temporal/instance.hpp"

namespace redplan::cp {

InstanceResult Instance::create(std::shared_ptr<const Mission> mission, const InstanceOptions& options) {
  InstanceResult out;
  if (!mission) {
    out.diagnostics.error({}, "no mission to derive an instance from");
    return out;
  }
  auto net = TemporalNetwork::build(*mission, options.temporal);
  out.diagnostics.append(net.diagnostics);
  if (!net.network) return out;
  std::shared_ptr<Instance> inst(new Instance());
  inst->mission_ = std::move(mission);
  inst->temporal_.emplace(std::move(*net.network));
  inst->overlap_ = RequirementOverlap::compute(*inst->mission_, *inst->temporal_);
  inst->options_ = options;
  out.instance = std::move(inst);
  return out;
}

InstanceResult loadInstance(const std::filesystem::path& file, const LoadOptions& load,
                            const InstanceOptions& options) {
  InstanceResult out;
  auto loaded = loadMission(file, load);
  out.diagnostics.append(loaded.diagnostics);
  if (!loaded.mission) return out;
  auto created = Instance::create(loaded.mission, options);
  out.diagnostics.append(created.diagnostics);
  out.instance = created.instance;
  return out;
}

}  // namespace redplan::cp
