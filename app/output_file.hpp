// SPDX-License-Identifier: BSD-3-Clause
// Output files are checked before long work starts (a solve of the whole time limit must not end
// in "cannot write"): checkOutputFile tries what the atomic writer (cp::writeFileAtomically) will
// do, creating and removing a file in the target directory.
#pragma once

#include <filesystem>

#include "common/diagnostic.hpp"

namespace redplan::app {

/// Can `file` be written later? False, with one error naming the file and the reason (missing
/// directory, a directory given as the file, no write permission), if not. An empty path is fine.
bool checkOutputFile(const std::filesystem::path& file, Diagnostics& diags);

}  // namespace redplan::app
