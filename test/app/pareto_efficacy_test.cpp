// SPDX-License-Identifier: BSD-3-Clause
// Issue 13 item 3, the efficacy axis of `redplan pareto` (--axes safety,energy,efficacy
// --allow-partial, model.min-efficacy) on missions/pareto/partial-survey.xml: one rover, a short
// survey nearby and a long one far away, so leaving the far survey out trades fulfilment for
// safety and energy. The front's points are mutually non-dominated over (E, SAF, SAT), re-checked
// here from the numbers; each meets its efficacy and safety levels and passes `redplan verify`;
// a point that leaves a requirement out is valid only because the front allows partial plans.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <set>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "test/redplan_process.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using redplan::test::quoted;
using redplan::test::runRedplan;

namespace {

/// a is at least as good as b on every axis (E lower, SAF and SAT higher) and better on one.
bool dominates3(const json& a, const json& b) {
  const double ea = a["energy_kwh"], eb = b["energy_kwh"], sa = a["saf"], sb = b["saf"], ta = a["sat"], tb = b["sat"];
  const double tol = 1e-9;
  const bool noWorse = ea <= eb + tol && sa >= sb - tol && ta >= tb - tol;
  const bool better = ea < eb - tol || sa > sb + tol || ta > tb + tol;
  return noWorse && better;
}

}  // namespace

TEST_SUITE("app") {
TEST_CASE("pareto efficacy axis: dropping a requirement trades fulfilment for safety and energy, points non-dominated and verified") {
  const fs::path mission = redplan::test::kMissionsDir / "pareto" / "partial-survey.xml";
  const fs::path dir = redplan::test::tempPath("efficacy-front");
  const auto r = runRedplan("pareto " + quoted(mission) +
                            " --axes safety,energy,efficacy --allow-partial --time-limit 5 --strategy bab --no-plots -o " +
                            quoted(dir));
  INFO(r.err);
  REQUIRE(r.code == 0);
  std::ifstream in(dir / "front.json");
  const json front = json::parse(in);
  CHECK(front["allow_partial"] == true);
  std::vector<json> onFront;
  for (const auto& p : front["points"]) {
    CAPTURE(p.dump());
    CHECK(p["verified"] == true);
    CHECK(p["saf"].get<double>() >= p["epsilon"].get<double>() - 1e-9);
    CHECK(p["sat"].get<double>() >= p["min_efficacy"].get<double>() - 1e-9);
    const fs::path plan = dir / p["plan"].get<std::string>();
    // The independent verifier accepts the plan under the options it records (allow-partial) ...
    CHECK(runRedplan("verify -q " + quoted(mission) + " " + quoted(plan)).code == 0);
    // ... and a plan that leaves a requirement out only because of them.
    if (p["sat"].get<double>() < 1.0 - 1e-9) {
      const auto strict = runRedplan("verify " + quoted(mission) + " " + quoted(plan) + " --allow-partial=false");
      CHECK(strict.code == 1);
      CHECK(strict.out.find("allow-partial is off") != std::string::npos);
    }
    if (p["dominated"] == false) onFront.push_back(p);
  }
  // Mutually non-dominated over all three axes, and no point the tool dropped dominates one it kept.
  REQUIRE(onFront.size() >= 3);
  for (const auto& a : onFront)
    for (const auto& b : onFront) CHECK_FALSE(dominates3(a, b));
  for (const auto& p : front["points"])
    if (p["dominated"] == true) {
      bool beaten = false;
      for (const auto& q : front["points"]) beaten = beaten || dominates3(q, p);
      CHECK(beaten);
    }
  // The trade-off: the complete plan is on the front, and a partial one beats it in both safety
  // and energy (the far survey is long, so it is the least reliable and the most costly).
  const json* full = nullptr;
  for (const auto& p : onFront)
    if (p["sat"].get<double>() > 1.0 - 1e-9) full = &p;
  REQUIRE(full != nullptr);
  bool traded = false;
  for (const auto& p : onFront)
    traded = traded || (p["sat"].get<double>() < 1.0 - 1e-9 && p["saf"].get<double>() > (*full)["saf"].get<double>() &&
                        p["energy_kwh"].get<double>() < (*full)["energy_kwh"].get<double>());
  CHECK(traded);
  // Several efficacy levels were explored, each SAT a share of the three requirements.
  std::set<long long> levels;
  for (const auto& p : onFront) {
    const double l = p["sat"].get<double>() * 3.0;
    CHECK(std::abs(l - std::round(l)) < 1e-9);
    levels.insert(std::llround(l));
  }
  CHECK(levels.size() >= 2);
  fs::remove_all(dir);
  // The efficacy axis without partial plans has nothing to trade: refused before any work.
  const fs::path refused = redplan::test::tempPath("efficacy-refused");
  const auto no = runRedplan("pareto " + quoted(mission) + " --axes safety,energy,efficacy -o " + quoted(refused));
  CHECK(no.code == 2);
  CHECK(no.err.find("needs --allow-partial") != std::string::npos);
  CHECK_FALSE(fs::exists(refused / "front.json"));
}
}
