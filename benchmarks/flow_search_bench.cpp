// SPDX-License-Identifier: BSD-3-Clause
// bench_flow_search: the transport flow check inside the search (issue 6, docs/design/model.md
// "Transport flow in the search"). Per mission and model.flow-check mode (off, leaves, lp): BAB
// with the staged branching, same seed and time limit; time to first plan, time to best, nodes,
// fails, outcome, best cost, exact flow checks, relaxation checks, flow failures, nogoods learnt
// and used. The engine is run here (not through search::solve) so the model's flow counters are
// reachable; every plan is re-checked by the independent verifier.
//
//   bench_flow_search [--time-limit S] [--modes off,leaves,lp] [--set name=value ...] [--out PREFIX] MISSION...
// Writes PREFIX.csv and PREFIX.md (default benchmarks/results/flow_search).
#include <fmt/format.h>
#include <gecode/search.hh>

#include <chrono>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "cp/mission/mission_reader.hpp"
#include "cp/model/mission_model.hpp"
#include "cp/model/restrictions.hpp"
#include "cp/plan/verifier.hpp"
#include "search/branching.hpp"
#include "search/planner_options.hpp"

namespace {

using namespace redplan;
using Clock = std::chrono::steady_clock;

struct Row {
  std::string mission, mode, outcome;
  double first = -1, best = -1, total = 0, cost = 0;
  unsigned long nodes = 0, fails = 0;
  long long checks = 0, lpChecks = 0, flowFails = 0, learnt = 0, used = 0, suggestions = 0;
  double flowSeconds = 0;
  bool verified = true;
  int plans = 0;
};

Row runOne(const std::shared_ptr<const cp::Mission>& mission, const search::PlannerOptions& o, const std::string& name,
           const std::string& mode) {
  Row row;
  row.mission = name;
  row.mode = mode;
  const auto t0 = Clock::now();
  auto built = cp::buildModelInstance(mission, o.model);
  if (!built.instance) {
    row.outcome = "model-error";
    return row;
  }
  auto* root = new cp::MissionModel(built.instance);
  search::postMissionBranching(*root, o.search, o.seed);
  const auto shared = root->vars.transportFlow();  // counters outlive the engine
  // An exhausted search claims optimal/infeasible only without restrictions (cp/model/restrictions.hpp).
  const bool restricted = !cp::searchRestrictions(*built.instance).empty();
  if (root->status() == Gecode::SS_FAILED) {
    row.outcome = std::string(cp::toString(cp::exhaustedPlanStatus(false, restricted)));
    delete root;
    return row;
  }
  Gecode::Search::Options so;
  so.threads = 1;
  so.c_d = static_cast<unsigned>(o.search.commitDistance);
  so.a_d = static_cast<unsigned>(o.search.adaptiveDistance);
  Gecode::Search::TimeStop stop(static_cast<unsigned long>(o.search.timeLimitSeconds * 1000));
  so.stop = &stop;
  Gecode::BAB<cp::MissionModel> engine(root, so);
  delete root;
  while (cp::MissionModel* s = engine.next()) {
    const double t = std::chrono::duration<double>(Clock::now() - t0).count();
    if (row.plans == 0) row.first = t;
    row.best = t;
    ++row.plans;
    row.cost = s->realCost();
    const cp::Plan plan = cp::extractPlan(*s);
    row.verified = row.verified && cp::verifyPlan(*mission, plan, plan.options).valid();
    delete s;
  }
  row.total = std::chrono::duration<double>(Clock::now() - t0).count();
  const auto st = engine.statistics();
  row.nodes = st.node;
  row.fails = st.fail;
  const bool complete = !engine.stopped();
  row.outcome = complete ? std::string(cp::toString(cp::exhaustedPlanStatus(row.plans > 0, restricted)))
                         : (row.plans > 0 ? "feasible" : "unknown");
  if (shared.stats) {
    row.checks = shared.stats->checks.load();
    row.lpChecks = shared.stats->lpChecks.load();
    row.flowFails = shared.stats->failures.load();
    row.suggestions = shared.stats->suggestions.load();
    row.flowSeconds = static_cast<double>(shared.stats->nanoseconds.load()) * 1e-9;
  }
  if (shared.nogoods) {
    row.learnt = shared.nogoods->learnt();
    row.used = shared.nogoods->used();
  }
  return row;
}

std::string secs(double s) { return s < 0 ? std::string("-") : fmt::format("{:.3f}", s); }

}  // namespace

int main(int argc, char** argv) {
  search::PlannerOptions base;
  base.search.timeLimitSeconds = 10;
  std::vector<std::string> modes = {"off", "leaves", "lp"}, missions;
  std::string out = std::string(REDPLAN_SOURCE_DIR) + "/benchmarks/results/flow_search";
  std::vector<std::pair<std::string, std::string>> sets;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string { return i + 1 < argc ? argv[++i] : std::string(); };
    if (a == "--time-limit") base.search.timeLimitSeconds = std::stod(next());
    else if (a == "--modes") {
      modes.clear();
      std::stringstream ss(next());
      for (std::string m; std::getline(ss, m, ',');) modes.push_back(m);
    } else if (a == "--set") {
      const std::string kv = next();
      sets.emplace_back(kv.substr(0, kv.find('=')), kv.substr(kv.find('=') + 1));
    } else if (a == "--out") out = next();
    else missions.push_back(a);
  }
  Diagnostics diags;
  for (const auto& [k, v] : sets) search::applyOption(base, k, v, {}, diags);
  if (diags.hasErrors() || missions.empty()) {
    std::cerr << diags.format() << "usage: bench_flow_search [--time-limit S] [--modes off,leaves,lp] [--set k=v] [--out PREFIX] MISSION...\n";
    return 2;
  }
  std::cout << search::printOptions(base);
  std::vector<Row> rows;
  for (const auto& file : missions) {
    cp::LoadOptions load;
    load.catalog = orgmodel::Catalog::fromEnvironment();
    auto loaded = cp::loadMission(file, load);
    if (!loaded.mission) {
      std::cerr << loaded.diagnostics.format();
      return 2;
    }
    std::string name = file;
    if (auto p = name.find("scenarios/"); p != std::string::npos) name = name.substr(p + 10);
    else if (auto q = name.find("missions/"); q != std::string::npos) name = name.substr(q + 9);
    for (const auto& mode : modes) {
      search::PlannerOptions o = base;
      Diagnostics d;
      search::applyOption(o, "model.flow-check", mode, {}, d);
      rows.push_back(runOne(loaded.mission, o, name, mode));
      const Row& r = rows.back();
      std::cerr << fmt::format("{} {}: {} cost {:.6f} first {} best {} nodes {} fails {} checks {}/{} (+{} brancher, {:.3f} s) flow-fails {} nogoods {}/{} verified {}\n",
                               r.mission, r.mode, r.outcome, r.cost, secs(r.first), secs(r.best), r.nodes, r.fails,
                               r.checks, r.lpChecks, r.suggestions, r.flowSeconds, r.flowFails, r.learnt, r.used, r.verified);
    }
  }
  std::ofstream csv(out + ".csv");
  csv << "mission,mode,outcome,cost,first_s,best_s,total_s,nodes,fails,flow_checks,lp_checks,brancher_solves,flow_s,flow_fails,nogoods_learnt,nogoods_used,plans,verified\n";
  for (const auto& r : rows)
    csv << fmt::format("{},{},{},{:.6f},{},{},{:.3f},{},{},{},{},{},{:.3f},{},{},{},{},{}\n", r.mission, r.mode, r.outcome, r.cost,
                       secs(r.first), secs(r.best), r.total, r.nodes, r.fails, r.checks, r.lpChecks, r.suggestions,
                       r.flowSeconds, r.flowFails, r.learnt,
                       r.used, r.plans, r.verified ? "yes" : "NO");
  std::ofstream md(out + ".md");
  md << fmt::format("# Transport flow in the search (bench_flow_search, BAB, seed {}, {} s per run)\n\n", base.seed,
                    base.search.timeLimitSeconds);
  md << "| mission | flow-check | outcome | cost | first [s] | best [s] | nodes | fails | exact / relaxed checks | flow time [s] | flow fails | nogoods learnt / used | verified |\n";
  md << "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : rows)
    md << fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} / {} | {:.3f} | {} | {} / {} | {} |\n", r.mission, r.mode,
                      r.outcome, r.plans ? fmt::format("{:.6f}", r.cost) : std::string("-"), secs(r.first), secs(r.best),
                      r.nodes, r.fails, r.checks, r.lpChecks, r.flowSeconds, r.flowFails, r.learnt, r.used, r.verified ? "yes" : "NO");
  bool allVerified = true;
  for (const auto& r : rows) allVerified = allVerified && r.verified;
  return allVerified ? 0 : 1;
}
