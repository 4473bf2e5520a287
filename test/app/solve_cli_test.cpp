// SPDX-License-Identifier: BSD-3-Clause
// End-to-end tests of `redplan solve`: exit codes 0 / 1 / 2 / 3 / 8 / 9, the plan file (top-level
// status, restrictions and caps, accepted by `redplan verify`), no output file on bad input, config
// files and --print-options.
#include <cmath>
#include <doctest/doctest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <unistd.h>

#include "test/redplan_process.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;
using redplan::test::kMissionsDir;
using redplan::test::runRedplan;
using Run = redplan::test::CliRun;

namespace {

std::string tiny(const std::string& f) { return (kMissionsDir / "tiny" / f).string(); }

/// Exit codes of a run that wrote a plan: 0 (optimal or feasible) or 8 (optimal under restriction).
bool wrotePlan(int code) { return code == 0 || code == 8; }

fs::path tempFile(const std::string& name) {
  fs::path p = fs::temp_directory_path() / ("redplan_solve_cli_" + std::to_string(getpid()) + "_" + name);
  fs::remove(p);
  return p;
}

nlohmann::json readJson(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

}  // namespace

TEST_SUITE("app") {
TEST_CASE("solve cli: a mission the layered model covers exactly exits 0, status optimal, no restriction") {
  // One location: no plan has a leg (stationary lemma), and the order is total.
  const fs::path plan = tempFile("stationary.json");
  Run r = runRedplan("solve " + tiny("stationary-watch.xml") + " --time-limit 30 --out " + plan.string());
  CHECK(r.code == 0);
  CHECK(r.out.find("status: optimal\n") != std::string::npos);
  CHECK(r.out.find("restrictions: none") != std::string::npos);
  CHECK(r.out.find("caps: psi_mobile 0, psi_immobile 0") != std::string::npos);
  REQUIRE(fs::exists(plan));
  const auto j = readJson(plan);
  CHECK(j["status"] == "optimal");
  CHECK(j["restrictions"].empty());
  CHECK(j["caps"]["psi_mobile"] == 0);
  Run v = runRedplan("verify " + tiny("stationary-watch.xml") + " " + plan.string());
  CHECK(v.code == 0);
}

TEST_CASE("solve cli: two carriers with payloads exit 8, status optimal-under-restriction, the restriction named") {
  // relay-three-sites: two SherpaTT carry payloads, and no lemma bounds the legs that could help.
  const fs::path plan = tempFile("relay.json");
  Run r = runRedplan("solve " + tiny("relay-three-sites.xml") + " --time-limit 30 --out " + plan.string());
  CHECK(r.code == 8);
  CHECK(r.out.find("status: optimal-under-restriction\n") != std::string::npos);
  CHECK(r.out.find("status: optimal\n") == std::string::npos);
  CHECK(r.out.find("  one-leg-per-gap: at most one leg per agent") != std::string::npos);
  CHECK(r.out.find("(under the restrictions)") != std::string::npos);
  REQUIRE(fs::exists(plan));
  const auto j = readJson(plan);
  CHECK(j["status"] == "optimal-under-restriction");
  REQUIRE(j["restrictions"].size() >= 1);
  CHECK(j["restrictions"][0]["id"] == "one-leg-per-gap");
  Run v = runRedplan("verify " + tiny("relay-three-sites.xml") + " " + plan.string());
  CHECK(v.code == 0);
  Run js = runRedplan("solve " + tiny("relay-three-sites.xml") + " --time-limit 30 --json");
  CHECK(js.code == 8);
  const auto s = nlohmann::json::parse(js.out);
  CHECK(s["status"] == "optimal-under-restriction");
  CHECK(s["bound_under_restriction"] == true);
  CHECK(s["restrictions"][0]["id"] == "one-leg-per-gap");
}

TEST_CASE("solve cli: two rovers with nothing to carry are exact with legs across layers, restricted without") {
  // two-rovers-image: lemma "no cargo" (docs/design/model.md), exit 0 and no restriction; the
  // layered model alone (model.transit-legs 0) names one leg per gap and exits 8 without the
  // proof by relaxation, and with it (the default) the relaxation, which has no cargo either,
  // proves the restricted optimum exact.
  Run exact = runRedplan("solve " + tiny("two-rovers-image.xml") + " --time-limit 30 --json");
  CHECK(exact.code == 0);
  const auto e = nlohmann::json::parse(exact.out);
  CHECK(e["status"] == "optimal");
  CHECK(e["restrictions"].empty());
  CHECK(e["relaxation"]["outcome"] == "not-tried");
  Run layered = runRedplan("solve " + tiny("two-rovers-image.xml") +
                           " --time-limit 30 --model.transit-legs 0 --search.relaxation-proof=false --json");
  CHECK(layered.code == 8);
  const auto l = nlohmann::json::parse(layered.out);
  CHECK(l["status"] == "optimal-under-restriction");
  CHECK(l["restrictions"][0]["id"] == "one-leg-per-gap");
  Run proved = runRedplan("solve " + tiny("two-rovers-image.xml") + " --time-limit 30 --model.transit-legs 0 --json");
  CHECK(proved.code == 0);
  const auto p = nlohmann::json::parse(proved.out);
  CHECK(p["status"] == "optimal");
  CHECK(p["restrictions"].empty());
  CHECK(p["relaxation"]["outcome"] == "proved");
  CHECK(std::abs(p["plan"]["cost"]["cost"].get<double>() - e["plan"]["cost"]["cost"].get<double>()) <= 1e-6);
  // Two carriers with a relay: the relaxation has a cheaper plan, so the restriction stays.
  Run relay = runRedplan("solve " + tiny("relay-three-sites.xml") + " --time-limit 30 --json");
  CHECK(relay.code == 8);
  CHECK(nlohmann::json::parse(relay.out)["relaxation"]["outcome"] == "refuted");
}

TEST_CASE("solve cli: the flow check's counters are in --json and the summary, zero when it is off") {
  // The payload must ride: the exact flow check runs at least once on the leaf.
  Run on = runRedplan("solve " + tiny("one-rover-one-payload.xml") + " --time-limit 30 --json");
  REQUIRE(wrotePlan(on.code));
  const auto j = nlohmann::json::parse(on.out);
  CHECK(j["flow"]["checks"].get<long>() >= 1);
  CHECK(j["flow"]["lp_checks"] == 0);
  Run off = runRedplan("solve " + tiny("one-rover-one-payload.xml") + " --time-limit 30 --model.flow-check off --json");
  REQUIRE(wrotePlan(off.code));
  CHECK(nlohmann::json::parse(off.out)["flow"]["checks"] == 0);
  Run text = runRedplan("solve " + tiny("one-rover-one-payload.xml") + " --time-limit 30");
  CHECK(text.out.find("\nflow: ") != std::string::npos);
}

TEST_CASE("solve cli: a proved infeasible mission exits 1 and writes status infeasible") {
  // Nothing is mobile: no plan has a leg, so the layered model is exact (stationary lemma).
  const fs::path plan = tempFile("infeasible.json");
  Run r = runRedplan("solve " + tiny("no-carrier.xml") + " --time-limit 30 --json --out " + plan.string());
  CHECK(r.code == 1);
  auto j = nlohmann::json::parse(r.out);
  CHECK(j["status"] == "infeasible");
  CHECK(j["restrictions"].empty());
  CHECK(j["plan"].is_null());
  REQUIRE(fs::exists(plan));
  CHECK(readJson(plan)["status"] == "infeasible");
}

TEST_CASE("solve cli: no plan within the model's restrictions exits 9, never 'infeasible'") {
  const fs::path plan = tempFile("restricted_infeasible.json");
  Run r = runRedplan("solve " + tiny("carriers-too-few.xml") + " --time-limit 30 --json --out " + plan.string());
  CHECK(r.code == 9);
  auto j = nlohmann::json::parse(r.out);
  CHECK(j["status"] == "infeasible-under-restriction");
  // One SherpaTT carries: waypoint layers were searched, up to the cap, and the bound is named.
  CHECK(j["restrictions"][0]["id"] == "legs-per-gap");
  REQUIRE(fs::exists(plan));
  CHECK(readJson(plan)["status"] == "infeasible-under-restriction");
  CHECK(readJson(plan)["restrictions"].size() == j["restrictions"].size());
}

TEST_CASE("solve cli: a limit without a plan exits 3 with status unknown") {
  const fs::path plan = tempFile("limit.json");
  Run r = runRedplan("solve " + tiny("relay-three-sites.xml") + " --node-limit 1 --json --out " + plan.string());
  // One node is not enough for a plan here; if it ever is, the run must say feasible and exit 0.
  auto j = nlohmann::json::parse(r.out);
  if (j["status"] == "unknown") {
    CHECK(r.code == 3);
    CHECK(readJson(plan)["status"] == "unknown");
  } else {
    CHECK((j["status"] == "feasible" || j["status"] == "optimal-under-restriction"));
    CHECK(wrotePlan(r.code));
  }
}

TEST_CASE("solve cli: a model above model.max-size is not posted: exit 3, status unknown, the estimate on stderr") {
  const fs::path plan = tempFile("max_size.json");
  // relay-three-sites: 5 agents x 7 layers = 35 positions + 4 x 5 assignments = 55 > 50
  Run r = runRedplan("solve " + tiny("relay-three-sites.xml") + " --model.max-size 50 --json --out " + plan.string());
  CHECK(r.code == 3);
  CHECK(nlohmann::json::parse(r.out)["status"] == "unknown");
  CHECK(readJson(plan)["status"] == "unknown");
  CHECK(r.err.find("model.max-size = 50") != std::string::npos);
  // the same mission under the limit is solved
  Run ok = runRedplan("solve " + tiny("relay-three-sites.xml") + " --model.max-size 55 --time-limit 1 --json");
  CHECK(wrotePlan(ok.code));
}

TEST_CASE("solve cli: a mission without requirements has nothing to plan: exit 2 with a message") {
  const fs::path plan = tempFile("nothing.json");
  const fs::path mission = tempFile("nothing.xml");
  {
    // relay-three-sites without its requirements
    std::ifstream in(tiny("relay-three-sites.xml"));
    std::stringstream ss;
    ss << in.rdbuf();
    std::string text = ss.str();
    const auto a = text.find("<requirements>"), b = text.find("</requirements>");
    REQUIRE(a != std::string::npos);
    REQUIRE(b != std::string::npos);
    text.replace(a, b + std::string("</requirements>").size() - a, "<requirements></requirements>");
    const auto c = text.find("<constraints>"), d = text.find("</constraints>");
    if (c != std::string::npos && d != std::string::npos) text.erase(c, d + std::string("</constraints>").size() - c);
    std::ofstream(mission) << text;
  }
  Run r = runRedplan("solve " + mission.string() + " --out " + plan.string());
  CHECK(r.code == 2);
  CHECK_FALSE(fs::exists(plan));
  CHECK(r.err.find("error: the mission has no requirements: there is nothing to plan") != std::string::npos);
  fs::remove(mission);
}

TEST_CASE("solve cli: bad options and bad missions exit 2 and write no plan file") {
  const fs::path plan = tempFile("bad.json");
  for (const std::string& args :
       {"solve " + tiny("one-rover-one-payload.xml") + " --threads 0 --out " + plan.string(),
        "solve " + tiny("one-rover-one-payload.xml") + " --strategy nope --out " + plan.string(),
        "solve " + tiny("one-rover-one-payload.xml") + " --weights 1,2 --out " + plan.string(),
        "solve " + (kMissionsDir / "invalid" / "unknown_agent_type.xml").string() + " --out " + plan.string(),
        "solve no-such-file.xml --out " + plan.string()}) {
    INFO(args);
    Run r = runRedplan(args);
    CHECK(r.code == 2);
    CHECK_FALSE(fs::exists(plan));
  }
}

TEST_CASE("solve cli: --print-options output is a config file that gives the same options") {
  const fs::path cfg = tempFile("options.toml");
  Run a = runRedplan("solve " + tiny("one-rover-one-payload.xml") +
                  " --print-options --strategy rbs-luby --psi-mobile 1 --seed 9 --weights 1,-50,-5 --json");
  REQUIRE(wrotePlan(a.code));
  const std::string printed = a.out.substr(0, a.out.find("\n{"));
  std::ofstream(cfg) << printed;
  Run b = runRedplan("solve " + tiny("one-rover-one-payload.xml") + " --config " + cfg.string() + " --print-options --json");
  REQUIRE(wrotePlan(b.code));
  CHECK(b.out.substr(0, b.out.find("\n{")) == printed);
  CHECK(printed.find("strategy = \"rbs-luby\"") != std::string::npos);
  CHECK(printed.find("beta = -50.0") != std::string::npos);
}

TEST_CASE("solve cli: an upstream TemPl configuration sets psi and threads") {
  const fs::path cfg = tempFile("templ.xml");
  std::ofstream(cfg) << "<templ-configuration><TransportNetwork><search><options><threads>1</threads>"
                        "<role-usage><mobile><bounded>true</bounded><bound-offset>2</bound-offset></mobile></role-usage>"
                        "<lp><solver>CLP_SOLVER</solver></lp></options></search></TransportNetwork></templ-configuration>";
  Run r = runRedplan("solve " + tiny("one-rover-one-payload.xml") + " --config " + cfg.string() + " --print-options");
  CHECK(wrotePlan(r.code));
  CHECK(r.out.find("psi-mobile = 2") != std::string::npos);
}
}

TEST_SUITE("app") {
TEST_CASE("solve cli: --warm-start seeds the search from a plan file, and a bad one is one error (exit 2, no plan)") {
  const fs::path plan = tempFile("warm.json");
  Run r = runRedplan("solve " + tiny("one-rover-one-payload.xml") + " --strategy bab --time-limit 30 --warm-start " +
                     tiny("one-rover-one-payload.plan.json") + " --out " + plan.string());
  CHECK(r.code == 0);
  CHECK(r.out.find("warm start: first incumbent") != std::string::npos);
  REQUIRE(fs::exists(plan));
  CHECK(runRedplan("verify " + tiny("one-rover-one-payload.xml") + " " + plan.string()).code == 0);
  fs::remove(plan);
  const std::string missing = tempFile("no-such-hint.json").string();
  r = runRedplan("solve " + tiny("one-rover-one-payload.xml") + " --warm-start " + missing + " --out " + plan.string());
  CHECK(r.code == 2);
  CHECK(r.err.find(missing + ": error: cannot open plan file") != std::string::npos);
  std::size_t errors = 0;
  for (std::size_t at = 0; (at = r.err.find("error:", at)) != std::string::npos; ++at) ++errors;
  CHECK(errors == 1);
  CHECK_FALSE(fs::exists(plan));
}
}
