// SPDX-License-Identifier: BSD-3-Clause
// `redplan check` end to end (the executable is a dependency of every test binary): the paper
// mission's summary, --json, and bad input -> exit 2, diagnostics on stderr, nothing on stdout.
#include <doctest/doctest.h>

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "test/redplan_process.hpp"
#include "test_paths.hpp"

namespace {
std::string mission(const std::string& rel) { return fmt::format("'{}'", (redplan::test::kMissionsDir / rel).string()); }
}  // namespace

TEST_SUITE("app") {
  TEST_CASE("redplan check: the paper mission summary names its counts and exits 0") {
    REQUIRE(std::filesystem::exists(redplan::test::kRedplanExe));
    const auto r = redplan::test::runRedplan(fmt::format("check {}", mission("paper/lunar-transterra.xml")));
    INFO(r.err);
    CHECK(r.code == 0);
    CHECK(r.out.find("agents: 29 (8 mobile, 21 immobile") != std::string::npos);
    CHECK(r.out.find("locations: 10 declared, 6 used (lander, b1, b2, b4, b6, b7)") != std::string::npos);
    CHECK(r.out.find("timepoints: 15") != std::string::npos);
    CHECK(r.out.find("requirements: 10") != std::string::npos);
    CHECK(r.out.find("temporal network: consistent") != std::string::npos);
    CHECK(r.err.find("warning: location 'base1' is used by no requirement") != std::string::npos);
  }

  TEST_CASE("redplan check: --json and --distance-metric legacy-swapped-mercator") {
    const auto r = redplan::test::runRedplan(fmt::format("check --json --distance-metric legacy-swapped-mercator {}", mission("paper/lunar-transterra.xml")));
    REQUIRE(r.code == 0);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j["agents"]["total"] == 29);
    CHECK(j["distance_metric"] == "legacy-swapped-mercator");
    const auto& names = j["distances"]["locations"];
    REQUIRE(names[0] == "lander");
    REQUIRE(names[1] == "b1");
    CHECK(std::abs(j["distances"]["metres"][0][1].get<double>() - 48226) < 1.0);
  }

  TEST_CASE("redplan check: bad input exits 2 with positioned diagnostics and no output") {
    const auto r = redplan::test::runRedplan(fmt::format("check {}", mission("invalid/unknown_location.xml")));
    CHECK(r.code == 2);
    CHECK(r.out.empty());
    CHECK(r.err.find("unknown_location.xml:") != std::string::npos);
    CHECK(r.err.find(": error: requirement 1 refers to unknown location 'crater'") != std::string::npos);
    const auto m = redplan::test::runRedplan(fmt::format("check --distance-metric nonsense {}", mission("tiny/one-rover-one-payload.xml")));
    CHECK(m.code == 2);
    CHECK(m.out.empty());
  }
}
