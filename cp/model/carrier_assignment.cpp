// SPDX-License-Identifier: BSD-3-Clause
// Carrier assignment over the per-carrier port network (see carrier_assignment.hpp). Built from
// the layered positions alone, so tests can feed hand-made routes and extractPlan() the solved
// ones; the answer is re-checked against the instance's tables before anyone uses it.
#include "cp/model/carrier_assignment.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

namespace redplan::cp {
namespace {

/// Layers of a position table (rows of equal length).
int layersOf(const std::vector<std::vector<int>>& pos) { return pos.empty() ? 0 : static_cast<int>(pos.front().size()); }

int sizeOf(const ModelAgentType& t) { return std::max(1, t.demand); }

int limitOf(const ModelAgentType& carrier, std::size_t d) {
  return d < carrier.limitCapacity.size() ? carrier.limitCapacity[d] : 0;
}

bool member(const ModelAgentType& t, std::size_t d) { return d < t.limitMember.size() && t.limitMember[d] != 0; }

/// A group leg: every agent going from -> to in one layer gap.
struct Group {
  int layer = 0, from = 0, to = 0;
  std::vector<int> carriers;  // mobile agents
  std::vector<int> items;     // immobile agents
};

std::vector<Group> groupLegs(const ModelInstance& in, const std::vector<std::vector<int>>& pos) {
  const int A = static_cast<int>(in.agents.size());
  const int K = layersOf(pos);
  const int L = static_cast<int>(in.locations.size());
  std::vector<Group> out;
  for (int k = 0; k + 1 < K; ++k) {
    std::map<int, std::size_t> index;
    for (int a = 0; a < A; ++a) {
      const int f = pos[static_cast<std::size_t>(a)][static_cast<std::size_t>(k)];
      const int t = pos[static_cast<std::size_t>(a)][static_cast<std::size_t>(k + 1)];
      if (f == t) continue;
      auto [it, fresh] = index.emplace(f * L + t, out.size());
      if (fresh) out.push_back({k, f, t, {}, {}});
      auto& g = out[it->second];
      (in.types[static_cast<std::size_t>(in.agents[static_cast<std::size_t>(a)].type)].mobile ? g.carriers : g.items)
          .push_back(a);
    }
  }
  return out;
}

}  // namespace

bool canRide(const ModelInstance& in, int carriedType, int carrierType) {
  const auto& item = in.types[static_cast<std::size_t>(carriedType)];
  const auto& car = in.types[static_cast<std::size_t>(carrierType)];
  if (!car.mobile || car.capacity < sizeOf(item)) return false;
  for (std::size_t d = 0; d < in.limitClasses.size(); ++d)
    if (member(item, d) && limitOf(car, d) <= 0) return false;
  return true;
}

namespace {

/// Group legs are identified by layer gap and from/to.
using GroupKey = std::tuple<int, int, int>;

CarrierNetwork buildNetwork(const ModelInstance& in, const std::vector<std::vector<int>>& positions,
                            const std::set<GroupKey>& excluded) {
  CarrierNetwork out;
  auto groups = groupLegs(in, positions);
  // Excluded group legs (no per-carrier packing of their own) are left out: their riders' moves
  // there stay unnamed, and the connection arcs join the moves around them.
  std::erase_if(groups, [&](const Group& g) { return excluded.count({g.layer, g.from, g.to}) > 0; });
  auto typeOf = [&](int a) -> const ModelAgentType& {
    return in.types[static_cast<std::size_t>(in.agents[static_cast<std::size_t>(a)].type)];
  };
  auto rides = [&](int item, int carrier) {
    return canRide(in, in.agents[static_cast<std::size_t>(item)].type, in.agents[static_cast<std::size_t>(carrier)].type);
  };
  // Moves of each carried agent, in layer order (group indices).
  std::map<int, std::vector<std::size_t>> moves;
  for (std::size_t g = 0; g < groups.size(); ++g)
    for (int i : groups[g].items) moves[i].push_back(g);
  flow::NetworkBuilder b;
  // One class per item: every arc leaving a shared ride node is closed to all items but its owner.
  std::map<int, flow::ClassId> privacy;
  for (const auto& [i, m] : moves) {
    (void)m;
    privacy[i] = b.addClass();
    out.itemAgent.push_back(i);
  }
  // Ride arcs (and gates) per (group, carrier) that some item may ride.
  struct Port {
    flow::NodeId in, out;
    std::map<std::size_t, flow::NodeId> gate;  // binding limit class -> gate entry node
  };
  std::map<std::pair<std::size_t, int>, Port> ports;
  std::vector<int> rideOfArc;
  auto noteArc = [&](flow::ArcId a, int ride) {
    if (rideOfArc.size() <= a.index()) rideOfArc.resize(a.index() + 1, -1);
    rideOfArc[a.index()] = ride;
  };
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const auto& grp = groups[g];
    for (int c : grp.carriers) {
      std::vector<int> riders;
      for (int i : grp.items)
        if (rides(i, c)) riders.push_back(i);
      if (riders.empty()) continue;
      Port p;
      p.in = b.addNode();
      p.out = b.addNode();
      const auto& ct = typeOf(c);
      const auto arc = b.addArc(p.in, p.out, std::max(0, ct.capacity));
      noteArc(arc, static_cast<int>(out.rides.size()));
      out.rides.push_back({grp.layer, grp.from, grp.to, c});
      // A class limit binds when more riders of the class could board than it allows. Its gate
      // counts size, so it is exact when the class's riders have one size and sound otherwise
      // (limit x smallest size); the answer is re-checked exactly below.
      for (std::size_t d = 0; d < in.limitClasses.size(); ++d) {
        int count = 0, smallest = 0;
        for (int i : riders)
          if (member(typeOf(i), d)) {
            smallest = count == 0 ? sizeOf(typeOf(i)) : std::min(smallest, sizeOf(typeOf(i)));
            ++count;
          }
        if (count == 0 || count <= limitOf(ct, d)) continue;
        const auto gin = b.addNode();
        (void)b.addArc(gin, p.in, static_cast<std::int64_t>(limitOf(ct, d)) * smallest);
        p.gate[d] = gin;
      }
      ports[{g, c}] = p;
    }
  }
  auto entry = [&](int item, const Port& p) {
    for (const auto& [d, node] : p.gate)
      if (member(typeOf(item), d)) return node;  // the first binding class (others re-checked)
    return p.in;
  };
  auto closeToOthers = [&](flow::ArcId arc, std::size_t g, int owner) {
    for (int i : groups[g].items)
      if (i != owner && privacy.count(i)) b.setClassCapacity(arc, privacy[i], 0);
  };
  for (const auto& [i, m] : moves) {
    const auto origin = b.addNode();
    const auto sink = b.addNode();
    bool routable = true;
    for (std::size_t j = 0; j < m.size(); ++j) {
      bool any = false;
      for (int c : groups[m[j]].carriers) {
        auto pc = ports.find({m[j], c});
        if (pc == ports.end() || !rides(i, c)) continue;
        any = true;
        const auto target = entry(i, pc->second);
        if (j == 0) {
          (void)b.addArc(origin, target);
        } else {
          for (int prev : groups[m[j - 1]].carriers) {
            auto pp = ports.find({m[j - 1], prev});
            if (pp == ports.end() || !rides(i, prev)) continue;
            const auto arc = b.addArc(pp->second.out, target);
            if (prev != c) b.setSecondaryCost(arc, 1.0);
            closeToOthers(arc, m[j - 1], i);
          }
        }
        if (j + 1 == m.size()) {
          const auto arc = b.addArc(pc->second.out, sink);
          closeToOthers(arc, m[j], i);
        }
      }
      routable = routable && any;
    }
    if (!routable) out.structurallyInfeasible = true;
    flow::Commodity k;
    k.origin = origin;
    k.destination = sink;
    k.size = sizeOf(typeOf(i));
    k.cls = privacy[i];
    k.name = in.agents[static_cast<std::size_t>(i)].name;
    (void)b.addCommodity(std::move(k));
  }
  out.network = b.build();
  rideOfArc.resize(static_cast<std::size_t>(out.network.arcCount()), -1);
  out.rideOfArc = std::move(rideOfArc);
  return out;
}

}  // namespace

CarrierNetwork buildCarrierNetwork(const ModelInstance& in, const std::vector<std::vector<int>>& positions) {
  return buildNetwork(in, positions, {});
}

namespace {

/// Solve the network and read carrierOf from its paths; false if it has no integral optimum.
bool solveNetwork(const CarrierNetwork& net, const flow::FlowOptions& options, CarrierAssignment& out, bool& failure) {
  failure = false;
  if (net.structurallyInfeasible) return false;
  const auto r = flow::solve(net.network, options);
  out.lpRows = r.lpRows;
  out.lpColumns = r.lpColumns;
  out.method = r.method;
  if (r.status != flow::FlowStatus::Optimal) {
    failure = r.status != flow::FlowStatus::Infeasible;
    return false;
  }
  for (std::size_t k = 0; k < net.itemAgent.size(); ++k) {
    const auto paths = flow::decomposePaths(net.network, r, flow::CommodityId(static_cast<int>(k)));
    if (paths.size() != 1) {
      failure = true;
      return false;
    }
    for (auto arc : paths.front()) {
      const int ride = net.rideOfArc[arc.index()];
      if (ride < 0) continue;
      const auto& rd = net.rides[static_cast<std::size_t>(ride)];
      out.carrierOf[static_cast<std::size_t>(net.itemAgent[k])][static_cast<std::size_t>(rd.layer)] = rd.carrier;
    }
  }
  return true;
}

}  // namespace

CarrierAssignment assignCarriers(const ModelInstance& in, const std::vector<std::vector<int>>& positions,
                                 const flow::FlowOptions& options) {
  CarrierAssignment out;
  const int A = static_cast<int>(in.agents.size());
  const int K = layersOf(positions);
  const auto empty = std::vector<std::vector<int>>(static_cast<std::size_t>(A), std::vector<int>(static_cast<std::size_t>(std::max(0, K - 1)), -1));
  out.carrierOf = empty;
  auto opts = options;
  opts.explain = false;  // only yes/no is needed here
  std::set<GroupKey> excluded;
  auto net = buildNetwork(in, positions, excluded);
  out.nodes = net.network.nodeCount();
  out.arcs = net.network.arcCount();
  out.commodities = net.network.commodityCount();
  if (net.itemAgent.empty()) return out;  // NothingCarried
  bool failure = false;
  if (!solveNetwork(net, opts, out, failure)) {
    if (failure) {
      out.carrierOf = empty;
      out.status = CarrierAssignmentStatus::SolverFailure;
      return out;
    }
    // Packing is independent per group leg (transfers only join them in the objective), so the
    // group legs that cannot be packed on their own are exactly the ones to leave out.
    int packable = 0;
    for (const auto& g : groupLegs(in, positions)) {
      if (g.items.empty()) continue;
      std::vector<std::vector<int>> local(static_cast<std::size_t>(A));
      for (int a = 0; a < A; ++a) {
        const int at = positions[static_cast<std::size_t>(a)][static_cast<std::size_t>(g.layer)];
        const int to = positions[static_cast<std::size_t>(a)][static_cast<std::size_t>(g.layer + 1)];
        local[static_cast<std::size_t>(a)] = at == g.from && to == g.to ? std::vector<int>{at, to} : std::vector<int>{at, at};
      }
      CarrierAssignment probe;
      probe.carrierOf = std::vector<std::vector<int>>(static_cast<std::size_t>(A), std::vector<int>(1, -1));
      bool probeFailure = false;
      if (solveNetwork(buildNetwork(in, local, {}), opts, probe, probeFailure)) {
        ++packable;
      } else if (probeFailure) {
        out.status = CarrierAssignmentStatus::SolverFailure;
        return out;
      } else {
        excluded.insert({g.layer, g.from, g.to});
      }
    }
    out.carrierOf = empty;
    net = buildNetwork(in, positions, excluded);
    if (packable == 0 || !solveNetwork(net, opts, out, failure)) {
      out.carrierOf = empty;
      out.status = packable == 0 || !failure ? CarrierAssignmentStatus::NoPerCarrierRouting : CarrierAssignmentStatus::SolverFailure;
      return out;
    }
  }
  for (const auto& [layer, from, to] : excluded) out.unassigned.push_back({layer, from, to, -1});
  // Exact re-check: gates are exact only for single-size classes and one binding class per item.
  if (!assignmentRespectsLimits(in, positions, out.carrierOf, !excluded.empty())) {
    out.status = CarrierAssignmentStatus::NoPerCarrierRouting;
    out.carrierOf = empty;
    out.unassigned.clear();
    return out;
  }
  out.transfers = countTransfers(out.carrierOf);
  out.status = excluded.empty() ? CarrierAssignmentStatus::Assigned : CarrierAssignmentStatus::PartlyAssigned;
  return out;
}

int countTransfers(const std::vector<std::vector<int>>& carrierOf) {
  int transfers = 0;
  for (const auto& row : carrierOf) {
    int last = -1;
    for (int c : row) {
      if (c < 0) continue;
      if (last >= 0 && c != last) ++transfers;
      last = c;
    }
  }
  return transfers;
}

bool assignmentRespectsLimits(const ModelInstance& in, const std::vector<std::vector<int>>& positions,
                              const std::vector<std::vector<int>>& carrierOf, bool allowUncarried) {
  const int A = static_cast<int>(in.agents.size());
  const int K = layersOf(positions);
  const std::size_t D = in.limitClasses.size();
  auto at = [&](int a, int k) { return positions[static_cast<std::size_t>(a)][static_cast<std::size_t>(k)]; };
  auto typeOf = [&](int a) -> const ModelAgentType& {
    return in.types[static_cast<std::size_t>(in.agents[static_cast<std::size_t>(a)].type)];
  };
  for (int k = 0; k + 1 < K; ++k) {
    std::map<int, std::vector<long long>> load;  // carrier -> [size, class counts...]
    for (int a = 0; a < A; ++a) {
      const bool moves = at(a, k) != at(a, k + 1);
      const int c = carrierOf[static_cast<std::size_t>(a)][static_cast<std::size_t>(k)];
      if (typeOf(a).mobile) {
        if (c >= 0) return false;  // mobile agents move themselves
        continue;
      }
      if (!moves && c >= 0) return false;  // no ride without a move
      if (moves && c < 0 && !allowUncarried) return false;  // every move carried
      if (c < 0) continue;
      if (c >= A || !typeOf(c).mobile || at(c, k) != at(a, k) || at(c, k + 1) != at(a, k + 1)) return false;
      if (!canRide(in, in.agents[static_cast<std::size_t>(a)].type, in.agents[static_cast<std::size_t>(c)].type)) return false;
      auto& l = load[c];
      l.resize(D + 1, 0);
      l[0] += sizeOf(typeOf(a));
      for (std::size_t d = 0; d < D; ++d)
        if (member(typeOf(a), d)) ++l[d + 1];
    }
    for (const auto& [c, l] : load) {
      if (l[0] > typeOf(c).capacity) return false;
      for (std::size_t d = 0; d < D; ++d)
        if (l[d + 1] > limitOf(typeOf(c), d)) return false;
    }
  }
  return true;
}

}  // namespace redplan::cp
