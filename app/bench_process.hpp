// SPDX-License-Identifier: BSD-3-Clause
// Isolated child processes for `redplan bench`, in the manner of runsolver and benchexec: each
// run is fork/exec'd into its own process group with an address-space limit (RLIMIT_AS), no core
// files, a parent-death signal, and a wall-clock kill of the whole group; the parent reads the
// exit status and the peak resident memory from wait4's rusage, and samples the peak address
// space (VmPeak, what RLIMIT_AS bounds) from /proc while the child runs. A crash, a hang or an
// out-of-memory ends one run, never the campaign.
#pragma once

#include <string>
#include <vector>

namespace redplan::app::bench {

/// Limits of one child.
struct ProcessLimits {
  double wallSeconds = 0;   ///< kill the process group after this (0 = never)
  long long memoryMb = 0;   ///< RLIMIT_AS in MiB (0 = none)
};

/// How a child ended.
struct ProcessOutcome {
  int execErrno = 0;        ///< errno of a failed execv (0: it started)
  bool exited = false;      ///< normal exit (then exitCode is valid)
  int exitCode = -1;        ///< exit status
  int signal = 0;           ///< terminating signal (0 if none)
  bool wallKilled = false;  ///< killed by the wall-clock limit
  double wallSeconds = 0;   ///< elapsed wall time
  double cpuSeconds = 0;    ///< user + system time
  double peakMb = 0;        ///< peak resident set size (ru_maxrss) in MiB
  double vmPeakMb = 0;      ///< peak address space (VmPeak) last seen while it ran, MiB (a lower bound)
};

/// Runs up to N children at once; `poll` reaps finished ones and enforces wall limits.
class ProcessPool {
 public:
  /// One finished child: the tag given to start() and its outcome.
  struct Finished {
    int tag;                 ///< caller's identifier
    ProcessOutcome outcome;  ///< how it ended
  };
  ProcessPool() = default;
  ProcessPool(const ProcessPool&) = delete;
  ProcessPool& operator=(const ProcessPool&) = delete;
  ~ProcessPool();  ///< kills whatever still runs

  /// Start `argv[0]` with `argv`, stdout/stderr to the given files (truncated). A failed exec
  /// is reported by the next poll() as an outcome with execErrno set.
  void start(int tag, const std::vector<std::string>& argv, const std::string& stdoutFile,
             const std::string& stderrFile, const ProcessLimits& limits);
  /// Wait up to `waitSeconds` for at least one child to end; returns those that ended.
  std::vector<Finished> poll(double waitSeconds);
  /// Children still running.
  [[nodiscard]] int running() const { return static_cast<int>(children_.size()); }
  /// SIGKILL every child's process group and reap them.
  void killAll();

 private:
  struct Child {
    int tag;
    int pid;
    double started;
    ProcessLimits limits;
    bool wallKilled = false;
    int execErrno = 0;
    double vmPeakMb = 0;
  };
  std::vector<Child> children_;
  std::vector<Finished> failedStarts_;
};

/// Monotonic seconds.
double nowSeconds();

}  // namespace redplan::app::bench
