// SPDX-License-Identifier: BSD-3-Clause
// The transport flow check (propagators/flow_feasibility.hpp) against the direct carrying rule
// on tiny domains: no solution lost (also by nogoods learnt elsewhere: one store is shared by
// every space of a test case), every complete non-solution fails, clones propagate alike.
#include <doctest/doctest.h>

#include <gecode/minimodel.hh>

#include "propagator_check.hpp"
#include "propagators/argument_error.hpp"
#include "propagators/flow_feasibility.hpp"
#include "propagators/nogood_store.hpp"
#include "spec_checkers.hpp"

using namespace redplan;
using namespace redplan::propagators;
using redplan::test::CheckSpace;
using redplan::test::checkPropagator;

namespace {

/// Variables: mobile positions (M x K), immobile positions (I x K), then the booleans.
struct Layout {
  FlowCheckData data;
  int mobileVars() const { return data.mobileCount() * data.layers; }
  int immobileVars() const { return data.immobileCount() * data.layers; }
  int boolVars() const { return static_cast<int>(data.boolAgent.size()); }
};

std::vector<std::pair<int, int>> domainsOf(const Layout& lay, bool startsFixed) {
  const auto& d = lay.data;
  std::vector<std::pair<int, int>> dom;
  // With fixed starts every mobile agent starts at location 0.
  for (int m = 0; m < d.mobileCount(); ++m)
    for (int k = 0; k < d.layers; ++k) dom.emplace_back(0, k == 0 && startsFixed ? 0 : d.locations - 1);
  for (int i = 0; i < d.immobileCount(); ++i)
    for (int k = 0; k < d.layers; ++k)
      dom.emplace_back(k == 0 && startsFixed ? d.immobileStart[static_cast<std::size_t>(i)] : 0,
                       k == 0 && startsFixed ? d.immobileStart[static_cast<std::size_t>(i)] : d.locations - 1);
  for (int j = 0; j < lay.boolVars(); ++j) dom.emplace_back(0, 1);
  return dom;
}

bool checker(const Layout& lay, const std::vector<int>& a) {
  const auto mv = static_cast<std::ptrdiff_t>(lay.mobileVars()), iv = static_cast<std::ptrdiff_t>(lay.immobileVars());
  std::vector<int> mobile(a.begin(), a.begin() + mv), immobile(a.begin() + mv, a.begin() + mv + iv),
      assigned(a.begin() + mv + iv, a.end());
  return redplan::test::spec::immobileAgentsCarried(lay.data, mobile, immobile, assigned);
}

void post(CheckSpace& s, const Layout& lay, FlowCheckMode mode, const std::shared_ptr<NogoodStore>& store) {
  Gecode::IntVarArgs mobile, immobile;
  Gecode::BoolVarArgs bools;
  int v = 0;
  for (int p = 0; p < lay.mobileVars(); ++p) mobile << s.x[v++];
  for (int p = 0; p < lay.immobileVars(); ++p) immobile << s.x[v++];
  for (int j = 0; j < lay.boolVars(); ++j) bools << s.boolOf(v++);
  FlowFeasibility::Shared sh{std::make_shared<const FlowCheckData>(lay.data), store, nullptr, mode, nullptr};
  flowFeasibility(s, mobile, immobile, bools, sh);
}

/// Two locations, three layers, two carriers of capacity 1, two payloads starting at 0 that
/// must reach location 1 (one over layers 1-2, one at layer 2).
Layout twoCarriersTwoPayloads() {
  Layout lay;
  auto& d = lay.data;
  d.locations = 2;
  d.layers = 3;
  d.mobileCapacity = {1, 1};
  d.immobileStart = {0, 0};
  d.immobileSize = {1, 1};
  d.immobileClass = {-1, -1};
  d.boolAgent = {0, 1};
  d.boolLocation = {1, 1};
  d.boolFirst = {1, 2};
  d.boolLast = {2, 2};
  return lay;
}

/// Three locations, two layers, one carrier of capacity 2 that takes one bulky item, two bulky
/// payloads of size 1 with requirements at locations 1 and 2.
Layout classLimited() {
  Layout lay;
  auto& d = lay.data;
  d.locations = 3;
  d.layers = 2;
  d.classes = 1;
  d.mobileCapacity = {2, 1};
  d.mobileClassCapacity = {{1, 1}};
  d.immobileStart = {0, 0};
  d.immobileSize = {1, 1};
  d.immobileClass = {0, 0};
  d.boolAgent = {0, 1};
  d.boolLocation = {1, 1};
  d.boolFirst = {1, 1};
  d.boolLast = {1, 1};
  return lay;
}

}  // namespace

TEST_SUITE("propagators") {
  TEST_CASE("flow feasibility: leaves mode matches the carrying rule on every assignment") {
    const Layout lay = twoCarriersTwoPayloads();
    auto store = std::make_shared<NogoodStore>();
    checkPropagator(domainsOf(lay, true), [&](CheckSpace& s) { post(s, lay, FlowCheckMode::Leaves, store); },
                    [&](const std::vector<int>& a) { return checker(lay, a); });
    CHECK(store->learnt() > 0);  // infeasible leaves were explained
  }

  TEST_CASE("flow feasibility: lp mode matches the carrying rule on every assignment") {
    const Layout lay = twoCarriersTwoPayloads();
    auto store = std::make_shared<NogoodStore>();
    checkPropagator(domainsOf(lay, true), [&](CheckSpace& s) { post(s, lay, FlowCheckMode::Lp, store); },
                    [&](const std::vector<int>& a) { return checker(lay, a); }, 150, 7);
  }

  TEST_CASE("flow feasibility: class limits, three locations, free start positions") {
    const Layout lay = classLimited();
    auto store = std::make_shared<NogoodStore>();
    checkPropagator(domainsOf(lay, false), [&](CheckSpace& s) { post(s, lay, FlowCheckMode::Leaves, store); },
                    [&](const std::vector<int>& a) { return checker(lay, a); }, 200, 3);
  }

  TEST_CASE("flow feasibility: the lp check fails before the carriers' routes are fixed") {
    // Both payloads must be at location 1 at layer 1, but only carrier 0 may still go there and
    // it carries one unit: the relaxation already fails; the leaves check waits.
    Layout lay = twoCarriersTwoPayloads();
    lay.data.boolFirst = {1, 1};
    lay.data.boolLast = {1, 1};
    for (FlowCheckMode mode : {FlowCheckMode::Leaves, FlowCheckMode::Lp}) {
      CheckSpace s(domainsOf(lay, true));
      post(s, lay, mode, std::make_shared<NogoodStore>());
      Gecode::rel(s, s.x[4], Gecode::IRT_EQ, 0);  // carrier 1 stays at 0 at layer 1
      Gecode::rel(s, s.x[12], Gecode::IRT_EQ, 1);
      Gecode::rel(s, s.x[13], Gecode::IRT_EQ, 1);
      CHECK((s.status() == Gecode::SS_FAILED) == (mode == FlowCheckMode::Lp));
    }
  }

  TEST_CASE("flow feasibility: a learnt nogood prunes the last open literal elsewhere") {
    const Layout lay = twoCarriersTwoPayloads();
    auto store = std::make_shared<NogoodStore>();
    // Carrier 0 stays home throughout, carrier 1 goes 0 -> 1 -> 1: only one payload gets there.
    const std::vector<int> fail = {0, 0, 0, 0, 1, 1};
    {
      CheckSpace s(domainsOf(lay, true));
      post(s, lay, FlowCheckMode::Leaves, store);
      for (int v = 0; v < 6; ++v) Gecode::rel(s, s.x[v], Gecode::IRT_EQ, fail[static_cast<std::size_t>(v)]);
      Gecode::rel(s, s.x[12], Gecode::IRT_EQ, 1);
      Gecode::rel(s, s.x[13], Gecode::IRT_EQ, 1);
      REQUIRE(s.status() == Gecode::SS_FAILED);
    }
    REQUIRE(store->learnt() == 1);
    const auto ng = store->at(0);
    // The nogood names both assignments and keeps carrier 0 off the explained leg(s).
    CHECK(std::count_if(ng.begin(), ng.end(), [](const NogoodLiteral& l) { return l.isBool; }) == 2);
    CHECK(std::any_of(ng.begin(), ng.end(), [](const NogoodLiteral& l) { return !l.isBool && l.var < 3; }));
    // Elsewhere: the same carriers' routes and one assignment; the other assignment is pruned.
    CheckSpace s(domainsOf(lay, true));
    post(s, lay, FlowCheckMode::Leaves, store);
    for (int v = 0; v < 6; ++v) Gecode::rel(s, s.x[v], Gecode::IRT_EQ, fail[static_cast<std::size_t>(v)]);
    Gecode::rel(s, s.x[12], Gecode::IRT_EQ, 1);
    REQUIRE(s.status() != Gecode::SS_FAILED);
    CHECK(s.x[13].assigned());
    CHECK(s.x[13].val() == 0);
    CHECK(store->used() >= 1);
  }

  TEST_CASE("flow feasibility: the exact answer carries routes that satisfy the rule") {
    const Layout lay = twoCarriersTwoPayloads();
    const std::vector<int> mobile = {0, 1, 1, 0, 0, 1};
    bool conflict = false;
    const auto w = flowWaypoints(lay.data, std::vector<int>(6, -1), {1, 1}, conflict);
    CHECK_FALSE(conflict);
    const auto f = solveTransportFlow(lay.data, legCapacities(lay.data, mobile), w, false);
    REQUIRE(f.status == flow::FlowStatus::Optimal);
    REQUIRE(f.routes.size() == 6);
    CHECK(redplan::test::spec::immobileAgentsCarried(lay.data, mobile, f.routes, {1, 1}));
  }

  TEST_CASE("flow feasibility: misuse is an ArgumentError") {
    const Layout lay = twoCarriersTwoPayloads();
    CheckSpace s(domainsOf(lay, true));
    FlowFeasibility::Shared sh{std::make_shared<const FlowCheckData>(lay.data), nullptr, nullptr, FlowCheckMode::Leaves, nullptr};
    CHECK_THROWS_AS(flowFeasibility(s, {s.x[0]}, {s.x[1]}, {}, sh), ArgumentError);
  }
}
