// SPDX-License-Identifier: BSD-3-Clause
// Running a shell command from a test: its stdout and exit code. Tests that run the redplan
// executable use test/redplan_process.hpp, which builds on this.
#pragma once

#include <doctest/doctest.h>
#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace redplan::test {

/// Output of a shell command (stdout only; redirect stderr in the command) and its exit code.
struct ShellRun {
  int code = -1;    ///< exit status, -1 if the command did not exit normally
  std::string out;  ///< everything it wrote to stdout
};

inline ShellRun runShell(const std::string& command) {
  ShellRun r;
  FILE* p = popen(command.c_str(), "r");
  REQUIRE(p != nullptr);
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof buf, p)) r.out.append(buf, n);
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace redplan::test
