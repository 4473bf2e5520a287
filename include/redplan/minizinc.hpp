// SPDX-License-Identifier: BSD-3-Clause
// redplan public API: a mission's model as a self-contained MiniZinc model (docs/embedding.md,
// "redplan export-mzn"): the data of the model instance inline, the constraints of redplan's
// layered model written with the redplan globals of share/minizinc/redplan/redplan.mzn, and the
// cost minimised in the same integer units as redplan's own model. The export covers what
// `redplan solve` searches: every timepoint order it searches (the order is a decision of the
// MiniZinc model) and the waypoint layers its deepening ends with.
#pragma once

#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "common/diagnostic.hpp"
#include "cp/plan/plan.hpp"
#include "redplan/instance.hpp"

namespace redplan {

/// The layered models one MiniZinc model covers: one instance per timepoint order (the same
/// mission data; layer orders and waypoint layers differ), and what they still leave out of
/// semantics §3, named as `redplan solve` names it (cp/model/restrictions.hpp ids).
struct MiniZincExport {
  std::vector<std::shared_ptr<const ModelInstance>> orders;
  std::vector<cp::SearchRestriction> restrictions;
  int waypoints = 0;      ///< waypoint layers per gap (cp/model/waypoints.hpp)
  bool searched = false;  ///< the waypoint count is the one a run of search::solve ended with
};

/// What `redplan solve` would search for `loaded` under `options`: every linear extension of the
/// timepoint order when there are at most options.model.max-orders (else the instance's one,
/// named timepoint-order), each with options.model.waypoints waypoint layers per gap; with the
/// default -1, where the lone-carrier lemma asks solve to deepen, search::solve runs once (BAB,
/// options.search's limits; a line on `progress` if given) and its final count is taken, so the
/// export's optimum is solve's. Otherwise -1 means none, as in solve.
[[nodiscard]] MiniZincExport exportModelOf(const Loaded& loaded, const PlannerOptions& options,
                                           std::ostream* progress = nullptr);

/// The MiniZinc text of `model`, or "" with the reason in `diags` (options the export does not
/// cover: allow-partial).
[[nodiscard]] std::string exportMiniZinc(const MiniZincExport& model, Diagnostics& diags);

/// One instance as it is (its own layer order and waypoint layers).
[[nodiscard]] std::string exportMiniZinc(const ModelInstance& instance, Diagnostics& diags);

}  // namespace redplan
