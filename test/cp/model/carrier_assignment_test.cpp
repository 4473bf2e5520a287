// SPDX-License-Identifier: BSD-3-Clause
// Carrier assignment (cp/model/carrier_assignment.hpp) against brute force: on small hand-made
// layered routes, the transfers it reports equal the minimum over every per-carrier assignment
// that respects capacity, class limits and docking, and it reports "no per-carrier routing"
// exactly when brute force finds none. Plus hand-made cases for a forced transfer, a class
// limit, docking, and sizes that fit the aggregate capacity but do not pack.
#include <doctest/doctest.h>
#include <fmt/format.h>

#include <functional>
#include <random>
#include <set>
#include <tuple>

#include "cp/model/carrier_assignment.hpp"

using namespace redplan::cp;

namespace {

/// A synthetic instance: carrier types (mobile) and payload types (immobile), one limit class
/// "bulky" whose members the carriers take at most `bulkyLimit` of.
struct Spec {
  std::vector<int> carrierCapacity;  // per carrier type
  std::vector<int> bulkyLimit;       // per carrier type (per-class limit)
  std::vector<int> payloadDemand;    // per payload type
  std::vector<bool> payloadBulky;    // per payload type
  std::vector<std::vector<int>> dock;  // [payload type][carrier type] 0/1; empty = all may dock
  std::vector<int> agentType;        // per agent: index into carriers then payloads
  int locations = 3;
  int layers = 4;
};

std::shared_ptr<const ModelInstance> makeInstance(const Spec& s) {
  ModelInstance in;
  const int C = static_cast<int>(s.carrierCapacity.size());
  const int P = static_cast<int>(s.payloadDemand.size());
  in.limitClasses.push_back("bulky");
  if (!s.dock.empty())
    for (int p = 0; p < P; ++p) in.limitClasses.push_back(fmt::format("docking:{}", p));
  for (int c = 0; c < C; ++c) {
    ModelAgentType t;
    t.name = t.iri = fmt::format("Carrier{}", c);
    t.mobile = true;
    t.velocity = 1.0;
    t.capacity = s.carrierCapacity[static_cast<std::size_t>(c)];
    t.limitCapacity.push_back(s.bulkyLimit[static_cast<std::size_t>(c)]);
    t.limitMember.push_back(0);
    for (int p = 0; p < P && !s.dock.empty(); ++p) {
      t.limitCapacity.push_back(s.dock[static_cast<std::size_t>(p)][static_cast<std::size_t>(c)] ? 1000 : 0);
      t.limitMember.push_back(0);
    }
    in.types.push_back(t);
  }
  for (int p = 0; p < P; ++p) {
    ModelAgentType t;
    t.name = t.iri = fmt::format("Payload{}", p);
    t.demand = s.payloadDemand[static_cast<std::size_t>(p)];
    t.limitCapacity.push_back(0);
    t.limitMember.push_back(s.payloadBulky[static_cast<std::size_t>(p)] ? 1 : 0);
    for (int q = 0; q < P && !s.dock.empty(); ++q) {
      t.limitCapacity.push_back(0);
      t.limitMember.push_back(q == p ? 1 : 0);
    }
    in.types.push_back(t);
  }
  for (std::size_t a = 0; a < s.agentType.size(); ++a) in.agents.push_back({fmt::format("a{}", a), s.agentType[a], 0});
  for (int l = 0; l < s.locations; ++l) in.locations.push_back(fmt::format("l{}", l));
  in.distance.assign(static_cast<std::size_t>(s.locations), std::vector<double>(static_cast<std::size_t>(s.locations), 10.0));
  for (int k = 0; k < s.layers; ++k) {
    in.timepoints.push_back(fmt::format("t{}", k));
    in.layerOrder.push_back(k);
  }
  return std::make_shared<const ModelInstance>(std::move(in));
}

/// Independent of the implementation: every move of an immobile agent on a carrier making the same
/// move whose type may take it (non-zero limit for each of its classes), and per carrier and gap
/// the riders' demand within capacity and each class within the carrier's limit.
bool respects(const ModelInstance& in, const std::vector<std::vector<int>>& pos, const std::vector<std::vector<int>>& table) {
  const int A = static_cast<int>(in.agents.size());
  const int K = static_cast<int>(pos.front().size());
  auto ty = [&](int a) -> const ModelAgentType& { return in.types[static_cast<std::size_t>(in.agents[static_cast<std::size_t>(a)].type)]; };
  for (int k = 0; k + 1 < K; ++k)
    for (int c = 0; c < A; ++c) {
      if (!ty(c).mobile) continue;
      int load = 0;
      std::vector<int> perClass(in.limitClasses.size(), 0);
      for (int a = 0; a < A; ++a) {
        if (table[a][k] != c) continue;
        if (pos[c][k] != pos[a][k] || pos[c][k + 1] != pos[a][k + 1] || pos[a][k] == pos[a][k + 1]) return false;
        load += std::max(1, ty(a).demand);
        for (std::size_t d = 0; d < perClass.size(); ++d)
          if (ty(a).limitMember[d]) {
            if (ty(c).limitCapacity[d] == 0) return false;  // cannot dock / class not carried
            ++perClass[d];
          }
      }
      if (load > ty(c).capacity) return false;
      for (std::size_t d = 0; d < perClass.size(); ++d)
        if (perClass[d] > ty(c).limitCapacity[d]) return false;
    }
  return true;
}

/// Minimum transfers over every assignment of a carrier (making the same move) to every move of
/// every immobile agent that respects() accepts; -1 if none.
using GroupKey = std::tuple<int, int, int>;  // (gap, from, to)

int bruteForce(const ModelInstance& in, const std::vector<std::vector<int>>& pos, const std::set<GroupKey>& skip = {}) {
  const int A = static_cast<int>(in.agents.size());
  const int K = static_cast<int>(pos.front().size());
  std::vector<std::pair<int, int>> moves;  // (agent, gap)
  for (int a = 0; a < A; ++a)
    if (!in.types[static_cast<std::size_t>(in.agents[static_cast<std::size_t>(a)].type)].mobile)
      for (int k = 0; k + 1 < K; ++k)
        if (pos[a][k] != pos[a][k + 1] && !skip.count({k, pos[a][k], pos[a][k + 1]})) moves.push_back({a, k});
  std::vector<std::vector<int>> table(static_cast<std::size_t>(A), std::vector<int>(static_cast<std::size_t>(K - 1), -1));
  int best = -1;
  std::function<void(std::size_t)> rec = [&](std::size_t m) {
    if (m == moves.size()) {
      const bool ok = respects(in, pos, table);
      CHECK(assignmentRespectsLimits(in, pos, table, !skip.empty()) == ok);
      if (!ok) return;
      int t = 0;  // transfers, counted here again
      for (const auto& row : table) {
        int last = -1;
        for (int c : row)
          if (c >= 0) {
            t += last >= 0 && c != last ? 1 : 0;
            last = c;
          }
      }
      if (best < 0 || t < best) best = t;
      return;
    }
    const auto [a, k] = moves[m];
    for (int c = 0; c < A; ++c) {
      if (!in.types[static_cast<std::size_t>(in.agents[static_cast<std::size_t>(c)].type)].mobile) continue;
      if (pos[c][k] != pos[a][k] || pos[c][k + 1] != pos[a][k + 1]) continue;
      table[a][k] = c;
      rec(m + 1);
    }
    table[a][k] = -1;
  };
  rec(0);
  return best;
}

}  // namespace

TEST_SUITE("cp/model") {
  TEST_CASE("carrier assignment: fewest transfers equal brute force on random layered routes") {
    std::mt19937 rng(6061);
    auto pick = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
    int assigned = 0, none = 0, partly = 0, withTransfers = 0;
    for (int round = 0; round < 400; ++round) {
      Spec s;
      s.layers = pick(3, 6);
      s.locations = pick(2, 3);
      const int carrierTypes = pick(1, 2), payloadTypes = pick(1, 2);
      for (int c = 0; c < carrierTypes; ++c) {
        s.carrierCapacity.push_back(pick(1, 3));
        s.bulkyLimit.push_back(pick(0, 2));
      }
      for (int p = 0; p < payloadTypes; ++p) {
        s.payloadDemand.push_back(pick(1, 2));
        s.payloadBulky.push_back(pick(0, 2) == 0);
      }
      if (pick(0, 2) == 0) {
        s.dock.assign(static_cast<std::size_t>(payloadTypes), std::vector<int>(static_cast<std::size_t>(carrierTypes)));
        for (auto& row : s.dock)
          for (auto& v : row) v = pick(0, 3) != 0;
      }
      const int carriers = pick(2, 3), payloads = pick(1, 3);
      for (int c = 0; c < carriers; ++c) s.agentType.push_back(pick(0, carrierTypes - 1));
      for (int p = 0; p < payloads; ++p) s.agentType.push_back(carrierTypes + pick(0, payloadTypes - 1));
      const auto in = makeInstance(s);
      // Carriers wander; payloads ride along with some carrier's move or stay.
      std::vector<std::vector<int>> pos(s.agentType.size(), std::vector<int>(static_cast<std::size_t>(s.layers)));
      for (int c = 0; c < carriers; ++c) {
        pos[c][0] = pick(0, s.locations - 1);
        // Carriers often copy another carrier's move, so that payloads have a choice.
        for (int k = 1; k < s.layers; ++k)
          pos[c][k] = c > 0 && pick(0, 1) == 0 && pos[c - 1][k - 1] == pos[c][k - 1] ? pos[c - 1][k]
                      : pick(0, 1) == 0                                       ? pos[c][k - 1]
                                                                              : pick(0, s.locations - 1);
      }
      for (int p = carriers; p < carriers + payloads; ++p) {
        pos[p][0] = pos[pick(0, carriers - 1)][0];
        for (int k = 1; k < s.layers; ++k) {
          pos[p][k] = pos[p][k - 1];
          std::vector<int> moving;  // carriers leaving the payload's location in this gap
          for (int c = 0; c < carriers; ++c)
            if (pos[c][k - 1] == pos[p][k - 1] && pos[c][k] != pos[c][k - 1]) moving.push_back(c);
          if (!moving.empty() && pick(0, 3) != 0) pos[p][k] = pos[moving[pick(0, static_cast<int>(moving.size()) - 1)]][k];
        }
      }
      const int expected = bruteForce(*in, pos);
      const auto got = assignCarriers(*in, pos);
      INFO("round " << round);
      if (got.status == CarrierAssignmentStatus::NothingCarried) {
        CHECK(expected == 0);
        continue;
      }
      if (expected < 0) {
        ++none;
        if (got.status == CarrierAssignmentStatus::NoPerCarrierRouting) continue;
        // Partly assigned: exactly the group legs that cannot be packed on their own are left
        // out, and the rest has the fewest transfers.
        REQUIRE(got.status == CarrierAssignmentStatus::PartlyAssigned);
        ++partly;
        std::set<GroupKey> skip;
        for (const auto& u : got.unassigned) skip.insert({u.layer, u.from, u.to});
        for (int k = 0; k + 1 < s.layers; ++k) {
          std::set<GroupKey> groups;
          for (int p = carriers; p < carriers + payloads; ++p)
            if (pos[p][k] != pos[p][k + 1]) groups.insert({k, pos[p][k], pos[p][k + 1]});
          for (const auto& g : groups) {
            auto local = pos;  // only this group leg moves
            for (auto& row : local) {
              const bool inGroup = row[k] == std::get<1>(g) && row[k + 1] == std::get<2>(g);
              row = {row[k], inGroup ? row[k + 1] : row[k]};
            }
            CHECK((bruteForce(*in, local) < 0) == (skip.count(g) > 0));
          }
        }
        CHECK(respects(*in, pos, got.carrierOf));
        for (int p = carriers; p < carriers + payloads; ++p)
          for (int k = 0; k + 1 < s.layers; ++k)
            if (pos[p][k] != pos[p][k + 1]) CHECK((got.carrierOf[p][k] >= 0) == (skip.count({k, pos[p][k], pos[p][k + 1]}) == 0));
        CHECK(got.transfers == bruteForce(*in, pos, skip));
        continue;
      }
      REQUIRE(got.status == CarrierAssignmentStatus::Assigned);
      CHECK(respects(*in, pos, got.carrierOf));
      for (std::size_t a = 0; a < pos.size(); ++a)  // every move of a payload is carried
        for (int k = 0; k + 1 < s.layers; ++k)
          if (a >= static_cast<std::size_t>(carriers) && pos[a][k] != pos[a][k + 1]) CHECK(got.carrierOf[a][k] >= 0);
      CHECK(got.transfers == countTransfers(got.carrierOf));
      CHECK(got.transfers == expected);
      ++assigned;
      if (expected > 0) ++withTransfers;
    }
    MESSAGE("assigned " << assigned << " (" << withTransfers << " with transfers), no full per-carrier routing " << none
                        << " (" << partly << " partly assigned)");
    CHECK(assigned > 50);
    CHECK(withTransfers > 5);
    CHECK(none > 5);
    CHECK(partly > 5);
  }

  TEST_CASE("carrier assignment: a payload stays on its carrier when it can and transfers when it must") {
    // Carriers 0 and 1 go l0 -> l1 together; then only carrier 1 goes on to l2.
    Spec s;
    s.carrierCapacity = {1};
    s.bulkyLimit = {5};
    s.payloadDemand = {1};
    s.payloadBulky = {false};
    s.agentType = {0, 0, 1, 1};
    s.layers = 3;
    const auto in = makeInstance(s);
    std::vector<std::vector<int>> pos = {{0, 1, 1}, {0, 1, 2}, {0, 1, 2}, {0, 1, 1}};
    const auto got = assignCarriers(*in, pos);
    REQUIRE(got.status == CarrierAssignmentStatus::Assigned);
    CHECK(got.transfers == 0);
    CHECK(got.carrierOf[2][0] == 1);  // the payload going on to l2 boards carrier 1 at once
    CHECK(got.carrierOf[2][1] == 1);
    CHECK(got.carrierOf[3][0] == 0);
    // Carrier 1 brings payload 3 from l2 to l0 (gap 0), then carriers 0 and 1 (capacity 1 each)
    // take payloads 2 and 3 to l1 (gap 1), then only carrier 1 takes payload 2 on to l2 (gap 2).
    // Both payloads would like carrier 1 in gap 1: exactly one transfer. Payload 4 never moves.
    Spec t = s;
    t.agentType = {0, 0, 1, 1, 1};
    t.layers = 4;
    const auto in2 = makeInstance(t);
    std::vector<std::vector<int>> p2 = {{0, 0, 1, 1}, {2, 0, 1, 2}, {0, 0, 1, 2}, {2, 0, 1, 1}, {0, 0, 0, 0}};
    const auto g2 = assignCarriers(*in2, p2);
    REQUIRE(g2.status == CarrierAssignmentStatus::Assigned);
    CHECK(g2.carrierOf[3][0] == 1);
    CHECK(g2.carrierOf[2][1] != g2.carrierOf[3][1]);
    CHECK(g2.carrierOf[4] == std::vector<int>{-1, -1, -1});
    CHECK(g2.transfers == 1);
    CHECK(bruteForce(*in2, p2) == 1);
  }

  TEST_CASE("carrier assignment: class limits, docking and packing decide the split") {
    // Two carriers of capacity 2 with a bulky limit of 1, two bulky payloads of demand 1 on one leg.
    Spec s;
    s.carrierCapacity = {2};
    s.bulkyLimit = {1};
    s.payloadDemand = {1};
    s.payloadBulky = {true};
    s.agentType = {0, 0, 1, 1};
    s.layers = 2;
    std::vector<std::vector<int>> pos = {{0, 1}, {0, 1}, {0, 1}, {0, 1}};
    const auto a = assignCarriers(*makeInstance(s), pos);
    REQUIRE(a.status == CarrierAssignmentStatus::Assigned);
    CHECK(a.carrierOf[2][0] != a.carrierOf[3][0]);  // one bulky payload per carrier
    // Only carrier type 1 can dock payloads: both ride the one carrier of that type.
    Spec d;
    d.carrierCapacity = {2, 2};
    d.bulkyLimit = {2, 2};
    d.payloadDemand = {1};
    d.payloadBulky = {false};
    d.dock = {{0, 1}};
    d.agentType = {0, 1, 2, 2};
    d.layers = 2;
    const auto b = assignCarriers(*makeInstance(d), pos);
    REQUIRE(b.status == CarrierAssignmentStatus::Assigned);
    CHECK(b.carrierOf[2][0] == 1);
    CHECK(b.carrierOf[3][0] == 1);
    // Aggregate capacity 3 + 3 = 6 >= 2 + 2 + 2, but payloads of demand 2 do not pack into 3 + 3.
    Spec p;
    p.carrierCapacity = {3};
    p.bulkyLimit = {9};
    p.payloadDemand = {2};
    p.payloadBulky = {false};
    p.agentType = {0, 0, 1, 1, 1};
    p.layers = 2;
    std::vector<std::vector<int>> pos3 = {{0, 1}, {0, 1}, {0, 1}, {0, 1}, {0, 1}};
    const auto c = assignCarriers(*makeInstance(p), pos3);
    CHECK(c.status == CarrierAssignmentStatus::NoPerCarrierRouting);
    CHECK(bruteForce(*makeInstance(p), pos3) == -1);
    // The same unpackable leg followed by a leg that packs: only the first stays unassigned.
    std::vector<std::vector<int>> pos4 = {{0, 1, 2}, {0, 1, 2}, {0, 1, 2}, {0, 1, 2}, {0, 1, 1}};
    const auto e = assignCarriers(*makeInstance(p), pos4);
    REQUIRE(e.status == CarrierAssignmentStatus::PartlyAssigned);
    REQUIRE(e.unassigned.size() == 1);
    CHECK(e.unassigned[0].layer == 0);
    CHECK(e.carrierOf[2][0] == -1);
    CHECK(e.carrierOf[2][1] >= 0);
    CHECK(e.carrierOf[3][1] >= 0);
    CHECK(e.carrierOf[2][1] != e.carrierOf[3][1]);  // two payloads of demand 2 need both carriers
  }
}
