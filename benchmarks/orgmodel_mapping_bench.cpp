// SPDX-License-Identifier: BSD-3-Clause
// Benchmark of the organisation-model layer (issue 2): loading the TransTerrA model (OWL with
// imports, and its TOML form), and the minimal-composition mapping over all functionalities for
// the pool BaseCamp 3, CoyoteIII 3, Payload 25, Sherpa 5 -- with the saturation bound and without
// it. Upstream's own log: 0.24 s with the bound, 48.9 s without.
//
// Usage: bench_orgmodel_mapping [RESULTS_DIR] [REPEATS]; with RESULTS_DIR the figures are written
// to RESULTS_DIR/orgmodel_mapping.{csv,json,md}.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <thread>
#include <vector>

#include "orgmodel/loader.hpp"
#include "orgmodel/minimal_compositions.hpp"
#include "orgmodel/toml_io.hpp"
#include "orgmodel/vocabulary.hpp"

using namespace redplan;
using namespace redplan::orgmodel;

namespace {

struct Row {
  std::string name;
  double medianMs = 0;
  double minMs = 0;
  std::size_t repeats = 0;
  std::string result;  // what was computed (sizes), to show the work is real
};

template <class F>
Row measure(const std::string& name, std::size_t repeats, F&& f) {
  std::vector<double> ms;
  std::string result;
  for (std::size_t i = 0; i < repeats; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    result = f();
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  return {name, ms[ms.size() / 2], ms.front(), repeats, result};
}

}  // namespace

int main(int argc, char** argv) {
  const std::filesystem::path source = REDPLAN_SOURCE_DIR;
  const std::string resultsDir = argc > 1 ? argv[1] : "";
  const std::size_t repeats = argc > 2 ? std::max(1, std::atoi(argv[2])) : 5;
  Catalog catalog;
  catalog.searchPath.push_back(source / "missions" / "orgmodels" / "owl");
  const std::string iri = "http://www.rock-robotics.org/2015/12/projects/TransTerrA";

  std::vector<Row> rows;
  std::shared_ptr<const OrganizationModel> model;
  rows.push_back(measure("load TransTerrA (OWL, 9 files)", repeats, [&] {
    auto r = loadOrganizationModel(iri, catalog);
    if (!r.model) {
      std::cerr << r.diagnostics.format();
      std::exit(2);
    }
    model = r.model;
    return fmt::format("{} classes, {} agent types, {} functionalities", model->classes.size(),
                       model->agentTypes.size(), model->functionalities.size());
  }));
  const std::string tomlText = writeOrganizationModelToml(*model);
  rows.push_back(measure("load TransTerrA (TOML form)", repeats, [&] {
    Diagnostics d;
    auto m = parseOrganizationModelToml(tomlText, "transterra.toml", d);
    return fmt::format("{} classes", m ? m->classes.size() : 0);
  }));

  const ModelPool pool{{vocab::schema("BaseCamp"), 3}, {vocab::schema("CoyoteIII"), 3},
                       {vocab::schema("Payload"), 25}, {vocab::schema("Sherpa"), 5}};
  const auto all = allFunctionalities(*model);
  auto describe = [](const FunctionalityMapping& m) {
    std::size_t n = 0;
    for (const auto& [f, pools] : m) n += pools.size();
    return fmt::format("{} functionalities, {} compositions", m.size(), n);
  };
  rows.push_back(measure("mapping, saturation bound (BaseCamp 3, CoyoteIII 3, Payload 25, Sherpa 5)", repeats,
                         [&] { return describe(functionalityMapping(*model, pool, all)); }));
  MappingOptions unbounded;
  unbounded.applySaturationBound = false;
  rows.push_back(measure("mapping, no bound: every supporting connectable sub-pool (same pool)", std::max<std::size_t>(1, repeats / 2),
                         [&] { return describe(functionalityMapping(*model, pool, all, unbounded)); }));

  const unsigned cores = std::thread::hardware_concurrency();
  std::cout << fmt::format("orgmodel benchmark ({} repeats, {} hardware threads)\n", repeats, cores);
  for (const auto& r : rows)
    std::cout << fmt::format("  {:<80} median {:>9.3f} ms  min {:>9.3f} ms  ({})\n", r.name, r.medianMs, r.minMs, r.result);

  if (!resultsDir.empty()) {
    const std::filesystem::path dir(resultsDir);
    std::filesystem::create_directories(dir);
    std::ofstream csv(dir / "orgmodel_mapping.csv");
    csv << "benchmark,median_ms,min_ms,repeats,result\n";
    for (const auto& r : rows) csv << fmt::format("\"{}\",{:.3f},{:.3f},{},\"{}\"\n", r.name, r.medianMs, r.minMs, r.repeats, r.result);
    nlohmann::json j = nlohmann::json::array();
    for (const auto& r : rows)
      j.push_back({{"benchmark", r.name}, {"median_ms", r.medianMs}, {"min_ms", r.minMs}, {"repeats", r.repeats}, {"result", r.result}});
    std::ofstream(dir / "orgmodel_mapping.json") << j.dump(2) << "\n";
    std::ofstream md(dir / "orgmodel_mapping.md");
    md << "# Organisation model: loading and minimal-composition mapping\n\n"
       << "Produced by `build*/bench_orgmodel_mapping benchmarks/results " << repeats << "` (Release build, "
       << cores << " hardware threads, machine shared with other builds: treat as upper bounds).\n"
       << "Upstream MoreOrg's log for the same mapping: 0.24 s with its saturation bound, 48.9 s without.\n\n"
       << "| benchmark | median [ms] | min [ms] | repeats | result |\n|---|---:|---:|---:|---|\n";
    for (const auto& r : rows)
      md << fmt::format("| {} | {:.3f} | {:.3f} | {} | {} |\n", r.name, r.medianMs, r.minMs, r.repeats, r.result);
  }
  return 0;
}
