// SPDX-License-Identifier: BSD-3-Clause
// Drawing a generator scenario (docs/generator.md "Families"): fleet mix, payload units, sites
// on a square that grows with sqrt(L), and waves of K tasks at distinct sites, each served by
// at least one unit.
#include "cp/generator/scenario.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "orgmodel/coalition.hpp"
#include "orgmodel/vocabulary.hpp"

namespace redplan::cp::generator {

int draw(std::mt19937& rng, int lo, int hi) {
  const auto span = static_cast<std::uint32_t>(hi - lo + 1);
  return lo + static_cast<int>(rng() % span);
}

namespace {

/// Fisher-Yates with draw() (std::shuffle's use of the engine is implementation-defined).
template <class T>
void shuffle(std::vector<T>& v, std::mt19937& rng) {
  for (int i = static_cast<int>(v.size()) - 1; i > 0; --i) std::swap(v[static_cast<std::size_t>(i)], v[static_cast<std::size_t>(draw(rng, 0, i))]);
}

/// Mobile agent i's type: the first is a SherpaTT (the fleet can always carry); then SherpaTT,
/// CoyoteIII and CREX in the ratio 3 : 2 : 1.
std::string mobileType(int i, std::mt19937& rng) {
  if (i == 0) return "SherpaTT";
  const int r = draw(rng, 0, 5);
  return r < 3 ? "SherpaTT" : r < 5 ? "CoyoteIII" : "CREX";
}

}  // namespace

int payloadCapacity(const orgmodel::OrganizationModel& model, const std::string& carrierType) {
  const auto carrier = orgmodel::vocab::schema(carrierType);
  const auto payload = orgmodel::vocab::schema("Payload");
  const auto it = model.agentTypes.find(carrier);
  if (it == model.agentTypes.end()) return 0;
  const auto cap = it->second.properties.find(orgmodel::vocab::kTransportCapacity);
  int k = cap == it->second.properties.end() ? 0 : static_cast<int>(cap->second);
  for (; k > 0; --k) {
    orgmodel::ModelPool group{{carrier, 1u}, {payload, static_cast<std::uint32_t>(k)}};
    if (orgmodel::findCoalitionStructure(model, group).feasible) return k;
  }
  return 0;
}

Scenario drawScenario(const GeneratorOptions& options, const orgmodel::OrganizationModel& model, std::mt19937& rng) {
  Scenario s;
  // Fleet and units: payloads are dealt round-robin to the units that still have room.
  std::map<std::string, int> instances;
  std::map<std::string, int> capacity;
  for (int i = 0; i < options.mobile; ++i) {
    Unit u;
    u.carrierType = mobileType(i, rng);
    u.carrier = fmt::format("{}#{}", u.carrierType, instances[u.carrierType]++);
    if (!capacity.count(u.carrierType)) capacity[u.carrierType] = payloadCapacity(model, u.carrierType);
    s.units.push_back(std::move(u));
  }
  for (const char* t : {"SherpaTT", "CoyoteIII", "CREX"})
    if (instances[t] > 0) s.pool.emplace_back(t, instances[t]);
  if (options.payloads > 0) s.pool.emplace_back("Payload", options.payloads);
  std::size_t next = 0;
  for (int p = 0; p < options.payloads; ++p) {
    const auto name = fmt::format("Payload#{}", p);
    bool placed = false;
    for (std::size_t tries = 0; tries < s.units.size() && !placed; ++tries, next = (next + 1) % s.units.size()) {
      auto& u = s.units[next];
      if (static_cast<int>(u.payloads.size()) < capacity[u.carrierType]) {
        u.payloads.push_back(name);
        placed = true;
      }
    }
    if (!placed) s.idlePayloads.push_back(name);
  }
  // Sites: whole metres on a square of side 1000 m * sqrt(L) centred on the depot.
  const int half = static_cast<int>(std::lround(500.0 * std::sqrt(static_cast<double>(options.sites))));
  s.sites.push_back({"depot", 0.0, 0.0});
  for (int l = 1; l <= options.sites; ++l) {
    int x = 0, y = 0;
    while (x == 0 && y == 0) {
      x = draw(rng, -half, half);
      y = draw(rng, -half, half);
    }
    s.sites.push_back({fmt::format("s{}", l), static_cast<double>(x), static_cast<double>(y)});
  }
  // Waves of K tasks (the last one takes the remainder) at distinct sites, sites not used yet first; unit j of a shuffled
  // order serves task j, every further unit joins a random task with probability 1/3.
  std::vector<int> siteOrder(static_cast<std::size_t>(options.sites));
  for (int l = 0; l < options.sites; ++l) siteOrder[static_cast<std::size_t>(l)] = l + 1;
  std::vector<int> unitOrder(s.units.size());
  for (std::size_t u = 0; u < s.units.size(); ++u) unitOrder[u] = static_cast<int>(u);
  std::vector<bool> used(static_cast<std::size_t>(options.sites) + 1, false);  // sites not used yet go first
  for (int done = 0; done < options.requirements;) {
    Wave w;
    const int tasks = std::min(options.concurrency, options.requirements - done);
    shuffle(siteOrder, rng);
    std::stable_partition(siteOrder.begin(), siteOrder.end(), [&](int l) { return !used[static_cast<std::size_t>(l)]; });
    shuffle(unitOrder, rng);
    for (int j = 0; j < tasks; ++j) w.tasks.push_back({siteOrder[static_cast<std::size_t>(j)], {unitOrder[static_cast<std::size_t>(j)]}, 0});
    for (std::size_t j = static_cast<std::size_t>(tasks); j < unitOrder.size(); ++j)
      if (draw(rng, 0, 2) == 0) w.tasks[static_cast<std::size_t>(draw(rng, 0, tasks - 1))].units.push_back(unitOrder[j]);
    for (auto& t : w.tasks) {
      used[static_cast<std::size_t>(t.site)] = true;
      int carried = 0;
      for (int u : t.units) carried += static_cast<int>(s.units[static_cast<std::size_t>(u)].payloads.size());
      // Three tasks in four that can ask for payloads do, for between one and all of the team's.
      if (carried > 0 && draw(rng, 0, 3) > 0) t.payloadsAsked = draw(rng, 1, carried);
    }
    w.durationSeconds = 600 + 60 * draw(rng, 0, 50);
    done += tasks;
    s.waves.push_back(std::move(w));
  }
  return s;
}

}  // namespace redplan::cp::generator
