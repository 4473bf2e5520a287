// SPDX-License-Identifier: BSD-3-Clause
// Issue 5: redplan's best cost against upstream TemPl's stored solutions on the same missions.
//
// Every reference run under the corpus' sample_mission/ is solved by `redplan solve` (LNS, short
// limit, seed 1) and every stored upstream final_solution_network.gexf is imported; both are verified and
// scored by `redplan analyse --upstream-compatible` (the readings upstream used, same derived E_max),
// so the costs are comparable. Asserted: redplan's plan verifies and its cost is <= every upstream
// plan's cost, including the paper mission's (test2), whose one upstream plan the verifier rejects
// and which LNS beats on energy (docs/design/upstream-comparison.md); where redplan proves the mission infeasible, every upstream plan must be rejected
// by the verifier (a valid plan would contradict the proof). The full table with 20 s solves is
// benchmarks/upstream_comparison.sh.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

#include "test/redplan_process.hpp"
#include "test/corpus.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;
using redplan::test::kCorpusDir;
using redplan::test::kRedplanExe;

namespace {

using Run = redplan::test::ProcessRun;
/// Run `redplan <args>` with stdout captured and stderr discarded.
Run runRedplan(const std::string& args) { return redplan::test::runRedplanQuiet(args); }

/// Single-quoted for the shell (appended piecewise: GCC 12 warns falsely on "'" + s + "'").
std::string quoted(const fs::path& p) {
  std::string s = p.string();
  s.insert(s.begin(), '\'');
  s.push_back('\'');
  return s;
}

/// The mission XML of a reference run (specs/ also holds configuration.xml).
fs::path missionOf(const fs::path& runDir) {
  for (const auto& e : fs::directory_iterator(runDir / "specs"))
    if (e.path().extension() == ".xml" && e.path().filename() != "configuration.xml") return e.path();
  return {};
}

bool hasLatLong(const fs::path& mission) {
  std::ifstream in(mission);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return text.find("<latitude>") != std::string::npos;
}

/// Cost of a plan under the upstream-compatible options.
double scoreOf(const fs::path& mission, const fs::path& plan) {
  Run a = runRedplan("analyse --upstream-compatible " + quoted(mission) + " " + quoted(plan) + " --format json");
  REQUIRE(a.code == 0);
  return nlohmann::json::parse(a.out).at("cost").get<double>();
}

}  // namespace

TEST_SUITE("app") {
TEST_CASE("upstream comparison: redplan's verified cost is at most every stored upstream solution's") {
  REDPLAN_SKIP_WITHOUT_CORPUS();
  const fs::path samples = kCorpusDir / "templ/test/data/solution_simulation/sample_mission";
  REQUIRE(fs::is_directory(samples));
  const fs::path tmp = fs::temp_directory_path() / ("redplan_upstream_cmp_" + std::to_string(getpid()));
  fs::create_directories(tmp);

  std::vector<fs::path> runs;
  for (const auto& e : fs::directory_iterator(samples))
    if (e.is_directory()) runs.push_back(e.path());
  std::sort(runs.begin(), runs.end());
  CHECK(runs.size() == 5);

  int compared = 0;
  for (const fs::path& runDir : runs) {
    const std::string run = runDir.filename().string();
    CAPTURE(run);
    const fs::path mission = missionOf(runDir);
    REQUIRE(!mission.empty());
    // A fail limit, not a time limit, so that the outcome does not depend on the machine's load:
    // on the paper mission (test2, lat/long, 14 agents) LNS with seed 1 passes upstream's energy
    // after 6.5 k fails (measured, about 1 s on an idle core); 40 k fails leave room to spare. The
    // time limit is only a safety net.
    const bool latLong = hasLatLong(mission);
    const std::string limit = "60 --fail-limit 40000";
    const fs::path rplan = tmp / (run + "-redplan.json");
    Run s = runRedplan("solve " + quoted(mission) +
                       " --min-activity 1800 --model.rho upstream --templ-compat --strategy lns --seed 1 --time-limit " + limit +
                       (latLong ? " --distance-metric legacy-swapped-mercator" : "") + " --json --out " +
                       quoted(rplan));
    const std::string status = nlohmann::json::parse(s.out).at("status").get<std::string>();
    CAPTURE(status);
    // Without a plan (exhausted, with or without the model's restrictions) an upstream plan must
    // not be valid either: upstream keeps one leg per slot too.
    const bool infeasible = status == "infeasible" || status == "infeasible-under-restriction";
    double rcost = 0.0;
    if (!infeasible) {
      REQUIRE((s.code == 0 || s.code == 8));
      Run v = runRedplan("verify -q --upstream-compatible " + quoted(mission) + " " + quoted(rplan));
      REQUIRE(v.code == 0);
      rcost = scoreOf(mission, rplan);
    }
    for (const auto& e : fs::directory_iterator(runDir)) {
      const fs::path gexf = e.path() / "final_solution_network.gexf";
      if (!fs::exists(gexf)) continue;
      const std::string sol = e.path().filename().string();
      CAPTURE(sol);
      const fs::path uplan = tmp / (run + "-" + sol + ".json");
      Run imp = runRedplan("import-templ --upstream-compatible " + quoted(mission) + " " + quoted(gexf) + " -o " +
                           quoted(uplan));
      REQUIRE(imp.code == 0);
      Run uv = runRedplan("verify -q --upstream-compatible " + quoted(mission) + " " + quoted(uplan));
      const bool upstreamValid = uv.code == 0;
      if (infeasible) {
        CHECK_FALSE(upstreamValid);  // a valid upstream plan would refute redplan's proof
        continue;
      }
      const double ucost = scoreOf(mission, uplan);
      MESSAGE(run << "/" << sol << ": upstream " << ucost << std::string(upstreamValid ? " (valid)" : " (rejected)")
                  << ", redplan " << rcost);
      CHECK(rcost <= ucost + 1e-9);
      ++compared;
    }
  }
  CHECK(compared >= 8);
  fs::remove_all(tmp);
}
}
