// SPDX-License-Identifier: BSD-3-Clause
// ModelInstance lookups and completion of hand-made instances: admissible minimal compositions,
// the horizon bound and E_max when not given (docs/design/model.md, "Instance").
#include "cp/model/model_instance.hpp"
#include "cp/model/restrictions.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace redplan::cp {

namespace {
constexpr int kUnreachable = std::numeric_limits<int>::max() / 4;  // travelSeconds' clamp (~2^29 s)
}  // namespace

int ModelInstance::layerOf(int timepoint) const {
  for (std::size_t k = 0; k < layerOrder.size(); ++k)
    if (layerOrder[k] == timepoint) return static_cast<int>(k);
  return -1;
}

int ModelInstance::travelSeconds(int type, int a, int b) const {
  if (a == b) return 0;
  const auto& t = types[static_cast<std::size_t>(type)];
  if (!t.mobile || t.velocity <= 0) return kUnreachable;
  const double s = distance[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)] / t.velocity;
  // Round up: a plan must never be faster than distance / v (the verifier's tolerance is 1e-6 s).
  return static_cast<int>(std::min(std::ceil(s - 1e-9), static_cast<double>(kUnreachable)));
}

int ModelInstance::slowestCrossingSeconds() const {
  int crossing = 0;
  for (std::size_t t = 0; t < types.size(); ++t) {
    if (!types[t].mobile) continue;
    for (std::size_t a = 0; a < locations.size(); ++a)
      for (std::size_t b = 0; b < locations.size(); ++b)
        crossing = std::max(crossing, travelSeconds(static_cast<int>(t), static_cast<int>(a), static_cast<int>(b)));
  }
  return crossing;
}

std::vector<int> ModelInstance::agentsPerType() const {
  std::vector<int> n(types.size(), 0);
  for (const auto& a : agents) ++n[static_cast<std::size_t>(a.type)];
  return n;
}

double ModelInstance::reliability(int r, const std::vector<int>& counts, double ts, double te) const {
  return propagators::reliabilityOf(requirements[static_cast<std::size_t>(r)].reliability, counts, ts, te);
}

namespace {

/// Minimal type-count vectors within [min, max] satisfying every row. Because >= rows are upward
/// closed and <= rows (non-negative coefficients) downward closed, a valid vector is minimal iff no
/// single decrement stays valid. Counts beyond max(min, saturation) are never needed in a minimal
/// vector, so the enumeration box is capped there.
std::vector<std::vector<int>> minimalCompositions(const ModelRequirement& req, const std::vector<int>& available,
                                                  std::size_t cap, bool& truncated) {
  const std::size_t T = available.size();
  std::vector<int> lo(T), hi(T);
  for (std::size_t t = 0; t < T; ++t) {
    lo[t] = req.minCount[t];
    int sat = 0;
    for (const auto& row : req.rows) {
      if (!row.atLeast || row.coef[t] <= 0) continue;
      sat = std::max(sat, (row.bound + row.coef[t] - 1) / row.coef[t]);
    }
    hi[t] = std::min({req.maxCount[t], available[t], std::max(lo[t], sat)});
  }
  std::vector<std::vector<int>> out;
  for (std::size_t t = 0; t < T; ++t)
    if (lo[t] > hi[t]) return out;
  auto valid = [&](const std::vector<int>& n) {
    for (std::size_t t = 0; t < T; ++t)
      if (n[t] < req.minCount[t] || n[t] > std::min(req.maxCount[t], available[t])) return false;
    return propagators::satisfiesRows(req.rows, n);
  };
  std::vector<int> n = lo;
  std::size_t visited = 0;
  std::function<void(std::size_t)> rec = [&](std::size_t t) {
    if (out.size() >= cap || visited > cap * 50) {
      truncated = true;
      return;
    }
    if (t == T) {
      ++visited;
      if (!valid(n)) return;
      for (std::size_t m = 0; m < T; ++m) {
        if (n[m] == 0) continue;
        --n[m];
        const bool smaller = valid(n);
        ++n[m];
        if (smaller) return;
      }
      out.push_back(n);
      return;
    }
    for (int v = lo[t]; v <= hi[t]; ++v) {
      n[t] = v;
      rec(t + 1);
    }
    n[t] = lo[t];
  };
  rec(0);
  return out;
}

}  // namespace

std::shared_ptr<const ModelInstance> finalizeInstance(ModelInstance in) {
  const auto available = in.agentsPerType();
  for (auto& r : in.requirements) {
    if (r.minCount.size() < in.types.size()) r.minCount.resize(in.types.size(), 0);
    if (r.maxCount.size() < in.types.size()) r.maxCount.resize(in.types.size(), std::numeric_limits<int>::max() / 4);
    for (auto& row : r.rows) row.coef.resize(in.types.size(), 0);
    for (auto& f : r.reliability) f.perType.resize(in.types.size(), 0);
    if (r.compositions.empty()) r.compositions = minimalCompositions(r, available, 20000, r.compositionsTruncated);
  }
  if (in.layerOrder.empty())
    for (std::size_t t = 0; t < in.timepoints.size(); ++t) in.layerOrder.push_back(static_cast<int>(t));
  const int K = static_cast<int>(in.layerOrder.size());
  if (in.options.horizonMaxSeconds > 0) in.horizonMax = in.options.horizonMaxSeconds;
  if (in.horizonMax <= 0) {
    // Every gap needs at most the slowest crossing plus the largest reconfiguration plus one
    // min-activity; minimum durations add on top (docs/design/model.md, "Horizon").
    const double crossing = in.slowestCrossingSeconds();
    const double n = static_cast<double>(in.agents.size());
    const double rho = (in.options.semantics.rhoCoalitionSeconds() + in.options.semantics.rhoAgentSeconds()) * n;
    const double activity = std::max(1.0, in.options.semantics.minActivitySeconds);
    double h = (K - 1) * (crossing + rho + activity);
    for (const auto& d : in.durations) h += std::max(0LL, d.min);
    in.horizonMax = static_cast<int>(std::min(h + 1.0, 2.0e9));
  }
  // travelSeconds() clamps an impossible or absurd crossing (velocity ~0) to kUnreachable; no gap
  // may hold one, or a plan with a clamped leg would come out shorter than the verifier's travel
  // time. A horizon that large (17 years) is then named as a restriction (horizon-cap).
  in.horizonMax = std::min(in.horizonMax, kUnreachable - 1);
  in.transitLegs = in.options.transitLegs > 0 || (in.options.transitLegs < 0 && transitLemmaApplies(in));
  if (in.eMaxKwh <= 0) {
    double watts = 0.0;
    for (const auto& a : in.agents) watts += in.types[static_cast<std::size_t>(a.type)].powerWatts;
    in.eMaxKwh = std::max(1e-9, watts * in.horizonMax / 3.6e6);
    in.eMaxRule = "sum of the agents' power x horizon bound (synthetic instance)";
  }
  return std::make_shared<const ModelInstance>(std::move(in));
}

}  // namespace redplan::cp
