// SPDX-License-Identifier: BSD-3-Clause
// Proof by relaxation (search/relaxation_proof.hpp, cp/model/relaxation.hpp), checked against the
// independent enumeration of every plan semantics §3 allows (exact_enumerator.hpp, any number of
// legs per gap, every order). Two properties:
//  - the relaxation is a lower bound: it always has a plan at least as cheap as the exhaustive
//    optimum (so it can never "prove" a cost that some plan beats);
//  - end to end: solve confined to one leg per gap (model.transit-legs 0, model.waypoints 0) says
//    `optimal` / `infeasible` only when that is the exhaustive answer; on ferry missions, where
//    one leg per gap loses the optimum, the relaxation must therefore refute.
#include <doctest/doctest.h>

#include <cmath>
#include <memory>
#include <vector>

#include <fmt/format.h>

#include "cp/mission/mission_reader.hpp"
#include "cp/model/relaxation.hpp"
#include "cp/model/restrictions.hpp"
#include "cp/model/timepoint_order.hpp"
#include "exact_enumerator.hpp"
#include "search/relaxation_proof.hpp"
#include "search/solve.hpp"
#include "tiny_mission_generator.hpp"

using namespace redplan;

namespace {

constexpr double kTolerance = 1e-6;

std::shared_ptr<const cp::Mission> load(const std::string& xml, const std::string& name) {
  cp::LoadOptions options;
  options.catalog = orgmodel::Catalog::fromEnvironment();
  auto loaded = cp::loadMissionText(xml, name, options);
  INFO(loaded.diagnostics.format());
  REQUIRE(loaded.mission);
  return loaded.mission;
}

/// One instance per order the search covers (as solve builds them).
std::vector<std::shared_ptr<const cp::ModelInstance>> orderInstances(const cp::ModelInstance& in) {
  std::vector<std::shared_ptr<const cp::ModelInstance>> out;
  const auto order = cp::timepointOrderOf(in);
  if (order.unique()) return {std::make_shared<cp::ModelInstance>(in)};
  const auto selected = cp::selectOrders(in, in.options.maxOrders);
  REQUIRE(selected.complete);
  for (const auto& classOrder : selected.orders) {
    auto copy = std::make_shared<cp::ModelInstance>(in);
    copy->layerOrder = order.layerOrder(classOrder);
    out.push_back(std::move(copy));
  }
  return out;
}

struct Counts {
  int missions = 0, proved = 0, refuted = 0, notApplicable = 0, lowerBoundChecks = 0;
};

/// Both properties on one generated mission.
void check(const std::string& xml, const std::string& name, Counts& counts) {
  const auto mission = load(xml, name + ".xml");
  search::PlannerOptions options;
  options.search.strategy = search::Strategy::Bab;
  options.search.timeLimitSeconds = 20;
  options.model.transitLegs = 0;  // the layered model with its old restriction, then the proof
  options.model.waypoints = 0;
  const auto solved = search::solve(mission, options);
  INFO(solved.diagnostics.format());
  REQUIRE((solved.status != search::SolveStatus::ModelError));
  const cp::SemanticOptions semantics = solved.best ? solved.best->options : cp::SemanticOptions{};
  test::ExactEnumerator enumerator(*mission, semantics, {options.model.psiMobile, options.model.psiImmobile});
  const auto reference = enumerator.run();
  REQUIRE(reference.complete);
  ++counts.missions;
  INFO("solve: ", std::string(search::toString(solved.status)), " cost ",
       solved.best ? fmt::format("{:.6f}", solved.best->cost.cost) : "none", " relaxation ", solved.stats.relaxation, " ",
       solved.stats.relaxationDetail, "; exhaustive ", reference.optimum ? fmt::format("{:.6f}", *reference.optimum) : "none");
  // End to end: an exact status is the exhaustive answer.
  if (solved.status == search::SolveStatus::Optimal) {
    REQUIRE(solved.best);
    REQUIRE(reference.optimum);
    CHECK(std::abs(solved.best->cost.cost - *reference.optimum) <= kTolerance);
  }
  if (solved.status == search::SolveStatus::Infeasible) CHECK_FALSE(reference.optimum);
  if (solved.stats.relaxation == "proved") ++counts.proved;
  if (solved.stats.relaxation == "refuted") ++counts.refuted;
  if (solved.stats.relaxation == "not-applicable") ++counts.notApplicable;

  // Lower bound: asked for a plan at most the exhaustive optimum (plus the model's integer
  // resolution: SAF is floored to 1e-5, at most 1e-4 of cost), the relaxation always has one.
  if (!reference.optimum) return;
  auto built = cp::buildModelInstance(mission, options.model);
  REQUIRE(built.instance);
  const double res = built.instance->options.costResolution;
  const int below = static_cast<int>(std::floor(*reference.optimum * res)) + 200;
  search::SearchOptions so;
  so.timeLimitSeconds = 20;
  const auto proof = search::proveByRelaxation(orderInstances(*built.instance), below, so, 1);
  CHECK_MESSAGE((proof.outcome != search::RelaxationOutcome::Proved), std::string(search::toString(proof.outcome)));
  CHECK_MESSAGE((proof.outcome != search::RelaxationOutcome::LimitReached), std::string(search::toString(proof.outcome)));
  ++counts.lowerBoundChecks;
}

}  // namespace

TEST_CASE("proof by relaxation: never claims what the exhaustive enumeration refutes (ferry and partial-order missions)") {
  Counts ferry, partial;
  for (std::uint32_t seed = 1; seed <= 16; ++seed) {
    CAPTURE(seed);
    const auto tiny = test::generateFerryMission(seed);
    INFO(tiny.xml);
    check(tiny.xml, fmt::format("ferry-{}", seed), ferry);
  }
  for (std::uint32_t seed = 1; seed <= 24; ++seed) {
    CAPTURE(seed);
    const auto tiny = test::generatePartialOrderMission(seed);
    INFO(tiny.xml);
    check(tiny.xml, fmt::format("partial-order-{}", seed), partial);
  }
  MESSAGE("ferry: ", ferry.missions, " missions, relaxation proved ", ferry.proved, ", refuted ", ferry.refuted,
          ", not applicable ", ferry.notApplicable, "; partial order: ", partial.missions, " missions, proved ",
          partial.proved, ", refuted ", partial.refuted, ", not applicable ", partial.notApplicable);
  CHECK(ferry.lowerBoundChecks + partial.lowerBoundChecks >= 30);
  // The proof must be able to fire: on one-carrier missions that need no second trip it closes
  // the restricted search (measured: see the message).
  CHECK(ferry.proved + partial.proved >= 1);
}

TEST_CASE("carry-free relaxation: immobile agents move alone from the earliest time a carrier could fetch them") {
  // One SherpaTT at the depot, one Payload 1 km away at the site; the Payload is needed at the
  // depot. Release: SherpaTT's 1 km (rounded up) plus the rho of docking two singletons
  // (2 t_a + 2 t_b = 1400 s, paper).
  std::string xml = test::tinyMissionHead("relax", 1, 0, 1);
  xml += "  <constants>\n    <location><id>depot</id><x>0</x><y>0</y><z>0</z></location>\n"
         "    <location><id>site</id><x>1000</x><y>0</y><z>0</z></location>\n  </constants>\n  <requirements>\n";
  xml += test::tinyRequirement(0, "depot", "t0", "t1", {{"SherpaTT", 1}});
  xml += test::tinyRequirement(1, "site", "t0", "t1", {{"Payload", 1}});
  xml += test::tinyRequirement(2, "depot", "t2", "t3", {{"Payload", 1}});
  xml += "  </requirements>\n  <constraints>\n    <temporal-constraints>\n"
         "      <lessThan lval=\"t0\" rval=\"t1\"/>\n      <lessThan lval=\"t1\" rval=\"t2\"/>\n"
         "      <lessThan lval=\"t2\" rval=\"t3\"/>\n    </temporal-constraints>\n  </constraints>\n</mission>\n";
  const auto mission = load(xml, "relax.xml");
  cp::ModelOptions options;
  auto built = cp::buildModelInstance(mission, options);
  INFO(built.diagnostics.format());
  REQUIRE(built.instance);
  const auto& in = *built.instance;
  std::string why;
  const auto relaxed = cp::carryFreeRelaxation(in, &why);
  INFO(why);
  REQUIRE(relaxed);
  CHECK(relaxed->transitLegs);
  int sherpa = -1, payload = -1;
  for (int a = 0; a < in.agentCount(); ++a) (in.isMobile(a) ? sherpa : payload) = a;
  REQUIRE(sherpa >= 0);
  REQUIRE(payload >= 0);
  const auto& pt = relaxed->typeOf(payload);
  CHECK(pt.mobile);
  CHECK(pt.relaxedCarried);
  CHECK_FALSE(pt.psiMobile());  // still counted against psi_notm
  CHECK(pt.velocity == doctest::Approx(in.typeOf(sherpa).velocity));
  CHECK(relaxed->agent(sherpa).releaseSeconds == 0);
  const int approach = in.travelSeconds(in.agent(sherpa).type, in.agent(sherpa).start, in.agent(payload).start);
  CHECK(approach > 0);
  CHECK(relaxed->agent(payload).releaseSeconds == approach + 1400);
  // The relaxation proves nothing where its own lemma fails: a negative alpha rewards moves.
  options.semantics.alpha = -1.0;
  auto rewarded = cp::buildModelInstance(mission, options);
  REQUIRE(rewarded.instance);
  CHECK_FALSE(cp::carryFreeRelaxation(*rewarded.instance));
}
