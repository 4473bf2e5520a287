// SPDX-License-Identifier: BSD-3-Clause
// Carrier assignment over the per-carrier port network (see carrier_assignment.hpp). Built from
// the layered positions alone, so tests can feed hand-made routes and extractPlan() the solved
// ones; the answer is re-checked against the instance's tables before anyone uses it.
#include "cp/model/carrier_assignment.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace redplan::cp {
namespace {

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
  const int K = static_cast<int>(in.layerOrder.size());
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

CarrierNetwork buildCarrierNetwork(const ModelInstance& in, const std::vector<std::vector<int>>& positions) {
  CarrierNetwork out;
  const auto groups = groupLegs(in, positions);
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

CarrierAssignment assignCarriers(const ModelInstance& in, const std::vector<std::vector<int>>& positions,
                                 const flow::FlowOptions& options) {
  CarrierAssignment out;
  const int A = static_cast<int>(in.agents.size());
  const int K = static_cast<int>(in.layerOrder.size());
  out.carrierOf.assign(static_cast<std::size_t>(A), std::vector<int>(static_cast<std::size_t>(std::max(0, K - 1)), -1));
  const auto net = buildCarrierNetwork(in, positions);
  out.nodes = net.network.nodeCount();
  out.arcs = net.network.arcCount();
  out.commodities = net.network.commodityCount();
  if (net.itemAgent.empty()) return out;  // NothingCarried
  if (net.structurallyInfeasible) {
    out.status = CarrierAssignmentStatus::NoPerCarrierRouting;
    return out;
  }
  auto opts = options;
  opts.explain = false;  // the caller only needs yes/no here
  const auto r = flow::solve(net.network, opts);
  out.lpRows = r.lpRows;
  out.lpColumns = r.lpColumns;
  out.method = r.method;
  if (r.status == flow::FlowStatus::Infeasible) {
    out.status = CarrierAssignmentStatus::NoPerCarrierRouting;
    return out;
  }
  if (r.status != flow::FlowStatus::Optimal) {
    out.status = CarrierAssignmentStatus::SolverFailure;
    return out;
  }
  for (std::size_t k = 0; k < net.itemAgent.size(); ++k) {
    const auto paths = flow::decomposePaths(net.network, r, flow::CommodityId(static_cast<int>(k)));
    if (paths.size() != 1) {
      out.status = CarrierAssignmentStatus::SolverFailure;
      return out;
    }
    for (auto arc : paths.front()) {
      const int ride = net.rideOfArc[arc.index()];
      if (ride < 0) continue;
      const auto& rd = net.rides[static_cast<std::size_t>(ride)];
      out.carrierOf[static_cast<std::size_t>(net.itemAgent[k])][static_cast<std::size_t>(rd.layer)] = rd.carrier;
    }
  }
  // Exact re-check: gates are exact only for single-size classes and one binding class per item.
  if (!assignmentRespectsLimits(in, positions, out.carrierOf)) {
    out.status = CarrierAssignmentStatus::NoPerCarrierRouting;
    out.carrierOf.assign(out.carrierOf.size(), std::vector<int>(out.carrierOf.front().size(), -1));
    return out;
  }
  out.transfers = countTransfers(out.carrierOf);
  out.status = CarrierAssignmentStatus::Assigned;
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
                              const std::vector<std::vector<int>>& carrierOf) {
  const int A = static_cast<int>(in.agents.size());
  const int K = static_cast<int>(in.layerOrder.size());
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
      if (moves != (c >= 0)) return false;  // every move carried, no ride without a move
      if (!moves) continue;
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
