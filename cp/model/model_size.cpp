// SPDX-License-Identifier: BSD-3-Clause
// estimateModelSize: see model_size.hpp.
#include "cp/model/model_size.hpp"

#include <fmt/format.h>

#include "cp/model/model_instance.hpp"

namespace redplan::cp {

ModelSize estimateModelSize(const ModelInstance& in) {
  ModelSize s;
  const auto agents = static_cast<std::int64_t>(in.agents.size());
  const auto layers = static_cast<std::int64_t>(in.layerOrder.size());
  s.positions = agents * layers;
  s.assignments = static_cast<std::int64_t>(in.requirements.size()) * agents;
  const auto perType = in.agentsPerType();
  for (const auto& c : in.constraints) {
    using Kind = ModelCardinalityConstraint::Kind;
    if (c.kind != Kind::MinAccess && c.kind != Kind::MaxAccess) continue;
    const auto ofType = c.type >= 0 && c.type < static_cast<int>(perType.size())
                            ? perType[static_cast<std::size_t>(c.type)]
                            : 0;
    s.accessArrivals += static_cast<std::int64_t>(ofType) * std::max<std::int64_t>(0, layers - 1);
  }
  return s;
}

std::string describe(const ModelSize& s, const ModelInstance& in) {
  return fmt::format("{} position variables ({} agents x {} layers), {} assignment booleans ({} requirements x {} "
                     "agents), {} access arrivals",
                     s.positions, in.agents.size(), in.layerOrder.size(), s.assignments, in.requirements.size(),
                     in.agents.size(), s.accessArrivals);
}

}  // namespace redplan::cp
