// SPDX-License-Identifier: BSD-3-Clause
// exportMiniZinc: the layered model of cp/model/mission_model.cpp written as MiniZinc. Each block
// states one constraint family of docs/design/model.md with the same data; the custom propagators become
// calls of the redplan globals, so fzn-redplan posts the very same propagators and other solvers
// use the plain-MiniZinc decompositions. Redundant parts of redplan's model (cost bounds, agent
// sequencing, layer distance, symmetry breaking, the exact transport-flow check) are left out:
// they prune, they do not change which plans are valid or what they cost.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "cp/model/restrictions.hpp"
#include "redplan/minizinc.hpp"

namespace redplan {
namespace {

template <class T>
std::string list(const std::vector<T>& v) {
  return fmt::format("[{}]", fmt::join(v, ", "));
}

/// A float literal MiniZinc reads back exactly enough (17 significant digits, always with a dot).
std::string real(double x) {
  std::string s = fmt::format("{:.17g}", x);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

std::string reals(const std::vector<double>& v) {
  std::vector<std::string> out;
  for (double x : v) out.push_back(real(x));
  return list(out);
}

int clipInt(long long x) { return static_cast<int>(std::clamp<long long>(x, -1000000000LL, 1000000000LL)); }

}  // namespace

std::string exportMiniZinc(const ModelInstance& instance, Diagnostics& diags) {
  MiniZincExport one;
  one.orders.push_back(std::shared_ptr<const ModelInstance>(std::shared_ptr<const ModelInstance>{}, &instance));
  one.restrictions = cp::searchRestrictions(instance);
  one.waypoints = instance.waypointsPerGap;
  return exportMiniZinc(one, diags);
}

std::string exportMiniZinc(const MiniZincExport& model, Diagnostics& diags) {
  if (model.orders.empty() || !model.orders.front()) {
    diags.error({"", 0, 0}, "export-mzn: no model instance to export");
    return {};
  }
  // Everything but the layers is the same in every order's instance; the layers are per order.
  const ModelInstance& in = *model.orders.front();
  const auto& sem = in.options.semantics;
  const SourcePos where{in.missionFile, 0, 0};
  if (sem.allowPartial) {
    diags.error(where, "export-mzn does not cover allow-partial (every requirement is satisfied in the export)");
    return {};
  }
  if (in.layerOrder.empty() || in.requirements.empty()) {
    diags.error(where, "export-mzn: the mission has no requirements: there is nothing to plan");
    return {};
  }
  const int R = static_cast<int>(in.requirements.size()), T = static_cast<int>(in.types.size());
  const int NO = static_cast<int>(model.orders.size());
  int K = 0, H = 0;
  for (const auto& o : model.orders) {
    K = std::max(K, static_cast<int>(o->layerOrder.size()));
    H = std::max(H, o->horizonMax);
  }
  const int A = static_cast<int>(in.agents.size());
  const int L = static_cast<int>(in.locations.size()), P = in.missionTimepointCount();
  const int S = in.options.safetyResolution;
  const auto pool = in.agentsPerType();
  auto mobile = [&](int a) { return in.types[static_cast<std::size_t>(in.agents[static_cast<std::size_t>(a)].type)].mobile; };
  std::ostringstream o;

  o << "% SPDX-License-Identifier: BSD-3-Clause\n"
    << "% MiniZinc model of the redplan mission " << in.missionFile << " (redplan export-mzn).\n"
    << "% Layered model of docs/design/model.md: one position per agent and timepoint layer. Solve with\n"
    << "%   minizinc --solver redplan THIS.mzn        (redplan's propagators)\n"
    << "%   minizinc --solver gecode -I <prefix>/share/minizinc/redplan/decomposition THIS.mzn\n"
    << "% Objective: the cost in units of 1/" << in.options.costResolution << "; 'score' is the exact real cost.\n"
    << "% Covers " << NO << (NO == 1 ? " timepoint order" : " timepoint orders (the order is a decision)") << " and "
    << model.waypoints << " waypoint layers per gap"
    << (model.searched ? " (the count redplan solve's waypoint deepening ended with)" : "") << ".\n";
  if (model.restrictions.empty()) {
    o << "% Restrictions: none (its optimum is the mission's optimum; unsatisfiable means infeasible).\n";
  } else {
    o << "% Restrictions (as redplan solve names them; the optimum holds under them):\n";
    for (const auto& r : model.restrictions) o << "%   " << r.id << ": " << r.text << "\n";
  }
  o << "include \"redplan.mzn\";\ninclude \"table.mzn\";\ninclude \"lex_lesseq.mzn\";\n\n";
  o << "% timepoint orders (layer order; '~waypoint' layers are free layers between two timepoints):\n";
  for (int k = 0; k < NO; ++k) {
    std::vector<std::string> names;
    for (int t : model.orders[static_cast<std::size_t>(k)]->layerOrder)
      names.push_back(model.orders[static_cast<std::size_t>(k)]->timepoints[static_cast<std::size_t>(t)]);
    o << fmt::format("%   {}: {}\n", k + 1, fmt::join(names, " -> "));
  }
  o << "\n";
    ;

  // Names, as comments and output strings.
  o << "% agents (index: name, type, start):\n";
  for (int a = 0; a < A; ++a)
    o << fmt::format("%   {}: {} ({}), start {}\n", a + 1, in.agents[static_cast<std::size_t>(a)].name,
                     in.types[static_cast<std::size_t>(in.agents[static_cast<std::size_t>(a)].type)].name,
                     in.locations[static_cast<std::size_t>(in.agents[static_cast<std::size_t>(a)].start)]);
  std::vector<std::string> locNames, tpNames;
  for (const auto& l : in.locations) locNames.push_back("\"" + l + "\"");
  for (int t = 0; t < P; ++t) tpNames.push_back("\"" + in.timepoints[static_cast<std::size_t>(t)] + "\"");
  o << "array[0.." << L - 1 << "] of string: location_name = array1d(0.." << L - 1 << ", " << list(locNames) << ");\n";
  o << "array[0.." << P - 1 << "] of string: timepoint_name = array1d(0.." << P - 1 << ", " << list(tpNames) << ");\n\n";

  // Time: the layer order of each timepoint order; tau per mission timepoint, lt per layer.
  // layer_tp[o, k]: the mission timepoint at layer k of order o, -1 a waypoint layer, -2 padding
  // (orders with fewer layers repeat their last layer: same time, same positions).
  std::vector<int> layerTp, slot, horizon;
  for (const auto& ord : model.orders) {
    const int Ko = static_cast<int>(ord->layerOrder.size());
    for (int k = 0; k < K; ++k) {
      const int t = k < Ko ? ord->layerOrder[static_cast<std::size_t>(k)] : -2;
      layerTp.push_back(t >= P ? -1 : t);
    }
    for (int t = 0; t < P; ++t) slot.push_back(ord->layerOf(t));
    horizon.push_back(ord->horizonMax);
  }
  o << "% --- time: tau per timepoint, lt per layer; the layer order is order 'order' of the list above\n"
    << "int: H = " << H << ";\n"
    << (NO == 1 ? std::string("int: order = 1;\n") : fmt::format("var 1..{}: order;\n", NO))
    << "array[0.." << P - 1 << "] of var 0..H: tau;\n"
    << "array[0.." << K - 1 << "] of var 0..H: lt;\n"
    << "array[1.." << NO << ", 0.." << K - 1 << "] of int: layer_tp = array2d(1.." << NO << ", 0.." << K - 1 << ", " << list(layerTp)
    << ");   % -1 waypoint, -2 padding\n"
    << "array[1.." << NO << ", 0.." << P - 1 << "] of int: slot = array2d(1.." << NO << ", 0.." << P - 1 << ", " << list(slot)
    << ");   % layer of each timepoint\n"
    << "array[1.." << NO << "] of int: order_horizon = " << list(horizon) << ";\n"
    << "array[0.." << std::max(0, K - 2) << "] of var 0..H: gap;\n"
    << "constraint lt[0] = 0;\n"
    << "constraint forall (k in 0.." << K - 2 << ") (lt[k + 1] = lt[k] + gap[k]);\n"
    << "constraint forall (p in 0.." << P - 1 << ") (tau[p] = lt[slot[order, p]]);\n"
    << "constraint lt[" << K - 1 << "] <= order_horizon[order];\n"
    << "constraint forall (o in 1.." << NO << ", k in 1.." << K - 1 << " where layer_tp[o, k] = -2) (order = o -> (gap[k - 1] = 0 /\\\n"
    << "  forall (a in 1.." << A << ") (pos[a, k] = pos[a, k - 1])));\n";
  // Waypoint relations (a chain between two layers) hold by the layer order; only the mission's own.
  for (const auto& r : in.relations) {
    if (r.lhs >= P || r.rhs >= P) continue;
    switch (r.kind) {
      case cp::ModelRelation::Kind::Less: o << fmt::format("constraint tau[{}] + 1 <= tau[{}];\n", r.lhs, r.rhs); break;
      case cp::ModelRelation::Kind::LessEqual: o << fmt::format("constraint tau[{}] <= tau[{}];\n", r.lhs, r.rhs); break;
      case cp::ModelRelation::Kind::Equal: o << fmt::format("constraint tau[{}] = tau[{}];\n", r.lhs, r.rhs); break;
      case cp::ModelRelation::Kind::Distinct: o << fmt::format("constraint tau[{}] != tau[{}];\n", r.lhs, r.rhs); break;
    }
  }
  for (const auto& d : in.durations) {
    o << fmt::format("constraint tau[{}] < tau[{}];\n", d.from, d.to);
    if (d.min >= 0) o << fmt::format("constraint tau[{}] - tau[{}] >= {};\n", d.to, d.from, clipInt(d.min));
    if (d.max >= 0) o << fmt::format("constraint tau[{}] - tau[{}] <= {};\n", d.to, d.from, clipInt(d.max));
  }
  const int minActivity = std::max(1, static_cast<int>(std::ceil(sem.minActivitySeconds - 1e-9)));
  for (const auto& r : in.requirements) o << fmt::format("constraint tau[{}] - tau[{}] >= {};\n", r.to, r.from, minActivity);

  // Compositions and assignments.
  std::vector<int> agentType, agentStart, mobileFlag;
  for (int a = 0; a < A; ++a) {
    agentType.push_back(in.agents[static_cast<std::size_t>(a)].type);
    agentStart.push_back(in.agents[static_cast<std::size_t>(a)].start);
    mobileFlag.push_back(mobile(a) ? 1 : 0);
  }
  o << "\n% --- compositions (admissible minimal compositions), assignments, agent counts, psi\n"
    << "array[1.." << A << "] of int: agent_type = " << list(agentType) << ";   % 0-based types\n"
    << "array[1.." << A << "] of int: agent_start = " << list(agentStart) << ";\n"
    << "array[1.." << A << "] of int: agent_mobile = " << list(mobileFlag) << ";\n"
    << "array[1.." << T << "] of int: pool = " << list(pool) << ";\n"
    << "array[1.." << R << ", 1.." << T << "] of var 0.." << *std::max_element(pool.begin(), pool.end()) << ": comp;\n"
    << "array[1.." << R << ", 1.." << T << "] of var 0.." << *std::max_element(pool.begin(), pool.end()) << ": count;\n"
    << "array[1.." << R << ", 1.." << A << "] of var bool: x;   % agent a serves requirement r\n"
    << "constraint forall (r in 1.." << R << ", t in 1.." << T << ") (\n"
    << "  count[r, t] = sum (a in 1.." << A << " where agent_type[a] = t - 1) (bool2int(x[r, a])) /\\\n"
    << "  count[r, t] >= comp[r, t] /\\ comp[r, t] <= pool[t]);\n";
  for (int r = 0; r < R; ++r) {
    const auto& req = in.requirements[static_cast<std::size_t>(r)];
    o << fmt::format("% requirement {} (id {}) at {} [{}, {}]{}\n", r + 1, req.id, in.locations[static_cast<std::size_t>(req.location)],
                     in.timepoints[static_cast<std::size_t>(req.from)], in.timepoints[static_cast<std::size_t>(req.to)],
                     req.start ? " (start)" : "");
    for (int t = 0; t < T; ++t)
      o << fmt::format("constraint count[{}, {}] <= {};\n", r + 1, t + 1,
                       std::min(pool[static_cast<std::size_t>(t)], req.maxCount[static_cast<std::size_t>(t)]));
    if (req.compositions.empty()) {
      o << "constraint false;   % no admissible composition\n";
      continue;
    }
    std::vector<int> flat;
    for (const auto& c : req.compositions) flat.insert(flat.end(), c.begin(), c.end());
    o << fmt::format("constraint table(row(comp, {}), array2d(1..{}, 1..{}, {}));\n", r + 1, req.compositions.size(), T, list(flat));
    std::vector<int> coef, bound, atLeast;
    for (const auto& row : req.rows) {
      coef.insert(coef.end(), row.coef.begin(), row.coef.end());
      bound.push_back(row.bound);
      atLeast.push_back(row.atLeast ? 1 : 0);
    }
    if (!req.rows.empty())
      o << fmt::format("constraint redplan_composition_support(row(count, {}), {}, {}, {});\n", r + 1, list(coef), list(bound), list(atLeast));
    std::vector<std::string> extraM, extraI;
    for (int t = 0; t < T; ++t)
      (in.types[static_cast<std::size_t>(t)].mobile ? extraM : extraI).push_back(fmt::format("count[{0}, {1}] - comp[{0}, {1}]", r + 1, t + 1));
    if (!extraM.empty()) o << fmt::format("constraint {} <= {};\n", fmt::join(extraM, " + "), in.options.psiMobile);
    if (!extraI.empty()) o << fmt::format("constraint {} <= {};\n", fmt::join(extraI, " + "), in.options.psiImmobile);
  }

  // Routes: positions, presence, transport capacity, leg timing, occupancy, used.
  std::vector<int> reqLoc, reqFirst, reqLast;  // reqFirst/reqLast: orders x requirements
  for (const auto& req : in.requirements) reqLoc.push_back(req.location);
  for (const auto& ord : model.orders)
    for (const auto& req : ord->requirements) {
      reqFirst.push_back(ord->layerOf(req.from));
      reqLast.push_back(ord->layerOf(req.to));
    }
  o << "\n% --- routes: position of every agent at every layer\n"
    << "array[1.." << A << ", 0.." << K - 1 << "] of var 0.." << L - 1 << ": pos;\n"
    << "array[1.." << R << "] of int: req_location = " << list(reqLoc) << ";\n"
    << "array[1.." << NO << ", 1.." << R << "] of int: req_first = array2d(1.." << NO << ", 1.." << R << ", " << list(reqFirst)
    << ");   % first layer per order\n"
    << "array[1.." << NO << ", 1.." << R << "] of int: req_last = array2d(1.." << NO << ", 1.." << R << ", " << list(reqLast)
    << ");    % last layer per order\n"
    << "constraint forall (a in 1.." << A << ") (pos[a, 0] = agent_start[a]);\n"
    << "% one presence row per (order, requirement): it binds only under its order\n"
    << "constraint forall (a in 1.." << A << ") (redplan_route_presence([x[r, a] /\\ order = o | o in 1.." << NO << ", r in 1.." << R
    << "], row(pos, a),\n  [req_location[r] | o in 1.." << NO << ", r in 1.." << R << "], [req_first[o, r] | o in 1.." << NO
    << ", r in 1.." << R << "], [req_last[o, r] | o in 1.." << NO << ", r in 1.." << R << "]));\n";
  std::vector<int> demand, capacity;
  for (int a = 0; a < A; ++a) {
    const auto& ty = in.types[static_cast<std::size_t>(agentType[static_cast<std::size_t>(a)])];
    demand.push_back(ty.mobile ? 0 : std::max(1, ty.demand));
    capacity.push_back(ty.mobile ? std::max(0, ty.capacity) : 0);
  }
  for (std::size_t d = 0; d < in.limitClasses.size(); ++d)
    for (int a = 0; a < A; ++a) {
      const auto& ty = in.types[static_cast<std::size_t>(agentType[static_cast<std::size_t>(a)])];
      demand.push_back(!ty.mobile && d < ty.limitMember.size() ? ty.limitMember[d] : 0);
    }
  for (std::size_t d = 0; d < in.limitClasses.size(); ++d)
    for (int a = 0; a < A; ++a) {
      const auto& ty = in.types[static_cast<std::size_t>(agentType[static_cast<std::size_t>(a)])];
      capacity.push_back(ty.mobile && d < ty.limitCapacity.size() ? ty.limitCapacity[d] : 0);
    }
  // Agents that start docked (<start-coalition/>): one coalition while none of them has moved.
  std::string startGroups;
  if (std::any_of(in.agents.begin(), in.agents.end(), [](const cp::ModelAgent& a) { return a.startGroup >= 0; })) {
    std::vector<int> groups;
    for (const auto& a : in.agents) groups.push_back(a.startGroup);
    startGroups = ", " + list(groups);
  }
  std::vector<int> travel;
  for (int t = 0; t < T; ++t)
    for (int a = 0; a < L; ++a)
      for (int b = 0; b < L; ++b) travel.push_back(in.travelSeconds(t, a, b));
  o << "array[int] of int: demand = " << list(demand) << ";     % dimensions x agents\n"
    << "array[int] of int: capacity = " << list(capacity) << ";   % dimensions x agents\n"
    << "array[int] of int: travel = " << list(travel) << ";   % types x locations x locations [s]\n"
    << "constraint forall (k in 0.." << K - 2 << ") (\n"
    << "  redplan_transport_capacity([pos[a, k] | a in 1.." << A << "], [pos[a, k + 1] | a in 1.." << A << "], " << L
    << ", demand, capacity) /\\\n"
    << "  redplan_leg_timing([pos[a, j] | a in 1.." << A << ", j in 0..k + 1], gap[k], [lt[j] | j in 0..k + 1], k, " << L
    << ", agent_type, agent_mobile, travel, " << real(sem.rhoCoalitionSeconds()) << ", " << real(sem.rhoAgentSeconds()) << ", "
    << (sem.rho == cp::RhoVariant::Upstream ? 1 : 0) << startGroups << "));\n";
  o << "% occupancy: requirements active at one layer at different locations share the pool\n";
  for (int ord = 0; ord < NO; ++ord)
  for (int k = 0; k < K; ++k)
    for (int t = 0; t < T; ++t) {
      std::vector<std::string> perLocation;
      for (int l = 0; l < L; ++l) {
        std::vector<std::string> here;
        for (int r = 0; r < R; ++r)
          if (reqLoc[static_cast<std::size_t>(r)] == l && reqFirst[static_cast<std::size_t>(ord * R + r)] <= k &&
              k <= reqLast[static_cast<std::size_t>(ord * R + r)])
            here.push_back(fmt::format("count[{}, {}]", r + 1, t + 1));
        if (here.size() == 1) perLocation.push_back(here[0]);
        else if (here.size() > 1) perLocation.push_back(fmt::format("max([{}])", fmt::join(here, ", ")));
      }
      if (perLocation.size() > 1)
        o << fmt::format("constraint {}{} <= {}{};\n", NO > 1 ? fmt::format("order = {} -> (", ord + 1) : "",
                         fmt::join(perLocation, " + "), pool[static_cast<std::size_t>(t)], NO > 1 ? ")" : "");
    }
  std::vector<int> startReq;
  for (const auto& req : in.requirements) startReq.push_back(req.start ? 1 : 0);
  o << "array[1.." << R << "] of int: req_start = " << list(startReq) << ";\n"
    << "% used: serves a non-start requirement or moves\n"
    << "array[1.." << A << "] of var bool: used;\n"
    << "constraint forall (a in 1.." << A << ") (used[a] <-> (exists (r in 1.." << R << " where req_start[r] = 0) (x[r, a])"
    << " \\/ exists (k in 0.." << K - 2 << ") (pos[a, k] != pos[a, k + 1])));\n";

  // Symmetry breaking as redplan posts it (model.symmetry-breaking): of two interchangeable agents
  // (same type, same start, same start group) the first has the lexicographically larger assignments-then-positions
  // row, chained to the next such agent. Every plan has a permutation that satisfies it, at the
  // same cost; stock solvers need it most (relay-three-sites 54 s -> 4 s with Gecode).
  if (in.options.symmetryBreaking) {
    o << "% symmetry breaking: interchangeable agents (same type and start) in lexicographic order\n"
      << "function array[int] of var int: agent_row(int: a) =\n"
      << "  [bool2int(x[r, a]) | r in 1.." << R << "] ++ [pos[a, k] | k in 1.." << K - 1 << "];\n";
    for (int a = 0; a < A; ++a)
      for (int b = a + 1; b < A; ++b) {
        const auto& p = in.agents[static_cast<std::size_t>(a)];
        const auto& q = in.agents[static_cast<std::size_t>(b)];
        if (p.type != q.type || p.start != q.start || p.startGroup != q.startGroup) continue;
        o << fmt::format("constraint lex_lesseq(agent_row({}), agent_row({}));\n", b + 1, a + 1);
        break;
      }
  }

  // Model constraints (semantics §2).
  o << "\n% --- model constraints\n";
  for (const auto& c : in.constraints) {
    using Kind = cp::ModelCardinalityConstraint::Kind;
    std::vector<std::string> reqs;
    for (int r : c.requirements) reqs.push_back(std::to_string(r + 1));
    const std::string rs = "{" + fmt::format("{}", fmt::join(reqs, ", ")) + "}";
    const std::string ofType = fmt::format("a in 1..{} where agent_type[a] = {}", A, c.type);
    const bool compat = sem.templCompat;
    switch (c.kind) {
      case Kind::MinCard:
      case Kind::MaxCard: {
        const char* op = c.kind == Kind::MinCard ? ">=" : "<=";
        if (compat) o << fmt::format("constraint sum ({}) (bool2int(exists (r in {}) (x[r, a]))) {} {};\n", ofType, rs, op, c.value);
        else o << fmt::format("constraint forall (r in {}) (count[r, {}] {} {});\n", rs, c.type + 1, op, c.value);
        break;
      }
      case Kind::AllDistinct:
        o << fmt::format("constraint forall ({}) (sum (r in {}) (bool2int(x[r, a])) <= 1);\n", ofType, rs);
        break;
      case Kind::MinDistinct:
      case Kind::MaxDistinct: {
        const char* op = c.kind == Kind::MinDistinct ? ">=" : "<=";
        if (compat)
          o << fmt::format("constraint forall (r in {0}, r2 in {0} where r < r2) (sum ({1}) (bool2int(x[r, a] != x[r2, a])) {2} {3});\n",
                           rs, ofType, op, c.value);
        else
          o << fmt::format("constraint forall (r in {0}, r2 in {0} where r < r2) (abs(count[r, {1}] - count[r2, {1}]) {2} {3});\n",
                           rs, c.type + 1, op, c.value);
        break;
      }
      case Kind::MinEqual:
      case Kind::MaxEqual:
        o << fmt::format("constraint sum ({}) (bool2int(forall (r in {}) (x[r, a]))) {} {};\n", ofType, rs,
                         c.kind == Kind::MinEqual ? ">=" : "<=", c.value);
        break;
      case Kind::AllEqual:
        o << fmt::format("constraint forall ({}, r in {}) (x[r, a] = x[{}, a]);\n", ofType, rs, reqs.empty() ? "1" : reqs[0]);
        break;
      case Kind::MinAccess:
      case Kind::MaxAccess:
        o << fmt::format("constraint sum ({}, k in 0..{}) (bool2int(pos[a, k] != {} /\\ pos[a, k + 1] = {})) {} {};\n", ofType, K - 2,
                         c.location, c.location, c.kind == Kind::MinAccess ? ">=" : "<=", c.value);
        break;
    }
  }

  // Cost: reliability and SAF, energy, the weighted sum.
  o << "\n% --- reliability per requirement (scaled by S), SAF over the non-start ones\n"
    << "int: S = " << S << ";\n"
    << "array[1.." << R << "] of var 0..S: rel;\n";
  std::vector<std::string> safTerms, exactRel;
  std::vector<bool> exactNonStart;
  for (int r = 0; r < R; ++r) {
    const auto& req = in.requirements[static_cast<std::size_t>(r)];
    std::vector<int> perType, required, kind;
    std::vector<double> p, lambda, eta, beta;
    for (const auto& f : req.reliability) {
      std::vector<int> row(static_cast<std::size_t>(T), 0);
      for (std::size_t m = 0; m < row.size() && m < f.perType.size(); ++m) row[m] = f.perType[m];
      perType.insert(perType.end(), row.begin(), row.end());
      required.push_back(f.required);
      kind.push_back(f.failureKind);
      p.push_back(f.p);
      lambda.push_back(f.lambda);
      eta.push_back(f.eta);
      beta.push_back(f.beta);
    }
    const int n = r + 1;
    o << fmt::format("array[int] of int: rel_per_type_{} = {};   % factors x types\n", n, list(perType))
      << fmt::format("array[int] of int: rel_required_{} = {};\n", n, list(required))
      << fmt::format("array[int] of int: rel_kind_{} = {};\n", n, list(kind))
      << fmt::format("array[int] of float: rel_p_{} = {};\n", n, reals(p))
      << fmt::format("array[int] of float: rel_lambda_{} = {};\n", n, reals(lambda))
      << fmt::format("array[int] of float: rel_eta_{} = {};\n", n, reals(eta))
      << fmt::format("array[int] of float: rel_beta_{} = {};\n", n, reals(beta));
    if (req.reliability.empty()) {
      o << fmt::format("constraint rel[{}] = S;\n", n);
    } else {
      o << fmt::format("constraint redplan_reliability(row(count, {0}), tau[{1}], tau[{2}], rel[{0}], rel_per_type_{0}, "
                       "rel_required_{0}, rel_kind_{0}, rel_p_{0}, rel_lambda_{0}, rel_eta_{0}, rel_beta_{0}, S);\n",
                       n, req.from, req.to);
    }
    exactRel.push_back(fmt::format(
        "product (i in index_set(rel_required_{0})) (exact_rsub(rel_required_{0}[i], sum (m in 1..{1}) "
        "(rel_per_type_{0}[(i - 1) * {1} + m] * fix(count[{0}, m])), exact_survival(rel_kind_{0}[i], rel_p_{0}[i], "
        "rel_lambda_{0}[i], rel_eta_{0}[i], rel_beta_{0}[i], int2float(fix(tau[{2}])), int2float(fix(tau[{3}])))))",
        n, T, req.from, req.to));
    exactNonStart.push_back(!req.start);
    if (!req.start) safTerms.push_back(fmt::format("rel[{}]", r + 1));
  }
  o << "var 0..S: saf = " << (safTerms.empty() ? std::string("S") : fmt::format("min([{}])", fmt::join(safTerms, ", "))) << ";\n";
  std::vector<double> watts;
  double wattSum = 0;
  for (int a = 0; a < A; ++a) {
    watts.push_back(std::max(0.0, in.types[static_cast<std::size_t>(agentType[static_cast<std::size_t>(a)])].powerWatts));
    wattSum += watts.back();
  }
  const double res = in.options.costResolution;
  const double scale = std::abs(sem.alpha) * res / (3.6e6 * std::max(1e-12, in.eMaxKwh));
  const long long eMax = static_cast<long long>(std::floor(scale * wattSum * H + 1e-7)) + 1;
  const int bcoef = static_cast<int>(std::lround(sem.beta * res / R));
  const int ecoef = static_cast<int>(std::lround(sem.epsilon * res / S));
  o << "\n% --- energy: e = floor(scale * sum(power * used) * H), scale = |alpha| * resolution / (3.6e6 * E_max)\n"
    << "% E_max = " << real(in.eMaxKwh) << " kWh (" << in.eMaxRule << ")\n"
    << "array[1.." << A << "] of float: power = " << reals(watts) << ";   % W\n"
    << "var 0.." << clipInt(eMax) << ": e;\n"
    << "constraint redplan_energy_bound(used, lt[" << K - 1 << "], e, power, " << real(scale) << ");\n"
    << "\n% --- cost = sign(alpha) e + sum_r round(beta res / R) + round(epsilon res / S) saf\n"
    << "var int: cost = " << (sem.alpha >= 0 ? "" : "-") << "e + " << static_cast<long long>(bcoef) * R << " + " << ecoef << " * saf;\n"
    << "solve minimize cost;\n\n";
  // The exact score of the solution (what redplan's verifier computes): real reliabilities and
  // energy, no integer scaling.
  std::vector<std::string> safExact;
  for (std::size_t r = 0; r < exactRel.size(); ++r)
    if (exactNonStart[r]) safExact.push_back(exactRel[r]);
  o << "% --- the exact (real) score of a solution, as redplan's verifier computes it\n"
    << "function float: exact_rsub(int: q, int: n, float: s) =\n"
    << "  if n < q then 0.0 else 1.0 - pow(1.0 - pow(s, int2float(q)), int2float(n) / int2float(q)) endif;\n"
    << "function float: exact_survival(int: kind, float: p, float: lambda, float: eta, float: beta, float: ts, float: te) =\n"
    << "  if kind = 1 then exp(-lambda * max(0.0, te - ts))\n"
    << "  elseif kind = 2 then (if eta <= 0.0 then 0.0 else exp(-max(0.0, pow(max(0.0, te) / eta, beta) - pow(max(0.0, ts) / eta, beta))) endif)\n"
    << "  else 1.0 - p endif;\n"
    << "float: e_max_kwh = " << real(in.eMaxKwh) << ";\n\n";
  const std::string safExpr = safExact.empty() ? std::string("1.0") : fmt::format("min([{}])", fmt::join(safExact, ",\n    "));
  o << "output [\"score: \", show_float(0, 9, " << real(sem.alpha) << " * (sum (a in 1.." << A
    << ") (power[a] * bool2float(fix(used[a]))) * int2float(fix(lt[" << K - 1 << "])) / 3.6e6) / e_max_kwh + "
    << real(sem.beta) << " + " << real(sem.epsilon) << " *\n    " << safExpr << "), \"\\n\",\n";
  o << "        \"cost: \", show_float(0, 9, int2float(fix(cost)) / " << real(res) << "), \"\\n\",\n"
    << "        \"order: \", show(fix(order)), \"\\n\",\n"
    << "        \"times:\"] ++ [\" \" ++ timepoint_name[p] ++ \"=\" ++ show(fix(tau[p])) | p in 0.." << P - 1 << "] ++ [\"\\n\"] ++\n"
    << "       [\"agent \" ++ show(a) ++ \":\" ++ concat([\" \" ++ location_name[fix(pos[a, k])] | k in 0.." << K - 1
    << "]) ++ \"\\n\" | a in 1.." << A << "];\n";
  return o.str();
}

}  // namespace redplan
