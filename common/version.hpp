// SPDX-License-Identifier: BSD-3-Clause
#pragma once

namespace redplan {
/// Version string of this build (CMake project version).
const char* versionString();
}  // namespace redplan
