// SPDX-License-Identifier: BSD-3-Clause
// Proof by relaxation (docs/design/model.md, "Proof by relaxation"): a search that ended under a
// leg restriction (`one-leg-per-gap`, `legs-per-gap`) is exact when the carry-free relaxation of
// every searched order (cp/model/relaxation.hpp) has no plan cheaper than the incumbent, or no
// plan at all when there is none.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cp/model/model_instance.hpp"
#include "search/engine.hpp"
#include "search/planner_options.hpp"

namespace redplan::search {

/// How the proof ended.
enum class RelaxationOutcome {
  NotTried,       ///< not needed (no leg restriction), switched off, or no time left
  NotApplicable,  ///< the relaxation is not exact for itself (reason in `detail`)
  Proved,         ///< no relaxed plan beats the incumbent (or none exists): the answer is exact
  Refuted,        ///< the relaxation has a cheaper plan: the restriction stays named
  LimitReached,   ///< a limit stopped the relaxed search
};
[[nodiscard]] std::string_view toString(RelaxationOutcome o);

struct RelaxationProof {
  RelaxationOutcome outcome = RelaxationOutcome::NotTried;
  std::string detail;  ///< why not applicable
  EngineStats stats;   ///< the relaxed searches together
};

/// Search the relaxation of each order's instance (no waypoint layers) for a plan of integer
/// model cost below `costBelow` (none: any plan), depth first, within `limits`' time, node and
/// fail limits.
[[nodiscard]] RelaxationProof proveByRelaxation(const std::vector<std::shared_ptr<const cp::ModelInstance>>& orders,
                                                std::optional<int> costBelow, const SearchOptions& limits,
                                                std::uint64_t seed);

}  // namespace redplan::search
