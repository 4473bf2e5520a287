// SPDX-License-Identifier: BSD-3-Clause
// How long loading an organisation model takes: the bundled TransTerrA model (nine OWL files,
// imports resolved through the catalog, inference included) and the vrp model, repeated to get
// a stable median. Writes benchmarks/results/orgmodel_load.{csv,md}.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <vector>

#include "orgmodel/loader.hpp"

namespace {

struct Row {
  std::string name;
  std::string source;
  std::size_t files = 0;
  double medianMs = 0, minMs = 0, maxMs = 0, cpuMedianMs = 0;
  int runs = 0;
};

Row measure(const std::string& name, const std::string& fileOrIri, const redplan::orgmodel::Catalog& catalog,
            int runs) {
  std::vector<double> ms, cpu;
  Row row{name, fileOrIri};
  for (int i = 0; i < runs; ++i) {
    const auto c0 = std::clock();
    const auto t0 = std::chrono::steady_clock::now();
    auto r = redplan::orgmodel::loadOrganizationModel(fileOrIri, catalog);
    const auto t1 = std::chrono::steady_clock::now();
    cpu.push_back(1000.0 * double(std::clock() - c0) / CLOCKS_PER_SEC);
    if (!r.model) {
      std::cerr << r.diagnostics.format();
      std::exit(2);
    }
    row.files = 1 + r.model->imports.size();
    ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  std::sort(cpu.begin(), cpu.end());
  row.cpuMedianMs = cpu[cpu.size() / 2];
  row.medianMs = ms[ms.size() / 2];
  row.minMs = ms.front();
  row.maxMs = ms.back();
  row.runs = runs;
  return row;
}

}  // namespace

int main(int argc, char** argv) {
  const std::filesystem::path source = REDPLAN_SOURCE_DIR;
  const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 50;
  redplan::orgmodel::Catalog catalog{{source / "missions/orgmodels/owl"}, {}};
  std::vector<Row> rows{
      measure("TransTerrA", "http://www.rock-robotics.org/2015/12/projects/TransTerrA", catalog, runs),
      measure("vrp", "http://www.rock-robotics.org/2017/11/vrp", catalog, runs)};

  std::string load = "unknown";
  if (std::ifstream in("/proc/loadavg"); in) in >> load;  // wall times depend on it
  const auto dir = source / "benchmarks/results";
  std::filesystem::create_directories(dir);
  std::ofstream csv(dir / "orgmodel_load.csv");
  csv << "model,iri,files,runs,median_ms,min_ms,max_ms,cpu_median_ms\n";
  std::ofstream md(dir / "orgmodel_load.md");
  md << "# Organisation model loading\n\n"
     << "`build/bench_orgmodel_load " << runs << "`: wall time of `loadOrganizationModel(IRI)` on the bundled\n"
     << "files (`missions/orgmodels/owl/`): catalog lookup, raptor2 parsing of every file, import closure\n"
     << "and the full inference. Median over " << runs << " runs; wall time on a shared machine varies, the\n"
     << "process CPU time (median) is the steadier figure. About three quarters of it is raptor2/libxml2.\n"
     << "Load average (1 min) when measured: " << load << ".\n\n"
     << "| model | files | wall median [ms] | wall min [ms] | wall max [ms] | CPU median [ms] |\n"
     << "|---|---|---|---|---|---|\n";
  for (const auto& r : rows) {
    csv << fmt::format("{},{},{},{},{:.3f},{:.3f},{:.3f},{:.3f}\n", r.name, r.source, r.files, r.runs, r.medianMs,
                       r.minMs, r.maxMs, r.cpuMedianMs);
    md << fmt::format("| {} | {} | {:.2f} | {:.2f} | {:.2f} | {:.2f} |\n", r.name, r.files, r.medianMs, r.minMs,
                      r.maxMs, r.cpuMedianMs);
    std::cout << fmt::format("{}: {} files, wall median {:.2f} ms (min {:.2f}, max {:.2f}), CPU median {:.2f} ms, {} runs\n",
                             r.name, r.files, r.medianMs, r.minMs, r.maxMs, r.cpuMedianMs, r.runs);
  }
  return 0;
}
