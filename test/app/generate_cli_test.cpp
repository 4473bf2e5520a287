// SPDX-License-Identifier: BSD-3-Clause
// End-to-end test of `redplan generate`: the written mission passes `redplan check`, the witness
// passes `redplan verify`; bad input exits 2 and leaves no file behind.
#include <doctest/doctest.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <unistd.h>

#include "test/redplan_process.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;

namespace {

int run(const std::string& args) { return redplan::test::runRedplan(args).code; }

fs::path temp(const std::string& name) {
  fs::path p = fs::temp_directory_path() / ("redplan_generate_cli_" + std::to_string(getpid()) + "_" + name);
  fs::remove(p);
  return p;
}

}  // namespace

TEST_SUITE("app") {

TEST_CASE("generate: the mission checks and the witness verifies, bad input exits 2 without files") {
  const auto mission = temp("m.xml"), plan = temp("w.json");
  const std::string sizes = "--mobile 3 --payloads 8 --sites 4 --requirements 8 --seed 5 --coords moon --functionalities";
  REQUIRE(run("generate " + sizes + " -o " + mission.string() + " --plan " + plan.string()) == 0);
  CHECK(run("check " + mission.string()) == 0);
  CHECK(run("verify " + mission.string() + " " + plan.string()) == 0);
  fs::remove(mission);
  fs::remove(plan);
  CHECK(run("generate " + sizes + " -o /nonexistent-dir/m.xml --plan " + plan.string()) == 2);
  CHECK_FALSE(fs::exists(plan));
  CHECK(run("generate --mobile 0 -o " + mission.string()) == 2);
  CHECK(run("generate --coords mars -o " + mission.string()) == 2);
  CHECK_FALSE(fs::exists(mission));
}

}  // TEST_SUITE
