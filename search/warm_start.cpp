// SPDX-License-Identifier: BSD-3-Clause
// Warm start from a hint plan (warm_start.hpp).
#include "search/warm_start.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <set>

#include "cp/plan/plan_json.hpp"

namespace redplan::search {

HintMatch matchHint(const cp::Mission& mission, const cp::Plan& hint) {
  HintMatch m;
  for (const auto& r : hint.requirements) (mission.requirementOfFileId(r.id).valid() ? m.requirements : m.unknownRequirements)++;
  std::set<std::string> available;
  for (const auto& a : mission.agents())
    if (a.available()) available.insert(a.name);
  for (const auto& route : hint.agents) (available.count(route.agent) != 0 ? m.agents : m.unknownAgents)++;
  return m;
}

std::optional<cp::Plan> loadWarmStart(const std::string& file, const cp::Mission& mission, Diagnostics& diags) {
  auto plan = cp::readPlanFile(file, diags);
  if (!plan) return std::nullopt;
  const SourcePos where{file, 0, 0};
  const auto m = matchHint(mission, *plan);
  if (m.requirements == 0 && m.agents == 0) {
    diags.error(where, fmt::format("search.warm-start: the plan names none of the requirements and agents of {}: "
                                   "not a plan of this mission",
                                   mission.sourceFile()));
    return std::nullopt;
  }
  if (m.unknownRequirements > 0 || m.unknownAgents > 0)
    diags.warning(where, fmt::format("search.warm-start: {} requirement(s) and {} agent(s) of the plan are not in the "
                                     "mission; the rest guides the search",
                                     m.unknownRequirements, m.unknownAgents));
  return plan;
}

namespace {
constexpr double kTimeTolerance = 1e-6;

/// Where `route` is at time t: the location of the stay that covers t, or empty while on a leg.
std::string locationAt(const cp::AgentRoute& route, double t) {
  for (const auto& s : route.stays)
    if (s.arrival <= t + kTimeTolerance && (!s.departure || *s.departure >= t - kTimeTolerance)) return s.location;
  return {};
}
}  // namespace

bool postHint(cp::MissionModel& space, const cp::Plan& hint, int level) {
  const auto& in = space.instance();
  std::map<std::string, int> agentOf, locationOf;
  for (int a = 0; a < in.agentCount(); ++a) agentOf[in.agent(a).name] = a;
  for (int l = 0; l < in.locationCount(); ++l) locationOf[in.locations[static_cast<std::size_t>(l)]] = l;
  std::map<int, int> requirementOf;  // plan id -> model index
  for (int r = 0; r < in.requirementCount(); ++r) requirementOf[in.requirement(r).id] = r;

  std::set<int> involved;  // agents the hint assigns to a non-start requirement or moves
  for (const auto& ra : hint.requirements) {
    auto it = requirementOf.find(ra.id);
    if (it == requirementOf.end() || !ra.satisfied || in.requirement(it->second).start) continue;
    const int r = it->second;
    std::set<int> named;
    bool complete = true;  // every agent the hint names is in the model
    for (const auto& n : ra.agents) {
      auto a = agentOf.find(n);
      if (a == agentOf.end()) complete = false;
      else named.insert(a->second);
    }
    involved.insert(named.begin(), named.end());
    for (int a = 0; a < in.agentCount(); ++a) {
      if (named.count(a) != 0) Gecode::rel(space, space.vars.assigned(r, a), Gecode::IRT_EQ, 1);
      else if (level == 1 && complete) Gecode::rel(space, space.vars.assigned(r, a), Gecode::IRT_EQ, 0);
    }
  }
  if (level == 1) {
    for (const auto& route : hint.agents) {
      auto a = agentOf.find(route.agent);
      if (a == agentOf.end() || (route.stays.size() < 2 && involved.count(a->second) == 0)) continue;
      for (int k = 0; k < in.layerCount(); ++k) {
        const int tp = in.layerOrder[static_cast<std::size_t>(k)];
        if (tp >= in.missionTimepointCount()) continue;  // a waypoint layer: no plan time
        const auto t = hint.timeOf(in.timepoints[static_cast<std::size_t>(tp)]);
        if (!t) continue;
        auto l = locationOf.find(locationAt(route, *t));
        if (l != locationOf.end()) Gecode::rel(space, space.vars.position(a->second, k), Gecode::IRT_EQ, l->second);
      }
    }
  }
  return space.status() != Gecode::SS_FAILED;
}

WarmStartResult searchNearHint(cp::MissionModel& root, const cp::Plan& hint, const SearchOptions& options,
                               std::uint64_t seed, const SolutionCallback<cp::MissionModel>& onSolution) {
  WarmStartResult out;
  if (root.status() == Gecode::SS_FAILED) return out;
  SearchOptions so = options;
  so.strategy = Strategy::Bab;  // the best plan of the neighbourhood within the budget
  so.failLimit = kWarmStartFails;
  so.nodeLimit = 0;
  if (options.timeLimitSeconds > 0) so.timeLimitSeconds = options.timeLimitSeconds / 4;
  for (int level = 1; level <= 2 && !out.best; ++level) {
    std::unique_ptr<cp::MissionModel> near(static_cast<cp::MissionModel*>(root.clone()));
    if (!postHint(*near, hint, level)) continue;
    auto r = runEngine<cp::MissionModel>(*near, so, seed, onSolution);
    out.stats.nodes += r.stats.nodes;
    out.stats.fails += r.stats.fails;
    out.stats.propagations += r.stats.propagations;
    out.stats.solutions += r.stats.solutions;
    out.stats.elapsedSeconds += r.stats.elapsedSeconds;
    out.stats.depth = std::max(out.stats.depth, r.stats.depth);
    if (r.stats.timeToFirstSeconds >= 0 && out.stats.timeToFirstSeconds < 0)
      out.stats.timeToFirstSeconds = r.stats.timeToFirstSeconds;
    if (r.best) {
      out.best = std::move(r.best);
      out.level = level;
      out.stats.timeToBestSeconds = out.stats.elapsedSeconds;
    }
  }
  return out;
}

}  // namespace redplan::search
