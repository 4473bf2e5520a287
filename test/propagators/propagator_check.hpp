// SPDX-License-Identifier: BSD-3-Clause
// Brute-force checking of a propagator on tiny domains (conventions §5): enumerates every
// assignment and compares what the propagator does with a pure checker. It asserts that
//  - every complete non-solution fails, and every solution survives (posted before and after fixing);
//  - no solution is pruned at the root or after random partial assignments;
//  - a clone propagates exactly like its original;
//  - DFS finds exactly the checker's solutions.
#pragma once

#include <doctest/doctest.h>
#include <gecode/int.hh>
#include <gecode/search.hh>

#include <functional>
#include <random>
#include <utility>
#include <vector>

namespace redplan::test {

/// A space of integer variables with the given domains.
class CheckSpace : public Gecode::Space {
 public:
  Gecode::IntVarArray x;
  explicit CheckSpace(const std::vector<std::pair<int, int>>& domains) : x(*this, static_cast<int>(domains.size())) {
    for (std::size_t i = 0; i < domains.size(); ++i)
      x[static_cast<int>(i)] = Gecode::IntVar(*this, domains[i].first, domains[i].second);
  }
  CheckSpace(CheckSpace& other) : Gecode::Space(other) { x.update(*this, other.x); }
  Gecode::Space* copy() override { return new CheckSpace(*this); }
  /// BoolVar view of x[i] (x[i] must have domain [0,1]).
  Gecode::BoolVar boolOf(int i) {
    Gecode::BoolVar b(*this, 0, 1);
    Gecode::channel(*this, b, x[i]);
    return b;
  }
};

using PostFunction = std::function<void(CheckSpace&)>;
using Checker = std::function<bool(const std::vector<int>&)>;

namespace detail {
inline std::vector<std::vector<int>> allAssignments(const std::vector<std::pair<int, int>>& d) {
  std::vector<std::vector<int>> out;
  std::vector<int> cur(d.size());
  std::function<void(std::size_t)> rec = [&](std::size_t i) {
    if (i == d.size()) {
      out.push_back(cur);
      return;
    }
    for (int v = d[i].first; v <= d[i].second; ++v) {
      cur[i] = v;
      rec(i + 1);
    }
  };
  rec(0);
  return out;
}
inline std::vector<std::pair<int, int>> domainsOf(const CheckSpace& s) {
  std::vector<std::pair<int, int>> out;
  for (int i = 0; i < s.x.size(); ++i) out.emplace_back(s.x[i].min(), s.x[i].max());
  return out;
}
inline std::vector<std::vector<int>> valuesOf(const CheckSpace& s) {
  std::vector<std::vector<int>> out;
  for (int i = 0; i < s.x.size(); ++i) {
    std::vector<int> v;
    for (Gecode::IntVarValues it(s.x[i]); it(); ++it) v.push_back(it.val());
    out.push_back(v);
  }
  return out;
}
inline bool contains(const CheckSpace& s, const std::vector<int>& a) {
  for (int i = 0; i < s.x.size(); ++i)
    if (!s.x[i].in(a[static_cast<std::size_t>(i)])) return false;
  return true;
}
}  // namespace detail

/// Run every check. `partials` random partial assignments are tried (fixed seed).
inline void checkPropagator(const std::vector<std::pair<int, int>>& domains, const PostFunction& post,
                            const Checker& solution, int partials = 300, unsigned seed = 1) {
  using namespace Gecode;
  const auto all = detail::allAssignments(domains);
  std::vector<std::vector<int>> sols;
  for (const auto& a : all)
    if (solution(a)) sols.push_back(a);
  // Complete assignments: fixed before and after posting.
  for (const auto& a : all) {
    for (int order = 0; order < 2; ++order) {
      CheckSpace s(domains);
      if (order == 1) post(s);
      for (int i = 0; i < s.x.size(); ++i) rel(s, s.x[i], IRT_EQ, a[static_cast<std::size_t>(i)]);
      if (order == 0) post(s);
      const bool ok = s.status() != SS_FAILED;
      const long index = &a - &all[0];
      const char* when = order == 0 ? "before" : "after";
      INFO("assignment index " << index << ", fixed " << when << " posting");
      REQUIRE(ok == solution(a));
    }
  }
  // Root: no solution pruned.
  {
    CheckSpace s(domains);
    post(s);
    const bool failed = s.status() == SS_FAILED;
    REQUIRE(failed == sols.empty());
    if (!failed)
      for (const auto& a : sols) REQUIRE(detail::contains(s, a));
  }
  // Random partial assignments: no solution lost; clones propagate alike.
  std::mt19937 rng(seed);
  for (int p = 0; p < partials; ++p) {
    CheckSpace s(domains);
    post(s);
    if (s.status() == SS_FAILED) break;  // nothing to compare (root already checked)
    CheckSpace* clone = static_cast<CheckSpace*>(s.clone());
    std::vector<int> fixedVal(domains.size(), 0);
    std::vector<bool> fixed(domains.size(), false);
    for (std::size_t i = 0; i < domains.size(); ++i) {
      if (rng() % 2 == 0) continue;
      fixed[i] = true;
      fixedVal[i] = domains[i].first + static_cast<int>(rng() % static_cast<unsigned>(domains[i].second - domains[i].first + 1));
      rel(s, s.x[static_cast<int>(i)], IRT_EQ, fixedVal[i]);
      rel(*clone, clone->x[static_cast<int>(i)], IRT_EQ, fixedVal[i]);
    }
    const SpaceStatus st = s.status();
    const SpaceStatus stc = clone->status();
    REQUIRE((st == SS_FAILED) == (stc == SS_FAILED));
    bool anyConsistent = false;
    for (const auto& a : sols) {
      bool consistent = true;
      for (std::size_t i = 0; i < a.size() && consistent; ++i) consistent = !fixed[i] || a[i] == fixedVal[i];
      if (!consistent) continue;
      anyConsistent = true;
      if (st != SS_FAILED) REQUIRE(detail::contains(s, a));
    }
    if (st == SS_FAILED) REQUIRE_FALSE(anyConsistent);
    else REQUIRE(detail::valuesOf(s) == detail::valuesOf(*clone));
    delete clone;
  }
  // Search finds exactly the checker's solutions.
  {
    auto* s = new CheckSpace(domains);
    post(*s);
    branch(*s, s->x, INT_VAR_NONE(), INT_VAL_MIN());
    DFS<CheckSpace> e(s);
    delete s;
    std::size_t found = 0;
    while (CheckSpace* sol = e.next()) {
      std::vector<int> a;
      for (int i = 0; i < sol->x.size(); ++i) a.push_back(sol->x[i].val());
      REQUIRE(solution(a));
      ++found;
      delete sol;
    }
    REQUIRE(found == sols.size());
  }
}

}  // namespace redplan::test
