// SPDX-License-Identifier: BSD-3-Clause
// Issue 17 item 5, last bullet: upstream <qxcfg> configuration files (the TemPl GUI's settings
// store) load as solver options through `--config`, and the keys redplan does not apply are
// listed in one warning, each key once. Checked on the corpus's reference-run configurations
// (skipped loudly without the corpus) and on the bundled missions/config/templ-gui-settings.qxcfg.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "search/planner_options.hpp"
#include "test/corpus.hpp"
#include "test/redplan_process.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;
using redplan::search::PlannerOptions;

namespace {

/// Occurrences of `part` in `text`.
int count(const std::string& text, const std::string& part) {
  int n = 0;
  for (auto at = text.find(part); at != std::string::npos; at = text.find(part, at + part.size())) ++n;
  return n;
}

/// The warnings of a load (there must be no errors).
std::vector<redplan::Diagnostic> warningsOf(const redplan::Diagnostics& d) {
  std::vector<redplan::Diagnostic> out;
  for (const auto& x : d.items())
    if (x.severity == redplan::Severity::Warning) out.push_back(x);
  return out;
}

const fs::path kBundled = redplan::test::kMissionsDir / "config/templ-gui-settings.qxcfg";

}  // namespace

TEST_SUITE("app") {
TEST_CASE("qxcfg: upstream <qxcfg> configuration files load (with the ignored keys listed once) - bundled file") {
  PlannerOptions o;
  redplan::Diagnostics d;
  redplan::search::loadConfigFile(kBundled, o, d);
  INFO(d.format());
  REQUIRE_FALSE(d.hasErrors());
  CHECK(o.search.threads == 1);
  CHECK(o.search.timeLimitSeconds == 20.0);
  CHECK(o.model.psiMobile == 1);
  const auto w = warningsOf(d);
  REQUIRE(w.size() == 1);
  // The three keys redplan does not apply, each named once, with its line; the warning points at
  // the first of them (templ-gui/min_solutions, line 7 of the bundled file).
  CHECK(w[0].message.find("3 upstream TemPl keys not applied") != std::string::npos);
  CHECK(count(w[0].message, "'templ-gui/min_solutions'") == 1);
  CHECK(count(w[0].message, "'use-transfer-location'") == 1);
  CHECK(count(w[0].message, "'search/options/epoch_timeout_in_s' ignored") == 1);
  CHECK(w[0].pos.line == 7);
  CHECK(w[0].pos.file == kBundled.string());
}

TEST_CASE("qxcfg: upstream <qxcfg> configuration files load (with the ignored keys listed once) - corpus reference runs") {
  REDPLAN_SKIP_WITHOUT_CORPUS();
  const fs::path runs = redplan::test::kCorpusDir / "templ/test/data/solution_simulation/sample_mission";
  int loaded = 0;
  for (const auto& run : fs::directory_iterator(runs)) {
    const fs::path cfg = run.path() / "specs/configuration.xml";
    if (!fs::exists(cfg)) continue;
    const std::string text = redplan::test::readFile(cfg);
    if (text.find("<qxcfg") == std::string::npos) continue;
    PlannerOptions o;
    redplan::Diagnostics d;
    redplan::search::loadConfigFile(cfg, o, d);
    INFO(cfg.string(), "\n", d.format());
    CHECK_FALSE(d.hasErrors());
    const auto w = warningsOf(d);
    CHECK(w.size() <= 1);  // never one line per key
    const int listed = w.empty() ? 0 : count(w[0].message, "\n  line ");
    if (run.path().filename() == "test2") {  // the paper mission's run: a full solver section
      CHECK(o.search.timeLimitSeconds == 900.0);
      CHECK(o.search.threads == 1);
      CHECK(o.search.restartScale == 2);
      CHECK(o.search.nogoodsLimit == 128);
      CHECK(o.search.commitDistance == 120);
      CHECK(o.search.adaptiveDistance == 40);
      CHECK(o.model.psiMobile == 0);
      CHECK(o.model.psiImmobile == 0);
      REQUIRE(w.size() == 1);
      // 25 values in the file, 10 applied (the six above, two bound-offsets, two bounded flags).
      CHECK(listed == 15);
      CHECK(count(w[0].message, "'search/options/lpsolver'") == 1);
      CHECK(count(w[0].message, "'search/options/cost-function/safety/weight' ignored") == 1);
      // Applied keys are not listed as ignored.
      CHECK(count(w[0].message, "total_timeout_in_s") == 0);
      CHECK(count(w[0].message, "bound-offset") == 0);
    } else if (text.find("<templ-gui>") != std::string::npos) {  // GUI-only settings
      REQUIRE(w.size() == 1);
      CHECK(listed == 1);
      CHECK(count(w[0].message, "'templ-gui/min_solutions'") == 1);
      CHECK(o.search.timeLimitSeconds == PlannerOptions{}.search.timeLimitSeconds);
    } else {  // the empty <qxcfg/>: nothing to apply, nothing to say
      CHECK(d.items().empty());
    }
    ++loaded;
  }
  CHECK(loaded == 5);
}

TEST_CASE("qxcfg: upstream <qxcfg> configuration files load (with the ignored keys listed once) - solve --config") {
  using redplan::test::quoted;
  const fs::path mission = redplan::test::kMissionsDir / "tiny/one-rover-one-payload.xml";
  auto r = redplan::test::runRedplan("solve " + quoted(mission) + " --config " + quoted(kBundled) +
                                     " --print-options");
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK(r.out.find("psi-mobile = 1") != std::string::npos);
  CHECK(r.out.find("time-limit = 20.0") != std::string::npos);
  CHECK(count(r.err, "not applied") == 1);
  CHECK(count(r.err, "templ-gui/min_solutions") == 1);
  // The command line still wins over the file.
  auto c = redplan::test::runRedplan("solve " + quoted(mission) + " --config " + quoted(kBundled) +
                                     " --psi-mobile 0 --print-options");
  REQUIRE(c.code == 0);
  CHECK(c.out.find("psi-mobile = 0") != std::string::npos);
  // Not a configuration at all: one positioned error, exit 2.
  const fs::path bad = redplan::test::tempPath("bad.qxcfg");
  std::ofstream(bad) << "<?xml version=\"1.0\"?>\n<settings/>\n";
  auto b = redplan::test::runRedplan("solve " + quoted(mission) + " --config " + quoted(bad));
  CHECK(b.code == 2);
  CHECK(b.err.find(bad.string() + ":2:") != std::string::npos);
  CHECK(b.err.find("<qxcfg>") != std::string::npos);
  fs::remove(bad);
}
}
