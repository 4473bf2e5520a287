// SPDX-License-Identifier: BSD-3-Clause
// bench_solve: missions x strategies x seeds -> one CSV row and one JSON object per run (status,
// best cost, bound, gap, SAF, time to first plan, time to best, nodes, fails, restarts, verified),
// plus a markdown table. Every returned plan is re-checked by the independent verifier.
//
//   bench_solve --missions FILE [--strategies bab,rbs-luby] [--seeds 1,2] [--set name=value ...]
//               [--out PREFIX]
// FILE lists one mission per line: `path [expected] [option=value ...]` (paths relative to the
// source tree; `../shared/...` for the corpus; '#' starts a comment). The effective options head
// the log (printOptions), as conventions §9 asks.
#include <fmt/format.h>

#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cp/mission/mission_reader.hpp"
#include "cp/plan/verifier.hpp"
#include "search/solve.hpp"

namespace {

using namespace redplan;

struct MissionLine {
  std::string path, expected;
  std::vector<std::pair<std::string, std::string>> sets;
};

std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) if (!item.empty()) out.push_back(item);
  return out;
}

std::pair<std::string, std::string> splitSet(const std::string& s) {
  auto eq = s.find('=');
  return {s.substr(0, eq), eq == std::string::npos ? "" : s.substr(eq + 1)};
}

std::vector<MissionLine> readList(const std::string& file) {
  std::vector<MissionLine> out;
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    if (auto h = line.find('#'); h != std::string::npos) line.resize(h);
    std::stringstream ss(line);
    MissionLine m;
    if (!(ss >> m.path)) continue;
    std::string tok;
    while (ss >> tok) {
      if (tok.find('=') != std::string::npos) m.sets.push_back(splitSet(tok));
      else m.expected = tok;
    }
    out.push_back(m);
  }
  return out;
}

std::string num(const std::optional<double>& v) { return v ? fmt::format("{:.6f}", *v) : std::string(); }

}  // namespace

int main(int argc, char** argv) {
  std::string listFile, outPrefix = "benchmarks/results/solve";
  std::vector<std::string> strategies = {"bab"}, seeds = {"1"};
  std::vector<std::pair<std::string, std::string>> sets;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto next = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
    if (a == "--missions") listFile = next();
    else if (a == "--strategies") strategies = splitList(next());
    else if (a == "--seeds") seeds = splitList(next());
    else if (a == "--set") sets.push_back(splitSet(next()));
    else if (a == "--out") outPrefix = next();
    else {
      std::cerr << "usage: bench_solve --missions FILE [--strategies a,b] [--seeds 1,2] [--set name=value] [--out PREFIX]\n";
      return 2;
    }
  }
  const auto missions = readList(listFile);
  if (missions.empty()) {
    std::cerr << "bench_solve: no missions in '" << listFile << "'\n";
    return 2;
  }
  search::PlannerOptions base;
  Diagnostics diags;
  for (const auto& [k, v] : sets) search::applyOption(base, k, v, {"--set", 0, 0}, diags);
  if (diags.hasErrors()) {
    std::cerr << diags.format();
    return 2;
  }
  std::cout << search::printOptions(base) << "\n";

  std::ofstream csv(outPrefix + ".csv");
  csv << "mission,expected,strategy,seed,psi_mobile,time_limit,status,cost,bound,gap,sat,saf,energy_kwh,"
         "time_first,time_best,elapsed,nodes,fails,restarts,verified,restrictions\n";
  nlohmann::json rows = nlohmann::json::array();
  std::string md = "| mission | expected | strategy | seed | ψ_m | status | cost | bound | gap | SAF | first [s] | best [s] | "
                   "nodes | fails | restarts | verified | restrictions |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& m : missions) {
    cp::LoadOptions load;
    load.catalog = orgmodel::Catalog::fromEnvironment();
    auto loaded = cp::loadMission(m.path, load);
    if (!loaded.mission) {
      std::cerr << loaded.diagnostics.format();
      csv << fmt::format("{},{},,,,,bad-input,,,,,,,,,,,,,,\n", m.path, m.expected);
      md += fmt::format("| `{}` | {} | | | | bad input | | | | | | | | | | | |\n", m.path, m.expected);
      continue;
    }
    for (const auto& st : strategies)
      for (const auto& seed : seeds) {
        search::PlannerOptions o = base;
        Diagnostics d;
        search::applyOption(o, "search.strategy", st, {}, d);
        search::applyOption(o, "seed", seed, {}, d);
        for (const auto& [k, v] : m.sets) search::applyOption(o, k, v, {m.path, 0, 0}, d);
        if (d.hasErrors()) {
          std::cerr << d.format();
          return 2;
        }
        std::cerr << fmt::format("== {} {} seed {}\n", m.path, st, seed);
        auto r = search::solve(loaded.mission, o);
        std::string verified = "-";
        if (r.best) verified = cp::verifyPlan(*loaded.mission, *r.best, r.best->options).valid() ? "yes" : "NO";
        const auto& e = r.stats.engine;
        std::optional<double> cost, sat, saf, energy;
        if (r.best) {
          cost = r.best->cost.cost;
          sat = r.best->cost.sat;
          saf = r.best->cost.saf;
          energy = r.best->cost.energyKwh;
        }
        auto t = [](double x) { return x < 0 ? std::optional<double>() : std::optional<double>(x); };
        // The restrictions the status holds under (ids, docs/plan-format.md), ';'-separated.
        std::string restricted;
        for (const auto& x : r.restrictions) restricted += (restricted.empty() ? "" : ";") + x.id;
        csv << fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{:.3f},{},{},{},{},{}\n", m.path, m.expected, st,
                           o.seed, o.model.psiMobile, o.search.timeLimitSeconds, search::toString(r.status), num(cost),
                           num(r.bound), num(r.gap), num(sat), num(saf), num(energy), num(t(e.timeToFirstSeconds)),
                           num(t(e.timeToBestSeconds)), e.elapsedSeconds, e.nodes, e.fails, e.restarts, verified, restricted);
        csv.flush();
        rows.push_back({{"mission", m.path}, {"expected", m.expected}, {"strategy", st}, {"seed", o.seed},
                        {"psi_mobile", o.model.psiMobile}, {"time_limit", o.search.timeLimitSeconds},
                        {"status", search::toString(r.status)}, {"cost", cost ? nlohmann::json(*cost) : nlohmann::json()},
                        {"bound", r.bound ? nlohmann::json(*r.bound) : nlohmann::json()},
                        {"gap", r.gap ? nlohmann::json(*r.gap) : nlohmann::json()},
                        {"saf", saf ? nlohmann::json(*saf) : nlohmann::json()},
                        {"time_first", e.timeToFirstSeconds}, {"time_best", e.timeToBestSeconds},
                        {"elapsed", e.elapsedSeconds}, {"nodes", e.nodes}, {"fails", e.fails},
                        {"restarts", e.restarts}, {"verified", verified}, {"restrictions", restricted}});
        auto f = [](const std::optional<double>& v, const char* spec) {
          return v ? fmt::format(fmt::runtime(spec), *v) : std::string("-");
        };
        md += fmt::format("| `{}` | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
                          m.path, m.expected, st, o.seed, o.model.psiMobile, search::toString(r.status),
                          f(cost, "{:.4f}"), f(r.bound, "{:.4f}"),
                          r.gap ? fmt::format("{:.2f}%", 100 * *r.gap) : std::string("-"), f(saf, "{:.4f}"),
                          f(t(e.timeToFirstSeconds), "{:.2f}"), f(t(e.timeToBestSeconds), "{:.2f}"), e.nodes, e.fails,
                          e.restarts, verified, restricted.empty() ? std::string("none") : restricted);
      }
  }
  std::ofstream(outPrefix + ".json") << rows.dump(2) << "\n";
  std::ofstream(outPrefix + ".md") << md;
  std::cout << md;
  return 0;
}
