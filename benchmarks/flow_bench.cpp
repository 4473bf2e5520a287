// SPDX-License-Identifier: BSD-3-Clause
// bench_flow: the flow stage at the size of the paper mission (upstream's LP for its reference
// plan had 1 502 rows x 1 695 columns).
//   * Synthetic rows: a space-time network of 15 timepoints x 8 locations, 8 mobile carriers whose
//     fixed routes create the leg capacities, 21 immobile commodities with waypoints (seeded).
//   * Real rows (issue 6 must-show): the paper mission (missions/paper/lunar-transterra.xml) with
//     (a) upstream's stored reference plan (corpus sample_mission/test2/4/final_solution_network.gexf,
//     imported like `redplan import-templ --upstream-compatible`) and (b) the first plan redplan's
//     model finds (DFS, default branching). From each plan the flow instance the solver checks is
//     built as propagators/flow_feasibility.hpp describes it: nodes (location, layer) for every
//     location and timepoint (layers = timepoints in time order) plus a sink; waiting arcs;
//     a moving arc for every ordered pair of locations per gap with the summed transport capacity
//     of the mobile agents making that move (0 if none) and per-class limits, or one arc per moving
//     carrier; one commodity per immobile agent: origin (start, 0), waypoints at its requirements'
//     location over their layers. For (b) also the per-carrier transfer network that extractPlan
//     solves (cp/model/carrier_assignment.hpp). Without the corpus, (a) is skipped loudly.
// Target: solve() under 10 ms. Writes benchmarks/results/flow.{csv,json,md}.
//
// Usage: bench_flow [repetitions=50] [seed=2026]
#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gecode/search.hh>

#include "cp/mission/mission_reader.hpp"
#include "cp/model/carrier_assignment.hpp"
#include "cp/model/mission_model.hpp"
#include "cp/plan/templ_import.hpp"
#include "cp/plan/verifier.hpp"
#include "flow/multi_commodity_flow.hpp"
#include "flow/network.hpp"

using namespace redplan::flow;

namespace {

constexpr int kTimepoints = 15, kLocations = 8, kCarriers = 8, kCommodities = 21;

struct Instance {
  Network network;
  std::string name;
  std::string note;  ///< where it comes from (real rows)
};

// Carriers wander over the locations; every payload follows a random ride-or-wait walk that
// respects the residual carrier capacity, so the instance is feasible by construction, and
// its waypoints are points of that walk (the requirements it serves).
// perCarrier: one arc per moving carrier (its own capacity, a cost depending on the carrier) as
// the caller builds it to name carriers and count transfers; payloads then compete for the
// cheap carriers, which exercises the row generation.
Instance makeInstance(std::uint32_t seed, int capacityBoost, int droppedCarriers, std::string name,
                      bool perCarrier = false) {
  std::mt19937 rng(seed);
  auto pick = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  NetworkBuilder b;
  std::vector<std::vector<NodeId>> node(kTimepoints, std::vector<NodeId>(kLocations));
  for (int t = 0; t < kTimepoints; ++t)
    for (int l = 0; l < kLocations; ++l) node[t][l] = b.addNode(fmt::format("l{}@t{}", l, t));
  const NodeId end = b.addNode("end");
  const ClassId bulky = b.addClass();
  // Carrier routes and capacities.
  std::vector<std::vector<int>> where(kCarriers, std::vector<int>(kTimepoints));
  std::vector<int> tcap(kCarriers);
  for (int c = 0; c < kCarriers; ++c) {
    tcap[c] = pick(1, 4);
    where[c][0] = pick(0, kLocations - 1);
    for (int t = 1; t < kTimepoints; ++t) where[c][t] = pick(0, 2) == 0 ? where[c][t - 1] : pick(0, kLocations - 1);
  }
  // Payload walks using residual capacity of moving carriers.
  std::vector<std::vector<int>> bulkyOn(kTimepoints, std::vector<int>(kCarriers, 0));  // at most 2 each
  std::vector<std::vector<int>> residual(kTimepoints, std::vector<int>(kCarriers));
  for (int t = 0; t < kTimepoints; ++t)
    for (int c = 0; c < kCarriers; ++c) residual[t][c] = tcap[c];
  std::vector<Commodity> payloads;
  for (int k = 0; k < kCommodities; ++k) {
    Commodity p;
    p.size = pick(0, 4) == 0 ? 2 : 1;
    if (pick(0, 3) == 0) p.cls = bulky;
    int at = pick(0, kLocations - 1);
    p.origin = node[0][at];
    p.destination = end;
    p.name = "payload" + std::to_string(k);
    for (int t = 0; t + 1 < kTimepoints; ++t) {
      std::vector<int> options;
      for (int c = 0; c < kCarriers; ++c)
        if (where[c][t] == at && where[c][t + 1] != at && residual[t][c] >= p.size &&
            (!p.cls.valid() || bulkyOn[t][c] < 2))
          options.push_back(c);
      if (!options.empty() && pick(0, 1) == 0) {
        const int c = options[static_cast<std::size_t>(pick(0, static_cast<int>(options.size()) - 1))];
        residual[t][c] -= p.size;
        if (p.cls.valid()) ++bulkyOn[t][c];
        at = where[c][t + 1];
      }
      if (pick(0, 4) == 0) p.waypoints.push_back(node[t + 1][at]);
    }
    payloads.push_back(p);
  }
  // Arcs: waiting (unlimited), moving (sum of the carriers making the move), to the end.
  for (int t = 0; t + 1 < kTimepoints; ++t)
    for (int l = 0; l < kLocations; ++l) {
      b.addArc(node[t][l], node[t + 1][l], kUnlimited, 0.0);
      for (int l2 = 0; l2 < kLocations && perCarrier; ++l2)
        for (int c = droppedCarriers; c < kCarriers; ++c)
          if (l2 != l && where[c][t] == l && where[c][t + 1] == l2) {
            const ArcId a = b.addArc(node[t][l], node[t + 1][l2], std::max(0, tcap[c] + capacityBoost), 1.0 + c % 3);
            b.setClassCapacity(a, bulky, 2);
          }
      for (int l2 = 0; l2 < kLocations && !perCarrier; ++l2) {
        if (l2 == l) continue;
        std::int64_t cap = 0;
        int carriers = 0;
        for (int c = droppedCarriers; c < kCarriers; ++c)
          if (where[c][t] == l && where[c][t + 1] == l2) { cap += std::max(0, tcap[c] + capacityBoost); ++carriers; }
        if (carriers == 0) continue;
        const ArcId a = b.addArc(node[t][l], node[t + 1][l2], cap, 1.0);  // cost: one leg ridden
        b.setClassCapacity(a, bulky, std::max(0, 2 * carriers + capacityBoost));
      }
    }
  for (int l = 0; l < kLocations; ++l) b.addArc(node[kTimepoints - 1][l], end, kUnlimited, 0.0);
  for (auto& p : payloads) b.addCommodity(p);
  return {b.build(), std::move(name), {}};
}

struct Row {
  std::string instance, mode, status, method;
  int nodes = 0, arcs = 0, commodities = 0, rows = 0, columns = 0, solves = 0, explanationSize = 0;
  double cost = 0.0, secondary = 0.0, medianMs = 0.0, maxMs = 0.0, medianCpuMs = 0.0;
};

Row measure(const Instance& inst, const std::string& mode, const FlowOptions& o, int reps) {
  Row row;
  row.instance = inst.name;
  row.mode = mode;
  std::vector<double> ms, cpu;
  FlowResult r;
  for (int i = 0; i < reps; ++i) {
    // Wall time, and this process's CPU time (the machine may be shared).
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    r = o.integral ? solve(inst.network, o) : solveRelaxation(inst.network, o);
    cpu.push_back(1000.0 * static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  std::sort(cpu.begin(), cpu.end());
  row.medianCpuMs = cpu[cpu.size() / 2];
  row.medianMs = ms[ms.size() / 2];
  row.maxMs = ms.back();
  row.status = std::string(statusName(r.status));
  row.method = r.method == FlowMethod::FastPath ? "fast-path" : r.method == FlowMethod::Mip ? "mip" : "lp";
  row.nodes = inst.network.nodeCount();
  row.arcs = inst.network.arcCount();
  row.commodities = inst.network.commodityCount();
  row.rows = r.lpRows;
  row.columns = r.lpColumns;
  row.solves = r.backendSolves;
  row.cost = r.cost;
  row.secondary = r.secondaryCost;
  row.explanationSize = r.explanation ? static_cast<int>(r.explanation->capacities.size()) : 0;
  if (r.status == FlowStatus::Optimal && !checkFlow(inst.network, r, o.integral).empty())
    row.status = "INVALID: " + checkFlow(inst.network, r, o.integral);
  return row;
}

// ---- Real instances from the paper mission's plans -------------------------------------------

namespace cp = redplan::cp;

/// Agent positions per layer, layers = the plan's timepoints in time order.
struct PlanLayers {
  std::vector<std::string> locations;      ///< instance locations, then any others the plan visits
  std::map<std::string, int> layerOf;      ///< timepoint name -> layer
  std::vector<std::vector<int>> pos;       ///< instance agents x layers
};

PlanLayers layersOf(const cp::ModelInstance& in, const cp::Plan& plan) {
  PlanLayers out;
  out.locations = in.locations;
  auto loc = [&](const std::string& n) {
    auto it = std::find(out.locations.begin(), out.locations.end(), n);
    if (it != out.locations.end()) return static_cast<int>(it - out.locations.begin());
    out.locations.push_back(n);
    return static_cast<int>(out.locations.size()) - 1;
  };
  std::vector<cp::TimepointTime> times = plan.times;
  std::stable_sort(times.begin(), times.end(), [](const auto& a, const auto& b) { return a.time < b.time; });
  for (std::size_t k = 0; k < times.size(); ++k) out.layerOf[times[k].name] = static_cast<int>(k);
  for (const auto& ag : in.agents) {
    std::vector<int> row(times.size(), ag.start);
    if (const auto* route = plan.routeOf(ag.name))
      for (std::size_t k = 0; k < times.size(); ++k)
        for (const auto& st : route->stays)  // the last stay begun by the layer's time
          if (st.arrival <= times[k].time + 1e-6) row[k] = loc(st.location);
    out.pos.push_back(std::move(row));
  }
  return out;
}

/// The solver's transport-flow instance of a plan (see the file comment). AllPairs: a moving arc
/// for every location pair and gap, capacity 0 where nobody moves (the solver's check, so that
/// explanations can name those legs); MovesOnly: arcs only where carriers move; PerCarrier: one
/// arc per moving carrier.
enum class Arcs { AllPairs, MovesOnly, PerCarrier };

Instance planInstance(const cp::ModelInstance& in, const cp::Plan& plan, Arcs arcs, std::string name,
                      std::string note) {
  const bool perCarrier = arcs == Arcs::PerCarrier;
  const PlanLayers pl = layersOf(in, plan);
  const int L = static_cast<int>(pl.locations.size());
  const int K = static_cast<int>(pl.layerOf.size());
  const int A = static_cast<int>(in.agents.size());
  const std::size_t D = in.limitClasses.size();
  auto type = [&](int a) -> const cp::ModelAgentType& { return in.types[static_cast<std::size_t>(in.agents[static_cast<std::size_t>(a)].type)]; };
  NetworkBuilder b;
  std::vector<std::vector<NodeId>> node(static_cast<std::size_t>(K), std::vector<NodeId>(static_cast<std::size_t>(L)));
  for (int k = 0; k < K; ++k)
    for (int l = 0; l < L; ++l) node[k][l] = b.addNode(fmt::format("{}@{}", pl.locations[static_cast<std::size_t>(l)], k));
  const NodeId sink = b.addNode("sink");
  std::vector<ClassId> cls;
  for (std::size_t d = 0; d < D; ++d) cls.push_back(b.addClass());
  auto limit = [&](const cp::ModelAgentType& t, std::size_t d) -> std::int64_t {
    return d < t.limitCapacity.size() ? t.limitCapacity[d] : 0;
  };
  for (int k = 0; k + 1 < K; ++k)
    for (int l = 0; l < L; ++l) {
      b.addArc(node[k][l], node[k + 1][l]);
      for (int l2 = 0; l2 < L; ++l2) {
        if (l2 == l) continue;
        std::vector<int> carriers;
        for (int a = 0; a < A; ++a)
          if (type(a).mobile && pl.pos[a][k] == l && pl.pos[a][k + 1] == l2) carriers.push_back(a);
        if (perCarrier) {
          for (int c : carriers) {
            const ArcId arc = b.addArc(node[k][l], node[k + 1][l2], std::max(0, type(c).capacity), 1.0);
            for (std::size_t d = 0; d < D; ++d) b.setClassCapacity(arc, cls[d], limit(type(c), d));
          }
          continue;
        }
        if (carriers.empty() && arcs == Arcs::MovesOnly) continue;
        std::int64_t cap = 0;
        std::vector<std::int64_t> perClass(D, 0);
        for (int c : carriers) {
          cap += std::max(0, type(c).capacity);
          for (std::size_t d = 0; d < D; ++d) perClass[d] += limit(type(c), d);
        }
        const ArcId arc = b.addArc(node[k][l], node[k + 1][l2], cap, 1.0);  // cost: one leg ridden, as the solver
        for (std::size_t d = 0; d < D; ++d) b.setClassCapacity(arc, cls[d], perClass[d]);
      }
    }
  for (int l = 0; l < L; ++l) b.addArc(node[static_cast<std::size_t>(K - 1)][l], sink);
  for (int a = 0; a < A; ++a) {
    if (type(a).mobile) continue;
    Commodity c;
    c.origin = node[0][in.agents[static_cast<std::size_t>(a)].start];
    c.destination = sink;
    c.size = std::max(1, type(a).demand);
    for (std::size_t d = 0; d < D && !c.cls.valid(); ++d)  // one class per item, as the solver's check
      if (d < type(a).limitMember.size() && type(a).limitMember[d]) c.cls = cls[d];
    c.name = in.agents[static_cast<std::size_t>(a)].name;
    for (const auto& r : plan.requirements) {
      if (std::find(r.agents.begin(), r.agents.end(), c.name) == r.agents.end()) continue;
      const auto l = std::find(pl.locations.begin(), pl.locations.end(), r.location) - pl.locations.begin();
      for (int k = pl.layerOf.at(r.from); k <= pl.layerOf.at(r.to); ++k)
        if (std::find(c.waypoints.begin(), c.waypoints.end(), node[k][l]) == c.waypoints.end())
          c.waypoints.push_back(node[k][l]);
    }
    b.addCommodity(std::move(c));
  }
  return {b.build(), std::move(name), std::move(note)};
}

std::shared_ptr<const cp::Mission> loadPaper(const std::filesystem::path& file) {
  cp::LoadOptions lo;
  lo.catalog = redplan::orgmodel::Catalog::fromEnvironment();
  auto r = cp::loadMission(file, lo);
  if (!r.mission) std::fprintf(stderr, "%s\n", r.diagnostics.format().c_str());
  return r.mission;
}

/// The paper-mission rows: upstream's reference plan (corpus) and redplan's first plan.
std::vector<Instance> paperInstances() {
  std::vector<Instance> out;
  const std::filesystem::path src(REDPLAN_SOURCE_DIR), corpus(REDPLAN_CORPUS_DIR);
  const auto sample = corpus / "templ/test/data/solution_simulation/sample_mission/test2";
  if (!std::filesystem::exists(sample / "4/final_solution_network.gexf")) {
    std::fprintf(stderr, "SKIPPED: corpus not found at %s: no row for upstream's reference plan of the paper mission\n",
                 sample.string().c_str());
  } else if (auto mission = loadPaper(sample / "specs/4_mission.xml")) {
    redplan::Diagnostics diags;
    auto sol = cp::readTemplSolution(sample / "4/final_solution_network.gexf", diags);
    auto built = cp::buildModelInstance(mission, cp::ModelOptions{});
    std::optional<cp::Plan> plan;
    if (sol) plan = cp::importTemplSolution(*mission, *sol, cp::SemanticOptions::upstreamCompatible(), diags);
    if (plan && built.instance) {
      const std::string note = "upstream test2/4 plan (import-templ)";
      out.push_back(planInstance(*built.instance, *plan, Arcs::AllPairs, "paper upstream plan, solver check (all pairs)", note));
      out.push_back(planInstance(*built.instance, *plan, Arcs::MovesOnly, "paper upstream plan, aggregated moving legs", note));
      out.push_back(planInstance(*built.instance, *plan, Arcs::PerCarrier, "paper upstream plan, per-carrier arcs", note));
    } else {
      std::fprintf(stderr, "could not import the upstream plan: %s\n", diags.format().c_str());
    }
  }
  auto mission = loadPaper(src / "missions/paper/lunar-transterra.xml");
  if (!mission) return out;
  auto built = cp::buildModelInstance(mission, cp::ModelOptions{});
  if (!built.instance) return out;
  auto* root = new cp::MissionModel(built.instance);
  root->branchDefault();
  Gecode::Search::Options so;
  so.stop = Gecode::Search::Stop::time(60000);
  Gecode::DFS<cp::MissionModel> engine(root, so);
  delete root;
  cp::MissionModel* s = engine.next();
  if (s == nullptr) {
    std::fprintf(stderr, "no first plan for the paper mission\n");
    return out;
  }
  const cp::Plan plan = cp::extractPlan(*s);
  const auto report = cp::verifyPlan(*mission, plan, plan.options);
  const std::string note = std::string("redplan first plan (DFS, default branching), verifier: ") +
                           (report.valid() ? "valid" : "INVALID");
  out.push_back(planInstance(*built.instance, plan, Arcs::AllPairs, "paper redplan plan, solver check (all pairs)", note));
  out.push_back(planInstance(*built.instance, plan, Arcs::MovesOnly, "paper redplan plan, aggregated moving legs", note));
  out.push_back(planInstance(*built.instance, plan, Arcs::PerCarrier, "paper redplan plan, per-carrier arcs", note));
  std::vector<std::vector<int>> pos(built.instance->agents.size());
  for (std::size_t a = 0; a < pos.size(); ++a)
    for (std::size_t k = 0; k < built.instance->layerOrder.size(); ++k)
      pos[a].push_back(s->vars.position(static_cast<int>(a), static_cast<int>(k)).val());
  delete s;
  auto net = cp::buildCarrierNetwork(*built.instance, pos);
  out.push_back({std::move(net.network), "paper redplan plan, carrier transfer network", note});
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  const int reps = argc > 1 ? std::max(1, std::atoi(argv[1])) : 50;
  const std::uint32_t seed = argc > 2 ? static_cast<std::uint32_t>(std::atoi(argv[2])) : 2026u;
  std::vector<Instance> instances{
      makeInstance(seed, 0, 0, "paper-shape tight"),
      makeInstance(seed, 8, 0, "paper-shape roomy"),
      makeInstance(seed, -1, 0, "paper-shape 1 unit less per carrier"),
      makeInstance(seed, -2, 0, "paper-shape 2 units less per carrier"),
      makeInstance(seed, 0, 3, "paper-shape 3 carriers fewer"),
      makeInstance(seed, 0, 0, "paper-shape per-carrier arcs", true),
      makeInstance(seed, -1, 0, "paper-shape per-carrier arcs, 1 unit less", true),
  };
  const std::size_t synthetic = instances.size();
  for (auto& inst : paperInstances()) instances.push_back(std::move(inst));
  std::vector<Row> rows;
  for (const Instance& inst : instances) {
    FlowOptions dflt, mip, lp;
    mip.allowFastPath = false;
    lp.integral = false;
    rows.push_back(measure(inst, "solve", dflt, reps));
    rows.push_back(measure(inst, "mip only", mip, reps));
    rows.push_back(measure(inst, "lp relaxation", lp, reps));
  }
  const std::string dir = std::string(REDPLAN_SOURCE_DIR) + "/benchmarks/results/";
  std::ofstream csv(dir + "flow.csv"), json(dir + "flow.json"), md(dir + "flow.md");
  csv << "instance,mode,status,method,nodes,arcs,commodities,lp_rows,lp_columns,backend_solves,explanation_size,cost,"
         "secondary_cost,median_ms,max_ms,median_cpu_ms\n";
  json << "[\n";
  md << "# bench_flow: flow stage at the paper mission's size\n\n"
     << "Upstream's LP for the paper mission's reference plan: **1 502 rows x 1 695 columns**. Target: solve() < 10 ms. "
     << reps << " repetitions per row, median and max wall time per call and median CPU time of this process "
     << "(the machine is shared: wall time includes waiting for a core).\n\n"
     << "Synthetic rows (first " << synthetic << " instances): space-time network of " << kTimepoints << " timepoints x "
     << kLocations << " locations, " << kCarriers << " mobile carriers (fixed routes give the leg capacities), "
     << kCommodities << " immobile commodities with waypoints; seed " << seed << ".\n\n"
     << "Paper-mission rows: the flow instance of the immobile agents over the mobile routes of a plan of "
     << "missions/paper/lunar-transterra.xml, built as the solver's check (propagators/flow_feasibility.hpp) does: "
     << "nodes (location, layer) for every location and timepoint plus a sink, waiting arcs, a moving arc per ordered "
     << "location pair and gap (summed capacity of the carriers making that move, 0 if none: `solver check (all pairs)`), "
     << "or only where carriers move (`aggregated moving legs`), or one arc per moving carrier (`per-carrier arcs`); "
     << "cost 1 per moving arc (a leg ridden), one commodity per immobile agent with waypoints at its requirements over "
     << "their layers. `mip only` is the full "
     << "pruned formulation (LP rows x columns comparable to upstream's LP); `solve` is what the planner calls. The "
     << "carrier transfer network is the one extractPlan solves to name carriers with the fewest transfers "
     << "(cp/model/carrier_assignment.hpp; secondary cost = transfers).\n\n";
  for (std::size_t i = synthetic; i < instances.size(); i += 1)
    if (i == synthetic || instances[i].note != instances[i - 1].note)
      md << "* " << instances[i].name.substr(0, instances[i].name.find(',')) << ": " << instances[i].note << "\n";
  md << "\n| instance | mode | status | method | nodes | arcs | commodities | LP rows | LP cols | solves | expl. | cost | "
        "secondary | median ms | max ms | median CPU ms |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Row& r = rows[i];
    char buf[768];
    std::snprintf(buf, sizeof buf, "%s,%s,%s,%s,%d,%d,%d,%d,%d,%d,%d,%.3f,%.3f,%.3f,%.3f,%.3f\n", r.instance.c_str(),
                  r.mode.c_str(), r.status.c_str(), r.method.c_str(), r.nodes, r.arcs, r.commodities, r.rows, r.columns,
                  r.solves, r.explanationSize, r.cost, r.secondary, r.medianMs, r.maxMs, r.medianCpuMs);
    csv << buf;
    std::snprintf(buf, sizeof buf,
                  "  {\"instance\": \"%s\", \"mode\": \"%s\", \"status\": \"%s\", \"method\": \"%s\", \"nodes\": %d, "
                  "\"arcs\": %d, \"commodities\": %d, \"lp_rows\": %d, \"lp_columns\": %d, \"backend_solves\": %d, "
                  "\"explanation_size\": %d, \"cost\": %.3f, \"secondary_cost\": %.3f, \"median_ms\": %.3f, "
                  "\"max_ms\": %.3f, \"median_cpu_ms\": %.3f}%s\n",
                  r.instance.c_str(), r.mode.c_str(), r.status.c_str(), r.method.c_str(), r.nodes, r.arcs, r.commodities,
                  r.rows, r.columns, r.solves, r.explanationSize, r.cost, r.secondary, r.medianMs, r.maxMs, r.medianCpuMs,
                  i + 1 < rows.size() ? "," : "");
    json << buf;
    std::snprintf(buf, sizeof buf, "| %s | %s | %s | %s | %d | %d | %d | %d | %d | %d | %d | %.0f | %.0f | %.3f | %.3f | %.3f |\n",
                  r.instance.c_str(), r.mode.c_str(), r.status.c_str(), r.method.c_str(), r.nodes, r.arcs, r.commodities,
                  r.rows, r.columns, r.solves, r.explanationSize, r.cost, r.secondary, r.medianMs, r.maxMs, r.medianCpuMs);
    md << buf;
    std::fputs(buf, stdout);
  }
  json << "]\n";
  md << "\nReproduce: `./build/bench_flow " << reps << " " << seed << "` (Release build).\n";
  return 0;
}
