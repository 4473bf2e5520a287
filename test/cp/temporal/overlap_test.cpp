// SPDX-License-Identifier: BSD-3-Clause
// Requirement overlap: on random chains of requirements over a small model built in code, the
// overlap relation is checked against enumeration of all timepoint orders (for these networks,
// without "!=", "not necessarily disjoint" is "overlaps in some order"), and the cliques against
// brute-force maximal cliques.
#include <doctest/doctest.h>

#include <functional>
#include <random>

#include "cp/temporal/instance.hpp"

using namespace redplan;
using namespace redplan::cp;

namespace {
std::shared_ptr<const orgmodel::OrganizationModel> tinyModel() {
  auto m = std::make_shared<orgmodel::OrganizationModel>();
  m->iri = "urn:test";
  orgmodel::AgentType rover;
  rover.iri = "urn:test#Rover";
  m->agentTypes[rover.iri] = rover;
  m->classes[rover.iri] = orgmodel::ClassInfo{rover.iri, {}, {}, "Rover"};
  return m;
}

MissionSpec randomSpec(std::mt19937& rng, std::size_t nReq, std::size_t nTp) {
  MissionSpec s;
  s.file = "random.xml";
  s.pool.push_back({"urn:test#Rover", 2, {}});
  s.locations.push_back({"a", CoordinateKind::Cartesian, 0, 0, 0, 0, 0, "", {}});
  s.locations.push_back({"b", CoordinateKind::Cartesian, 10, 0, 0, 0, 0, "", {}});
  for (std::size_t i = 0; i < nReq; ++i) {
    MissionSpec::RequirementItem r;
    r.id = static_cast<int>(i);
    r.location = rng() % 2 ? "a" : "b";
    const auto f = rng() % (nTp - 1);
    const auto t = f + 1 + rng() % (nTp - 1 - f);
    r.from = "t" + std::to_string(f);
    r.to = "t" + std::to_string(t);
    r.resources.push_back({"urn:test#Rover", 0, std::nullopt, {}});
    s.requirements.push_back(r);
  }
  for (int k = 0; k < 3; ++k) {
    const auto a = rng() % nTp, b = rng() % nTp;
    if (a < b) s.relations.push_back({"t" + std::to_string(a), "t" + std::to_string(b), TemporalRelationKind::Less, {}});
  }
  return s;
}
}  // namespace

TEST_SUITE("cp/temporal") {
  TEST_CASE("overlap: pairs match enumeration of orders, cliques are exactly the maximal cliques") {
    std::mt19937 rng(5);
    const auto model = tinyModel();
    int checked = 0;
    for (int round = 0; round < 60; ++round) {
      const auto spec = randomSpec(rng, 2 + rng() % 4, 5);
      const auto mission = Mission::create(spec, model);
      REQUIRE(mission.mission);
      const auto inst = Instance::create(mission.mission);
      if (!inst.instance) continue;  // a random cycle: fine, nothing to compare
      const Mission& m = *mission.mission;
      const auto& ov = inst.instance->overlap();
      const std::size_t n = m.requirements().size(), nt = m.timepoints().size();
      // enumerate integer schedules 0..nt-1 satisfying the relations
      std::vector<char> seen(n * n, 0);
      std::vector<int> x(nt, 0);
      std::function<void(std::size_t)> rec = [&](std::size_t i) {
        if (i == nt) {
          for (const auto& r : m.temporalRelations())
            if (r.kind == TemporalRelationKind::Less && !(x[r.lhs.index()] < x[r.rhs.index()])) return;
          for (std::size_t a = 0; a < n; ++a)
            for (std::size_t b = 0; b < n; ++b) {
              const auto &ra = m.requirements()[a], &rb = m.requirements()[b];
              if (x[ra.from.index()] <= x[rb.to.index()] && x[rb.from.index()] <= x[ra.to.index()]) seen[a * n + b] = 1;
            }
          return;
        }
        for (int v = 0; v < static_cast<int>(nt); ++v) x[i] = v, rec(i + 1);
      };
      rec(0);
      for (std::size_t a = 0; a < n; ++a)
        for (std::size_t b = 0; b < n; ++b)
          CHECK(ov.canOverlap(RequirementId(static_cast<int>(a)), RequirementId(static_cast<int>(b))) == (seen[a * n + b] != 0));
      // maximal cliques by brute force over subsets
      std::vector<std::vector<RequirementId>> want;
      for (unsigned mask = 1; mask < (1u << n); ++mask) {
        auto clique = [&](unsigned s) {
          for (std::size_t a = 0; a < n; ++a)
            for (std::size_t b = 0; b < n; ++b)
              if ((s >> a & 1) && (s >> b & 1) && !seen[a * n + b]) return false;
          return true;
        };
        if (!clique(mask)) continue;
        bool maximal = true;
        for (std::size_t c = 0; c < n && maximal; ++c)
          if (!(mask >> c & 1) && clique(mask | 1u << c)) maximal = false;
        if (!maximal) continue;
        std::vector<RequirementId> ids;
        for (std::size_t a = 0; a < n; ++a)
          if (mask >> a & 1) ids.push_back(RequirementId(static_cast<int>(a)));
        want.push_back(ids);
      }
      std::sort(want.begin(), want.end());
      CHECK(ov.cliques() == want);
      for (std::size_t a = 0; a < n; ++a)
        for (std::size_t b = 0; b < n; ++b) {
          const RequirementId ra(static_cast<int>(a)), rb(static_cast<int>(b));
          CHECK(ov.mutuallyExclusive(ra, rb) ==
                (a != b && seen[a * n + b] && m.requirement(ra).location != m.requirement(rb).location));
        }
      ++checked;
    }
    CHECK(checked > 30);
  }
}
