// SPDX-License-Identifier: BSD-3-Clause
// End-to-end tests of `redplan bench` (issue 13): a campaign of the tiny missions and two corpus
// missions with -j 2 gives one verified record per run; two shards merged give the same runs and
// statuses as the full campaign; --resume after a killed campaign runs only the missing runs; a
// crash, a hang and an out-of-memory run are recorded with their cause and the campaign ends;
// `bench report` writes the tables and plots, with counts equal to a recount of the JSON lines.
#include <doctest/doctest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "test/redplan_process.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using redplan::test::kCorpusDir;
using redplan::test::kMissionsDir;
using redplan::test::kRedplanExe;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("redplan_bench_test_" + std::to_string(getpid())) / name;
  fs::remove_all(p);
  fs::create_directories(p.parent_path());
  return p;
}

struct Run {
  int code = -1;
  std::string err;
};

/// `redplan <args>`, stdout discarded, stderr captured.
Run runRedplan(const std::string& args) {
  const auto r = redplan::test::runRedplan(args);
  return Run{r.code, r.err};
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream out(p);
  out << text;
}

std::vector<json> records(const fs::path& dir) {
  std::vector<json> out;
  std::ifstream in(dir / "results.jsonl");
  std::string line;
  while (std::getline(in, line)) out.push_back(json::parse(line));
  return out;
}

std::string quoted(const fs::path& p) { return "\"" + p.string() + "\""; }

/// Mission lines of the standard test campaign: the tiny missions, plus two corpus missions.
std::string missionsLine(bool withCorpus) {
  std::string m = "missions = [" + quoted(kMissionsDir / "tiny" / "*.xml");
  if (withCorpus) {
    const fs::path s = kCorpusDir / "templ" / "test" / "data" / "scenarios" / "should_succeed";
    m += ", " + quoted(s / "1.xml") + ", " + quoted(s / "4.xml");
  }
  return m + "]\n";
}

std::size_t tinyMissionCount() {
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(kMissionsDir / "tiny")) n += e.path().extension() == ".xml";
  return n;
}

/// key -> status of a results directory.
std::map<std::string, std::string> statuses(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& r : records(dir)) out[r["key"].get<std::string>()] = r["status"].get<std::string>();
  return out;
}

}  // namespace

TEST_SUITE("app") {
TEST_CASE("bench cli: a -j 2 campaign records one verified run each, two merged shards equal it, report counts match") {
  const bool corpus = redplan::test::corpusAvailable();
  if (!corpus) MESSAGE("SKIPPED (corpus part): corpus not found at " << kCorpusDir << "; tiny missions only");
  const fs::path campaign = scratch("campaign.toml");
  write(campaign, missionsLine(corpus) +
                      "strategies = [\"bab\", \"lns\", \"rbs-luby\"]\nseeds = [1, 2]\ntime_limit = 2\n"
                      "memory_limit_mb = 2048\nkill_grace = 20\n");
  const fs::path full = scratch("full");
  Run r = runRedplan("bench " + campaign.string() + " -o " + full.string() + " -j 2");
  INFO(r.err);
  REQUIRE(r.code == 0);
  const auto all = records(full);
  const std::size_t missions = tinyMissionCount() + (corpus ? 2 : 0);
  CHECK(all.size() == missions * 3 * 2);
  std::set<std::string> keys;
  for (const auto& rec : all) {
    CAPTURE(rec.dump());
    keys.insert(rec["key"].get<std::string>());
    for (const char* k : {"mission", "strategy", "seed", "psi_mobile", "status", "cost", "bound", "verified", "wall_s",
                          "peak_mb", "trace"})
      CHECK(rec.contains(k));
    const std::string status = rec["status"];
    // exact answers, or the same answers within the layered model's named restrictions
    CHECK((status == "optimal" || status == "optimal-under-restriction" || status == "feasible" ||
           status == "infeasible" || status == "infeasible-under-restriction"));
    if (status == "infeasible" || status == "infeasible-under-restriction") {
      CHECK(rec["plan"].is_null());
      continue;
    }
    // every plan was re-checked by `redplan verify`, and the trace ends at the final cost
    CHECK(rec["verified"] == true);
    REQUIRE(rec["plan"].is_string());
    CHECK(fs::exists(full / rec["plan"].get<std::string>()));
    REQUIRE(!rec["trace"].empty());
    // the trace holds the search's integer cost (1e-6 units), the record the recomputed real cost
    CHECK(rec["trace"].back()[1].get<double>() == doctest::Approx(rec["cost"].get<double>()).epsilon(1e-5));
    CHECK(rec["peak_mb"].get<double>() > 0);
  }
  CHECK(keys.size() == all.size());

  // Shards 1/2 and 2/2 (one job each), merged: the same keys and statuses.
  const fs::path s1 = scratch("shard1"), s2 = scratch("shard2"), merged = scratch("merged");
  REQUIRE(runRedplan("bench " + campaign.string() + " -o " + s1.string() + " --shard 1/2 -j 2").code == 0);
  REQUIRE(runRedplan("bench " + campaign.string() + " -o " + s2.string() + " --shard 2/2 -j 2").code == 0);
  CHECK(records(s1).size() + records(s2).size() == all.size());
  CHECK(records(s1).size() == (all.size() + 1) / 2);
  REQUIRE(runRedplan("bench merge " + s1.string() + " " + s2.string() + " -o " + merged.string()).code == 0);
  CHECK(statuses(merged) == statuses(full));
  for (const auto& rec : records(merged))
    if (rec["plan"].is_string()) CHECK(fs::exists(merged / rec["plan"].get<std::string>()));

  // The report: files, and the table's counts against a recount of the JSON lines.
  const fs::path report = scratch("report");
  Run rep = runRedplan("bench report " + full.string() + " -o " + report.string());
  INFO(rep.err);
  REQUIRE(rep.code == 0);
  for (const char* f : {"report.md", "strategies.csv", "runs.csv", "anytime.svg", "anytime.png", "cactus.svg",
                        "cactus.png", "profile.svg", "profile.png"}) {
    CAPTURE(f);
    CHECK(fs::exists(report / f));
    CHECK(fs::file_size(report / f) > 200);
  }
  std::map<std::string, std::array<int, 4>> recount;  // runs, solved, proved, infeasible proved
  for (const auto& rec : all) {
    auto& c = recount[rec["strategy"].get<std::string>()];
    const std::string status = rec["status"];
    ++c[0];
    c[1] += (rec["verified"] == true) || status == "infeasible";
    c[2] += status == "optimal" || status == "infeasible";
    c[3] += status == "infeasible";
  }
  std::ifstream csv(report / "strategies.csv");
  std::string line;
  std::getline(csv, line);
  CHECK(line.rfind("strategy,runs,solved,proved,infeasible_proved", 0) == 0);
  int rows = 0;
  while (std::getline(csv, line)) {
    std::stringstream ss(line);
    std::string name, cell;
    std::getline(ss, name, ',');
    std::array<int, 4> got{};
    for (int& g : got) {
      std::getline(ss, cell, ',');
      g = std::stoi(cell);
    }
    CAPTURE(line);
    CHECK(got == recount.at(name));
    ++rows;
  }
  CHECK(rows == 3);
  std::ifstream runsCsv(report / "runs.csv");
  int runLines = -1;  // header
  while (std::getline(runsCsv, line)) ++runLines;
  CHECK(runLines == static_cast<int>(all.size()));
}

TEST_CASE("bench cli: --resume after a killed campaign runs only the missing runs") {
  const fs::path campaign = scratch("resume.toml");
  write(campaign, missionsLine(false) + "strategies = [\"bab\"]\nseeds = [1, 2]\ntime_limit = 2\n");
  const std::size_t total = tinyMissionCount() * 2;
  const fs::path dir = scratch("resume");
  const std::string out = dir.string();
  const auto started = redplan::test::startRedplan("bench " + campaign.string() + " -o " + out);
  // Kill it (SIGKILL: no clean-up) once a few runs are recorded.
  std::size_t before = 0;
  for (int i = 0; i < 1200 && before < 3; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    std::ifstream in(dir / "results.jsonl");
    before = 0;
    std::string line;
    while (std::getline(in, line)) ++before;
  }
  kill(started.pid, SIGKILL);
  (void)redplan::test::finish(started);
  const auto partial = records(dir);  // a torn last line would throw here: lines are written whole
  REQUIRE(partial.size() >= 3);
  REQUIRE(partial.size() < total);
  Run r = runRedplan("bench " + campaign.string() + " -o " + out + " --resume");
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK(r.err.find(std::to_string(total - partial.size()) + " run(s) to do (" + std::to_string(partial.size()) +
                   " already recorded)") != std::string::npos);
  const auto done = records(dir);
  CHECK(done.size() == total);
  std::set<std::string> keys;
  for (const auto& rec : done) keys.insert(rec["key"].get<std::string>());
  CHECK(keys.size() == total);
  for (std::size_t i = 0; i < partial.size(); ++i) CHECK(done[i] == partial[i]);  // kept, not re-run
  // Without --resume a directory with results is refused before any work.
  Run again = runRedplan("bench " + campaign.string() + " -o " + out);
  CHECK(again.code == 2);
  CHECK(records(dir).size() == total);
}

TEST_CASE("bench cli: a crash, a hang and an out-of-memory run are recorded with their cause, the campaign ends") {
  // A stand-in solver: seed 1 dies of SIGSEGV, seed 2 hangs, seed 3 is the real redplan.
  const fs::path fake = scratch("fake-redplan.sh");
  write(fake, "#!/bin/sh\ncase \" $* \" in\n  *\" --seed 1 \"*) kill -SEGV $$ ;;\n  *\" --seed 2 \"*) sleep 60 ;;\n"
              "esac\nexec " + kRedplanExe.string() + " \"$@\"\n");
  fs::permissions(fake, fs::perms::owner_all);
  const fs::path campaign = scratch("faults.toml");
  write(campaign, "missions = [" + quoted(kMissionsDir / "tiny" / "one-rover-one-payload.xml") +
                      "]\nstrategies = [\"bab\"]\nseeds = [1, 2, 3]\ntime_limit = 1\nkill_grace = 1\n"
                      "executable = " + quoted(fake) + "\n");
  const fs::path dir = scratch("faults");
  Run r = runRedplan("bench " + campaign.string() + " -o " + dir.string() + " -j 2");
  INFO(r.err);
  REQUIRE(r.code == 0);
  std::map<long long, json> bySeed;
  for (const auto& rec : records(dir)) bySeed[rec["seed"].get<long long>()] = rec;
  REQUIRE(bySeed.size() == 3);
  CHECK(bySeed[1]["status"] == "crash");
  CHECK(bySeed[1]["cause"].get<std::string>().find("signal 11") != std::string::npos);
  CHECK(bySeed[2]["status"] == "timeout");
  CHECK(bySeed[2]["cause"].get<std::string>().find("killed after") != std::string::npos);
  CHECK(bySeed[2]["wall_s"].get<double>() < 30);
  CHECK((bySeed[3]["status"] == "optimal" || bySeed[3]["status"] == "optimal-under-restriction"));
  CHECK(bySeed[3]["verified"] == true);

  // A memory limit far below what the solver needs: recorded as memout, the campaign goes on.
  const fs::path small = scratch("memout.toml");
  write(small, "missions = [" + quoted(kMissionsDir / "tiny" / "relay-three-sites.xml") +
                   "]\nstrategies = [\"bab\", \"lns\"]\ntime_limit = 2\nmemory_limit_mb = 24\n");
  const fs::path mdir = scratch("memout");
  Run m = runRedplan("bench " + small.string() + " -o " + mdir.string());
  INFO(m.err);
  REQUIRE(m.code == 0);
  const auto mem = records(mdir);
  REQUIRE(mem.size() == 2);
  for (const auto& rec : mem) {
    CAPTURE(rec.dump());
    CHECK(rec["status"] == "memout");
    CHECK(rec["cause"].get<std::string>().find("24 MB") != std::string::npos);
  }
}

TEST_CASE("bench cli: bad campaigns are one positioned error, exit 2, and no output directory") {
  const fs::path campaign = scratch("bad.toml");
  write(campaign, "missions = [\"nothing-here-*.xml\"]\nstrategies = [\"bab\", \"quick\"]\n[options]\n"
                  "\"model.no-such\" = 1\n");
  const fs::path dir = scratch("bad");
  Run r = runRedplan("bench " + campaign.string() + " -o " + dir.string());
  CHECK(r.code == 2);
  CHECK(r.err.find("bad.toml:1:") != std::string::npos);
  CHECK(r.err.find("matches no file") != std::string::npos);
  CHECK(r.err.find("unknown strategy 'quick'") != std::string::npos);
  CHECK(r.err.find("bad.toml:4:") != std::string::npos);
  CHECK_FALSE(fs::exists(dir));
}

TEST_CASE("bench cli: [[generate]] families are made by redplan generate and benchmarked like listed missions") {
  const fs::path campaign = scratch("generated.toml");
  write(campaign, "strategies = [\"bab\"]\ntime_limit = 2\n[[generate]]\nname = \"small\"\nmobile = 2\n"
                  "payloads = 2\nsites = 2\nrequirements = 2\nseeds = [1, 2]\n");
  const fs::path dir = scratch("generated");
  Run r = runRedplan("bench " + campaign.string() + " -o " + dir.string());
  INFO(r.err);
  REQUIRE(r.code == 0);
  const auto all = records(dir);
  REQUIRE(all.size() == 2);
  CHECK(all[0]["mission"] == "generated/small-seed1.xml");
  CHECK(all[1]["mission"] == "generated/small-seed2.xml");
  for (const auto& rec : all) {
    CAPTURE(rec.dump());
    CHECK(fs::exists(dir / rec["mission"].get<std::string>()));
    // solvable by construction: a plan within the limit, and it verifies
    CHECK((rec["status"] == "optimal" || rec["status"] == "optimal-under-restriction" || rec["status"] == "feasible"));
    CHECK(rec["verified"] == true);
  }
}
}
