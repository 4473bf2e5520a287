// SPDX-License-Identifier: BSD-3-Clause
// redplan public API, everything at once (docs/embedding.md):
//   redplan/instance.hpp     mission + organisation model -> model instance
//   redplan/model.hpp        the mission as a Gecode space, redplan's branchings
//   redplan/plan.hpp         plan of a solved space, independent verification
//   redplan/propagators.hpp  the custom propagators' post functions, for a host's own variables
#pragma once

#include "redplan/instance.hpp"
#include "redplan/model.hpp"
#include "redplan/plan.hpp"
#include "redplan/propagators.hpp"
