// SPDX-License-Identifier: BSD-3-Clause
// postMissionBranching: the branching order of the mission model (see branching.hpp).
#include "search/branching.hpp"

#include <gecode/minimodel.hh>

#include <algorithm>
#include <cmath>
#include <memory>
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
Gecode::IntVarArgs positionsAgentMajor(const cp::MissionVars& m, bool mobile, int& agents) {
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

/// Where a mobile agent at `from` (layer k - 1) is needed as a carrier at layer k: the
/// destination l' with the largest demand of immobile agents fixed to go from -> l' that the
/// carriers already fixed to make that leg do not cover, among the values x still allows; -1 if
/// no load waits at `from`. O(agents) per call.
int loadWaiting(const cp::MissionVars& m, Gecode::IntVar x, int self, int k, int from) {
  const auto& in = m.instance();
  const int agents = static_cast<int>(in.agents.size());
  std::vector<int> need(in.locations.size(), 0);
  bool any = false;
  for (int b = 0; b < agents; ++b) {
    if (b == self) continue;
    const Gecode::IntVar p = m.position(b, k - 1), q = m.position(b, k);
    if (!p.assigned() || p.val() != from || !q.assigned() || q.val() == from) continue;
    const auto& type = in.types[static_cast<std::size_t>(in.agents[static_cast<std::size_t>(b)].type)];
    need[static_cast<std::size_t>(q.val())] += type.mobile ? -type.capacity : type.demand;
    any = any || !type.mobile;
  }
  if (!any) return -1;
  int best = -1;
  for (Gecode::IntVarValues v(x); v(); ++v)
    if (v.val() != from && need[static_cast<std::size_t>(v.val())] > 0 &&
        (best < 0 || need[static_cast<std::size_t>(v.val())] > need[static_cast<std::size_t>(best)]))
      best = v.val();
  return best;
}

/// Value of a layer-major position (index i = layer * agents + agent): with `fetchLoads`
/// (search.payload-affinity) a mobile agent first goes where payloads fixed to leave its location
/// need a carrier (loadWaiting); otherwise the model's stay value (stay where it was, else the
/// nearest location). Branching x = v / x != v stays complete. Why the carrier rule: with
/// assignments fixed before routes, a payload whose next requirement is elsewhere is fixed to
/// move, and "stay" for every carrier of that layer fails only once the last carrier is placed,
/// so the search tried the carriers' locations one by one (generated (6,32,8,32) missions: no
/// first plan in 40 s).
int positionValue(const cp::MissionVars& m, Gecode::IntVar x, int i, bool fetchLoads) {
  const int agents = m.instance().agentCount();
  const int a = i % agents, k = i / agents;
  if (fetchLoads && k > 0 && m.instance().isMobile(a)) {
    const Gecode::IntVar prev = m.position(a, k - 1);
    if (prev.assigned())
      if (const int to = loadWaiting(m, x, a, k, prev.val()); to >= 0) return to;
  }
  return cp::MissionVars::layerMajorStayValue(m, x, i);
}

/// Requirement order of the assignment branching (set once per space by postMissionBranching).
struct AssignmentOrder {
  std::vector<int> requirements;  ///< requirementsInLayerOrder
};

/// Value of assignment(r, a) for row-major index i over `order` (see postMissionBranching): 1,
/// except for an immobile agent whose latest earlier requirement was served together with mobile
/// agents of which none serves r: then 0 first. So payloads stay with the carriers they were
/// with (a unit moves as one), instead of the lowest payload of a type joining every
/// requirement and needing a carrier for every move. Symmetry breaking still holds: it is a
/// constraint, and the value order only changes which branch is tried first.
int keepWithCarriers(const cp::MissionVars& m, Gecode::BoolVar, int i, const AssignmentOrder& order) {
  const auto& in = m.instance();
  const int agents = static_cast<int>(in.agents.size());
  const int pos = i / agents, a = i % agents;
  if (in.types[static_cast<std::size_t>(in.agents[static_cast<std::size_t>(a)].type)].mobile) return 1;
  const int r = order.requirements[static_cast<std::size_t>(pos)];
  // Only where mobile agents serve r: a payload-only requirement keeps no carrier anyway.
  bool carriersAtR = false;
  for (int c = 0; c < agents && !carriersAtR; ++c)
    carriersAtR = in.types[static_cast<std::size_t>(in.agents[static_cast<std::size_t>(c)].type)].mobile &&
                  !(m.assigned(r, c).assigned() && m.assigned(r, c).val() == 0);
  if (!carriersAtR) return 1;
  const int startLayer = in.layerOf(in.requirements[static_cast<std::size_t>(r)].from);
  for (int j = pos - 1; j >= 0; --j) {
    const int q = order.requirements[static_cast<std::size_t>(j)];
    if (in.layerOf(in.requirements[static_cast<std::size_t>(q)].to) > startLayer) continue;
    const Gecode::BoolVar was = m.assigned(q, a);
    if (!was.assigned() || was.val() == 0) continue;
    bool mobileThere = false;
    for (int c = 0; c < agents; ++c) {
      if (!in.types[static_cast<std::size_t>(in.agents[static_cast<std::size_t>(c)].type)].mobile) continue;
      if (!m.assigned(q, c).assigned() || m.assigned(q, c).val() == 0) continue;
      mobileThere = true;
      const Gecode::BoolVar now = m.assigned(r, c);
      if (!now.assigned() || now.val() == 1) return 1;
    }
    return mobileThere ? 0 : 1;
  }
  return 1;
}

}  // namespace

void postMissionBranching(Gecode::Home home, const cp::MissionVars& model, const cp::VarsLocator& locate,
                          const SearchOptions& opts, std::uint64_t seed) {
  using namespace Gecode;
  if (opts.branching == Branching::ModelDefault) {
    model.branchDefault(home, locate);
    branch(home, model.cost(), INT_VAL_MIN());
    return;
  }
  const auto& in = model.instance();
  const int types = static_cast<int>(in.types.size());
  const int agents = static_cast<int>(in.agents.size());
  branch(home, model.satisfied(), BOOL_VAR_NONE(), BOOL_VAL_MAX());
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
    branch(home, comp, INT_VAR_NONE(), INT_VAL_RND(rnd));
  else
    branch(home, comp, INT_VAR_NONE(), INT_VAL_MIN());
  if (opts.payloadAffinity && opts.branching == Branching::Staged) {
    auto assignmentOrder = std::make_shared<const AssignmentOrder>(AssignmentOrder{order});
    branch(home, rows, BOOL_VAR_NONE(),
           BOOL_VAL([assignmentOrder, locate](const Space& s, BoolVar x, int i) {
             return keepWithCarriers(locate(s), x, i, *assignmentOrder);
           }));
  } else {
    branch(home, rows, BOOL_VAR_NONE(), BOOL_VAL_MAX());
  }
  const int layers = in.layerCount();
  if (opts.branching == Branching::Staged) {
    // Every agent's position at layer k before any at layer k+1, mobile and immobile together:
    // the carrying, pool-sharing and timing propagators then see whole layer gaps, and a payload
    // is placed while the carriers of that gap are known. Measured against agent-by-agent routes
    // (docs/design/search.md, "Route order"): never worse on the corpus, and the only order that finds a
    // plan for test-mission-5 and transterra-mission-0.7 at all.
    const bool fetch = opts.payloadAffinity;
    branch(home, model.positionsLayerMajor(), INT_VAR_NONE(),
           INT_VAL([fetch, locate](const Space& s, IntVar x, int i) { return positionValue(locate(s), x, i, fetch); }));
    branch(home, model.times(), INT_VAR_NONE(), INT_VAL_MIN());
    branch(home, model.cost(), INT_VAL_MIN());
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
      flowRouteBranch(home, mob, pos, bools, model.transportFlow(), dist);
    } else {
      routeBranch(home, pos, n, layers, dist, locations);
    }
  }
  branch(home, model.times(), INT_VAR_NONE(), INT_VAL_MIN());
  branch(home, model.cost(), INT_VAL_MIN());
}

void postMissionBranching(cp::MissionModel& model, const SearchOptions& opts, std::uint64_t seed) {
  postMissionBranching(model, model.vars, cp::MissionModel::locator(), opts, seed);
}

void missionDecisions(const cp::MissionModel& model, Gecode::IntVarArgs& ints, Gecode::BoolVarArgs& bools) {
  const cp::MissionVars& vars = model.vars;
  ints = Gecode::IntVarArgs(vars.composition());
  ints << Gecode::IntVarArgs(vars.positions());
  bools = Gecode::BoolVarArgs(vars.satisfied());
  bools << Gecode::BoolVarArgs(vars.assignment());
}

}  // namespace redplan::search
