// SPDX-License-Identifier: BSD-3-Clause
// Child processes with limits (bench_process.hpp). The exec error travels through a close-on-exec
// pipe, the usual way to tell "exec failed" from "the program exited 127".
#include "app/bench_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <fstream>
#include <string>
#include <thread>

namespace redplan::app::bench {

double nowSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

namespace {
/// VmPeak of a running process in MiB (0 when unreadable, e.g. already a zombie).
double vmPeakMb(int pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string key;
  while (in >> key) {
    if (key == "VmPeak:") {
      double kb = 0;
      in >> kb;
      return kb / 1024.0;
    }
    in.ignore(4096, '\n');
  }
  return 0;
}
}  // namespace

ProcessPool::~ProcessPool() { killAll(); }

void ProcessPool::start(int tag, const std::vector<std::string>& argv, const std::string& stdoutFile,
                        const std::string& stderrFile, const ProcessLimits& limits) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  int pipefd[2];
  if (pipe2(pipefd, O_CLOEXEC) != 0) {
    failedStarts_.push_back({tag, ProcessOutcome{errno}});
    return;
  }
  const pid_t parent = getpid();
  const double t0 = nowSeconds();
  const pid_t pid = fork();
  if (pid < 0) {
    close(pipefd[0]);
    close(pipefd[1]);
    failedStarts_.push_back({tag, ProcessOutcome{errno}});
    return;
  }
  if (pid == 0) {
    // Child: only async-signal-safe calls until exec.
    close(pipefd[0]);
    setpgid(0, 0);                          // own group: the wall kill reaches its children too
    prctl(PR_SET_PDEATHSIG, SIGKILL);       // a killed campaign leaves no orphan runs
    if (getppid() != parent) _exit(127);
    const int out = open(stdoutFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = open(stderrFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (out >= 0) dup2(out, 1);
    if (err >= 0) dup2(err, 2);
    const int devnull = open("/dev/null", O_RDONLY);
    if (devnull >= 0) dup2(devnull, 0);
    rlimit core{0, 0};
    setrlimit(RLIMIT_CORE, &core);
    if (limits.memoryMb > 0) {
      const rlim_t bytes = static_cast<rlim_t>(limits.memoryMb) << 20;
      rlimit as{bytes, bytes};
      setrlimit(RLIMIT_AS, &as);
    }
    execv(args[0], args.data());
    const int e = errno;
    (void)!write(pipefd[1], &e, sizeof e);
    _exit(127);
  }
  close(pipefd[1]);
  int e = 0;
  const ssize_t n = read(pipefd[0], &e, sizeof e);  // EOF (0) when exec succeeded
  close(pipefd[0]);
  children_.push_back({tag, pid, t0, limits, false, n == static_cast<ssize_t>(sizeof e) ? e : 0});
}

std::vector<ProcessPool::Finished> ProcessPool::poll(double waitSeconds) {
  std::vector<Finished> done;
  done.swap(failedStarts_);
  const double until = nowSeconds() + waitSeconds;
  while (true) {
    const double now = nowSeconds();
    for (std::size_t i = 0; i < children_.size();) {
      Child& c = children_[i];
      if (c.limits.wallSeconds > 0 && !c.wallKilled && now - c.started > c.limits.wallSeconds) {
        kill(-c.pid, SIGKILL);
        kill(c.pid, SIGKILL);
        c.wallKilled = true;
      }
      int status = 0;
      rusage ru{};
      const pid_t r = wait4(c.pid, &status, WNOHANG, &ru);
      if (r != c.pid) {
        c.vmPeakMb = std::max(c.vmPeakMb, vmPeakMb(c.pid));
        ++i;
        continue;
      }
      if (c.wallKilled || WIFSIGNALED(status)) kill(-c.pid, SIGKILL);  // leftovers of the group
      ProcessOutcome o;
      o.execErrno = c.execErrno;
      o.exited = WIFEXITED(status);
      o.exitCode = o.exited ? WEXITSTATUS(status) : -1;
      o.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
      o.wallKilled = c.wallKilled;
      o.wallSeconds = nowSeconds() - c.started;
      o.cpuSeconds = static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
                     1e-6 * static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
      o.peakMb = static_cast<double>(ru.ru_maxrss) / 1024.0;
      o.vmPeakMb = c.vmPeakMb;
      done.push_back({c.tag, o});
      children_.erase(children_.begin() + static_cast<std::ptrdiff_t>(i));
    }
    if (!done.empty() || children_.empty() || nowSeconds() >= until) return done;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

void ProcessPool::killAll() {
  for (const auto& c : children_) {
    kill(-c.pid, SIGKILL);
    kill(c.pid, SIGKILL);
  }
  for (const auto& c : children_) {
    int status = 0;
    waitpid(c.pid, &status, 0);
  }
  children_.clear();
}

}  // namespace redplan::app::bench
