// SPDX-License-Identifier: BSD-3-Clause
// End-to-end tests of `redplan solve`: exit codes 0 / 1 / 2 / 3, the plan file (top-level status,
// accepted by `redplan verify`), no output file on bad input, config files and --print-options.
#include <doctest/doctest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <sys/wait.h>

#include "test_paths.hpp"

namespace fs = std::filesystem;
using redplan::test::kMissionsDir;
using redplan::test::kRedplanExe;

namespace {

struct Run {
  int code = -1;
  std::string out;
};

/// Run `redplan <args>` with stdout captured (stderr to a file next to it).
Run runRedplan(const std::string& args) {
  const fs::path err = fs::temp_directory_path() / "redplan_solve_cli_stderr.txt";
  const std::string cmd = kRedplanExe.string() + " " + args + " 2>" + err.string();
  Run r;
  FILE* p = popen(cmd.c_str(), "r");
  REQUIRE(p != nullptr);
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof buf, p)) r.out.append(buf, n);
  int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string tiny(const std::string& f) { return (kMissionsDir / "tiny" / f).string(); }

fs::path tempFile(const std::string& name) {
  fs::path p = fs::temp_directory_path() / ("redplan_solve_cli_" + name);
  fs::remove(p);
  return p;
}

nlohmann::json readJson(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

}  // namespace

TEST_SUITE("app") {
TEST_CASE("solve cli: a solvable mission exits 0 with an optimal plan that verify accepts") {
  const fs::path plan = tempFile("one.json");
  Run r = runRedplan("solve " + tiny("one-rover-one-payload.xml") + " --time-limit 30 --out " + plan.string());
  CHECK(r.code == 0);
  CHECK(r.out.find("status: optimal") != std::string::npos);
  REQUIRE(fs::exists(plan));
  CHECK(readJson(plan)["status"] == "optimal");
  Run v = runRedplan("verify " + tiny("one-rover-one-payload.xml") + " " + plan.string());
  CHECK(v.code == 0);
}

TEST_CASE("solve cli: a proved infeasible mission exits 1 and writes status infeasible") {
  const fs::path plan = tempFile("infeasible.json");
  Run r = runRedplan("solve " + tiny("infeasible-in-time.xml") + " --time-limit 30 --json --out " + plan.string());
  CHECK(r.code == 1);
  auto j = nlohmann::json::parse(r.out);
  CHECK(j["status"] == "infeasible");
  CHECK(j["plan"].is_null());
  REQUIRE(fs::exists(plan));
  CHECK(readJson(plan)["status"] == "infeasible");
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
    CHECK(j["status"] == "feasible");
    CHECK(r.code == 0);
  }
}

TEST_CASE("solve cli: bad options and bad missions exit 2 and write no plan file") {
  const fs::path plan = tempFile("bad.json");
  for (const std::string args :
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
  REQUIRE(a.code == 0);
  const std::string printed = a.out.substr(0, a.out.find("\n{"));
  std::ofstream(cfg) << printed;
  Run b = runRedplan("solve " + tiny("one-rover-one-payload.xml") + " --config " + cfg.string() + " --print-options --json");
  REQUIRE(b.code == 0);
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
  CHECK(r.code == 0);
  CHECK(r.out.find("psi-mobile = 2") != std::string::npos);
}
}
