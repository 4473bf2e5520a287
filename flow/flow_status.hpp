// SPDX-License-Identifier: BSD-3-Clause
// The outcome of an LP, a MIP or a flow problem. Outcomes are values, not exceptions: an
// infeasible network is an ordinary answer; a backend that gives up is NumericalFailure.
#pragma once

#include <string_view>

namespace redplan::flow {

/// What a solve call established about the model (never "the call crashed").
enum class FlowStatus {
  Optimal,          ///< an optimal solution (integral if integrality was asked) is available
  Infeasible,       ///< proved: no (integral) solution exists
  Unbounded,        ///< proved: the objective is unbounded below
  NumericalFailure, ///< the backend gave up (numerical trouble, limit, internal error)
};

/// (Not named toString: doctest finds that by ADL and expects its own String.)
/// "optimal", "infeasible", "unbounded" or "numerical-failure".
[[nodiscard]] constexpr std::string_view statusName(FlowStatus s) {
  switch (s) {
    case FlowStatus::Optimal: return "optimal";
    case FlowStatus::Infeasible: return "infeasible";
    case FlowStatus::Unbounded: return "unbounded";
    case FlowStatus::NumericalFailure: return "numerical-failure";
  }
  return "numerical-failure";
}

}  // namespace redplan::flow
