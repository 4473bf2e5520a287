// SPDX-License-Identifier: BSD-3-Clause
// Running the built `redplan` executable from a test: stdout captured, stderr discarded.
#pragma once

#include <doctest/doctest.h>

#include <cstdio>
#include <string>
#include <sys/wait.h>

#include "test_paths.hpp"

namespace redplan::test {

/// Exit code and stdout of one run.
struct ProcessRun {
  int code = -1;    ///< exit status (-1 if killed by a signal)
  std::string out;  ///< everything written to stdout
};

/// Run `redplan <args>` (args are passed to the shell as written).
inline ProcessRun runRedplanQuiet(const std::string& args) {
  const std::string cmd = kRedplanExe.string() + " " + args + " 2>/dev/null";
  ProcessRun r;
  FILE* p = popen(cmd.c_str(), "r");
  REQUIRE(p != nullptr);
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof buf, p)) r.out.append(buf, n);
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace redplan::test
