// SPDX-License-Identifier: BSD-3-Clause
// TemporalNetwork::build (see temporal_network.hpp). The STN runs first because its negative
// cycle is the best explanation for a qualitative cycle too (strict relations are -1 s edges:
// "<" means at least one second earlier, semantics §3); "!=" conflicts are only visible to the
// point algebra and are explained by the equality they contradict.
#include "cp/temporal/temporal_network.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <numeric>

#include "cp/temporal/stn.hpp"

namespace redplan::cp {

namespace {
PointRelation relationOf(TemporalRelationKind k) {
  switch (k) {
    case TemporalRelationKind::Less: return kBefore;
    case TemporalRelationKind::LessOrEqual: return kBefore | kSame;
    case TemporalRelationKind::Equal: return kSame;
    case TemporalRelationKind::GreaterOrEqual: return kSame | kAfter;
    case TemporalRelationKind::Greater: return kAfter;
    case TemporalRelationKind::Distinct: return kBefore | kAfter;
    case TemporalRelationKind::Universal: return kAnyRelation;
  }
  return kAnyRelation;
}

std::string describe(const StnEdge& e) {
  if (e.pos.line > 0) return fmt::format("{} (line {})", e.label, e.pos.line);
  return e.label;
}
}  // namespace

std::size_t TemporalNetwork::fixedPairs() const {
  std::size_t n = 0;
  for (std::size_t a = 0; a < pa_.size(); ++a)
    for (std::size_t b = 0; b < pa_.size(); ++b) {
      const auto r = pa_.relation(a, b);
      if (a != b && (r == kBefore || r == kSame || r == kAfter)) ++n;
    }
  return n;
}

TemporalNetworkResult TemporalNetwork::build(const Mission& mission, const TemporalOptions& options) {
  TemporalNetworkResult out;
  const std::size_t n = mission.timepoints().size();
  auto name = [&](TimepointIndex t) { return mission.timepoint(t).name; };
  PointAlgebraNetwork pa(n);
  SimpleTemporalNetwork stn(n);
  for (const auto& r : mission.temporalRelations()) {
    const auto a = r.lhs.index(), b = r.rhs.index();
    pa.constrain(a, b, relationOf(r.kind));
    const std::string label = r.implied ? fmt::format("{} < {} (interval)", name(r.lhs), name(r.rhs))
                                        : fmt::format("{} {} {}", name(r.lhs), toString(r.kind), name(r.rhs));
    switch (r.kind) {
      case TemporalRelationKind::Less: stn.addLowerBound(a, b, 1.0, label, r.pos); break;
      case TemporalRelationKind::LessOrEqual: stn.addLowerBound(a, b, 0.0, label, r.pos); break;
      case TemporalRelationKind::Greater: stn.addLowerBound(b, a, 1.0, label, r.pos); break;
      case TemporalRelationKind::GreaterOrEqual: stn.addLowerBound(b, a, 0.0, label, r.pos); break;
      case TemporalRelationKind::Equal:
        stn.addLowerBound(a, b, 0.0, label, r.pos);
        stn.addLowerBound(b, a, 0.0, label, r.pos);
        break;
      default: break;  // != and universal are not simple temporal constraints
    }
  }
  for (const auto& d : mission.durations()) {
    if (d.min)
      stn.addLowerBound(d.from.index(), d.to.index(), d.min->value,
                        fmt::format("duration {}..{} >= {} s", name(d.from), name(d.to), d.min->value), d.pos);
    if (d.max)
      stn.addUpperBound(d.from.index(), d.to.index(), d.max->value,
                        fmt::format("duration {}..{} <= {} s", name(d.from), name(d.to), d.max->value), d.pos);
  }
  if (options.minActivity.value > 0)
    for (const auto& req : mission.requirements())
      stn.addLowerBound(req.from.index(), req.to.index(), options.minActivity.value,
                        fmt::format("requirement {} lasts >= {} s (min-activity)", req.fileIds.front(),
                                    options.minActivity.value), req.pos);

  const bool pcOk = pa.closePathConsistency() && pa.consistent();
  // the first timepoint: one that is <= every other one after closure
  TimepointIndex first;
  if (pcOk)
    for (std::size_t t = 0; t < n && !first.valid(); ++t) {
      bool all = true;
      for (std::size_t u = 0; u < n && all; ++u) all = (pa.relation(t, u) & kAfter) == 0;
      if (all) first = TimepointIndex(static_cast<std::int32_t>(t));
    }
  if (first.valid()) stn.anchor(first.index());
  const auto sol = stn.solve();
  if (!sol.consistent) {
    const bool quantitative = std::any_of(sol.negativeCycle.begin(), sol.negativeCycle.end(), [](const StnEdge& e) {
      return e.label.rfind("duration", 0) == 0 || e.label.find("min-activity") != std::string::npos ||
             e.label.find("time 0") != std::string::npos;
    });
    std::string list;
    for (const auto& e : sol.negativeCycle) list += (list.empty() ? "" : ", ") + describe(e);
    SourcePos where;
    // point at the earliest explicit constraint of the cycle (deterministic; requirement
    // intervals only count if the cycle has nothing else)
    for (int pass = 0; pass < 2 && where.line == 0; ++pass)
      for (const auto& e : sol.negativeCycle) {
        const bool implied = e.label.find("(interval)") != std::string::npos;
        if (e.pos.line > 0 && (pass == 1 || !implied) && (where.line == 0 || e.pos.line < where.line)) where = e.pos;
      }
    if (where.file.empty()) where = {mission.sourceFile(), 0, 0};
    out.diagnostics.error(where, quantitative
                                     ? fmt::format("the duration constraints cannot all hold: {} form a cycle", list)
                                     : fmt::format("timepoint cycle: {} order a timepoint before itself", list));
    return out;
  }
  if (!pcOk) {
    // only "!=" can make the point algebra fail when the STN is consistent: name it
    PointAlgebraNetwork eq(n);
    for (const auto& r : mission.temporalRelations())
      if (r.kind != TemporalRelationKind::Distinct) eq.constrain(r.lhs.index(), r.rhs.index(), relationOf(r.kind));
    eq.closePathConsistency();
    for (const auto& r : mission.temporalRelations())
      if (r.kind == TemporalRelationKind::Distinct && eq.relation(r.lhs.index(), r.rhs.index()) == kSame) {
        out.diagnostics.error(r.pos, fmt::format("temporal constraint {} distinct {} contradicts the other constraints, "
                                                 "which force them to be equal", name(r.lhs), name(r.rhs)));
        return out;
      }
    out.diagnostics.error({mission.sourceFile(), 0, 0}, "the qualitative temporal constraints are inconsistent");
    return out;
  }
  const bool minimise = n <= options.minimiseUpTo;
  if (minimise) pa.minimise();
  TemporalNetwork net(std::move(pa));
  net.minimal_ = minimise;
  net.earliest_ = sol.earliest;
  net.latest_ = sol.latest;
  net.first_ = first;
  net.options_ = options;
  net.rank_ = net.pa_.someOrder();
  std::vector<std::size_t> idx(n);
  std::iota(idx.begin(), idx.end(), 0);
  std::stable_sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) {
    if (net.rank_[a] != net.rank_[b]) return net.rank_[a] < net.rank_[b];
    return net.earliest_[a] < net.earliest_[b];
  });
  for (auto i : idx) net.order_.push_back(TimepointIndex(static_cast<std::int32_t>(i)));
  out.network.emplace(std::move(net));
  return out;
}

}  // namespace redplan::cp
