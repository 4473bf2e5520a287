// SPDX-License-Identifier: BSD-3-Clause
// End-to-end tests of `redplan pareto` (issue 13) on missions/pareto/redundant-survey.xml, where
// each extra rover raises SAF and costs energy: at least three mutually non-dominated points,
// each SAF meets its epsilon, each plan file passes `redplan verify`, and the table and plot
// exist. Non-domination is re-checked here from the numbers, not taken from the tool's flag.
#include <doctest/doctest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "test/redplan_process.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using redplan::test::kMissionsDir;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("redplan_pareto_test_" + std::to_string(getpid())) / name;
  fs::remove_all(p);
  fs::create_directories(p.parent_path());
  return p;
}

int runRedplan(const std::string& args, std::string* err = nullptr) {
  const auto r = redplan::test::runRedplan(args);
  if (err != nullptr) *err = r.err;
  return r.code;
}

bool dominates(const json& a, const json& b) {
  const double ea = a["energy_kwh"], eb = b["energy_kwh"], sa = a["saf"], sb = b["saf"];
  return ea <= eb && sa >= sb && (ea < eb || sa > sb);
}

}  // namespace

TEST_SUITE("app") {
TEST_CASE("pareto cli: redundant-survey gives >= 3 non-dominated verified points, each SAF meets its epsilon") {
  const fs::path mission = kMissionsDir / "pareto" / "redundant-survey.xml";
  const fs::path dir = scratch("front");
  std::string err;
  const int code = runRedplan("pareto " + mission.string() + " --psi-mobile 0..2 --time-limit 2 --strategy bab -o " +
                               dir.string(), &err);
  INFO(err);
  REQUIRE(code == 0);
  std::ifstream in(dir / "front.json");
  const json front = json::parse(in);
  std::vector<json> onFront;
  for (const auto& p : front["points"]) {
    CAPTURE(p.dump());
    CHECK(p["verified"] == true);
    CHECK(p["saf"].get<double>() >= p["epsilon"].get<double>() - 1e-9);
    // the plan file is there and the independent verifier accepts it
    CHECK(runRedplan("verify -q " + mission.string() + " " + (dir / p["plan"].get<std::string>()).string()) == 0);
    if (p["psi_mobile"] == 2 && p["dominated"] == false) onFront.push_back(p);
  }
  CHECK(onFront.size() >= 3);
  for (const auto& a : onFront)
    for (const auto& b : onFront) CHECK_FALSE(dominates(a, b));
  // A real trade-off: the front's safest point needs more energy than its cheapest.
  double eMin = 1e300, eMax = 0, sMin = 2, sMax = -1;
  for (const auto& p : onFront) {
    eMin = std::min(eMin, p["energy_kwh"].get<double>());
    eMax = std::max(eMax, p["energy_kwh"].get<double>());
    sMin = std::min(sMin, p["saf"].get<double>());
    sMax = std::max(sMax, p["saf"].get<double>());
  }
  CHECK(eMax > eMin);
  CHECK(sMax > sMin);
  // Every sweep ended by a proof (tiny mission): the next SAF level was infeasible or SAF reached 1,
  // exactly or within the layered model's restrictions (then the sweep says so).
  for (const auto& s : front["sweeps"])
    CHECK((s["end"] == "complete" || s["end"] == "saf-1" || s["end"] == "complete-under-restriction" ||
           s["end"] == "saf-1-under-restriction"));
  for (const char* f : {"front.md", "front.csv", "front.svg", "front.png"}) {
    CAPTURE(f);
    CHECK(fs::file_size(dir / f) > 100);
  }
  // The hand-written plan beside the mission (two rovers on separate legs) is valid.
  CHECK(runRedplan("verify -q " + mission.string() + " " + (kMissionsDir / "pareto" / "redundant-survey.plan.json").string()) == 0);
  // A second run into the same directory is refused before any work.
  CHECK(runRedplan("pareto " + mission.string() + " -o " + dir.string()) == 2);
}
}
