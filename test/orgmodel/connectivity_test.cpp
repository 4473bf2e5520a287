// SPDX-License-Identifier: BSD-3-Clause
// Physical connectivity (oracles 63-89): the closed form on TransTerrA, the general search on
// om-multiple-interfaces, and a brute-force cross-check of the closed form on small pools.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "orgmodel/connectivity.hpp"
#include "query_fixtures.hpp"

using namespace redplan;
using namespace redplan::orgmodel;
using redplan::test::pool;
using redplan::test::S;

namespace {
// Exhaustive: any set of n-1 links over slot pairs forming a spanning tree (small pools only).
bool bruteForce(const OrganizationModel& m, const ModelPool& p) {
  std::vector<std::map<Iri, std::uint32_t>> agents;
  for (const auto& [t, c] : p)
    for (std::uint32_t i = 0; i < c; ++i) agents.push_back(interfaceSlots(m, t));
  const std::size_t n = agents.size();
  if (n <= 1) return true;
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) pairs.emplace_back(i, j);
  // choose n-1 pairs, check connected and slot-feasible via trying slot assignment greedily per edge
  std::vector<int> pick(pairs.size(), 0);
  std::fill(pick.begin(), pick.begin() + (n - 1), 1);
  std::sort(pick.begin(), pick.end());
  do {
    std::vector<std::pair<std::size_t, std::size_t>> edges;
    for (std::size_t k = 0; k < pairs.size(); ++k)
      if (pick[k]) edges.push_back(pairs[k]);
    std::vector<std::size_t> comp(n);
    for (std::size_t i = 0; i < n; ++i) comp[i] = i;
    std::function<std::size_t(std::size_t)> find = [&](std::size_t x) { return comp[x] == x ? x : comp[x] = find(comp[x]); };
    for (auto [a, b] : edges) comp[find(a)] = find(b);
    bool connected = true;
    for (std::size_t i = 0; i < n; ++i) connected = connected && find(i) == find(0);
    if (!connected) continue;
    // assign an interface pair to every edge (backtracking)
    auto slots = agents;
    std::function<bool(std::size_t)> assign = [&](std::size_t e) {
      if (e == edges.size()) return true;
      auto [a, b] = edges[e];
      for (auto& [ia, na] : slots[a]) {
        if (na == 0) continue;
        for (auto& [ib, nb] : slots[b]) {
          if (nb == 0 || !interfacesCompatible(m, ia, ib)) continue;
          --na, --nb;
          if (assign(e + 1)) return true;
          ++na, ++nb;
        }
      }
      return false;
    };
    if (assign(0)) return true;
  } while (std::next_permutation(pick.begin(), pick.end()));
  return false;
}
}  // namespace

TEST_SUITE("orgmodel") {
  TEST_CASE("connectivity: TransTerrA pools, oracles 63-81") {
    const auto& m = *test::transterra();
    struct Row { ModelPool p; bool expected; };
    const Row rows[] = {
        {pool({{"Payload", 2}}), true},  {pool({{"Payload", 10}}), true}, {pool({{"Payload", 20}}), true},
        {pool({{"Payload", 40}}), true}, {pool({{"CREX", 1}}), true},     {pool({{"CREX", 2}}), false},
        {pool({{"CREX", 10}}), false},   {pool({{"Sherpa", 1}}), true},   {pool({{"Sherpa", 2}}), true},
        {pool({{"Sherpa", 20}}), true},  {pool({{"CREX", 1}, {"Sherpa", 1}}), true},
        {pool({{"CREX", 10}, {"Sherpa", 1}}), false}, {pool({{"CREX", 3}, {"Sherpa", 4}}), true},
        {pool({{"CREX", 10}, {"Sherpa", 10}}), true}, {pool({{"CREX", 10}, {"Sherpa", 4}}), false},
        {pool({{"CREX", 10}, {"Sherpa", 6}}), false}, {pool({{"CREX", 10}, {"Sherpa", 8}}), false},
        {pool({{"CREX", 10}, {"Sherpa", 9}}), true},
        {pool({{"BaseCamp", 3}, {"CREX", 3}, {"Payload", 10}, {"Sherpa", 5}}), true},
    };
    for (const auto& r : rows) {
      CAPTURE(formatModelPool(r.p, m));
      CHECK(isConnectable(m, r.p) == r.expected);
    }
  }

  TEST_CASE("connectivity: EmiActive is compatible with EmiPassive, symmetric, never with itself (oracle 89)") {
    const auto& m = *test::transterra();
    CHECK(interfacesCompatible(m, S("EmiActive"), S("EmiPassive")));
    CHECK(interfacesCompatible(m, S("EmiPassive"), S("EmiActive")));
    CHECK_FALSE(interfacesCompatible(m, S("EmiActive"), S("EmiActive")));
    CHECK_FALSE(interfacesCompatible(m, S("EmiPassive"), S("EmiPassive")));
  }

  TEST_CASE("connectivity: the closed form agrees with exhaustive search on small TransTerrA pools") {
    const auto& m = *test::transterra();
    const char* types[] = {"Sherpa", "CREX", "Payload", "BaseCamp", "CoyoteIII"};
    int checked = 0;
    for (int a = 0; a < 5; ++a)
      for (int b = a; b < 5; ++b)
        for (std::uint32_t ca = 1; ca <= 2; ++ca)
          for (std::uint32_t cb = 0; cb <= 2; ++cb) {
            ModelPool p{{S(types[a]), ca}};
            if (cb > 0) p[S(types[b])] += cb;
            if (poolSize(p) > 4) continue;
            CAPTURE(formatModelPool(p, m));
            CHECK(isConnectable(m, p) == bruteForce(m, p));
            ++checked;
          }
    CHECK(checked > 20);
  }

  TEST_CASE("connectivity: general compatibility graph of om-multiple-interfaces, oracles 82-88") {
    REDPLAN_REQUIRE_CORPUS();
    const auto mp = test::corpusModel("moreorg/test/data/om-multiple-interfaces.owl");
    const auto& m = *mp;
    const auto A = test::iriOf(m, "RobotA"), B = test::iriOf(m, "RobotB"), C = test::iriOf(m, "RobotC");
    CHECK_FALSE(isConnectable(m, {{A, 2}}));
    CHECK_FALSE(isConnectable(m, {{B, 2}}));
    CHECK_FALSE(isConnectable(m, {{C, 2}}));
    CHECK(isConnectable(m, {{A, 1}, {B, 1}}));
    CHECK(isConnectable(m, {{A, 1}, {C, 1}}));
    CHECK_FALSE(isConnectable(m, {{B, 1}, {C, 1}}));
    CHECK(isConnectable(m, {{A, 1}, {B, 1}, {C, 1}}));
    // the general search against the brute force on this model
    for (std::uint32_t a = 0; a <= 2; ++a)
      for (std::uint32_t b = 0; b <= 2; ++b)
        for (std::uint32_t c = 0; c <= 1; ++c) {
          ModelPool p = compact({{A, a}, {B, b}, {C, c}});
          CAPTURE(formatModelPool(p, m));
          CHECK(isConnectable(m, p) == bruteForce(m, p));
        }
  }
}
