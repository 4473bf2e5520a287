// SPDX-License-Identifier: BSD-3-Clause
// Campaign execution and merging (bench_run.hpp). One thread drives a ProcessPool: solve runs
// start while fewer than -j children run, a finished solve with a plan queues its verify run
// (started before any new solve, so plans are checked as they come), and every finished run
// becomes one line of results.jsonl at once, so a killed campaign loses only the runs in flight.
#include "app/bench_run.hpp"

#include <fmt/format.h>
#include <signal.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstring>
#include <deque>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <ostream>
#include <set>
#include <sstream>

#include "app/bench_process.hpp"
#include "app/bench_results.hpp"
#include "common/version.hpp"

namespace redplan::app::bench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

volatile sig_atomic_t gInterrupted = 0;
extern "C" void onSignal(int) { gInterrupted = 1; }

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// The first line of `text` containing `needle`, else its last non-empty line.
std::string telling(const std::string& text, const std::string& needle) {
  std::istringstream in(text);
  std::string line, last;
  while (std::getline(in, line)) {
    if (!needle.empty() && line.find(needle) != std::string::npos) return line;
    if (!line.empty() && line[0] != '[') last = line;  // skip progress lines
  }
  return last;
}

/// Whether the run's stderr tells of exhausted memory (std::bad_alloc, Gecode's heap, raptor,
/// the dynamic loader failing to map a library).
bool mentionsMemory(const std::string& err) {
  std::string lower = err;
  for (char& ch : lower) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  for (const char* s : {"bad_alloc", "memory exhausted", "out of memory", "cannot allocate memory",
                        "failed to map segment"})
    if (lower.find(s) != std::string::npos) return true;
  return false;
}

/// Whether a run that died ran out of memory: it says so, or its address space was seen
/// within 10 % of RLIMIT_AS (a segfault after an unchecked failed allocation says nothing).
bool outOfMemory(const std::string& err, const ProcessOutcome& o, long long limitMb) {
  return mentionsMemory(err) || (limitMb > 0 && o.vmPeakMb >= 0.9 * static_cast<double>(limitMb));
}

/// Per-run bookkeeping between the solve and the verify process.
struct Job {
  BenchRun run;
  json record;
  fs::path plan, out, err;
};

class CampaignRunner {
 public:
  CampaignRunner(const Campaign& c, const RunSettings& s, std::ostream& err) : c_(c), s_(s), log_(err) {}

  ExitCode run(std::vector<BenchRun> todo, std::size_t skipped);

 private:
  std::vector<std::string> solveArgv(const Job& j) const;
  void finishSolve(Job& j, const ProcessOutcome& o);
  void finishVerify(Job& j, const ProcessOutcome& o);
  void record(Job& j);

  const Campaign& c_;
  const RunSettings& s_;
  std::ostream& log_;
  std::ofstream results_;
  std::size_t done_ = 0, total_ = 0;
};

std::vector<std::string> CampaignRunner::solveArgv(const Job& j) const {
  std::vector<std::string> a = {c_.executable.empty() ? s_.selfExe : c_.executable, "solve", j.run.missionPath,
                                "--strategy", j.run.strategy, "--seed", std::to_string(j.run.seed),
                                "--psi-mobile", std::to_string(j.run.psiMobile), "--time-limit",
                                fmt::format("{}", c_.timeLimit), "--out", j.plan.string(), "--json"};
  if (!c_.optionsToml.empty()) {
    a.push_back("--config");
    a.push_back(fs::absolute(s_.dir / "options.toml").string());
  }
  for (const auto& d : c_.omPath) {
    a.push_back("--om-path");
    a.push_back(d);
  }
  return a;
}

/// Exit codes of a solve that ended normally (common/exit_codes.hpp): a plan (0, or 8 when it is
/// best only within named restrictions), no plan proved (1, or 9 within restrictions), a limit (3).
static bool isAnswer(int code) {
  for (ExitCode c : {ExitCode::Ok, ExitCode::NegativeResult, ExitCode::LimitNoPlan, ExitCode::RestrictedOptimal,
                     ExitCode::RestrictedInfeasible})
    if (code == static_cast<int>(c)) return true;
  return false;
}

/// Turn the solve process's outcome and output into the record's status, cause and figures.
void CampaignRunner::finishSolve(Job& j, const ProcessOutcome& o) {
  json& r = j.record;
  const std::string err = slurp(j.err);
  r["wall_s"] = o.wallSeconds;
  r["cpu_s"] = o.cpuSeconds;
  r["peak_mb"] = o.peakMb;
  r["vm_peak_mb"] = o.vmPeakMb;
  r["exit_code"] = o.exited ? json(o.exitCode) : json(nullptr);
  r["signal"] = o.signal != 0 ? json(o.signal) : json(nullptr);
  r["trace"] = json::array();
  r["plan"] = nullptr;
  r["verified"] = nullptr;
  for (const char* k : {"cost", "bound", "gap", "sat", "saf", "energy_kwh", "nodes", "fails", "restarts",
                        "time_to_first", "time_to_best"})
    r[k] = nullptr;
  std::string status, cause;
  const long long mem = c_.memoryLimitMb;
  if (o.execErrno != 0) {
    status = o.execErrno == ENOMEM ? "memout" : "error";
    cause = fmt::format("exec failed: {} (memory limit {} MB)", std::strerror(o.execErrno), mem);
  } else if (o.wallKilled) {
    status = "timeout";
    cause = fmt::format("killed after {:.1f} s wall-clock (time limit {} s + grace {} s)", o.wallSeconds,
                        c_.timeLimit, c_.killGrace);
  } else if (o.signal != 0 || !isAnswer(o.exitCode)) {
    // Died (signal, internal error, loader failure) or gave up on bad input for want of memory.
    const bool oom = outOfMemory(err, o, mem);
    if (o.exitCode == 2 && !oom) {
      status = "error";
      cause = telling(err, "error:");
    } else {
      status = oom ? "memout" : "crash";
      cause = o.signal != 0 ? fmt::format("signal {} ({})", o.signal, strsignal(o.signal))
                            : fmt::format("exit code {}", o.exitCode);
      const std::string said = telling(err, oom ? "emory" : "error");
      if (!said.empty()) cause += ": " + said;
      if (oom) cause += fmt::format(" (memory limit {} MB, address space seen {:.0f} MB)", mem, o.vmPeakMb);
    }
  } else {
    const auto summary = json::parse(slurp(j.out), nullptr, false);
    if (summary.is_discarded() || !summary.is_object() || !summary.contains("status")) {
      status = "error";
      cause = "solve printed no JSON summary";
    } else {
      status = summary["status"].get<std::string>();
      r["bound"] = summary.value("bound", json(nullptr));
      r["gap"] = summary.value("gap", json(nullptr));
      if (summary.contains("trace")) r["trace"] = summary["trace"];
      const json& se = summary.value("search", json::object());
      for (const char* k : {"nodes", "fails", "restarts", "time_to_first", "time_to_best"})
        r[k] = se.value(k, json(nullptr));
      const json& plan = summary.value("plan", json(nullptr));
      if (plan.is_object() && plan.contains("cost")) {
        const json& cost = plan["cost"];
        r["cost"] = cost.value("cost", json(nullptr));
        for (const char* k : {"sat", "saf", "energy_kwh"}) r[k] = cost.value(k, json(nullptr));
        if (fs::exists(j.plan)) r["plan"] = fs::relative(j.plan, s_.dir).string();
      }
    }
  }
  r["status"] = status;
  r["cause"] = cause.empty() ? json(nullptr) : json(cause);
}

void CampaignRunner::finishVerify(Job& j, const ProcessOutcome& o) {
  j.record["verified"] = o.exited && o.exitCode == 0;
  if (!(o.exited && o.exitCode == 0))
    j.record["verify_message"] = telling(slurp(j.out) + slurp(j.err), "");
}

void CampaignRunner::record(Job& j) {
  results_ << j.record.dump() << "\n";
  results_.flush();
  ++done_;
  const json& r = j.record;
  log_ << fmt::format("[{}/{}] {} {} psi {} seed {}: {}{}{} ({:.2f} s, {:.0f} MB)\n", done_, total_, j.run.mission,
                      j.run.strategy, j.run.psiMobile, j.run.seed, r["status"].get<std::string>(),
                      r["cost"].is_number() ? fmt::format(" cost {:.6f}", r["cost"].get<double>()) : std::string(),
                      r["verified"].is_boolean() ? (r["verified"].get<bool>() ? ", verified" : ", NOT VERIFIED")
                                                 : (r["cause"].is_string() ? ": " + r["cause"].get<std::string>()
                                                                           : std::string()),
                      number(r, "wall_s", 0), number(r, "peak_mb", 0));
}

ExitCode CampaignRunner::run(std::vector<BenchRun> todo, std::size_t skipped) {
  total_ = todo.size();
  results_.open(s_.dir / kResultsFile, std::ios::app);
  if (!results_) {
    log_ << fmt::format("{}: error: cannot append to the results file\n", (s_.dir / kResultsFile).string());
    return ExitCode::BadInput;
  }
  log_ << fmt::format("redplan bench: {} run(s) to do{}, {} at once, time limit {} s, memory limit {} MB\n", total_,
                      skipped > 0 ? fmt::format(" ({} already recorded)", skipped) : std::string(), s_.jobs,
                      c_.timeLimit, c_.memoryLimitMb);
  std::vector<Job> jobs(todo.size());
  json options = json::object();
  for (const auto& [k, v] : c_.options) options[k] = v;
  for (std::size_t i = 0; i < todo.size(); ++i) {
    Job& j = jobs[i];
    j.run = todo[i];
    const std::string id = j.run.id();
    j.plan = fs::absolute(s_.dir / "plans" / (id + ".json"));
    j.out = fs::absolute(s_.dir / "logs" / (id + ".out"));
    j.err = fs::absolute(s_.dir / "logs" / (id + ".err"));
    j.record = {{"key", j.run.key()},         {"index", j.run.index},       {"mission", j.run.mission},
                {"strategy", j.run.strategy}, {"seed", j.run.seed},         {"psi_mobile", j.run.psiMobile},
                {"options", options},         {"time_limit", c_.timeLimit}, {"memory_limit_mb", c_.memoryLimitMb},
                {"redplan", versionString()},  {"log", fs::relative(j.err, s_.dir).string()}};
  }
  struct sigaction sa{};
  sa.sa_handler = onSignal;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  ProcessPool pool;
  std::deque<std::size_t> verifyQueue;
  std::size_t next = 0;
  const ProcessLimits solveLimits{c_.timeLimit + c_.killGrace, c_.memoryLimitMb};
  // The verifier is this build's, with its own generous limits: a plan is judged independently
  // of the run that produced it.
  const ProcessLimits verifyLimits{std::max(60.0, c_.timeLimit), 0};
  while (!gInterrupted && (next < jobs.size() || pool.running() > 0 || !verifyQueue.empty())) {
    while (pool.running() < s_.jobs && (!verifyQueue.empty() || next < jobs.size())) {
      if (!verifyQueue.empty()) {
        Job& j = jobs[verifyQueue.front()];
        std::vector<std::string> a = {s_.selfExe, "verify", "-q", j.run.missionPath, j.plan.string()};
        for (const auto& d : c_.omPath) a.insert(a.end(), {"--om-path", d});
        pool.start(static_cast<int>(2 * verifyQueue.front() + 1), a, j.out.string() + ".verify",
                   j.err.string() + ".verify", verifyLimits);
        verifyQueue.pop_front();
      } else {
        Job& j = jobs[next];
        fs::remove(j.plan);
        pool.start(static_cast<int>(2 * next), solveArgv(j), j.out.string(), j.err.string(), solveLimits);
        ++next;
      }
    }
    for (const auto& f : pool.poll(0.5)) {
      const std::size_t i = static_cast<std::size_t>(f.tag / 2);
      Job& j = jobs[i];
      if (f.tag % 2 == 0) {
        finishSolve(j, f.outcome);
        if (j.record["plan"].is_string()) verifyQueue.push_back(i);
        else record(j);
      } else {
        // verify's own output goes to the .verify logs; read them as its out/err
        Job v = j;
        v.out = j.out.string() + ".verify";
        v.err = j.err.string() + ".verify";
        finishVerify(v, f.outcome);
        j.record = v.record;
        fs::remove(v.out);
        fs::remove(v.err);
        record(j);
      }
    }
  }
  if (gInterrupted) {
    pool.killAll();
    log_ << fmt::format("redplan bench: interrupted after {} of {} run(s); continue with --resume\n", done_, total_);
    return ExitCode::InternalError;
  }
  log_ << fmt::format("redplan bench: {} run(s) recorded in {}\n", done_, (s_.dir / kResultsFile).string());
  return ExitCode::Ok;
}

/// Checks and creates DIR (plans/, logs/); false (message on `err`) when it is unusable.
bool prepareDir(const fs::path& dir, bool resume, std::ostream& err) {
  std::error_code ec;
  if (fs::exists(dir) && !fs::is_directory(dir)) {
    err << fmt::format("{}: error: output path exists and is not a directory\n", dir.string());
    return false;
  }
  if (!resume && !readResults(dir / kResultsFile).empty()) {
    err << fmt::format("{}: error: the directory already holds results; use --resume to continue it or "
                       "another -o\n", dir.string());
    return false;
  }
  fs::create_directories(dir / "plans", ec);
  fs::create_directories(dir / "logs", ec);
  if (ec || access(dir.c_str(), W_OK) != 0) {
    err << fmt::format("{}: error: cannot create or write the output directory\n", dir.string());
    return false;
  }
  return true;
}

bool writeText(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::trunc | std::ios::binary);
  out << text;
  return static_cast<bool>(out.flush());
}

}  // namespace

std::string selfExecutable() {
  std::error_code ec;
  const auto p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("redplan") : p.string();
}

/// Make the missing generated missions with `redplan generate` (deterministic, so every shard
/// and every resume makes the same files); false with generate's message when one fails.
bool generateMissions(const Campaign& c, const RunSettings& s, std::ostream& err) {
  std::error_code ec;
  fs::create_directories(s.dir / "generated", ec);
  for (const auto& g : c.generated)
    for (long long seed : g.seeds) {
      const fs::path file = s.dir / "generated" / fmt::format("{}-seed{}.xml", g.name, seed);
      if (fs::exists(file)) continue;
      std::vector<std::string> a = {s.selfExe, "generate"};
      a.insert(a.end(), g.args.begin(), g.args.end());
      a.insert(a.end(), {"--seed", std::to_string(seed), "-o", file.string()});
      for (const auto& d : c.omPath) a.insert(a.end(), {"--om-path", d});
      ProcessPool pool;
      const fs::path log = s.dir / "logs" / fmt::format("generate-{}-seed{}.err", g.name, seed);
      pool.start(0, a, "/dev/null", log.string(), {600, 0});
      std::vector<ProcessPool::Finished> done;
      while (done.empty()) done = pool.poll(1.0);
      if (!done.front().outcome.exited || done.front().outcome.exitCode != 0) {
        err << slurp(log) << fmt::format("{}: error: generate family '{}' seed {} failed (see {})\n",
                                         c.file.string(), g.name, seed, log.string());
        return false;
      }
    }
  return true;
}

ExitCode runCampaign(const Campaign& campaign, const RunSettings& s, std::ostream& err) {
  if (!prepareDir(s.dir, s.resume, err)) return ExitCode::BadInput;
  if (!generateMissions(campaign, s, err)) return ExitCode::BadInput;
  Campaign c = campaign;
  c.addGenerated(fs::absolute(s.dir));
  const fs::path copy = s.dir / kCampaignCopy;
  if (s.resume && fs::exists(copy) && slurp(copy) != c.text)
    err << fmt::format("{}: warning: the campaign file differs from the one this directory was started with\n",
                       c.file.string());
  if (!writeText(copy, c.text) || (!c.optionsToml.empty() && !writeText(s.dir / "options.toml", c.optionsToml))) {
    err << fmt::format("{}: error: cannot write into the output directory\n", s.dir.string());
    return ExitCode::BadInput;
  }
  std::set<std::string> recorded;
  if (s.resume) {
    int torn = 0;
    auto old = readResults(s.dir / kResultsFile, &torn);
    if (torn > 0) {
      err << fmt::format("redplan bench: dropping {} incomplete line(s) of {}\n", torn,
                         (s.dir / kResultsFile).string());
      writeResults(s.dir / kResultsFile, old);
    }
    for (const auto& r : old) recorded.insert(r["key"].get<std::string>());
  }
  std::vector<BenchRun> todo;
  std::size_t skipped = 0;
  for (const auto& r : c.runs()) {
    if (s.shard && !s.shard->contains(r.index)) continue;
    if (recorded.count(r.key())) {
      ++skipped;
      continue;
    }
    todo.push_back(r);
  }
  CampaignRunner runner(c, s, err);
  return runner.run(std::move(todo), skipped);  // c outlives the runner
}

ExitCode mergeCampaigns(const std::vector<fs::path>& dirs, const fs::path& out, std::ostream& err) {
  for (const auto& d : dirs) {
    if (!fs::is_regular_file(d / kResultsFile)) {
      err << fmt::format("{}: error: no {} in this directory\n", d.string(), kResultsFile);
      return ExitCode::BadInput;
    }
  }
  if (!prepareDir(out, false, err)) return ExitCode::BadInput;
  std::map<std::string, json> byKey;
  std::string campaignText;
  for (const auto& d : dirs) {
    const std::string text = slurp(d / kCampaignCopy);
    if (campaignText.empty()) campaignText = text;
    else if (text != campaignText)
      err << fmt::format("{}: warning: its campaign file differs from {}'s\n", d.string(), dirs.front().string());
    std::error_code gen;
    if (fs::is_directory(d / "generated")) {  // generated missions, so merged plans verify
      fs::create_directories(out / "generated", gen);
      fs::copy(d / "generated", out / "generated", fs::copy_options::skip_existing, gen);
    }
    for (auto& r : readResults(d / kResultsFile)) {
      const std::string key = r["key"].get<std::string>();
      if (byKey.count(key)) {
        err << fmt::format("{}: warning: run '{}' is recorded twice; keeping the first\n", d.string(), key);
        continue;
      }
      std::error_code ec;
      for (const char* f : {"plan", "log"}) {
        if (!r.contains(f) || !r[f].is_string()) continue;
        const fs::path rel = r[f].get<std::string>();
        fs::copy_file(d / rel, out / rel, fs::copy_options::overwrite_existing, ec);
      }
      byKey.emplace(key, std::move(r));
    }
  }
  std::vector<json> merged;
  for (auto& [k, r] : byKey) merged.push_back(std::move(r));
  std::stable_sort(merged.begin(), merged.end(),
                   [](const json& a, const json& b) { return number(a, "index", 0) < number(b, "index", 0); });
  if (!writeText(out / kCampaignCopy, campaignText) || !writeResults(out / kResultsFile, merged)) {
    err << fmt::format("{}: error: cannot write the merged results\n", out.string());
    return ExitCode::BadInput;
  }
  err << fmt::format("redplan bench merge: {} run(s) from {} director{} into {}\n", merged.size(), dirs.size(),
                     dirs.size() == 1 ? "y" : "ies", (out / kResultsFile).string());
  return ExitCode::Ok;
}

}  // namespace redplan::app::bench
