// SPDX-License-Identifier: BSD-3-Clause
// Route/time formulations compared (docs/model.md, "Formulations compared"): the layered model
// (positions per agent and timepoint layer) against the visits prototype (pairwise ordering of the
// requirements an agent serves, integer times, no positions; mobile-only missions). Both run BAB
// with the model's default branching to optimality (or the time limit) on each mission; one CSV row
// per (mission, formulation): status, best cost, time to first/best plan, nodes, fails, and whether
// the verifier accepts the plan.
//   bench_formulation [--time-limit S] [--out DIR] [mission.xml ...]   (default: missions/tiny/*.xml)
#include <gecode/search.hh>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "cp/mission/mission_reader.hpp"
#include "cp/model/mission_model.hpp"
#include "cp/model/restrictions.hpp"
#include "cp/plan/verifier.hpp"

using namespace redplan;
using namespace redplan::cp;
namespace fs = std::filesystem;

namespace {

struct Row {
  std::string mission, formulation, status;
  double cost = 0, first = -1, best = -1, total = 0;
  unsigned long nodes = 0, fails = 0, solutions = 0;
  std::string verified = "-";
};

Row run(const std::shared_ptr<const Mission>& mission, const std::string& name, RouteFormulation f, double limit) {
  Row row;
  row.mission = name;
  row.formulation = f == RouteFormulation::Layered ? "layered" : "visits";
  ModelOptions options;
  options.formulation = f;
  auto built = buildModelInstance(mission, options);
  if (!built.instance) {
    row.status = "bad-input";
    return row;
  }
  if (f == RouteFormulation::Visits)
    for (const auto& a : built.instance->agents)
      if (!built.instance->types[static_cast<std::size_t>(a.type)].mobile) {
        row.status = "n/a (immobile agents)";
        return row;
      }
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  auto* root = new MissionModel(built.instance);
  root->branchDefault();
  Gecode::Search::Options so;
  so.stop = Gecode::Search::Stop::time(static_cast<unsigned long>(limit * 1000));
  Gecode::BAB<MissionModel> engine(root, so);
  delete root;
  std::optional<Plan> plan;
  while (MissionModel* s = engine.next()) {
    if (row.first < 0) row.first = elapsed();
    row.best = elapsed();
    row.cost = s->realCost();
    ++row.solutions;
    if (f == RouteFormulation::Layered) plan = extractPlan(*s);
    delete s;
  }
  row.total = elapsed();
  row.nodes = engine.statistics().node;
  row.fails = engine.statistics().fail;
  const bool exhausted = !engine.stopped();
  // An exhausted search claims optimal/infeasible only without restrictions (cp/model/restrictions.hpp).
  const bool restricted = !searchRestrictions(*built.instance).empty();
  row.status = exhausted ? std::string(toString(exhaustedPlanStatus(row.solutions > 0, restricted)))
                         : (row.solutions > 0 ? "feasible" : "unknown");
  if (plan) row.verified = verifyPlan(*mission, *plan, plan->options).valid() ? "yes" : "NO";
  return row;
}

}  // namespace

int main(int argc, char** argv) {
  double limit = 30;
  fs::path out = fs::path(REDPLAN_SOURCE_DIR) / "benchmarks" / "results";
  std::vector<fs::path> files;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--time-limit" && i + 1 < argc) limit = std::stod(argv[++i]);
    else if (a == "--out" && i + 1 < argc) out = argv[++i];
    else files.emplace_back(a);
  }
  if (files.empty()) {
    for (const auto& e : fs::directory_iterator(fs::path(REDPLAN_SOURCE_DIR) / "missions" / "tiny"))
      if (e.path().extension() == ".xml") files.push_back(e.path());
    std::sort(files.begin(), files.end());
  }
  std::vector<Row> rows;
  LoadOptions lo;
  lo.catalog = orgmodel::Catalog::fromEnvironment();
  for (const auto& f : files) {
    auto loaded = loadMission(f, lo);
    if (!loaded.mission) {
      std::cerr << loaded.diagnostics.format();
      continue;
    }
    for (auto form : {RouteFormulation::Layered, RouteFormulation::Visits}) {
      rows.push_back(run(loaded.mission, f.filename().string(), form, limit));
      const auto& r = rows.back();
      std::cerr << r.mission << " " << r.formulation << " " << r.status << " cost " << r.cost << " first " << r.first
                << " best " << r.best << " total " << r.total << " nodes " << r.nodes << " verified " << r.verified << "\n";
    }
  }
  fs::create_directories(out);
  std::ofstream csv(out / "formulation.csv");
  csv << "mission,formulation,status,cost,time_first_s,time_best_s,time_total_s,nodes,fails,solutions,verified\n";
  std::ofstream md(out / "formulation.md");
  md << "# Formulations compared (bench_formulation, time limit " << limit << " s)\n\n"
     << "| mission | formulation | status | cost | first [s] | best [s] | total [s] | nodes | fails | verified |\n"
     << "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : rows) {
    csv << r.mission << ',' << r.formulation << ',' << r.status << ',' << r.cost << ',' << r.first << ',' << r.best << ','
        << r.total << ',' << r.nodes << ',' << r.fails << ',' << r.solutions << ',' << r.verified << '\n';
    md << "| " << r.mission << " | " << r.formulation << " | " << r.status << " | " << r.cost << " | " << r.first << " | "
       << r.best << " | " << r.total << " | " << r.nodes << " | " << r.fails << " | " << r.verified << " |\n";
  }
  return 0;
}
