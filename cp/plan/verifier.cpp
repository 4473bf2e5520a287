// SPDX-License-Identifier: BSD-3-Clause
// The verifier's entry point, the name checks, the time checks (semantics §3.1) and the score
// comparison (§4). Assignment, motion and model-constraint checks live in verify_*.cpp.
#include "cp/plan/verifier.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "cp/plan/verifier_context.hpp"

namespace redplan::cp {

std::string_view toString(ViolationKind kind) {
  switch (kind) {
    case ViolationKind::UnknownName: return "unknown-name";
    case ViolationKind::MissingTime: return "missing-time";
    case ViolationKind::TimeOrigin: return "time-origin";
    case ViolationKind::TemporalRelation: return "temporal-relation";
    case ViolationKind::DurationBound: return "duration";
    case ViolationKind::MinActivity: return "min-activity";
    case ViolationKind::Unsatisfied: return "unsatisfied";
    case ViolationKind::Cardinality: return "cardinality";
    case ViolationKind::FunctionalSupport: return "functional-support";
    case ViolationKind::PropertyBound: return "property-bound";
    case ViolationKind::Presence: return "presence";
    case ViolationKind::UnavailableAgent: return "unavailable-agent";
    case ViolationKind::RouteStart: return "route-start";
    case ViolationKind::RouteOrder: return "route-order";
    case ViolationKind::LegMismatch: return "leg-mismatch";
    case ViolationKind::SelfMobility: return "self-mobility";
    case ViolationKind::TransportCapacity: return "transport-capacity";
    case ViolationKind::ClassLimit: return "class-limit";
    case ViolationKind::Connectivity: return "connectivity";
    case ViolationKind::TravelTime: return "travel-time";
    case ViolationKind::Reconfiguration: return "reconfiguration";
    case ViolationKind::LegPolicy: return "leg-policy";
    case ViolationKind::ModelConstraint: return "model-constraint";
    case ViolationKind::ScoreMismatch: return "score-mismatch";
  }
  return "unknown";
}

std::size_t VerificationReport::count(ViolationKind kind) const {
  return static_cast<std::size_t>(std::count_if(violations.begin(), violations.end(),
                                                [&](const Violation& v) { return v.kind == kind; }));
}

std::string describeRequirement(const Mission& mission, const Requirement& r) {
  const int id = r.fileIds.empty() ? static_cast<int>(r.id.value) : *std::min_element(r.fileIds.begin(), r.fileIds.end());
  return fmt::format("requirement {} at {} [{},{}]", id, mission.location(r.location).name,
                     mission.timepoint(r.from).name, mission.timepoint(r.to).name);
}

namespace detail {

std::string seconds(double t) { return fmt::format("{:g} s", t); }

std::vector<AgentId> VerifyContext::assigned(RequirementId r) const {
  std::vector<AgentId> out;
  const auto* ra = index.assignment(r);
  if (ra == nullptr) return out;
  for (const auto& n : ra->agents) {
    const auto a = index.agent(n);
    if (a.valid() && std::find(out.begin(), out.end(), a) == out.end()) out.push_back(a);
  }
  return out;
}

bool VerifyContext::satisfied(RequirementId r) const {
  const auto* ra = index.assignment(r);
  return ra != nullptr && ra->satisfied;
}

namespace {

void checkNames(const VerifyContext& ctx) {
  const auto& m = ctx.mission;
  std::set<std::string> seen;
  for (const auto& t : ctx.plan.times) {
    if (!m.findTimepoint(t.name).valid()) {
      ctx.add(ViolationKind::UnknownName, fmt::format("timepoint {} is not in the mission", t.name));
    } else if (!seen.insert(t.name).second) {
      ctx.add(ViolationKind::UnknownName, fmt::format("timepoint {} has more than one time", t.name));
    }
  }
  for (const auto& ra : ctx.plan.requirements) {
    if (!m.requirementOfFileId(ra.id).valid()) {
      ctx.add(ViolationKind::UnknownName, fmt::format("requirement {} is not in the mission", ra.id));
    }
    for (const auto& n : ra.agents) {
      if (!ctx.index.agent(n).valid()) {
        ctx.add(ViolationKind::UnknownName, fmt::format("requirement {}: agent {} is not in the mission", ra.id, n));
      }
    }
  }
  std::set<std::string> routed;
  for (const auto& r : ctx.plan.agents) {
    if (!ctx.index.agent(r.agent).valid()) {
      ctx.add(ViolationKind::UnknownName, fmt::format("route of unknown agent {}", r.agent));
    } else if (!routed.insert(r.agent).second) {
      ctx.add(ViolationKind::RouteOrder, fmt::format("agent {} has more than one route", r.agent));
    }
    for (const auto& s : r.stays) {
      if (!m.findLocation(s.location).valid()) {
        ctx.add(ViolationKind::UnknownName, fmt::format("agent {}: location {} is not in the mission", r.agent, s.location));
      }
    }
  }
  for (const auto& leg : ctx.plan.legs) {
    for (const auto* l : {&leg.from, &leg.to}) {
      if (!m.findLocation(*l).valid()) {
        ctx.add(ViolationKind::UnknownName, fmt::format("leg {}->{}: location {} is not in the mission", leg.from, leg.to, *l));
      }
    }
    for (const auto* group : {&leg.carriers, &leg.carried}) {
      for (const auto& n : *group) {
        if (!ctx.index.agent(n).valid()) {
          ctx.add(ViolationKind::UnknownName, fmt::format("leg {}->{}: agent {} is not in the mission", leg.from, leg.to, n));
        }
      }
    }
  }
}

void checkScore(const VerifyContext& ctx, const ScoreBreakdown& s) {
  auto differs = [](double file, double mine) {
    return std::fabs(file - mine) > kScoreTolerance * std::max(1.0, std::fabs(mine));
  };
  const auto& c = ctx.plan.cost;
  auto compare = [&](const char* what, double file, double mine) {
    if (differs(file, mine)) {
      ctx.add(ViolationKind::ScoreMismatch, fmt::format("{}: plan file says {:.9g}, recomputed {:.9g}", what, file, mine));
    }
  };
  if (ctx.plan.costReported) {
    compare("SAT", c.sat, s.sat);
    compare("SAF", c.saf, s.saf);
    compare("E [kWh]", c.energyKwh, s.energyKwh);
    compare("E_max [kWh]", c.eMaxKwh, s.eMaxKwh);
    compare("cost", c.cost, s.cost);
  }
  for (const auto& rs : s.requirements) {
    const auto* ra = ctx.index.assignment(rs.requirement);
    if (ra == nullptr || !rs.satisfied || !ra->reliabilityReported) continue;
    if (differs(ra->reliability, rs.reliability)) {
      ctx.add(ViolationKind::ScoreMismatch,
              fmt::format("{}: reliability in the plan file {:.9g}, recomputed {:.9g}",
                          describeRequirement(ctx.mission, ctx.mission.requirement(rs.requirement)),
                          ra->reliability, rs.reliability));
    }
  }
}

}  // namespace

void checkTimes(const VerifyContext& ctx) {
  const auto& m = ctx.mission;
  std::optional<double> earliest;
  for (const auto& t : m.timepoints()) {
    const auto v = ctx.index.time(t.id);
    if (!v) {
      ctx.add(ViolationKind::MissingTime, fmt::format("timepoint {} has no time", t.name));
      continue;
    }
    if (*v < -kTimeTolerance) {
      ctx.add(ViolationKind::TimeOrigin, fmt::format("timepoint {} at {} is before 0", t.name, seconds(*v)));
    }
    earliest = earliest ? std::min(*earliest, *v) : *v;
  }
  if (earliest && *earliest > kTimeTolerance) {
    ctx.add(ViolationKind::TimeOrigin, fmt::format("earliest timepoint is at {}, expected 0", seconds(*earliest)));
  }
  for (const auto& rel : m.temporalRelations()) {
    const auto a = ctx.index.time(rel.lhs), b = ctx.index.time(rel.rhs);
    if (!a || !b) continue;
    const double d = *b - *a;  // rhs - lhs
    bool ok = true;
    const char* op = "";
    switch (rel.kind) {
      case TemporalRelationKind::Less: ok = d >= 1.0 - kTimeTolerance; op = "<"; break;
      case TemporalRelationKind::LessOrEqual: ok = d >= -kTimeTolerance; op = "<="; break;
      case TemporalRelationKind::Equal: ok = std::fabs(d) <= kTimeTolerance; op = "="; break;
      case TemporalRelationKind::GreaterOrEqual: ok = d <= kTimeTolerance; op = ">="; break;
      case TemporalRelationKind::Greater: ok = d <= -1.0 + kTimeTolerance; op = ">"; break;
      case TemporalRelationKind::Distinct: ok = std::fabs(d) > kTimeTolerance; op = "!="; break;
      case TemporalRelationKind::Universal: ok = true; break;
    }
    if (!ok) {
      ctx.add(ViolationKind::TemporalRelation,
              fmt::format("{} {} {} violated: {} at {}, {} at {}{}", m.timepoint(rel.lhs).name, op,
                          m.timepoint(rel.rhs).name, m.timepoint(rel.lhs).name, seconds(*a),
                          m.timepoint(rel.rhs).name, seconds(*b),
                          (rel.kind == TemporalRelationKind::Less || rel.kind == TemporalRelationKind::Greater)
                              ? " (`<` needs at least 1 s)" : ""));
    }
  }
  for (const auto& dur : m.durations()) {
    const auto a = ctx.index.time(dur.from), b = ctx.index.time(dur.to);
    if (!a || !b) continue;
    const double d = *b - *a;
    const auto& from = m.timepoint(dur.from).name;
    const auto& to = m.timepoint(dur.to).name;
    if (dur.min && d < dur.min->value - kTimeTolerance) {
      ctx.add(ViolationKind::DurationBound, fmt::format("duration({},{}) = {}, at least {} required", from, to,
                                                        seconds(d), seconds(dur.min->value)));
    }
    if (dur.max && d > dur.max->value + kTimeTolerance) {
      ctx.add(ViolationKind::DurationBound, fmt::format("duration({},{}) = {}, at most {} allowed", from, to,
                                                        seconds(d), seconds(dur.max->value)));
    }
  }
  if (ctx.options.minActivitySeconds > 0.0) {
    for (const auto& r : m.requirements()) {
      if (ctx.options.allowPartial && !ctx.satisfied(r.id)) continue;
      const auto a = ctx.index.time(r.from), b = ctx.index.time(r.to);
      if (!a || !b) continue;
      if (*b - *a < ctx.options.minActivitySeconds - kTimeTolerance) {
        ctx.add(ViolationKind::MinActivity, fmt::format("{}: lasts {}, min-activity is {}", describeRequirement(m, r),
                                                        seconds(*b - *a), seconds(ctx.options.minActivitySeconds)));
      }
    }
  }
}

}  // namespace detail

VerificationReport verifyPlan(const Mission& mission, const Plan& plan, const SemanticOptions& options) {
  VerificationReport report;
  detail::VerifyContext ctx{mission, plan, options, PlanIndex(mission, plan), report.violations};
  detail::checkNames(ctx);
  report.score = scorePlan(mission, plan, options);
  if (carriesNoPlan(plan.status)) return report;
  detail::checkTimes(ctx);
  detail::checkAssignments(ctx);
  detail::checkRoutes(ctx);
  detail::checkLegs(ctx);
  detail::checkModelConstraints(ctx);
  detail::checkScore(ctx, report.score);
  return report;
}

}  // namespace redplan::cp
