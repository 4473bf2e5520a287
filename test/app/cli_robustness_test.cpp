// SPDX-License-Identifier: BSD-3-Clause
// Command-line robustness (issue 16, items 10-13): an unwritable output path fails before any
// search with exit 2 and one message; a directory given as the mission file says so; SIGINT and
// SIGTERM stop the search, print the summary, write the final plan and exit 130 / 143; `verify`
// on a plan file that records no plan says there is nothing to verify (exit 5).
// Wall times are printed, not asserted (a loaded machine); the assertions are on behaviour.
#include <doctest/doctest.h>

#include <csignal>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "test/redplan_process.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;
using namespace redplan::test;

namespace {

std::string tiny(const std::string& f) { return quoted(kMissionsDir / "tiny" / f); }
std::string paper() { return quoted(kMissionsDir / "paper" / "lunar-transterra.xml"); }

std::size_t count(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (auto at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

/// Wait until `file` exists (the first plan was written), at most `seconds`.
bool waitForFile(const fs::path& file, double seconds) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < until) {
    if (fs::exists(file)) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

}  // namespace

TEST_SUITE("app") {
TEST_CASE("cli robustness: solve --out into a missing directory fails before solving, exit 2, one message") {
  const fs::path dir = tempPath("no-such-dir");
  // The paper mission never proves within 60 s: a run that searched first would take the limit.
  CliRun r = runRedplan("solve " + paper() + " --time-limit 60 --out " + quoted(dir / "plan.json"));
  MESSAGE("time to the error: " << r.seconds << " s");
  CHECK(r.code == 2);
  CHECK(r.out.empty());  // no summary: nothing was solved
  CHECK(count(r.err, "error:") == 1);
  CHECK(r.err.find(dir.string()) != std::string::npos);
  CHECK(r.err.find("plan [") == std::string::npos);  // no progress line: the search never started
  CHECK_FALSE(fs::exists(dir));
}

TEST_CASE("cli robustness: solve --out onto a directory or into a read-only directory fails with exit 2") {
  const fs::path dir = tempPath("out-dir");
  fs::create_directories(dir);
  CliRun r = runRedplan("solve " + tiny("one-rover-one-payload.xml") + " --out " + quoted(dir));
  CHECK(r.code == 2);
  CHECK(count(r.err, "error:") == 1);
  CHECK(r.err.find("is a directory") != std::string::npos);
  if (::geteuid() != 0) {  // root writes anywhere: the read-only case needs an ordinary user
    fs::permissions(dir, fs::perms::owner_read | fs::perms::owner_exec);
    CliRun ro = runRedplan("solve " + tiny("one-rover-one-payload.xml") + " --out " + quoted(dir / "p.json"));
    CHECK(ro.code == 2);
    fs::permissions(dir, fs::perms::owner_all);
  }
  fs::remove_all(dir);
}

TEST_CASE("cli robustness: a directory as the mission file is reported as a directory (exit 2)") {
  const fs::path dir = tempPath("mission-dir");
  fs::create_directories(dir);
  for (const std::string cmd : {"solve", "check", "verify"}) {
    INFO(cmd);
    const std::string args = cmd == "verify" ? quoted(dir) + " " + quoted(dir / "p.json") : quoted(dir);
    CliRun r = runRedplan(cmd + " " + args);
    CHECK(r.code == 2);
    if (cmd != "verify") {  // verify reads the plan first; its message names the plan file
      CHECK(r.err.find("is a directory") != std::string::npos);
      CHECK(r.err.find("XML syntax error") == std::string::npos);
    }
  }
  fs::remove_all(dir);
}

TEST_CASE("cli robustness: SIGINT and SIGTERM stop solve with the summary, the final plan and exit 130 / 143") {
  for (auto [sig, code] : {std::pair{SIGINT, 130}, std::pair{SIGTERM, 143}}) {
    INFO("signal " << sig);
    const fs::path plan = tempPath("interrupted.json");
    CliProcess p = startRedplan("solve " + paper() + " --time-limit 120 --out " + quoted(plan));
    REQUIRE(waitForFile(plan, 60));  // the first plan comes within a second or so
    const auto sent = std::chrono::steady_clock::now();
    REQUIRE(::kill(p.pid, sig) == 0);
    CliRun r = finish(p);
    MESSAGE("exit " << std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count()
                    << " s after the signal");
    CHECK(r.signal == 0);
    CHECK(r.code == code);
    CHECK(r.out.find("status: feasible") != std::string::npos);
    CHECK(r.out.find("interrupted") != std::string::npos);
    CHECK(r.out.find("cost: ") != std::string::npos);
    const auto j = nlohmann::json::parse(readFile(plan));
    CHECK(j["status"] == "feasible");
    CHECK_FALSE(j["agents"].empty());
    fs::remove(plan);
  }
}

TEST_CASE("cli robustness: a second SIGINT ends solve at once with exit 130") {
  const fs::path plan = tempPath("twice.json");
  CliProcess p = startRedplan("solve " + paper() + " --time-limit 120 --out " + quoted(plan));
  REQUIRE(waitForFile(plan, 60));
  REQUIRE(::kill(p.pid, SIGINT) == 0);
  REQUIRE(::kill(p.pid, SIGINT) == 0);
  CliRun r = finish(p);
  CHECK(r.code == 130);
  fs::remove(plan);
}

TEST_CASE("cli robustness: verify on the plan file of an infeasible mission has nothing to verify (exit 5)") {
  const fs::path plan = tempPath("infeasible.json");
  CliRun s = runRedplan("solve " + tiny("infeasible-in-time.xml") + " --out " + quoted(plan));
  REQUIRE((s.code == 1 || s.code == 9));  // infeasible, exactly or within the model's restrictions
  CliRun v = runRedplan("verify " + tiny("infeasible-in-time.xml") + " " + quoted(plan));
  CHECK(v.code == 5);
  CHECK(v.out.find("valid") == std::string::npos);
  CHECK(v.err.find("nothing to verify") != std::string::npos);
  fs::remove(plan);
}
}
