// SPDX-License-Identifier: BSD-3-Clause
// redplan public API: the custom propagators, each with its Gecode-style post function (argument
// checks; propagators::ArgumentError on misuse), usable on a host's own variables in any
// Gecode::Home. The same post functions are behind redplan's model and fzn-redplan's globals.
//   compositionSupport  linear support rows over the agent counts of one requirement
//   reliabilityBound    r = floor(K * R(n, [ts, te])) of a composition (exponential, Weibull, constant)
//   transportCapacity   per-leg carried demand within carrier capacity between two layers
//   energyBound         e = floor(scale * sum(power * used) * H)
//   legTiming           a layer gap holds every leg (travel plus reconfiguration)
//   routePresence       an assigned agent is at its requirement's location while it lasts
//   layerDistance       travel between requirements of one agent bounds the durations
//   flowFeasibility     the immobile agents can be carried as a multi-commodity flow
//   nogoodCheck         a shared store of learnt nogoods over position and assignment variables
#pragma once

#include "propagators/argument_error.hpp"
#include "propagators/composition_support.hpp"
#include "propagators/energy_bound.hpp"
#include "propagators/flow_feasibility.hpp"
#include "propagators/layer_distance.hpp"
#include "propagators/leg_timing.hpp"
#include "propagators/nogood_store.hpp"
#include "propagators/reliability_bound.hpp"
#include "propagators/route_presence.hpp"
#include "propagators/transport_capacity.hpp"
