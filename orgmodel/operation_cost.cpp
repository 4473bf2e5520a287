// SPDX-License-Identifier: BSD-3-Clause
// Operation cost and motion estimates (see operation_cost.hpp).
#include "orgmodel/operation_cost.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "orgmodel/agent_properties.hpp"

namespace redplan::orgmodel {

namespace {
constexpr double kJoulePerKwh = 3.6e6;
}

Energy operationCost(const OrganizationModel& model, const ModelPool& pool, Duration duration) {
  double watts = 0.0;
  for (const auto& [type, count] : pool) watts += count * atomicProperties(model, type).powerConsumption;
  return Energy{watts * duration.value / kJoulePerKwh};
}

Energy operationCost(const OrganizationModel& model, const Iri& agentType, Duration duration) {
  return operationCost(model, ModelPool{{agentType, 1}}, duration);
}

Duration travelTime(const OrganizationModel& model, const ModelPool& pool, Distance distance) {
  if (distance.value <= 0.0) return Duration{0.0};
  const double v = compositeProperties(model, pool).velocity;
  if (v <= 0.0) return Duration{std::numeric_limits<double>::infinity()};
  return Duration{distance.value / v};
}

std::array<double, 3> linearPosition(const OrganizationModel& model, const ModelPool& pool,
                                     const std::array<double, 3>& from, const std::array<double, 3>& to,
                                     Duration elapsed) {
  const double dx = to[0] - from[0], dy = to[1] - from[1], dz = to[2] - from[2];
  const double length = std::sqrt(dx * dx + dy * dy + dz * dz);
  if (length <= 0.0) return from;
  const double v = compositeProperties(model, pool).velocity;
  const double travelled = std::min(length, std::max(0.0, v * elapsed.value));
  const double k = travelled / length;
  return {from[0] + k * dx, from[1] + k * dy, from[2] + k * dz};
}

}  // namespace redplan::orgmodel
