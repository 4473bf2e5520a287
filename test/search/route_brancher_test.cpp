// SPDX-License-Identifier: BSD-3-Clause
// RouteBrancher against brute force: DFS with it enumerates every assignment of the position
// variables exactly once (complete, no duplicates), and the first leaf follows "stay, else
// nearest"; clones branch alike.
#include <doctest/doctest.h>

#include <gecode/int.hh>
#include <gecode/search.hh>

#include <set>
#include <vector>

#include "search/branchers/route_brancher.hpp"

namespace {

class Positions : public Gecode::Space {
 public:
  Positions(int agents, int layers, int locations, const std::vector<int>& dist,
            const std::vector<std::vector<int>>& domains)
      : x_(*this, agents * layers, 0, locations - 1) {
    for (std::size_t i = 0; i < domains.size(); ++i)
      if (!domains[i].empty()) Gecode::dom(*this, x_[static_cast<int>(i)], Gecode::IntSet(Gecode::IntArgs(domains[i])));
    redplan::search::routeBranch(*this, x_, agents, layers, dist, locations);
  }
  Positions(Positions& s) : Gecode::Space(s) { x_.update(*this, s.x_); }
  Gecode::Space* copy() override { return new Positions(*this); }
  std::vector<int> values() const {
    std::vector<int> v;
    for (int i = 0; i < x_.size(); ++i) v.push_back(x_[i].val());
    return v;
  }

 private:
  Gecode::IntVarArray x_;
};

}  // namespace

TEST_SUITE("search") {
TEST_CASE("route brancher: enumerates every assignment exactly once") {
  const int agents = 2, layers = 3, locations = 3;
  std::vector<int> dist = {0, 5, 9, 5, 0, 2, 9, 2, 0};
  std::vector<std::vector<int>> domains(agents * layers);
  domains[0] = {1};        // agent 0 starts at 1
  domains[3] = {0};        // agent 1 starts at 0
  domains[4] = {1, 2};     // agent 1 cannot stay at layer 1
  Positions root(agents, layers, locations, dist, domains);
  Gecode::DFS<Positions> e(&root);
  std::set<std::vector<int>> seen;
  std::vector<int> first;
  int count = 0;
  while (Positions* s = e.next()) {
    if (count == 0) first = s->values();
    seen.insert(s->values());
    ++count;
    delete s;
  }
  // brute force: 1 * 3 * 3 for agent 0, 1 * 2 * 3 for agent 1
  CHECK(count == 9 * 6);
  CHECK(seen.size() == static_cast<std::size_t>(count));
  // first leaf: agent 0 stays at 1; agent 1 cannot stay at 0, nearest of {1,2} from 0 is 1, then stays
  CHECK(first == std::vector<int>{1, 1, 1, 0, 1, 1});
}

TEST_CASE("route brancher: nearest next location breaks ties by index") {
  const int agents = 1, layers = 2, locations = 4;
  std::vector<int> dist = {0, 7, 3, 3, 7, 0, 1, 1, 3, 1, 0, 1, 3, 1, 1, 0};
  std::vector<std::vector<int>> domains(2);
  domains[0] = {0};
  domains[1] = {1, 2, 3};
  Positions root(agents, layers, locations, dist, domains);
  Gecode::DFS<Positions> e(&root);
  Positions* s = e.next();
  REQUIRE(s != nullptr);
  CHECK(s->values() == std::vector<int>{0, 2});  // 2 and 3 both at 3; 2 has the lower index
  delete s;
}

TEST_CASE("route brancher: rejects size mismatches") {
  struct Bad : Gecode::Space {
    Gecode::IntVarArray x;
    Bad() : x(*this, 3, 0, 1) {}
    Bad(Bad& s) : Gecode::Space(s) { x.update(*this, s.x); }
    Gecode::Space* copy() override { return new Bad(*this); }
  } bad;
  CHECK_THROWS_AS(redplan::search::routeBranch(bad, bad.x, 2, 2, {0, 1, 1, 0}, 2),
                  Gecode::Int::ArgumentSizeMismatch);
}
}
