// SPDX-License-Identifier: BSD-3-Clause
// Timepoint orders (docs/design/model.md, "Every order, searched", "Equivalent orders",
// "Timepoint order: branch or decision"), two modes:
//   bench_orders corpus [DIR]  per corpus mission (default: the corpus next to the repository):
//                              linear extensions, admitted orders without and with merging of
//                              equivalent orders, and whether each fits model.max-orders (CSV on
//                              stdout: the `timepoint-order` restriction is named iff it does not)
//   bench_orders write DIR     writes the generated partial-order, twin and unordered ferry
//                              missions of the tests (test/search/*_generator.hpp) as DIR/*.xml,
//                              for benchmarks/orders_compare.sh
#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "../test/search/tiny_mission_generator.hpp"
#include "../test/search/twin_mission_generator.hpp"
#include "cp/mission/mission_reader.hpp"
#include "cp/model/model_instance.hpp"
#include "cp/model/model_size.hpp"
#include "cp/model/restrictions.hpp"
#include "cp/model/timepoint_order.hpp"

using namespace redplan;

namespace {

void write(const std::filesystem::path& file, const std::string& text) {
  std::ofstream out(file);
  out << text;
}

int writeMissions(const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  for (std::uint32_t seed = 1; seed <= 24; ++seed)
    write(dir / fmt::format("po-{:02}.xml", seed), test::generatePartialOrderMission(seed).xml);
  for (std::uint32_t seed = 1; seed <= 10; ++seed)
    write(dir / fmt::format("twins-{:02}.xml", seed), test::generateTwinMission(seed).xml);
  int ferries = 0;
  for (std::uint32_t seed = 1; seed <= 40 && ferries < 6; ++seed) {
    const auto f = test::generateFerryMission(seed);
    if (!f.timeline.empty()) continue;  // chains have one order
    write(dir / fmt::format("ferry-{:02}.xml", seed), f.xml);
    ++ferries;
  }
  return 0;
}

int corpus(const std::filesystem::path& dir) {
  cp::LoadOptions load;
  load.catalog = orgmodel::Catalog::fromEnvironment();
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".xml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  cp::ModelOptions defaults;
  fmt::print("mission,timepoints,extensions,admitted,classes,fits_before,fits_after\n");
  for (const auto& f : files) {
    auto loaded = cp::loadMission(f, load);
    if (!loaded.mission) {  // not a mission (configuration files) or unreadable
      fmt::print(stderr, "skipped {}: not loaded\n", f.string());
      continue;
    }
    cp::ModelOptions on = defaults, off = defaults;
    off.mergeOrders = false;
    auto a = cp::buildModelInstance(loaded.mission, off);
    auto b = cp::buildModelInstance(loaded.mission, on);
    if (!a.instance || !b.instance) {
      fmt::print("{},,,,,not modelled ({}),\n", std::filesystem::relative(f, dir).string(), 
                 "no model instance: errors");
      continue;
    }
    if (defaults.maxModelSize > 0 && cp::estimateModelSize(*a.instance).total() > defaults.maxModelSize) {
      fmt::print("{},{},,,,not modelled (model.max-size),\n", std::filesystem::relative(f, dir).string(),
                 a.instance->timepoints.size());
      continue;  // solve refuses the model before choosing orders
    }
    const auto order = cp::timepointOrderOf(*a.instance);
    const auto ext = order.countExtensions(1000000);
    const auto before = cp::selectOrders(*a.instance, defaults.maxOrders);
    const auto after = cp::selectOrders(*b.instance, defaults.maxOrders);
    const bool unique = order.unique();
    fmt::print("{},{},{},{},{},{},{}\n", std::filesystem::relative(f, dir).string(), a.instance->timepoints.size(), ext,
               unique ? 1 : before.orders.size() + before.merged, unique ? 1 : after.orders.size(),
               unique || before.complete ? "yes" : "no", unique || after.complete ? "yes" : "no");
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  if (mode == "write" && argc == 3) return writeMissions(argv[2]);
  if (mode == "corpus") return corpus(argc > 2 ? std::filesystem::path(argv[2]) : std::filesystem::path(REDPLAN_CORPUS_DIR));
  fmt::print(stderr, "usage: bench_orders corpus [DIR] | bench_orders write DIR\n");
  return 2;
}
