// SPDX-License-Identifier: BSD-3-Clause
// Running the built `redplan` executable from a test, the one way CLI tests do it.
// runRedplan("solve m.xml --json") runs it through /bin/sh (arguments written as on a command
// line) with stdout and stderr captured separately and returns the exit code (or the signal that
// ended it) and the wall time; startRedplan / finish do the same in two steps, so a test can
// signal the running process. Captures go to per-process temporary files (ctest -j runs test
// cases in parallel). runRedplanQuiet: stdout and exit code only, stderr discarded.
#pragma once

#include <doctest/doctest.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include "test/shell_run.hpp"
#include "test_paths.hpp"

namespace redplan::test {

using ProcessRun = ShellRun;  ///< exit code and stdout of one run

/// Run `redplan <args>` (args are passed to the shell as written), stderr discarded.
inline ProcessRun runRedplanQuiet(const std::string& args) {
  return runShell(kRedplanExe.string() + " " + args + " 2>/dev/null");
}


/// What a run of the executable produced.
struct CliRun {
  int code = -1;       ///< exit status, or -1 if a signal ended it
  int signal = 0;      ///< the signal that ended it, or 0
  std::string out;     ///< stdout
  std::string err;     ///< stderr
  double seconds = 0;  ///< wall time from start to exit
};

/// A started run (see startRedplan).
struct CliProcess {
  pid_t pid = -1;
  std::filesystem::path outFile, errFile;
  std::chrono::steady_clock::time_point started;
};

/// A fresh path in the temporary directory, unique per process and call; nothing is created.
inline std::filesystem::path tempPath(const std::string& name) {
  static std::atomic<int> counter{0};
  return std::filesystem::temp_directory_path() /
         ("redplan_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) + "_" + name);
}

inline std::string readFile(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Start `redplan <args>` (a shell command line; the shell is replaced by redplan, so signals
/// sent to pid reach it).
inline CliProcess startRedplan(const std::string& args) {
  CliProcess p;
  p.outFile = tempPath("stdout.txt");
  p.errFile = tempPath("stderr.txt");
  const std::string cmd = "exec " + kRedplanExe.string() + " " + args + " >" + p.outFile.string() + " 2>" +
                          p.errFile.string();
  p.started = std::chrono::steady_clock::now();
  p.pid = ::fork();
  REQUIRE(p.pid >= 0);
  if (p.pid == 0) {
    ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  return p;
}

/// Wait for a started run to end and collect what it wrote.
inline CliRun finish(const CliProcess& p) {
  int status = 0;
  REQUIRE(::waitpid(p.pid, &status, 0) == p.pid);
  CliRun r;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - p.started).count();
  if (WIFEXITED(status)) r.code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  r.out = readFile(p.outFile);
  r.err = readFile(p.errFile);
  std::filesystem::remove(p.outFile);
  std::filesystem::remove(p.errFile);
  return r;
}

/// Run `redplan <args>` to the end.
inline CliRun runRedplan(const std::string& args) { return finish(startRedplan(args)); }

/// A path quoted for the shell command lines above (single quotes; paths here have none).
inline std::string quoted(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

}  // namespace redplan::test
