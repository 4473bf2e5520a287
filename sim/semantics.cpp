// SPDX-License-Identifier: BSD-3-Clause
// Formula and physical decision of a requirement (semantics.hpp).
#include "sim/semantics.hpp"

#include <algorithm>
#include <cmath>

#include "sim/lifetime.hpp"

namespace redplan::sim {

const char* toString(Semantics s) { return s == Semantics::Formula ? "formula" : "physical"; }

std::optional<Semantics> parseSemantics(const std::string& s) {
  if (s == "formula") return Semantics::Formula;
  if (s == "physical") return Semantics::Physical;
  return std::nullopt;
}

namespace {

std::string classLabel(const orgmodel::Iri& iri) {
  const auto cut = iri.find_last_of("#/");
  return cut == std::string::npos ? iri : iri.substr(cut + 1);
}

// Failure time of one group of r components in series, all working at ts.
double groupFailure(const ClassNeed& need, double ts, double te, RandomStream& rng) {
  double t = kNever;
  for (std::uint32_t k = 0; k < need.required; ++k) t = std::min(t, sampleFailureTime(need.model, ts, te, rng));
  return t;
}

}  // namespace

Breakdown formulaBreakdown(const SimRequirement& r, RandomStream& rng) {
  Breakdown out{kNever, {}};
  for (const auto& need : r.needs) {
    double term;  // the class's structure fails when its last present group fails
    if (need.available < need.required) {
      term = r.ts;  // rsub = 0: no complete group
    } else {
      const std::uint32_t whole = need.available / need.required;
      const double fraction = double(need.available) / need.required - whole;
      term = -kNever;
      for (std::uint32_t g = 0; g < whole; ++g) term = std::max(term, groupFailure(need, r.ts, r.te, rng));
      if (fraction > 0.0) {
        // A fractional group is present with weight w = (1 - (1-q)^f) / q, q = p^r: then the class
        // fails with probability (1-q)^whole * (1 - w q) = (1-q)^(n/r) (docs "Fractional n/r").
        const double q = std::pow(intervalSurvival(need.model, r.ts, r.te), double(need.required));
        const double w = q > 0.0 ? (1.0 - std::pow(1.0 - q, fraction)) / q : fraction;
        const double u = rng.uniform();
        const double g = groupFailure(need, r.ts, r.te, rng);  // drawn either way: streams stay aligned
        if (u < w) term = std::max(term, g);
      }
    }
    if (term < out.time) out = Breakdown{term, classLabel(need.cls)};
  }
  return out;
}

std::vector<double> sampleComponentFailures(const ComponentTable& table, double horizon, RandomStream& rng) {
  std::vector<double> out(table.components.size());
  for (std::size_t k = 0; k < out.size(); ++k) out[k] = sampleFailureTime(table.components[k].model, 0.0, horizon, rng);
  return out;
}

Breakdown physicalBreakdown(const SimRequirement& r, const ComponentTable& table, const std::vector<double>& failures) {
  Breakdown out{kNever, {}};
  std::vector<std::pair<double, std::size_t>> times;
  for (const auto& need : r.needs) {
    if (need.available < need.required) return Breakdown{-kNever, classLabel(need.cls)};
    times.clear();
    for (auto k : need.instances) times.emplace_back(failures[k], k);
    // support of the class ends with the (n - r + 1)-th failure; bodies never fail
    const std::size_t losable = need.available - need.required;  // failures the class survives
    if (losable >= times.size()) continue;
    std::nth_element(times.begin(), times.begin() + static_cast<std::ptrdiff_t>(losable), times.end());
    const auto& [t, k] = times[losable];
    if (t < out.time) out = Breakdown{t, table.components[k].causeLabel};
  }
  return out;
}

}  // namespace redplan::sim
