// SPDX-License-Identifier: BSD-3-Clause
// The two ways a simulated run decides a requirement (docs/simulation.md):
//  - formula: the structure the reliability formula describes, drawn afresh for each requirement:
//    per required class, n/r parallel groups of r components in series, every component known to
//    work at ts (conditional survival); a fractional group is present with a weight chosen so that
//    the structure fails with probability (1 - p^r)^(n/r) (docs, "Fractional n/r").
//  - physical: every component instance of every agent gets one failure time, ageing from the
//    mission's start; a requirement holds while the surviving instances of its agents still cover
//    every required class (avail >= r), i.e. until the (n - r + 1)-th instance of some class fails.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sim/plan_structure.hpp"
#include "sim/random_stream.hpp"

namespace redplan::sim {

/// How requirements are decided.
enum class Semantics { Formula, Physical };
[[nodiscard]] const char* toString(Semantics s);              ///< "formula" | "physical"
[[nodiscard]] std::optional<Semantics> parseSemantics(const std::string& s);

/// When and why a requirement stops being supported.
struct Breakdown {
  double time = 0.0;     ///< the failure that ends support [s]; kNever if support never ends
  std::string cause;     ///< grouping label of the component class (and agent type) that failed
};

/// Formula semantics: one fresh draw of the structure of `r` (consumes draws from `rng`).
[[nodiscard]] Breakdown formulaBreakdown(const SimRequirement& r, RandomStream& rng);

/// Failure times of every component of `table` for one run of the physical semantics: ageing from
/// 0; constant models fail, with probability p, at a time uniform in [0, horizon].
[[nodiscard]] std::vector<double> sampleComponentFailures(const ComponentTable& table, double horizon,
                                                          RandomStream& rng);
/// Physical semantics: when the surviving instances of r's agents stop covering a required class,
/// given every component's failure time. A time before r.ts means the loss happened before start.
[[nodiscard]] Breakdown physicalBreakdown(const SimRequirement& r, const ComponentTable& table,
                                          const std::vector<double>& failures);

/// A requirement holds iff its support lasts past its end.
[[nodiscard]] inline bool holds(const SimRequirement& r, const Breakdown& b) { return b.time > r.te; }

}  // namespace redplan::sim
