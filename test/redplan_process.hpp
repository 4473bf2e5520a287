// SPDX-License-Identifier: BSD-3-Clause
// Running the built `redplan` executable from a test: stdout captured, stderr discarded.
#pragma once

#include <string>

#include "test/shell_run.hpp"
#include "test_paths.hpp"

namespace redplan::test {

using ProcessRun = ShellRun;  ///< exit code and stdout of one run

/// Run `redplan <args>` (args are passed to the shell as written).
inline ProcessRun runRedplanQuiet(const std::string& args) {
  return runShell(kRedplanExe.string() + " " + args + " 2>/dev/null");
}

}  // namespace redplan::test
