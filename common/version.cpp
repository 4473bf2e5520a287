// SPDX-License-Identifier: BSD-3-Clause
#include "common/version.hpp"

#ifndef REDPLAN_VERSION
#define REDPLAN_VERSION "0.1.0"
#endif

namespace redplan {
const char* versionString() { return REDPLAN_VERSION; }
}  // namespace redplan
