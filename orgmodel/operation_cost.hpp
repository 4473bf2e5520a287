// SPDX-License-Identifier: BSD-3-Clause
// Operation cost (paper: ocost(A,t) = sum over members of P x t) and simple motion estimates
// (travel time at nominal velocity, linear position along a straight leg).
#pragma once

#include <array>

#include "common/strong_id.hpp"
#include "orgmodel/agent_pool.hpp"
#include "orgmodel/organization_model.hpp"

namespace redplan::orgmodel {

/// Energy used by all members of the pool while operating for `duration`: sum count x P x t [kWh].
[[nodiscard]] Energy operationCost(const OrganizationModel& model, const ModelPool& pool, Duration duration);
/// Energy of one atomic agent of the type over `duration` [kWh].
[[nodiscard]] Energy operationCost(const OrganizationModel& model, const Iri& agentType, Duration duration);
/// distance / composite velocity [s]; +infinity if the pool does not move (velocity 0).
[[nodiscard]] Duration travelTime(const OrganizationModel& model, const ModelPool& pool, Distance distance);
/// Position after `elapsed` seconds moving from `from` towards `to` at the pool's velocity
/// (stops at `to`). Coordinates in metres.
[[nodiscard]] std::array<double, 3> linearPosition(const OrganizationModel& model, const ModelPool& pool,
                                                   const std::array<double, 3>& from,
                                                   const std::array<double, 3>& to, Duration elapsed);

}  // namespace redplan::orgmodel
