// SPDX-License-Identifier: BSD-3-Clause
// bench_flow: the flow stage at the size of the paper mission (upstream's LP for its reference
// plan had 1 502 rows x 1 695 columns): a synthetic space-time network of 15 timepoints x 8
// locations, 8 mobile carriers whose fixed routes create the leg capacities, 21 immobile
// commodities with waypoints. Deterministic (seeded); the solver engineers will feed the real
// instance later. Target: solve() under 10 ms. Writes benchmarks/results/flow.{csv,json,md}.
//
// Usage: bench_flow [repetitions=50] [seed=2026]
#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "flow/multi_commodity_flow.hpp"
#include "flow/network.hpp"

using namespace redplan::flow;

namespace {

constexpr int kTimepoints = 15, kLocations = 8, kCarriers = 8, kCommodities = 21;

struct Instance {
  Network network;
  std::string name;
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
    for (int l = 0; l < kLocations; ++l) node[t][l] = b.addNode("l" + std::to_string(l) + "@t" + std::to_string(t));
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
  return {b.build(), std::move(name)};
}

struct Row {
  std::string instance, mode, status, method;
  int nodes = 0, arcs = 0, rows = 0, columns = 0, solves = 0, explanationSize = 0;
  double cost = 0.0, medianMs = 0.0, maxMs = 0.0, medianCpuMs = 0.0;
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
  row.rows = r.lpRows;
  row.columns = r.lpColumns;
  row.solves = r.backendSolves;
  row.cost = r.cost;
  row.explanationSize = r.explanation ? static_cast<int>(r.explanation->capacities.size()) : 0;
  if (r.status == FlowStatus::Optimal && !checkFlow(inst.network, r, o.integral).empty())
    row.status = "INVALID: " + checkFlow(inst.network, r, o.integral);
  return row;
}

}  // namespace

int main(int argc, char** argv) {
  const int reps = argc > 1 ? std::max(1, std::atoi(argv[1])) : 50;
  const std::uint32_t seed = argc > 2 ? static_cast<std::uint32_t>(std::atoi(argv[2])) : 2026u;
  const std::vector<Instance> instances{
      makeInstance(seed, 0, 0, "paper-shape tight"),
      makeInstance(seed, 8, 0, "paper-shape roomy"),
      makeInstance(seed, -1, 0, "paper-shape 1 unit less per carrier"),
      makeInstance(seed, -2, 0, "paper-shape 2 units less per carrier"),
      makeInstance(seed, 0, 3, "paper-shape 3 carriers fewer"),
      makeInstance(seed, 0, 0, "paper-shape per-carrier arcs", true),
      makeInstance(seed, -1, 0, "paper-shape per-carrier arcs, 1 unit less", true),
  };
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
  csv << "instance,mode,status,method,nodes,arcs,lp_rows,lp_columns,backend_solves,explanation_size,cost,median_ms,max_ms,median_cpu_ms\n";
  json << "[\n";
  md << "# bench_flow: flow stage at the paper mission's size\n\n"
     << "Synthetic space-time network: " << kTimepoints << " timepoints x " << kLocations << " locations, "
     << kCarriers << " mobile carriers (fixed routes give the leg capacities), " << kCommodities
     << " immobile commodities with waypoints; seed " << seed << ", " << reps
     << " repetitions, median and max wall time per call. Upstream's LP for the paper plan: 1 502 rows x 1 695 columns. "
     << "Target: solve() < 10 ms.\n\n"
     << "| instance | mode | status | method | nodes | arcs | LP rows | LP cols | solves | expl. | cost | median ms | max ms | median CPU ms |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Row& r = rows[i];
    char buf[512];
    std::snprintf(buf, sizeof buf, "%s,%s,%s,%s,%d,%d,%d,%d,%d,%d,%.3f,%.3f,%.3f,%.3f\n", r.instance.c_str(), r.mode.c_str(),
                  r.status.c_str(), r.method.c_str(), r.nodes, r.arcs, r.rows, r.columns, r.solves, r.explanationSize,
                  r.cost, r.medianMs, r.maxMs, r.medianCpuMs);
    csv << buf;
    std::snprintf(buf, sizeof buf,
                  "  {\"instance\": \"%s\", \"mode\": \"%s\", \"status\": \"%s\", \"method\": \"%s\", \"nodes\": %d, "
                  "\"arcs\": %d, \"lp_rows\": %d, \"lp_columns\": %d, \"backend_solves\": %d, \"explanation_size\": %d, "
                  "\"cost\": %.3f, \"median_ms\": %.3f, \"max_ms\": %.3f, \"median_cpu_ms\": %.3f}%s\n",
                  r.instance.c_str(), r.mode.c_str(), r.status.c_str(), r.method.c_str(), r.nodes, r.arcs, r.rows,
                  r.columns, r.solves, r.explanationSize, r.cost, r.medianMs, r.maxMs, r.medianCpuMs, i + 1 < rows.size() ? "," : "");
    json << buf;
    std::snprintf(buf, sizeof buf, "| %s | %s | %s | %s | %d | %d | %d | %d | %d | %d | %.0f | %.3f | %.3f | %.3f |\n",
                  r.instance.c_str(), r.mode.c_str(), r.status.c_str(), r.method.c_str(), r.nodes, r.arcs, r.rows,
                  r.columns, r.solves, r.explanationSize, r.cost, r.medianMs, r.maxMs, r.medianCpuMs);
    md << buf;
    std::fputs(buf, stdout);
  }
  json << "]\n";
  md << "\nReproduce: `./build/bench_flow " << reps << " " << seed << "` (Release build).\n";
  return 0;
}
