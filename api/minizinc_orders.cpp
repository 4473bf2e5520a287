// SPDX-License-Identifier: BSD-3-Clause
// exportModelOf: the layered models `redplan solve` searches, for the MiniZinc export. It asks
// the same functions solve asks (timepoint orders, waypoint layers, restrictions, and solve
// itself for the count its waypoint deepening ends with), so the two cannot drift apart.
#include <fmt/format.h>

#include <algorithm>
#include <ostream>

#include "cp/model/restrictions.hpp"
#include "cp/model/timepoint_order.hpp"
#include "cp/model/waypoints.hpp"
#include "redplan/minizinc.hpp"
#include "search/solve.hpp"

namespace redplan {
namespace {

bool named(const std::vector<cp::SearchRestriction>& rs, const std::string& id) {
  return std::any_of(rs.begin(), rs.end(), [&](const cp::SearchRestriction& r) { return r.id == id; });
}

/// The leg entries of solve's answer replace the export's own (solve may have proved them away).
void takeLegRestrictions(std::vector<cp::SearchRestriction>& own, const std::vector<cp::SearchRestriction>& solved) {
  auto leg = [](const cp::SearchRestriction& r) { return r.id == "one-leg-per-gap" || r.id == "legs-per-gap"; };
  own.erase(std::remove_if(own.begin(), own.end(), leg), own.end());
  for (const auto& r : solved)
    if ((leg(r) || r.id == "horizon-cap") && !named(own, r.id)) own.push_back(r);
}

}  // namespace

MiniZincExport exportModelOf(const Loaded& loaded, const PlannerOptions& options, std::ostream* progress) {
  MiniZincExport out;
  if (!loaded.instance) return out;
  // The export writes the layered leg timing (redplan_leg_timing: every leg ends by the next
  // layer), so its restrictions are those of solve with model.transit-legs = 0: where solve's
  // default lets legs span layers (agent clocks), the export names one-leg-per-gap instead.
  std::shared_ptr<const ModelInstance> base = loaded.instance;
  if (base->transitLegs) {
    auto layered = std::make_shared<ModelInstance>(*base);
    layered->transitLegs = false;
    layered->options.transitLegs = 0;
    base = std::move(layered);
  }
  // Timepoint orders: the ones solve searches (cp::selectOrders), else one.
  const cp::TimepointOrder order = cp::timepointOrderOf(*base);
  const cp::OrderSelection selected = cp::selectOrders(*base, options.model.maxOrders);
  std::vector<std::shared_ptr<const ModelInstance>> orders;
  cp::OrderCoverage coverage;
  if (selected.complete) {
    // No admitted order: no plan exists; the first order's model says so (its occupancy fails).
    const auto classOrders = selected.orders.empty() ? std::vector<std::vector<int>>{order.firstExtension()} : selected.orders;
    for (const auto& classOrder : classOrders) {
      auto copy = std::make_shared<ModelInstance>(*base);
      copy->layerOrder = order.layerOrder(classOrder);
      orders.push_back(std::move(copy));
    }
    coverage.allExtensions = true;
    coverage.orders = classOrders;
  } else {
    orders.push_back(base);
  }
  out.restrictions = cp::searchRestrictions(*base, coverage);

  int waypoints = options.model.waypoints;
  if (waypoints < 0) {
    // Solve deepens only where the lone-carrier lemma bounds the legs; its count depends on the
    // plans it finds, so ask it.
    bool loneCarrier = named(out.restrictions, "one-leg-per-gap");
    for (const auto& o : orders) loneCarrier = loneCarrier && cp::loneCarrierWaypoints(*o, 0.0) >= 0;
    waypoints = 0;
    if (loneCarrier && loaded.mission) {
      PlannerOptions so = options;
      so.search.strategy = search::Strategy::Bab;
      so.model.transitLegs = 0;  // the layered model the export writes
      so.search.relaxationProof = false;  // the export names the restrictions of its own model
      if (progress)
        *progress << fmt::format("export-mzn: running redplan's search (bab, time limit {} s) for the waypoint layers "
                                 "its lone-carrier deepening ends with\n", so.search.timeLimitSeconds);
      const auto solved = search::solve(loaded.mission, so);
      waypoints = solved.stats.waypoints;
      takeLegRestrictions(out.restrictions, solved.restrictions);
      out.searched = true;
    }
  } else if (waypoints > 0) {
    for (auto& r : out.restrictions)
      if (r.id == "one-leg-per-gap") {
        r.id = "legs-per-gap";
        r.text = fmt::format("at most {} legs per agent between consecutive timepoints ({} waypoint layers per gap, "
                             "model.waypoints)", waypoints + 1, waypoints);
      }
  }
  out.waypoints = waypoints;
  for (auto& o : orders) {
    o = cp::withWaypoints(o, waypoints);
    if (!named(out.restrictions, "horizon-cap") && !cp::horizonLemmaHolds(*o))
      out.restrictions.push_back(cp::horizonRestriction(*o));
  }
  out.orders = std::move(orders);
  return out;
}

}  // namespace redplan
