// SPDX-License-Identifier: BSD-3-Clause
// FlowRouteBrancher: DFS with it enumerates every assignment of the immobile positions exactly
// once (complete, no duplicates, whatever the suggestion), and with the carriers' routes and the
// assignments fixed the first leaf is the transport flow's routing (which the carrying rule
// accepts) rather than "stay".
#include <doctest/doctest.h>

#include <gecode/int.hh>
#include <gecode/search.hh>

#include <memory>
#include <set>
#include <vector>

#include "propagators/flow_feasibility.hpp"
#include "search/branchers/flow_route_brancher.hpp"
#include "test/propagators/spec_checkers.hpp"

using namespace redplan;

namespace {

/// Two locations, three layers, two carriers (capacity 1), two payloads starting at 0, both
/// assigned to location 1 at layer 2.
std::shared_ptr<const propagators::FlowCheckData> data() {
  auto d = std::make_shared<propagators::FlowCheckData>();
  d->locations = 2;
  d->layers = 3;
  d->mobileCapacity = {1, 1};
  d->immobileStart = {0, 0};
  d->immobileSize = {1, 1};
  d->immobileClass = {-1, -1};
  d->boolAgent = {0, 1};
  d->boolLocation = {1, 1};
  d->boolFirst = {2, 2};
  d->boolLast = {2, 2};
  return d;
}

class Toy : public Gecode::Space {
 public:
  Gecode::IntVarArray mobile, immobile;
  Gecode::BoolVarArray bools;
  Toy(const std::vector<int>& carriers, bool withCache)
      : mobile(*this, 6, 0, 1), immobile(*this, 6, 0, 1), bools(*this, 2, 1, 1) {
    for (int p = 0; p < 6; ++p) Gecode::rel(*this, mobile[p], Gecode::IRT_EQ, carriers[static_cast<std::size_t>(p)]);
    propagators::FlowFeasibility::Shared sh;
    sh.data = data();
    if (withCache) sh.cache = std::make_shared<propagators::FlowAnswerCache>();
    search::flowRouteBranch(*this, mobile, immobile, bools, sh, {0, 10, 10, 0});
  }
  Toy(Toy& s) : Gecode::Space(s) {
    mobile.update(*this, s.mobile);
    immobile.update(*this, s.immobile);
    bools.update(*this, s.bools);
  }
  Gecode::Space* copy() override { return new Toy(*this); }
  std::vector<int> values() const {
    std::vector<int> v;
    for (int i = 0; i < immobile.size(); ++i) v.push_back(immobile[i].val());
    return v;
  }
};

}  // namespace

TEST_SUITE("search") {
TEST_CASE("flow route brancher: enumerates every assignment exactly once, first leaf follows the flow") {
  // Carrier 0 goes 0 -> 1 at once, carrier 1 only at the second gap.
  const std::vector<int> carriers = {0, 1, 1, 0, 0, 1};
  for (bool cache : {false, true}) {
    Toy root(carriers, cache);
    Gecode::DFS<Toy> e(&root);
    std::set<std::vector<int>> seen;
    std::vector<int> first;
    int count = 0;
    while (Toy* s = e.next()) {
      if (count == 0) first = s->values();
      seen.insert(s->values());
      ++count;
      delete s;
    }
    CHECK(count == 64);  // 2^6 immobile positions, nothing else constrains them here
    CHECK(seen.size() == 64u);
    // Stay-first would give {0,0,0, 0,0,0}; the flow moves one payload with each carrier.
    CHECK(first[2] == 1);
    CHECK(first[5] == 1);
    CHECK(redplan::test::spec::immobileAgentsCarried(*data(), carriers, first, {1, 1}));
  }
}

TEST_CASE("flow route brancher: rejects size mismatches") {
  Toy root({0, 1, 1, 0, 0, 1}, false);
  propagators::FlowFeasibility::Shared sh;
  sh.data = data();
  CHECK_THROWS(search::flowRouteBranch(root, root.mobile, Gecode::IntVarArgs(), root.bools, sh, {0, 10, 10, 0}));
}
}
