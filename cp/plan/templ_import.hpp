// SPDX-License-Identifier: BSD-3-Clause
// Import of an upstream TemPl solution (`final_solution_network.gexf`, templ-solver.md §7.4)
// into the plan format, so that upstream solutions are scored and verified under the same
// semantics as ours. The GEXF is read with pugixml; its attribute values are Boost text-archive
// serialisations, read by a small tokenizer that only relies on the parts that carry meaning
// (location and timepoint of a tuple, the roles per tag).
//
// Upstream solutions carry no times: they are computed the way semantics §3 defines them — the
// earliest times consistent with the mission's relations and durations, the minimum activity
// time, and for every leg its reconfiguration time plus the travel time of its slowest carrier.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "common/diagnostic.hpp"
#include "cp/mission/mission.hpp"
#include "cp/plan/plan.hpp"
#include "cp/plan/semantic_options.hpp"

namespace redplan::cp {

/// One vertex of the upstream solution network.
struct TemplTuple {
  std::string location;                         ///< location id
  std::string timepoint;                        ///< timepoint label
  std::vector<std::string> assigned;            ///< roles tagged "assigned" (upstream names, e.g. Payload_0)
  std::vector<std::string> required;            ///< roles tagged "required"
};

/// One edge of the upstream solution network.
struct TemplEdge {
  std::size_t source = 0;              ///< index into TemplSolution::tuples
  std::size_t target = 0;              ///< index into TemplSolution::tuples
  std::vector<std::string> assigned;   ///< roles travelling / waiting on the edge
};

/// The parsed network; role names map to models through `roleModel`.
struct TemplSolution {
  std::vector<TemplTuple> tuples;                        ///< vertices
  std::vector<TemplEdge> edges;                          ///< edges
  std::vector<std::pair<std::string, std::string>> roleModel;  ///< role name -> model IRI
};

/// Parse a final_solution_network.gexf; nullopt and diagnostics on malformed input.
[[nodiscard]] std::optional<TemplSolution> readTemplSolution(const std::filesystem::path& file, Diagnostics& diags);

/// Turn an upstream solution into a Plan for `mission` under `options` (normally
/// SemanticOptions::upstreamCompatible()); times as described above, A_s = the roles present
/// at l_s over the whole interval (restricted to the roles upstream tagged "required" there, if
/// any), cost recomputed by scoring.hpp. Problems that make a valid plan impossible are left to
/// the verifier; names that cannot be mapped are reported as warnings.
[[nodiscard]] std::optional<Plan> importTemplSolution(const Mission& mission, const TemplSolution& solution,
                                                      const SemanticOptions& options, Diagnostics& diags);

}  // namespace redplan::cp
