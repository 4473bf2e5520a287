// SPDX-License-Identifier: BSD-3-Clause
// flow::solve against exhaustive enumeration on tiny random networks (fixed seeds), for the
// fast path and the MIP; the LP relaxation as a bound; explanations re-checked for soundness
// (the explained capacities alone keep the network infeasible) and, when marked minimal, for
// irreducibility (dropping any one makes the LP relaxation feasible).
#include <doctest/doctest.h>

#include <random>
#include <set>

#include "flow/multi_commodity_flow.hpp"
#include "flow_brute_force.hpp"

using namespace redplan::flow;
using namespace redplan::flow::test;

namespace {

std::string describe(const FlowResult& r) {
  return std::string(statusName(r.status)) + " cost " + std::to_string(r.cost) + "/" +
         std::to_string(r.secondaryCost);
}

// Compares one solve() configuration with the exhaustive optimum.
void compareWithBruteForce(const Network& n, const BruteForceResult& bf, const FlowOptions& o) {
  const FlowResult r = solve(n, o);
  INFO("solver: " << describe(r) << " brute force: " << bf.feasible << " " << bf.primary << "/" << bf.secondary);
  REQUIRE(r.status == (bf.feasible ? FlowStatus::Optimal : FlowStatus::Infeasible));
  if (bf.feasible) {
    CHECK(checkFlow(n, r) == "");
    CHECK(r.cost == doctest::Approx(bf.primary));
    CHECK(r.secondaryCost == doctest::Approx(bf.secondary));
    for (int k = 0; k < n.commodityCount(); ++k)
      CHECK(decomposePaths(n, r, CommodityId(k)).size() ==
            static_cast<std::size_t>(n.commodity(CommodityId(k)).origin == n.commodity(CommodityId(k)).destination
                                         ? 0 : n.commodity(CommodityId(k)).units));
  }
}

}  // namespace

TEST_SUITE("flow") {
TEST_CASE("multi-commodity flow: optimal routings equal exhaustive enumeration") {
  std::mt19937 rng(6);
  int compared = 0, infeasible = 0, fast = 0;
  for (int round = 0; round < 400; ++round) {
    RandomShape shape;
    shape.layers = 2 + round % 3;
    shape.width = 2 + round % 2;
    shape.commodities = 1 + round % 3;
    const Network n = randomNetwork(rng, shape);
    const auto bf = bruteForce(n);
    if (!bf) continue;
    INFO("round " << round);
    FlowOptions mip;
    mip.allowFastPath = false;
    compareWithBruteForce(n, *bf, mip);
    compareWithBruteForce(n, *bf, FlowOptions{});
    if (solve(n).method == FlowMethod::FastPath) ++fast;
    if (bf->feasible) {
      const FlowResult lp = solveRelaxation(n);
      REQUIRE(lp.status == FlowStatus::Optimal);
      CHECK(lp.cost <= bf->primary + 1e-5 * (1.0 + std::fabs(bf->primary)));
      CHECK(checkFlow(n, lp, false) == "");
    } else {
      ++infeasible;
    }
    ++compared;
  }
  MESSAGE(compared << " instances compared, " << infeasible << " infeasible, " << fast << " on the fast path");
  CHECK(compared >= 300);
  CHECK(infeasible >= 20);
  CHECK(fast >= 50);
}

TEST_CASE("multi-commodity flow: row generation agrees with the full MIP beyond brute-force sizes") {
  std::mt19937 rng(31);
  int rowGenerated = 0, optimal = 0;
  for (int round = 0; round < 100; ++round) {
    RandomShape shape;
    shape.layers = 5;
    shape.width = 3;
    shape.commodities = 6;
    shape.maxUnits = 3;
    shape.unlimitedShare = 0.2;
    shape.minCapacity = 2;
    shape.maxCapacity = 6;
    const Network n = randomNetwork(rng, shape);
    FlowOptions full;
    full.allowFastPath = false;
    const FlowResult a = solve(n), b = solve(n, full);
    INFO("round " << round << ": " << describe(a) << " vs " << describe(b));
    REQUIRE(a.status == b.status);
    if (a.status != FlowStatus::Optimal) continue;
    ++optimal;
    CHECK(checkFlow(n, a) == "");
    CHECK(a.cost == doctest::Approx(b.cost));
    CHECK(a.secondaryCost == doctest::Approx(b.secondaryCost));
    if (a.method == FlowMethod::Mip) ++rowGenerated;
  }
  MESSAGE(optimal << " optimal, " << rowGenerated << " needed row generation");
  CHECK(rowGenerated >= 20);
}

TEST_CASE("multi-commodity flow: explanations are sound nogoods and minimal ones irreducible") {
  std::mt19937 rng(17);
  int explained = 0, minimal = 0, structural = 0;
  for (int round = 0; round < 500; ++round) {
    RandomShape shape;
    shape.layers = 2 + round % 3;
    shape.width = 2 + round % 2;
    shape.commodities = 1 + round % 3;
    shape.unlimitedShare = 0.1;
    const Network n = randomNetwork(rng, shape);
    for (bool fastPath : {true, false}) {
      FlowOptions o;
      o.allowFastPath = fastPath;
      const FlowResult r = solve(n, o);
      if (r.status != FlowStatus::Infeasible) continue;
      INFO("round " << round << " fast path allowed " << fastPath);
      REQUIRE(r.explanation.has_value());
      const Explanation& x = *r.explanation;
      if (x.structural) {
        // No path at all, whatever the capacities.
        CHECK(allPaths(n, n.commodity(x.commodity)).empty());
        ++structural;
        continue;
      }
      const std::set<CapacityRef> keep(x.capacities.begin(), x.capacities.end());
      const Network reduced = keepOnly(n, keep);
      CHECK(solve(reduced).status == FlowStatus::Infeasible);
      if (const auto bf = bruteForce(reduced)) CHECK_FALSE(bf->feasible);
      ++explained;
      if (!x.minimal) continue;
      ++minimal;
      for (const CapacityRef& c : x.capacities) {
        std::set<CapacityRef> fewer = keep;
        fewer.erase(c);
        CHECK(solveRelaxation(keepOnly(n, fewer)).status == FlowStatus::Optimal);
      }
    }
  }
  MESSAGE(explained << " explanations checked, " << minimal << " minimal, " << structural << " structural");
  CHECK(explained >= 50);
  CHECK(minimal >= 20);
}

TEST_CASE("multi-commodity flow: an integrality gap is explained by MIP re-solves") {
  // Three items of size 2 and parallel arcs of capacity 3, 3 and 1: the LP spreads 6 units over
  // 7 units of room, but integrally each big arc takes one item and the small one none. Lifting
  // any one capacity lets the third item through, so the explanation must name all three.
  NetworkBuilder b;
  const NodeId s = b.addNode("s"), t = b.addNode("t");
  const ArcId a1 = b.addArc(s, t, 3), a2 = b.addArc(s, t, 3), a3 = b.addArc(s, t, 1);
  for (int i = 0; i < 3; ++i) b.addCommodity({s, t, 1, 2, {}, {}, "item"});
  const Network n = b.build();
  REQUIRE(solveRelaxation(n).status == FlowStatus::Optimal);
  const FlowResult r = solve(n);
  REQUIRE(r.status == FlowStatus::Infeasible);
  REQUIRE(r.explanation.has_value());
  CHECK(r.explanation->minimal);
  const std::vector<CapacityRef> expected{{a1, {}}, {a2, {}}, {a3, {}}};
  CHECK(r.explanation->capacities == expected);
}

TEST_CASE("multi-commodity flow: class capacities limit items regardless of size") {
  // Three bulky items of size 0 on one arc allowing two bulky: infeasible, explained by the
  // class capacity alone; lifting it to 3 restores feasibility.
  for (std::int64_t limit : {2, 3}) {
    NetworkBuilder b;
    const NodeId s = b.addNode(), t = b.addNode();
    const ClassId bulky = b.addClass();
    const ArcId a = b.addArc(s, t, 1);
    b.setClassCapacity(a, bulky, limit);
    b.addCommodity({s, t, 3, 0, bulky, {}, "bulky"});
    b.addCommodity({s, t, 1, 1, {}, {}, "small"});
    const Network n = b.build();
    const FlowResult r = solve(n);
    if (limit == 2) {
      REQUIRE(r.status == FlowStatus::Infeasible);
      REQUIRE(r.explanation.has_value());
      CHECK(r.explanation->capacities == std::vector<CapacityRef>{{a, bulky}});
    } else {
      CHECK(r.status == FlowStatus::Optimal);
      CHECK(checkFlow(n, r) == "");
    }
  }
}

TEST_CASE("multi-commodity flow: secondary costs pick the fewest transfers among optima") {
  // Legs x -> y -> z, each flown by carriers a and b. The stop y is split into arrival ports
  // (per carrier) and departure ports (per carrier); staying with the carrier costs nothing, a
  // change of carrier crosses an arc with secondary cost 1 (docs/design/flow.md, "Transfers").
  for (std::int64_t aSecondLeg : {1, 0}) {
    NetworkBuilder b;
    const NodeId x = b.addNode("x"), z = b.addNode("z");
    const NodeId inA = b.addNode("y in a"), inB = b.addNode("y in b");
    const NodeId outA = b.addNode("y out a"), outB = b.addNode("y out b");
    b.addArc(x, inA, 1, 1.0);
    b.addArc(x, inB, 1, 1.0);
    b.addArc(inA, outA);
    b.addArc(inB, outB);
    b.setSecondaryCost(b.addArc(inA, outB), 1.0);
    b.setSecondaryCost(b.addArc(inB, outA), 1.0);
    b.addArc(outA, z, aSecondLeg, 1.0);
    b.addArc(outB, z, 2 - aSecondLeg, 1.0);
    b.addCommodity({x, z, 1, 1, {}, {}, "p"});
    b.addCommodity({x, z, 1, 1, {}, {}, "q"});
    const Network n = b.build();
    const FlowResult r = solve(n);
    REQUIRE(r.status == FlowStatus::Optimal);
    CHECK(r.cost == doctest::Approx(4.0));
    // With both carriers continuing nobody changes; with only b continuing, p or q must.
    CHECK(r.secondaryCost == doctest::Approx(aSecondLeg == 1 ? 0.0 : 1.0));
    const auto bf = bruteForce(n);
    REQUIRE(bf.has_value());
    CHECK(r.secondaryCost == doctest::Approx(bf->secondary));
  }
}

TEST_CASE("multi-commodity flow: waypoints in the wrong order are a structural infeasibility") {
  NetworkBuilder b;
  const NodeId u = b.addNode(), v = b.addNode(), w = b.addNode();
  b.addArc(u, v);
  b.addArc(v, w);
  b.addCommodity({u, v, 1, 1, {}, {w}, "late waypoint"});
  const FlowResult r = solve(b.build());
  REQUIRE(r.status == FlowStatus::Infeasible);
  REQUIRE(r.explanation.has_value());
  CHECK(r.explanation->structural);
  CHECK(r.explanation->commodity == CommodityId(0));
}

TEST_CASE("multi-commodity flow: the builder rejects cycles and bad quantities") {
  NetworkBuilder b;
  const NodeId u = b.addNode(), v = b.addNode();
  b.addArc(u, v);
  CHECK_THROWS_AS(b.addArc(u, NodeId(9)), std::invalid_argument);
  CHECK_THROWS_AS(b.addArc(u, v, -1), std::invalid_argument);
  CHECK_THROWS_AS(b.addCommodity({u, v, 0, 1, {}, {}, "none"}), std::invalid_argument);
  b.addArc(v, u);
  CHECK_THROWS_AS((void)b.build(), std::invalid_argument);
}
}
