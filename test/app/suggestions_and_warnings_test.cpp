// SPDX-License-Identifier: BSD-3-Clause
// Issue 17 item 5 (one option vocabulary), two bullets: "did you mean" is case-insensitive and
// covers functionalities, locations and timepoints; mission warnings print once in every command
// that loads a mission (verify and import-templ printed them twice). One test case per bullet.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "test/redplan_process.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;
using redplan::test::kMissionsDir;
using redplan::test::quoted;
using redplan::test::readFile;
using redplan::test::runRedplan;

namespace {

const std::string kSchema = "http://www.rock-robotics.org/2014/01/om-schema#";

/// `text` with the first occurrence of `from` after `after` replaced by `to`.
std::string replaced(std::string text, const std::string& after, const std::string& from, const std::string& to) {
  const auto at = text.find(from, text.find(after));
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

fs::path writeTemp(const std::string& name, const std::string& text) {
  const fs::path p = redplan::test::tempPath(name);
  std::ofstream(p) << text;
  return p;
}

/// How often each warning line occurs in `err`.
std::map<std::string, int> warningLines(const std::string& err) {
  std::map<std::string, int> n;
  std::istringstream in(err);
  for (std::string line; std::getline(in, line);)
    if (line.find(": warning: ") != std::string::npos) ++n[line];
  return n;
}

/// Every warning printed exactly once; returns the number of distinct warnings.
std::size_t checkOnce(const std::string& what, const std::string& err) {
  const auto n = warningLines(err);
  for (const auto& [line, count] : n) CHECK_MESSAGE(count == 1, what << ": printed " << count << " times: " << line);
  return n.size();
}

}  // namespace

TEST_SUITE("app") {
TEST_CASE("options: suggestions are case-insensitive and cover functionalities, locations and timepoints") {
  const std::string base = readFile(kMissionsDir / "tiny" / "two-rovers-image.xml");
  // A functionality written in the wrong case, and one misspelt.
  for (const std::string typo : {"locationimageprovider", "LocationImageProvidr"}) {
    CAPTURE(typo);
    const auto file = writeTemp("fn-typo.xml", replaced(base, "requirement id=\"1\"", "#LocationImageProvider", "#" + typo));
    for (const char* cmd : {"check", "solve"}) {
      const auto r = runRedplan(std::string(cmd) + " " + quoted(file) + (cmd == std::string("solve") ? " --time-limit 5" : ""));
      CHECK(r.code == 2);
      CHECK(r.out.empty());
      CHECK_MESSAGE(r.err.find("unknown agent type or functionality '" + kSchema + typo + "' (did you mean '" + kSchema +
                               "LocationImageProvider'?)") != std::string::npos,
                    r.err);
    }
    fs::remove(file);
  }
  // A location in capitals.
  {
    const auto file = writeTemp("loc-typo.xml", replaced(base, "requirement id=\"2\"", "<id>siteB</id>", "<id>SITEB</id>"));
    const auto r = runRedplan("check " + quoted(file));
    CHECK(r.code == 2);
    CHECK_MESSAGE(r.err.find("requirement 2 refers to unknown location 'SITEB' (did you mean 'siteB'?)") !=
                      std::string::npos,
                  r.err);
    fs::remove(file);
  }
  // A timepoint in the wrong case in a requirement: unordered, so read as a start requirement; the
  // warning names the timepoint meant.
  {
    const auto file = writeTemp("tp-typo.xml", replaced(base, "requirement id=\"2\"", "<from>t2</from>", "<from>T2</from>"));
    const auto r = runRedplan("check " + quoted(file));
    CHECK(r.code == 0);
    CHECK_MESSAGE(r.err.find("requirement 2 starts at timepoint 'T2' (did you mean 't2'?), which no temporal "
                             "constraint orders after the mission start 't0'") != std::string::npos,
                  r.err);
    fs::remove(file);
  }
  // No suggestion where nothing is close: a name is never "corrected" into an unrelated one.
  {
    const auto file = writeTemp("fn-far.xml", replaced(base, "requirement id=\"1\"", "#LocationImageProvider", "#Xyz"));
    const auto r = runRedplan("check " + quoted(file));
    CHECK(r.code == 2);
    CHECK(r.err.find("'" + kSchema + "Xyz'") != std::string::npos);
    CHECK(r.err.find("did you mean") == std::string::npos);
    fs::remove(file);
  }
}

TEST_CASE("options: warnings print once (verify and import-templ)") {
  // The bundled mission with an unused location and a timepoint only a constraint names: two
  // warnings, each must appear once whatever the command.
  std::string xml = readFile(kMissionsDir / "tiny" / "one-rover-one-payload.xml");
  xml.insert(xml.find("  </constants>"), "    <location><id>spare</id><x>9</x><y>9</y><z>0</z></location>\n");
  xml.insert(xml.find("    </temporal-constraints>"), "      <lessThan lval=\"t3\" rval=\"t9\"/>\n");
  const auto mission = writeTemp("warnings.xml", xml);
  const auto out = redplan::test::tempPath("warnings.plan.json");
  const auto html = redplan::test::tempPath("warnings.html");
  // solve first: the others read its plan (the bundled plan has no time for t9).
  const std::vector<std::pair<std::string, std::string>> commands = {
      {"solve", "solve " + quoted(mission) + " --time-limit 10 --out " + quoted(out)},
      {"check", "check " + quoted(mission)},
      {"verify", "verify " + quoted(mission) + " " + quoted(out)},
      {"analyse", "analyse " + quoted(mission) + " " + quoted(out)},
      {"view", "view " + quoted(mission) + " " + quoted(out) + " -o " + quoted(html)},
  };
  for (const auto& [name, args] : commands) {
    CAPTURE(name);
    const auto r = runRedplan(args);
    CHECK_MESSAGE((r.code == 0 || r.code == 8), r.err);
    const auto lines = warningLines(r.err);
    const std::size_t distinct = checkOnce(name, r.err);
    // analyse and view report on a plan and show only the mission's errors (app/mission_options.cpp).
    if (name == "analyse" || name == "view") {
      CHECK(distinct == 0);
      continue;
    }
    CHECK(distinct >= 2);
    bool spare = false, t9 = false;
    for (const auto& [line, count] : lines) {
      spare = spare || line.find("location 'spare' is used by no requirement") != std::string::npos;
      t9 = t9 || line.find("timepoint 't9' is used only in temporal constraints") != std::string::npos;
    }
    CHECK(spare);
    CHECK(t9);
  }
  fs::remove(mission);
  fs::remove(out);
  fs::remove(html);

  // import-templ reads an upstream solution: the corpus's reference runs (their missions warn
  // about unused locations and constraint-only timepoints).
  if (!redplan::test::corpusAvailable()) {
    MESSAGE("SKIPPED (import-templ part): corpus not found at " << redplan::test::kCorpusDir);
    return;
  }
  const fs::path runs = redplan::test::kCorpusDir / "templ/test/data/solution_simulation/sample_mission";
  std::size_t warned = 0;
  for (const auto& [run, missionName] : std::vector<std::pair<std::string, std::string>>{
           {"test2/4", "test2/specs/4_mission.xml"}, {"test1/0", "test1/specs/solution_analysis_test_mission.xml"}}) {
    CAPTURE(run);
    const auto plan = redplan::test::tempPath("imported.plan.json");
    const auto r = runRedplan("import-templ " + quoted(runs / missionName) + " " +
                              quoted(runs / run / "final_solution_network.gexf") + " -o " + quoted(plan));
    CHECK_MESSAGE(r.code == 0, r.err);
    const std::size_t n = checkOnce("import-templ " + run, r.err);
    // The same warnings as `check` gives for the mission.
    const auto c = runRedplan("check " + quoted(runs / missionName));
    CHECK(warningLines(c.err) == warningLines(r.err));
    CHECK(n >= 1);
    warned += n;
    fs::remove(plan);
  }
  CHECK(warned >= 2);
}
}
