// SPDX-License-Identifier: BSD-3-Clause
// Every mission file of the corpus gets a clear answer from `redplan solve` (the project's bar):
// a verified plan (exit 0), a proof of infeasibility (exit 1, plan file status "infeasible"), a
// precise error (exit 2, `file...: error: ...` on stderr, no plan file) or a limit without plan
// (exit 3, plan file status "unknown", and stderr says why when the model was not attempted).
// Never a crash, an internal error or a run far beyond its time limit. Skips loudly without the
// corpus.
#include <doctest/doctest.h>


#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "test/corpus.hpp"
#include "test/redplan_process.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;
using redplan::test::kCorpusDir;

namespace {

struct Answer {
  int code = -1;
  std::string err;
  double seconds = 0;
};

fs::path scratch(const std::string& name) {
  return fs::temp_directory_path() / ("redplan_corpus_answers_" + std::to_string(getpid()) + "_" + name);
}

Answer run(const std::string& args) {
  const auto r = redplan::test::runRedplan(args);
  return Answer{r.code, r.err, r.seconds};
}

/// Mission files: every .xml under the corpus that is not a planner configuration.
std::vector<fs::path> corpusMissions() {
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(kCorpusDir / "templ")) {
    if (!e.is_regular_file() || e.path().extension() != ".xml") continue;
    const std::string name = e.path().filename().string();
    if (name.find("config") != std::string::npos) continue;
    files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

TEST_SUITE("app") {
TEST_CASE("corpus answers: every corpus mission file gets a plan, a proof of infeasibility, a precise error or a limit") {
  REDPLAN_SKIP_WITHOUT_CORPUS();
  constexpr double kLimit = 0.5;
  const auto files = corpusMissions();
  CHECK(files.size() >= 50);
  int counts[4] = {0, 0, 0, 0};
  for (const auto& f : files) {
    CAPTURE(f.string());
    const fs::path plan = scratch("plan.json");
    fs::remove(plan);
    const auto a = run("solve \"" + f.string() + "\" --time-limit " + std::to_string(kLimit) + " --out " + plan.string());
    INFO("exit " << a.code << ", stderr:\n" << a.err);
    REQUIRE(a.code >= 0);
    // 4 would be an internal error, -1 a signal; 8 / 9 are the restricted forms of 0 / 1
    REQUIRE((a.code <= 3 || a.code == 8 || a.code == 9));
    const int kind = a.code == 8 ? 0 : a.code == 9 ? 1 : a.code;
    ++counts[kind];
    // limit plus model loading; a hang or a model that ignores the limit would blow this up
    CHECK(a.seconds < kLimit + 20.0);
    if (a.code == 2) {
      CHECK_FALSE(fs::exists(plan));
      CHECK(a.err.find(": error: ") != std::string::npos);
      continue;
    }
    REQUIRE(fs::exists(plan));
    std::ifstream in(plan);
    const auto j = nlohmann::json::parse(in);
    const std::string status = j.at("status");
    // optimal / infeasible only without restrictions, and the exit code says which
    CHECK((j.at("restrictions").empty() || (status != "optimal" && status != "infeasible")));
    if (a.code == 0) {
      CHECK((status == "optimal" || status == "feasible"));
      const auto v = run("verify -q \"" + f.string() + "\" " + plan.string());
      CHECK(v.code == 0);
    } else if (a.code == 8) {
      CHECK(status == "optimal-under-restriction");
      const auto v = run("verify -q \"" + f.string() + "\" " + plan.string());
      CHECK(v.code == 0);
    } else if (a.code == 1) {
      CHECK(status == "infeasible");
    } else if (a.code == 9) {
      CHECK(status == "infeasible-under-restriction");
    } else {
      CHECK(status == "unknown");
    }
    fs::remove(plan);
  }
  MESSAGE(files.size() << " corpus mission files: " << counts[0] << " plans, " << counts[1] << " infeasible, "
                       << counts[2] << " errors, " << counts[3] << " limits without plan");
  CHECK(counts[0] >= 20);  // the README's solvable missions at least
}
}
