// SPDX-License-Identifier: BSD-3-Clause
// postMissionBranching: the branching order of the mission model (see branching.hpp).
#include "search/branching.hpp"

#include <gecode/minimodel.hh>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "search/branchers/flow_route_brancher.hpp"
#include "search/branchers/route_brancher.hpp"

namespace redplan::search {
namespace {

/// Requirement indices sorted by the layer of their start, then end (stable: file order).
std::vector<int> requirementsInLayerOrder(const cp::ModelInstance& in) {
  std::vector<int> order(in.requirements.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    const auto& ra = in.requirements[static_cast<std::size_t>(a)];
    const auto& rb = in.requirements[static_cast<std::size_t>(b)];
    return std::pair(in.layerOf(ra.from), in.layerOf(ra.to)) < std::pair(in.layerOf(rb.from), in.layerOf(rb.to));
  });
  return order;
}

/// Positions of the agents with mobility `mobile`, agent-major (what the route brancher reads).
Gecode::IntVarArgs positionsAgentMajor(const cp::MissionModel& m, bool mobile, int& agents) {
  const auto& in = m.instance();
  Gecode::IntVarArgs v;
  agents = 0;
  for (int a = 0; a < in.agentCount(); ++a) {
    if (in.isMobile(a) != mobile) continue;
    ++agents;
    v << m.route(a);
  }
  return v;
}

/// Distances in whole metres, row-major.
std::vector<int> distanceTable(const cp::ModelInstance& in) {
  std::vector<int> d;
  for (const auto& row : in.distance)
    for (double x : row) d.push_back(static_cast<int>(std::min(2e9, std::round(x))));
  return d;
}

}  // namespace

void postMissionBranching(cp::MissionModel& model, const SearchOptions& opts, std::uint64_t seed) {
  using namespace Gecode;
  if (opts.branching == Branching::ModelDefault) {
    model.branchDefault();
    branch(model, model.cost(), INT_VAL_MIN());
    return;
  }
  const auto& in = model.instance();
  const int types = static_cast<int>(in.types.size());
  const int agents = static_cast<int>(in.agents.size());
  branch(model, model.satisfied(), BOOL_VAR_NONE(), BOOL_VAL_MAX());
  const auto order = requirementsInLayerOrder(in);
  Rnd rnd(deriveSeed(seed, 0x434f4d50));  // "COMP"
  // All compositions first (in layer order), then all assignments: choosing what is needed
  // everywhere before who serves it lets the pool-sharing constraints prune the compositions.
  IntVarArgs comp;
  BoolVarArgs rows;
  for (int r : order) {
    for (int t = 0; t < types; ++t) comp << model.composition(r, t);
    for (int a = 0; a < agents; ++a) rows << model.assigned(r, a);
  }
  if (opts.randomTieBreak)
    branch(model, comp, INT_VAR_NONE(), INT_VAL_RND(rnd));
  else
    branch(model, comp, INT_VAR_NONE(), INT_VAL_MIN());
  branch(model, rows, BOOL_VAR_NONE(), BOOL_VAL_MAX());
  const int layers = in.layerCount();
  if (opts.branching == Branching::Staged) {
    // Every agent's position at layer k before any at layer k+1, mobile and immobile together:
    // the carrying, pool-sharing and timing propagators then see whole layer gaps, and a payload
    // is placed while the carriers of that gap are known. Measured against agent-by-agent routes
    // (docs/search.md, "Route order"): never worse on the corpus, and the only order that finds a
    // plan for test-mission-5 and transterra-mission-0.7 at all.
    branch(model, model.positionsLayerMajor(), INT_VAR_NONE(), INT_VAL(&cp::MissionModel::layerMajorStayValue));
    branch(model, model.times(), INT_VAR_NONE(), INT_VAL_MIN());
    branch(model, model.cost(), INT_VAL_MIN());
    return;
  }
  const std::vector<int> dist = distanceTable(in);
  const int locations = static_cast<int>(in.locations.size());
  for (bool mobile : {true, false}) {
    int n = 0;
    IntVarArgs pos = positionsAgentMajor(model, mobile, n);
    if (n == 0) continue;
    if (!mobile && model.transportFlow().data) {
      // Immobile routes: the transport flow's routes first (the same agent-major order).
      IntVarArgs mob, imm;
      BoolVarArgs bools;
      model.transportFlowVars(mob, imm, bools);
      flowRouteBranch(model, mob, pos, bools, model.transportFlow(), dist);
    } else {
      routeBranch(model, pos, n, layers, dist, locations);
    }
  }
  branch(model, model.times(), INT_VAR_NONE(), INT_VAL_MIN());
  branch(model, model.cost(), INT_VAL_MIN());
}

void missionDecisions(const cp::MissionModel& model, Gecode::IntVarArgs& ints, Gecode::BoolVarArgs& bools) {
  ints = Gecode::IntVarArgs(model.composition());
  ints << Gecode::IntVarArgs(model.positions());
  bools = Gecode::BoolVarArgs(model.satisfied());
  bools << Gecode::BoolVarArgs(model.assignment());
}

}  // namespace redplan::search
