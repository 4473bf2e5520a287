// SPDX-License-Identifier: BSD-3-Clause
// What a new user meets on the command line: nonsense in a mission or a TOML model is an error or
// a warning with its place, an infeasible mission is explained by `check` and `solve`, and the
// user documentation and every --help text name no file outside the repository. One test case
// per bullet of the validation and explanation items, named after it.
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <unistd.h>

#include "test/redplan_process.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;
using redplan::test::kMissionsDir;
using redplan::test::kSourceDir;

namespace {

struct Run {
  int code = -1;
  std::string out, err;
};

fs::path tempPath(const std::string& name) {
  return fs::temp_directory_path() / ("redplan_usability_" + std::to_string(getpid()) + "_" + name);
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// `redplan <args>`: exit code, stdout and stderr.
Run runRedplan(const std::string& args) {
  const auto r = redplan::test::runRedplan(args);
  return Run{r.code, r.out, r.err};
}

fs::path writeTemp(const std::string& name, const std::string& text) {
  const fs::path p = tempPath(name);
  std::ofstream(p) << text;
  return p;
}

/// Line (1-based) of the first occurrence of `needle` in `text`.
int lineOf(const std::string& text, const std::string& needle) {
  const auto at = text.find(needle);
  REQUIRE(at != std::string::npos);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

const std::string kSchema = "http://www.rock-robotics.org/2014/01/om-schema#";

/// The bundled one-rover-one-payload mission with `extraRequirements` and `extraConstraints` added.
std::string roverMission(const std::string& extraRequirements, const std::string& extraConstraints) {
  std::string xml = slurp(kMissionsDir / "tiny" / "one-rover-one-payload.xml");
  xml.insert(xml.find("  </requirements>"), extraRequirements);
  xml.insert(xml.find("    </temporal-constraints>"), extraConstraints);
  return xml;
}

std::string requirementXml(int id, const std::string& at, const std::string& from, const std::string& to,
                           const std::string& type, int n) {
  return "    <requirement id=\"" + std::to_string(id) + "\">\n      <spatial-requirement><location><id>" + at +
         "</id></location></spatial-requirement>\n      <temporal-requirement><from>" + from + "</from><to>" + to +
         "</to></temporal-requirement>\n      <resource-requirement>\n        <resource><model>" + kSchema + type +
         "</model><minCardinality>" + std::to_string(n) +
         "</minCardinality></resource>\n      </resource-requirement>\n    </requirement>\n";
}

}  // namespace

TEST_SUITE("app") {
  TEST_CASE("validation: a mobile agent type with velocity 0 is an error naming the type and the override (exit 2)") {
    const auto file = kMissionsDir / "invalid" / "zero_velocity_override.xml";
    const int line = lineOf(slurp(file), "<override>");
    for (const char* cmd : {"solve", "check"}) {
      const Run r = runRedplan(std::string(cmd) + " " + file.string() + " --om-path " + (kMissionsDir / "orgmodels").string());
      CHECK(r.code == 2);
      CHECK(r.out.empty());
      CHECK(r.err.find(file.string() + ":" + std::to_string(line) + ":") != std::string::npos);
      CHECK(r.err.find("SherpaTT") != std::string::npos);
      CHECK(r.err.find("nominalVelocity = 0") != std::string::npos);
    }
  }

  TEST_CASE("validation: a misspelt property in a TOML model is an error with a suggestion") {
    std::string toml = slurp(kMissionsDir / "orgmodels" / "paper-example.toml");
    const auto at = toml.find("nominalVelocity = ");  // the property, not the comment that names it
    REQUIRE(at != std::string::npos);
    toml.replace(at, std::string("nominalVelocity").size(), "nominalVelocty");
    const auto file = writeTemp("typo.toml", toml);
    const Run r = runRedplan("om show " + file.string());
    CHECK(r.code == 2);
    CHECK(r.err.find(file.string() + ":" + std::to_string(lineOf(toml, "nominalVelocty = ")) + ":") != std::string::npos);
    CHECK(r.err.find("did you mean 'nominalVelocity'") != std::string::npos);
    fs::remove(file);
  }

  TEST_CASE("validation: a requirement on timepoints not ordered after the mission start is a warning") {
    const std::string xml = roverMission(requirementXml(2, "site", "t8", "t9", "SherpaTT", 1), "");
    const auto file = writeTemp("unordered.xml", xml);
    const Run r = runRedplan("check " + file.string());
    CHECK(r.err.find(file.string() + ":" + std::to_string(lineOf(xml, "<requirement id=\"2\"")) +
                     ":") != std::string::npos);
    CHECK(r.err.find("warning: requirement 2 starts at timepoint 't8'") != std::string::npos);
    fs::remove(file);
  }

  TEST_CASE("validation: a timepoint used only in temporal constraints is a warning") {
    const std::string xml = roverMission("", "      <lessThan lval=\"t3\" rval=\"t9\"/>\n");
    const auto file = writeTemp("constraint-only.xml", xml);
    const Run r = runRedplan("check " + file.string());
    CHECK(r.code == 0);
    CHECK(r.err.find(file.string() + ":" + std::to_string(lineOf(xml, "rval=\"t9\"")) + ":") != std::string::npos);
    CHECK(r.err.find("timepoint 't9' is used only in temporal constraints") != std::string::npos);
    fs::remove(file);
  }

  TEST_CASE("validation: start requirements naming more agents than the pool has are a warning") {
    // A second start requirement (t0 is the start of both) asks for the only SherpaTT again.
    const std::string xml = roverMission(requirementXml(2, "site", "t0", "t5", "SherpaTT", 1), "");
    const auto file = writeTemp("beyond-pool.xml", xml);
    const Run r = runRedplan("check " + file.string());
    CHECK(r.err.find(file.string() + ":" + std::to_string(lineOf(xml, "<requirement id=\"2\"")) + ":") !=
          std::string::npos);
    CHECK(r.err.find("start requirements name more SherpaTT agents than the pool has (1)") != std::string::npos);
    fs::remove(file);
  }

  TEST_CASE("validation: check and solve report a requirement no composition of the pool can provide") {
    const auto file = kMissionsDir / "tiny" / "no-soil-sampler.xml";
    const int line = lineOf(slurp(file), "<requirement id=\"1\"");
    const Run check = runRedplan("check " + file.string());
    CHECK(check.code == 1);
    CHECK(check.err.find(file.string() + ":" + std::to_string(line) + ":") != std::string::npos);
    CHECK(check.err.find("SoilSamplingProvider") != std::string::npos);
    const Run solve = runRedplan("solve " + file.string() + " --time-limit 30");
    CHECK(solve.code == 1);
    CHECK(solve.out.find("status: infeasible") != std::string::npos);
    CHECK(solve.out.find("why infeasible:") != std::string::npos);
    CHECK(solve.out.find("unprovidable: requirement 1") != std::string::npos);
    const Run json = runRedplan("solve " + file.string() + " --time-limit 30 --json");
    const auto j = nlohmann::json::parse(json.out);
    CHECK(j["search"]["nodes"] == 0);  // stopped before any search
    REQUIRE(j["explanation"].size() == 1);
    CHECK(j["explanation"][0]["kind"] == "unprovidable");
    CHECK(j["explanation"][0]["line"] == line);
    CHECK(j["explanation"][0]["file"] == file.string());
  }

  TEST_CASE("why infeasible: solve prints the explanation and --json lists it under explanation") {
    const auto file = kMissionsDir / "tiny" / "infeasible-in-time.xml";
    const std::string xml = slurp(file);
    const Run text = runRedplan("solve " + file.string() + " --time-limit 30");
    CHECK((text.code == 1 || text.code == 9));  // infeasible, or infeasible within the model's restrictions
    CHECK(text.out.find("why infeasible: these 2 mission elements cannot hold together") != std::string::npos);
    const Run json = runRedplan("solve " + file.string() + " --time-limit 30 --json");
    CHECK((json.code == 1 || json.code == 9));
    const auto j = nlohmann::json::parse(json.out);
    REQUIRE(j["explanation"].size() == 2);
    CHECK(j["explanation"][0]["kind"] == "requirement");
    CHECK(j["explanation"][0]["line"] == lineOf(xml, "<requirement id=\"1\""));
    CHECK(j["explanation"][1]["kind"] == "duration");
    CHECK(j["explanation"][1]["line"] == lineOf(xml, "<duration"));
    for (const auto& item : j["explanation"]) {
      CHECK(item.contains("message"));
      CHECK(item["file"] == file.string());
    }
  }

  TEST_CASE("options: booleans accept --x, --x=true|false and --x true|false in solve and verify") {
    const auto mission = (kMissionsDir / "tiny" / "one-rover-one-payload.xml").string();
    const auto plan = (kMissionsDir / "tiny" / "one-rover-one-payload.plan.json").string();
    for (const char* form : {"--allow-partial", "--allow-partial=true", "--allow-partial true", "--allow-partial false",
                             "--allow-partial=false"}) {
      CAPTURE(form);
      CHECK(runRedplan("solve " + mission + " --time-limit 20 --print-options " + form).code == 0);
      CHECK(runRedplan("verify " + mission + " " + plan + " " + form).code == 0);
    }
    const Run off = runRedplan("solve " + mission + " --print-options --flow.integral false");
    CHECK(off.code == 0);
    CHECK(off.out.find("integral = false") != std::string::npos);
    const Run on = runRedplan("solve " + mission + " --print-options --allow-partial true");
    CHECK(on.out.find("allow-partial = true") != std::string::npos);
  }

  TEST_CASE("options: --print-options prints the options and exits without solving") {
    const Run r = runRedplan("solve " + (kMissionsDir / "tiny" / "one-rover-one-payload.xml").string() + " --print-options");
    CHECK(r.code == 0);
    CHECK(r.out.find("status:") == std::string::npos);
    CHECK(r.out.find("[search]") != std::string::npos);
  }

  TEST_CASE("options: om --help lists every om subcommand") {
    const Run r = runRedplan("om --help");
    for (const char* sub : {"show", "query", "mapping", "convert"}) {
      CAPTURE(sub);
      CHECK(r.out.find(std::string("  ") + sub) != std::string::npos);
    }
    CHECK(runRedplan("--help").out.find("show, query, mapping, convert") != std::string::npos);
  }

  TEST_CASE("options: suggestions are case-insensitive and cover types, locations and timepoints") {
    std::string xml = roverMission("", "");
    const auto at = xml.find("#SherpaTT</model><maxCardinality>");
    REQUIRE(at != std::string::npos);
    xml.replace(at, std::string("#SherpaTT").size(), "#Sherpatt");
    const auto loc = xml.find("<id>site</id></location></spatial");
    REQUIRE(loc != std::string::npos);
    xml.replace(loc, std::string("<id>site</id>").size(), "<id>Site</id>");
    const auto file = writeTemp("typos.xml", xml);
    const Run r = runRedplan("check " + file.string());
    CHECK(r.code == 2);
    CHECK(r.err.find("did you mean 'http://www.rock-robotics.org/2014/01/om-schema#SherpaTT'") != std::string::npos);
    CHECK(r.err.find("unknown location 'Site' (did you mean 'site'?)") != std::string::npos);
    fs::remove(file);
    const auto tp = writeTemp("timepoint-typo.xml", roverMission("", "      <lessThan lval=\"t3\" rval=\"T3\"/>\n"));
    const Run w = runRedplan("check " + tp.string());
    CHECK(w.code == 0);
    CHECK(w.err.find("timepoint 'T3' is used only in temporal constraints, by no requirement (did you mean 't3'?)") !=
          std::string::npos);
    fs::remove(tp);
  }

  TEST_CASE("org model: owl:imports resolve beside the importing file first, then the catalog") {
    const fs::path dir = tempPath("omcopy");
    fs::remove_all(dir);
    fs::create_directories(dir);
    const fs::path owl = kMissionsDir / "orgmodels" / "owl";
    fs::copy_file(owl / "http___www_rock-robotics_org_2015_12_projects_TransTerrA.owl", dir / "om-project-transterra.owl");
    // An edited robot file under a name of the user's choosing: found by the ontology it declares.
    std::string sherpa = slurp(owl / "http___www_rock-robotics_org_2015_12_robots_SherpaTT.owl");
    const std::string v = ">0.5</om-schema:nominalVelocity>";
    REQUIRE(sherpa.find(v) != std::string::npos);
    sherpa.replace(sherpa.find(v), v.size(), ">0.7</om-schema:nominalVelocity>");
    std::ofstream(dir / "my-sherpatt.owl") << sherpa;
    const Run r = runRedplan("om show " + (dir / "om-project-transterra.owl").string());
    CHECK(r.code == 0);
    const auto at = r.out.find("SherpaTT  <");
    REQUIRE(at != std::string::npos);
    const auto props = r.out.find("properties:", at);
    CHECK(r.out.substr(props, r.out.find('\n', props) - props).find("nominalVelocity 0.7") != std::string::npos);
    fs::remove_all(dir);
  }

  TEST_CASE("org model: a relative <organization_model> path resolves against the mission file") {
    const fs::path dir = tempPath("relative");
    fs::remove_all(dir);
    fs::create_directories(dir / "models");
    fs::copy_file(kMissionsDir / "orgmodels" / "transterra.toml", dir / "models" / "tt.toml");
    std::string xml = slurp(kMissionsDir / "tiny" / "one-rover-one-payload.xml");
    const std::string iri = "http://www.rock-robotics.org/2015/12/projects/TransTerrA";
    xml.replace(xml.find(iri), iri.size(), "models/tt.toml");
    std::ofstream(dir / "mission.xml") << xml;
    // Run from elsewhere: the path must not depend on the working directory.
    const Run r = runRedplan("check " + (dir / "mission.xml").string());
    CHECK(r.code == 0);
    CHECK(r.out.find("tt.toml") != std::string::npos);
    fs::remove_all(dir);
  }

  TEST_CASE("org model: --catalog works on every command that loads a model") {
    const auto catalog = writeTemp("catalog.toml", "\"http://www.rock-robotics.org/2015/12/projects/TransTerrA\" = \"" +
                                                      (kMissionsDir / "orgmodels" / "transterra.toml").string() + "\"\n");
    const auto mission = (kMissionsDir / "tiny" / "one-rover-one-payload.xml").string();
    const auto plan = (kMissionsDir / "tiny" / "one-rover-one-payload.plan.json").string();
    const std::string c = " --catalog " + catalog.string();
    const Run check = runRedplan("check " + mission + c);
    CHECK(check.code == 0);
    CHECK(check.out.find("transterra.toml") != std::string::npos);
    CHECK(runRedplan("verify " + mission + " " + plan + c).code == 0);
    CHECK(runRedplan("analyse " + mission + " " + plan + c).code == 0);
    const int solved = runRedplan("solve " + mission + c + " --time-limit 20").code;
    CHECK((solved == 0 || solved == 8));  // a plan (optimal, or optimal within the model's restrictions)
    CHECK(runRedplan("om show http://www.rock-robotics.org/2015/12/projects/TransTerrA" + c).code == 0);
    fs::remove(catalog);
  }

  TEST_CASE("org model: the plan file records the model, and verify and analyse use it when --om is absent") {
    // The mission names a model nobody has; --om gives the one to plan with.
    const std::string xml = "<?xml version=\"1.0\"?>\n<mission>\n  <name>recorded-model</name>\n"
        "  <organization_model>http://example.org/no-such-model</organization_model>\n  <resources>\n"
        "    <resource><model>" + kSchema + "SherpaTT</model><maxCardinality>1</maxCardinality></resource>\n"
        "  </resources>\n  <constants>\n    <location><id>depot</id><x>0</x><y>0</y><z>0</z></location>\n"
        "    <location><id>site</id><x>100</x><y>0</y><z>0</z></location>\n  </constants>\n  <requirements>\n" +
        requirementXml(0, "depot", "t0", "t1", "SherpaTT", 1) + requirementXml(1, "site", "t2", "t3", "LocationImageProvider", 1) +
        "  </requirements>\n  <constraints>\n    <temporal-constraints>\n      <lessThan lval=\"t1\" rval=\"t2\"/>\n"
        "    </temporal-constraints>\n  </constraints>\n</mission>\n";
    const auto mission = writeTemp("recorded.xml", xml);
    const auto plan = tempPath("recorded.plan.json");
    const auto model = (kMissionsDir / "orgmodels" / "paper-example.toml").string();
    CHECK(runRedplan("check " + mission.string()).code == 2);  // the mission's own model cannot be found
    const Run solve = runRedplan("solve " + mission.string() + " --om " + model + " --time-limit 20 --out " + plan.string());
    REQUIRE((solve.code == 0 || solve.code == 8));
    const auto j = nlohmann::json::parse(slurp(plan));
    CHECK(j["organization_model"]["iri"] == "http://redplan.example.org/orgmodels/paper-example");
    CHECK(fs::equivalent(fs::path(j["organization_model"]["file"].get<std::string>()), model));
    const Run verify = runRedplan("verify " + mission.string() + " " + plan.string());
    CHECK(verify.code == 0);
    CHECK(verify.out.find("valid") != std::string::npos);
    CHECK(runRedplan("analyse " + mission.string() + " " + plan.string()).code == 0);
    fs::remove(mission);
    fs::remove(plan);
  }

  TEST_CASE("org model: om convert writes no blank-node classes") {
    const auto out = tempPath("converted.toml");
    const Run r = runRedplan("om convert http://www.rock-robotics.org/2015/12/projects/TransTerrA " + out.string());
    CHECK(r.code == 0);
    const std::string toml = slurp(out);
    CHECK(toml.find("[classes]") != std::string::npos);
    CHECK(toml.find("\"_:") == std::string::npos);
    fs::remove(out);
  }

  TEST_CASE("documentation: README, the user documentation and every --help text name no file outside the repository") {
    // Paths that leave the repository, and references to texts a user of the repository lacks.
    const std::regex outside(R"((\.\./)+shared|/w[o]rk/|shared/(spec|corpus|reference|seed)|templ-solver\.md|moreorg\.md|conventions\.md)");
    std::vector<fs::path> pages = {kSourceDir / "README.md"};
    for (const auto& e : fs::recursive_directory_iterator(kSourceDir / "docs"))
      if (e.path().extension() == ".md") pages.push_back(e.path());
    CHECK(pages.size() >= 8);
    for (const auto& p : pages) {
      CAPTURE(p.string());
      std::smatch m;
      const std::string text = slurp(p);
      CHECK_FALSE(std::regex_search(text, m, outside));
      if (!m.empty()) INFO(m.str());
    }
    // Every --help: the root, every subcommand and every subcommand of a group.
    std::vector<std::string> commands = {""};
    const Run root = runRedplan("--help");
    REQUIRE(root.code == 0);
    const std::regex sub(R"(^  ([a-z][a-z-]*)\s)");
    std::istringstream lines(root.out);
    bool inSubcommands = false;
    for (std::string line; std::getline(lines, line);) {
      if (line.rfind("SUBCOMMANDS", 0) == 0 || line.rfind("Subcommands:", 0) == 0) inSubcommands = true;
      std::smatch m;
      if (inSubcommands && std::regex_search(line, m, sub)) commands.push_back(m[1]);
    }
    CHECK(commands.size() >= 6);
    for (const std::string group : {"om"}) {
      const Run g = runRedplan(group + " --help");
      std::istringstream gl(g.out);
      bool in = false;
      for (std::string line; std::getline(gl, line);) {
        if (line.rfind("SUBCOMMANDS", 0) == 0 || line.rfind("Subcommands:", 0) == 0) in = true;
        std::smatch m;
        if (in && std::regex_search(line, m, sub)) commands.push_back(group + " " + m[1].str());
      }
    }
    const std::regex sourceFile(R"([a-z_/]+\.(hpp|cpp)\b)");
    for (const auto& c : commands) {
      CAPTURE(c);
      const Run h = runRedplan(c + " --help");
      CHECK(h.code == 0);
      CHECK_FALSE(std::regex_search(h.out, outside));
      CHECK_FALSE(std::regex_search(h.out, sourceFile));
    }
  }
}
