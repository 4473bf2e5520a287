// SPDX-License-Identifier: BSD-3-Clause
// Time of `verifyPlan` on the paper mission's reference plan (upstream run test2/4, imported
// with upstream-compatible options); target < 100 ms per verification (issue 4).
// Writes benchmarks/results/verify.csv and verify.md. Usage: bench_verify [repetitions]
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <vector>

#include "cp/plan/plan_loading.hpp"
#include "cp/plan/templ_import.hpp"
#include "cp/plan/verifier.hpp"

using namespace redplan;
using namespace redplan::cp;

int main(int argc, char** argv) {
  const int reps = argc > 1 ? std::max(1, std::atoi(argv[1])) : 50;
  const std::string run = std::string(REDPLAN_CORPUS_DIR) + "/templ/test/data/solution_simulation/sample_mission/test2";
  const SemanticOptions options = SemanticOptions::upstreamCompatible();
  MissionSource src;
  src.missionFile = run + "/specs/4_mission.xml";
  const auto mission = loadMissionFor(src, options);
  if (!mission.mission) {
    std::cerr << "bench_verify: cannot load " << src.missionFile << " (corpus missing?)\n" << mission.diagnostics.format();
    return 2;
  }
  Diagnostics d;
  const auto sol = readTemplSolution(run + "/4/final_solution_network.gexf", d);
  const auto plan = sol ? importTemplSolution(*mission.mission, *sol, options, d) : std::nullopt;
  if (!plan) {
    std::cerr << d.format();
    return 2;
  }
  std::vector<double> ms;
  std::size_t violations = 0;
  for (int i = 0; i < reps; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto report = verifyPlan(*mission.mission, *plan, options);
    const auto t1 = std::chrono::steady_clock::now();
    violations = report.violations.size();
    ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  const double median = ms[ms.size() / 2], worst = ms.back();
  const std::string dir = std::string(REDPLAN_SOURCE_DIR) + "/benchmarks/results/";
  std::ofstream csv(dir + "verify.csv");
  csv << "instance,agents,legs,requirements,repetitions,median_ms,max_ms,violations,target_ms\n";
  csv << fmt::format("paper-mission test2/4,{},{},{},{},{:.3f},{:.3f},{},100\n", plan->agents.size(), plan->legs.size(),
                     plan->requirements.size(), reps, median, worst, violations);
  std::ofstream md(dir + "verify.md");
  md << "# verify benchmark (bench_verify)\n\nVerifying the paper mission's upstream reference plan "
        "(`sample_mission/test2/4`, imported with upstream-compatible options), Release build.\n\n";
  md << "| instance | agents | legs | requirements | reps | median [ms] | max [ms] | target [ms] |\n|---|---|---|---|---|---|---|---|\n";
  md << fmt::format("| paper mission test2/4 | {} | {} | {} | {} | {:.3f} | {:.3f} | 100 |\n", plan->agents.size(),
                    plan->legs.size(), plan->requirements.size(), reps, median, worst);
  std::cout << fmt::format("verify paper-mission plan: median {:.3f} ms, max {:.3f} ms over {} runs ({} violations)\n", median,
                           worst, reps, violations);
  return median < 100.0 ? 0 : 1;
}
