// SPDX-License-Identifier: BSD-3-Clause
// NogoodCheck (propagators/nogood_store.hpp) on its own against the brute force: a fixed store of
// nogoods over three integer and two Boolean variables; an assignment is a solution exactly when
// no nogood has all its literals true. Covers a unit nogood, "!=" literals, two literals on one
// variable, Boolean literals of either value, and nogoods that become unit only after another
// one has pruned (unit propagation to a fixpoint).
#include <doctest/doctest.h>

#include <memory>
#include <vector>

#include "propagator_check.hpp"
#include "propagators/nogood_store.hpp"

using redplan::propagators::NogoodLiteral;
using redplan::propagators::NogoodStore;
using redplan::test::CheckSpace;
using redplan::test::checkPropagator;

namespace {

NogoodLiteral intEq(int var, int value) { return NogoodLiteral{false, var, true, value}; }
NogoodLiteral intNe(int var, int value) { return NogoodLiteral{false, var, false, value}; }
NogoodLiteral boolIs(int var, int value) { return NogoodLiteral{true, var, true, value}; }

const std::vector<std::vector<NogoodLiteral>> kNogoods = {
    {intEq(2, 0)},                          // unit: x2 != 0
    {intEq(0, 1), boolIs(0, 1)},            // not (x0 = 1 and b0)
    {intNe(1, 0), intEq(2, 2)},             // not (x1 != 0 and x2 = 2)
    {intEq(0, 2), intEq(1, 2), boolIs(1, 0)},
    {intNe(0, 1), intNe(0, 2)},             // two literals on x0: x0 = 0 is forbidden
    {boolIs(0, 0), boolIs(1, 0)},           // b0 or b1
};

/// Variables x0, x1, x2 in 0..2, then b0, b1 (as 0/1 integers, channelled to Booleans).
const std::vector<std::pair<int, int>> kDomains = {{0, 2}, {0, 2}, {0, 2}, {0, 1}, {0, 1}};

/// A literal's truth under a full assignment, read from NogoodLiteral's fields.
bool holds(const NogoodLiteral& l, const std::vector<int>& a) {
  const int value = a[static_cast<std::size_t>(l.isBool ? 3 + l.var : l.var)];
  return (value == l.value) == l.equal;
}

bool noNogoodHolds(const std::vector<int>& a) {
  for (const auto& ng : kNogoods) {
    bool all = true;
    for (const auto& l : ng) all = all && holds(l, a);
    if (all) return false;
  }
  return true;
}

std::shared_ptr<NogoodStore> storeOf(const std::vector<std::vector<NogoodLiteral>>& nogoods) {
  auto store = std::make_shared<NogoodStore>();
  for (const auto& ng : nogoods) REQUIRE(store->add(ng));
  return store;
}

void post(CheckSpace& s, const std::shared_ptr<NogoodStore>& store) {
  redplan::propagators::nogoodCheck(s, Gecode::IntVarArgs{s.x[0], s.x[1], s.x[2]},
                                    Gecode::BoolVarArgs{s.boolOf(3), s.boolOf(4)}, store);
}

}  // namespace

TEST_SUITE("propagators") {
  TEST_CASE("nogood check: the solutions are exactly the assignments no stored nogood covers") {
    const auto store = storeOf(kNogoods);
    checkPropagator(kDomains, [&](CheckSpace& s) { post(s, store); }, noNogoodHolds, 400, 5);
    CHECK(store->used() > 0);
  }

  TEST_CASE("nogood check: unit propagation reaches a fixpoint at the root") {
    // x2 != 0 (unit); with x1 fixed to 1, {x1 != 0, x2 = 2} makes x2 != 2, so x2 = 1.
    const auto store = storeOf(kNogoods);
    CheckSpace s(kDomains);
    Gecode::rel(s, s.x[1], Gecode::IRT_EQ, 1);
    post(s, store);
    REQUIRE(s.status() != Gecode::SS_FAILED);
    CHECK(s.x[2].assigned());
    CHECK(s.x[2].val() == 1);
  }

  TEST_CASE("nogood check: a nogood added after the space was cloned is enforced in the clone") {
    auto store = std::make_shared<NogoodStore>();
    CheckSpace s(kDomains);
    post(s, store);
    REQUIRE(s.status() != Gecode::SS_FAILED);
    std::unique_ptr<CheckSpace> clone(static_cast<CheckSpace*>(s.clone()));
    REQUIRE(store->add({intEq(0, 1), intEq(1, 1)}));
    Gecode::rel(*clone, clone->x[0], Gecode::IRT_EQ, 1);
    REQUIRE(clone->status() != Gecode::SS_FAILED);
    CHECK_FALSE(clone->x[1].in(1));
  }
}
