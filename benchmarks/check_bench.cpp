// SPDX-License-Identifier: BSD-3-Clause
// Benchmark of `redplan check` on the paper mission (target: under 50 ms without model loading).
// Measured separately: (1) loading the TransTerrA organisation model (OWL, imports, inference);
// (2) the check proper with the model already loaded: read XML, validate, build the Mission
// (distances, agents), the temporal network (path consistency, minimal labels, STN) and the
// overlap cliques; (3) if the executable is next to this program, the whole `redplan check`
// process (model loading included) as a user sees it. Writes benchmarks/results/check.{csv,json,md}.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <vector>

#include "cp/temporal/instance.hpp"

using namespace redplan;
using Clock = std::chrono::steady_clock;

namespace {
struct Stats {
  double median = 0, min = 0, max = 0;
  int runs = 0;
};

template <class F>
Stats measure(int runs, F&& f) {
  std::vector<double> ms;
  for (int i = 0; i < runs; ++i) {
    const auto t0 = Clock::now();
    f();
    ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  return {ms[ms.size() / 2], ms.front(), ms.back(), runs};
}
}  // namespace

int main(int argc, char** argv) {
  const std::filesystem::path source = REDPLAN_SOURCE_DIR;
  const auto mission = source / "missions" / "paper" / "lunar-transterra.xml";
  const auto results = source / "benchmarks" / "results";
  const auto catalog = orgmodel::Catalog::fromEnvironment();
  const std::string iri = "http://www.rock-robotics.org/2015/12/projects/TransTerrA";

  std::shared_ptr<const orgmodel::OrganizationModel> model;
  const Stats load = measure(5, [&] {
    auto r = orgmodel::loadOrganizationModel(iri, catalog);
    if (!r.model) {
      fmt::print(stderr, "{}", r.diagnostics.format());
      std::exit(1);
    }
    model = r.model;
  });

  cp::LoadOptions options;
  options.model = model;
  std::size_t cliques = 0;
  const Stats check = measure(50, [&] {
    auto r = cp::loadInstance(mission, options);
    if (!r.instance) std::exit(1);
    cliques = r.instance->overlap().cliques().size();
  });

  // the whole process, if the executable was built next to us
  Stats process;
  const auto exe = std::filesystem::path(argv[0]).parent_path() / "redplan";
  const bool haveExe = argc < 2 && std::filesystem::exists(exe);
  if (haveExe) {
    const std::string cmd = fmt::format("'{}' check '{}' > /dev/null 2>&1", exe.string(), mission.string());
    process = measure(5, [&] {
      if (std::system(cmd.c_str()) != 0) std::exit(1);
    });
  }

  std::filesystem::create_directories(results);
  nlohmann::json j;
  j["mission"] = "missions/paper/lunar-transterra.xml";
  j["target_ms"] = 50;
  auto put = [&](const char* key, const Stats& s) {
    j[key] = {{"median_ms", s.median}, {"min_ms", s.min}, {"max_ms", s.max}, {"runs", s.runs}};
  };
  put("model_loading", load);
  put("check_without_model_loading", check);
  if (haveExe) put("redplan_check_process", process);
  j["overlap_cliques"] = cliques;
  std::ofstream(results / "check.json") << j.dump(2) << "\n";
  std::ofstream csv(results / "check.csv");
  csv << "stage,median_ms,min_ms,max_ms,runs\n";
  csv << fmt::format("model_loading,{:.3f},{:.3f},{:.3f},{}\n", load.median, load.min, load.max, load.runs);
  csv << fmt::format("check_without_model_loading,{:.3f},{:.3f},{:.3f},{}\n", check.median, check.min, check.max,
                     check.runs);
  if (haveExe)
    csv << fmt::format("redplan_check_process,{:.3f},{:.3f},{:.3f},{}\n", process.median, process.min, process.max,
                       process.runs);
  std::ofstream md(results / "check.md");
  md << "# `redplan check` on the paper mission\n\n"
     << "Produced by `build*/bench_check` (benchmarks/check_bench.cpp). Target: check under 50 ms, model loading "
        "measured separately.\n\n"
     << "| stage | median ms | min ms | max ms | runs |\n|---|---|---|---|---|\n"
     << fmt::format("| model loading (TransTerrA OWL + imports + inference) | {:.2f} | {:.2f} | {:.2f} | {} |\n",
                    load.median, load.min, load.max, load.runs)
     << fmt::format("| check without model loading (read, validate, Mission, temporal network, overlap) | {:.2f} | "
                    "{:.2f} | {:.2f} | {} |\n", check.median, check.min, check.max, check.runs);
  if (haveExe)
    md << fmt::format("| `redplan check` process (everything, incl. model loading and printing) | {:.2f} | {:.2f} | "
                      "{:.2f} | {} |\n", process.median, process.min, process.max, process.runs);
  md << fmt::format("\nTarget met (check median < 50 ms): **{}**\n", check.median < 50 ? "yes" : "no");
  fmt::print("model loading: median {:.2f} ms\ncheck (model preloaded): median {:.2f} ms (target 50 ms)\n",
             load.median, check.median);
  if (haveExe) fmt::print("redplan check process: median {:.2f} ms\n", process.median);
  return check.median < 50 ? 0 : 1;
}
