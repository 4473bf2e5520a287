// SPDX-License-Identifier: BSD-3-Clause
// FlowCheckMode: when the transport flow check runs (propagators/flow_feasibility.hpp). A header
// of its own, without Gecode, so that the model options (cp/model/model_options.hpp) name the
// same enum the propagator reads.
#pragma once

#include <array>

#include "common/enum_names.hpp"

namespace redplan::propagators {

/// When the transport flow is checked.
enum class FlowCheckMode {
  Off,     ///< never (only the per-leg aggregate, propagators/transport_capacity.hpp)
  Leaves,  ///< exact integral flow once every mobile position and immobile assignment is fixed
  Lp,      ///< Leaves, plus the LP relaxation once the assignments are fixed (at mobile fixings)
};

/// Option names of the modes (model.flow-check).
inline constexpr std::array<EnumName<FlowCheckMode>, 3> kFlowCheckModeNames{{
    {FlowCheckMode::Off, "off"}, {FlowCheckMode::Leaves, "leaves"}, {FlowCheckMode::Lp, "lp"}}};

}  // namespace redplan::propagators
