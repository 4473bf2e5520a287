// SPDX-License-Identifier: BSD-3-Clause
// An estimate of how big the Gecode model of an instance will be, computed from the instance's
// tables before anything is posted. The layered formulation has one position variable per agent
// and layer, one assignment boolean per requirement and agent, and for every access constraint
// one reified "arrives at l" per agent of its type and layer gap. The converted CVRP missions of
// the corpus (4 800 agents over 480 layers) would need millions of each and take minutes and
// gigabytes just to post; the solve driver refuses such models up front with this estimate
// instead (docs/design/model.md, "Model size").
#pragma once

#include <cstdint>
#include <string>

namespace redplan::cp {

struct ModelInstance;

/// Counts the model would create (no propagation, no search).
struct ModelSize {
  std::int64_t positions = 0;       ///< agents x layers
  std::int64_t assignments = 0;     ///< requirements x agents
  std::int64_t accessArrivals = 0;  ///< reified arrivals of the access constraints
  /// The quantity compared with ModelOptions::maxModelSize.
  [[nodiscard]] std::int64_t total() const { return positions + assignments + accessArrivals; }
};

/// The estimate for `instance` (layered formulation).
[[nodiscard]] ModelSize estimateModelSize(const ModelInstance& instance);

/// One line naming what dominates the estimate, for the refusal message.
[[nodiscard]] std::string describe(const ModelSize& size, const ModelInstance& instance);

}  // namespace redplan::cp
