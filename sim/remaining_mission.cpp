// SPDX-License-Identifier: BSD-3-Clause
// State -> remaining mission (remaining_mission.hpp), and the rest of the plan in its terms.
#include "sim/remaining_mission.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>
#include <set>

#include "cp/plan/plan_index.hpp"
#include "orgmodel/reconfiguration.hpp"

namespace redplan::sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kEps = 1e-9;

// Where an agent is at the moment and when it is next free to leave.
struct Position {
  std::string location;
  double arrivalLeft = 0.0;    // time until it is at `location` (0: already there)
  double departure = kInf;     // next departure from `location`, plan time
  std::size_t stay = 0;        // index of that stay in the route (npos: no route)
};

Position positionAt(const cp::Mission& mission, const cp::AgentRoute* route, AgentId a, double t) {
  if (route == nullptr || route->stays.empty())
    return Position{mission.location(mission.agent(a).start).name, 0.0, kInf, std::string::npos};
  const auto& st = route->stays;
  for (std::size_t i = 0; i < st.size(); ++i) {
    const double dep = st[i].departure.value_or(kInf);
    if (st[i].arrival <= t + kEps && t < dep) return Position{st[i].location, 0.0, dep, i};
    if (i + 1 < st.size() && dep <= t && t < st[i + 1].arrival - kEps)
      return Position{st[i + 1].location, st[i + 1].arrival - t, st[i + 1].departure.value_or(kInf), i + 1};
  }
  return Position{st.back().location, 0.0, kInf, st.size() - 1};
}

bool usesLocations(cp::ModelConstraintKind k) {
  return k == cp::ModelConstraintKind::MinAccess || k == cp::ModelConstraintKind::MaxAccess;
}

}  // namespace

RemainingMission remainingMission(const cp::Mission& mission, const cp::Plan& plan, const ExecutionState& state) {
  const double t = state.time;
  const cp::PlanIndex index(mission, plan);
  const auto& spec = mission.spec();
  RemainingMission out;
  out.origin = t;

  auto unique = [&](std::string name) {
    while (mission.findTimepoint(name).valid()) name += "'";
    return name;
  };
  out.nowName = unique(kNowTimepoint);
  const std::string resumeName = unique(kResumeTimepoint);

  // Timepoints still ahead and the time of each (plan clock).
  std::map<std::string, double> timeOf;
  for (const auto& tp : mission.timepoints()) timeOf[tp.name] = index.time(tp.id).value_or(0.0);
  auto future = [&](const std::string& name) {
    auto it = timeOf.find(name);
    return it != timeOf.end() && it->second > t + kEps;
  };

  // Requirements: kept as written, resumed, or dropped.
  enum class Fate { Drop, Keep, Resume };
  std::vector<Fate> fate(mission.requirements().size(), Fate::Drop);
  for (const auto& r : mission.requirements()) {
    const double ts = index.time(r.from).value_or(0.0), te = index.time(r.to).value_or(0.0);
    Fate f = Fate::Drop;
    if (!r.start && te > t + kEps) f = ts > t + kEps ? Fate::Keep : (state.broken.count(r.id) ? Fate::Drop : Fate::Resume);
    fate[r.id.index()] = f;
    if (f == Fate::Drop) out.dropped.insert(r.id);
  }

  cp::MissionSpec& s = out.spec;
  s.file = spec.file;
  s.name = fmt::format("{} (remainder at {:.0f} s)", spec.name, t);
  s.description = spec.description;
  s.organizationModel = spec.organizationModel;
  s.pool = spec.pool;
  s.overrides = spec.overrides;
  s.locations = spec.locations;

  int nextId = 0;
  std::set<int> keptIds;
  bool resumed = false;
  for (const auto& item : spec.requirements) {
    nextId = std::max(nextId, item.id + 1);
    if (!item.active) continue;
    const auto r = mission.requirementOfFileId(item.id);
    if (!r.valid() || fate[r.index()] == Fate::Drop) continue;
    auto copy = item;
    if (fate[r.index()] == Fate::Resume) {
      copy.from = resumeName;
      resumed = true;
    }
    keptIds.insert(item.id);
    s.requirements.push_back(std::move(copy));
  }

  for (const auto& rel : spec.relations)
    if (future(rel.lhs) && future(rel.rhs)) s.relations.push_back(rel);
  for (const auto& [name, time] : timeOf)
    if (time > t + kEps) s.relations.push_back({out.nowName, name, cp::TemporalRelationKind::LessOrEqual, {}});
  for (const auto& d : spec.durations) {
    if (!future(d.to)) continue;
    if (future(d.from)) {
      s.durations.push_back(d);
      continue;
    }
    // from is past: the bound now counts from replan-now, shortened by the elapsed part
    const double elapsed = t - timeOf[d.from];
    cp::MissionSpec::DurationItem shifted{out.nowName, d.to, std::nullopt, std::nullopt, d.pos};
    if (d.min && *d.min - elapsed > 0.0) shifted.min = *d.min - elapsed;
    if (d.max) shifted.max = std::max(0.0, *d.max - elapsed);
    if (shifted.min || shifted.max) s.durations.push_back(shifted);
  }
  if (resumed) s.durations.push_back({out.nowName, resumeName, 1.0, 1.0, {}});

  for (const auto& c : spec.modelConstraints) {
    if (usesLocations(c.kind)) {
      s.modelConstraints.push_back(c);
      continue;
    }
    auto copy = c;
    copy.references.clear();
    for (const auto& ref : c.references) {
      char* end = nullptr;
      const long id = std::strtol(ref.c_str(), &end, 10);
      if (end != ref.c_str() && keptIds.count(static_cast<int>(id))) copy.references.push_back(ref);
    }
    if (!copy.references.empty()) s.modelConstraints.push_back(std::move(copy));
  }

  // Agents: at each location, one start requirement for the agents that are there on their own
  // and one marked <start-coalition/> per group that arrived (or is arriving) on one leg: such a
  // group is still docked, and leaving together costs it no reconfiguration in the plan either.
  struct Placed {
    AgentId agent;
    Position pos;
  };
  // The leg an agent arrived on at stay `k` of its route (-1: its start stay, or no such leg).
  auto arrivalLegOf = [&](const std::string& agent, const cp::AgentRoute* route, std::size_t k) {
    if (route == nullptr || k == 0 || k == std::string::npos || k >= route->stays.size()) return -1;
    const auto& a = route->stays[k - 1];
    const auto& b = route->stays[k];
    for (std::size_t i = 0; i < plan.legs.size(); ++i) {
      const auto& l = plan.legs[i];
      if (l.from != a.location || l.to != b.location || !a.departure || std::abs(l.departure - *a.departure) > 1e-6 ||
          std::abs(l.arrival - b.arrival) > 1e-6)
        continue;
      for (const auto* names : {&l.carriers, &l.carried})
        if (std::find(names->begin(), names->end(), agent) != names->end()) return static_cast<int>(i);
    }
    return -1;
  };
  // Group key per location: an arrival leg (>= 0), a docked start requirement of the plan's
  // mission (< -1), or -1 for agents on their own.
  std::map<std::string, std::map<int, std::vector<Placed>>> byLocation;
  for (const auto& a : mission.agents()) {
    if (!a.available() || state.damaged.count(a.name)) continue;
    const auto* route = index.route(a.id);
    auto p = positionAt(mission, route, a.id, t);
    int key = arrivalLegOf(a.name, route, p.stay);
    if (key < 0 && a.startRequirement.valid() && mission.requirement(a.startRequirement).startCoalition &&
        (p.stay == 0 || p.stay == std::string::npos))
      key = -2 - a.startRequirement.value;
    byLocation[p.location][key].push_back(Placed{a.id, p});
  }
  // A group that leaves together while its reconfiguration is under way at t (it departs less
  // than its rho after t) is treated as docked already, held until its departure: the rest of the
  // docking time stays charged, and no more than that. Groups whose rho fits after t stay apart.
  const orgmodel::ReconfigurationParams rho = plan.options.rho == cp::RhoVariant::Paper
                                                  ? orgmodel::ReconfigurationParams::paper()
                                                  : orgmodel::ReconfigurationParams::upstream();
  std::map<int, double> dockingHold;  // group key -> hold of its start requirement
  for (auto& [loc, groups] : byLocation) {
    std::map<int, std::vector<AgentId>> leaving;  // departure leg -> agents at `loc` on it
    std::map<AgentId, int> keyOf;
    for (const auto& [key, placed] : groups)
      for (const auto& p : placed) {
        keyOf[p.agent] = key;
        const auto* route = index.route(p.agent);
        if (p.pos.arrivalLeft > 0.0 || !std::isfinite(p.pos.departure) || route == nullptr) continue;
        const int leg = arrivalLegOf(mission.agent(p.agent).name, route, p.pos.stay + 1);
        if (leg >= 0) leaving[leg].push_back(p.agent);
      }
    int nextKey = 1 << 30;
    for (const auto& [leg, members] : leaving) {
      if (members.size() < 2) continue;
      orgmodel::Coalition group;
      std::map<int, orgmodel::Coalition> parts;
      int single = std::numeric_limits<int>::min();  // below every key: singletons
      for (const AgentId a : members) {
        const auto& name = mission.agent(a).name;
        group.insert(name);
        parts[keyOf[a] == -1 ? single++ : keyOf[a]].insert(name);
      }
      if (parts.size() < 2) continue;
      orgmodel::CoalitionStructure cs;
      for (const auto& [k, c] : parts) cs.push_back(c);
      const double left = plan.legs[static_cast<std::size_t>(leg)].departure - t;
      if (left >= orgmodel::formationTime(group, cs, rho).value - kEps) continue;
      const int docking = nextKey++;
      dockingHold[docking] = std::max(1.0, left);
      const std::set<AgentId> moving(members.begin(), members.end());
      auto& target = groups[docking];
      for (auto& [key, placed] : groups) {
        if (key == docking) continue;
        for (auto it = placed.begin(); it != placed.end();) {
          if (moving.count(it->agent)) {
            keyOf[it->agent] = docking;
            target.push_back(*it);
            it = placed.erase(it);
          } else {
            ++it;
          }
        }
      }
    }
  }
  // A group of one is on its own.
  for (auto& [loc, groups] : byLocation) {
    for (auto it = groups.begin(); it != groups.end();) {
      if (it->first != -1 && it->second.size() == 1) {
        groups[-1].push_back(it->second.front());
        it = groups.erase(it);
      } else {
        ++it;
      }
    }
  }
  std::map<std::string, double> holdOf;             // start requirement length per end timepoint
  std::map<int, std::vector<AgentId>> startMembers;  // start requirement file id -> plan agents
  std::vector<cp::MissionSpec::RequirementItem> starts;
  for (const auto& loc : spec.locations) {
    auto it = byLocation.find(loc.name);
    if (it == byLocation.end()) continue;
    int docked = 0;
    for (const auto& [key, placed] : it->second) {
      if (placed.empty()) continue;
      double arrive = 0.0, leave = kInf;
      std::map<std::string, std::int64_t> counts;
      for (const auto& p : placed) {
        arrive = std::max(arrive, p.pos.arrivalLeft);
        if (p.pos.arrivalLeft <= 0.0) leave = std::min(leave, p.pos.departure - t);
        counts[mission.poolEntry(mission.agent(p.agent).type).type] += 1;
        startMembers[nextId].push_back(p.agent);
      }
      // held until the last arrival, but never past an agent that is there and leaves earlier;
      // a group docking at t until its departure
      const auto docking = dockingHold.find(key);
      const double hold = docking != dockingHold.end() ? docking->second : std::max(1.0, std::min(arrive, leave));
      const std::string endName =
          unique(kStartEndTimepoint + loc.name + (key == -1 ? std::string() : fmt::format("-docked-{}", ++docked)));
      holdOf[endName] = hold;
      cp::MissionSpec::RequirementItem item;
      item.id = nextId++;
      item.location = loc.name;
      item.from = out.nowName;
      item.to = endName;
      item.startCoalition = key != -1;
      for (const auto& [type, n] : counts) item.resources.push_back({type, n, std::nullopt, {}});
      starts.push_back(std::move(item));
      if (hold > 1.0) s.durations.push_back({out.nowName, endName, hold, std::nullopt, {}});
    }
  }

  // Start requirements first: the solver takes the first timepoint of the file as the layer of
  // the start positions (a mission whose first requirement is not a start one came out
  // infeasible at the root), and a reader expects them there too.
  s.requirements.insert(s.requirements.begin(), std::make_move_iterator(starts.begin()),
                        std::make_move_iterator(starts.end()));
  auto built = cp::Mission::create(s, mission.model(), mission.options());
  out.diagnostics = std::move(built.diagnostics);
  out.mission = built.mission;
  if (!out.mission) return out;
  const auto& rem = *out.mission;

  // Names: agents of one type named by one start requirement are matched in index order.
  std::map<std::pair<std::string, int>, std::vector<AgentId>> oldAt;  // (type, start requirement file id)
  for (const auto& [id, members] : startMembers)
    for (const AgentId a : members) oldAt[{mission.poolEntry(mission.agent(a).type).type, id}].push_back(a);
  std::map<std::string, std::string> newName;  // plan name -> remainder name
  for (const auto& a : rem.agents()) {
    if (!a.available()) continue;
    auto& queue = oldAt[{rem.poolEntry(a.type).type, rem.requirement(a.startRequirement).fileIds.front()}];
    if (queue.empty()) continue;
    const auto& old = mission.agent(queue.front()).name;
    queue.erase(queue.begin());
    out.agentOrigin[a.name] = old;
    newName[old] = a.name;
  }

  // The rest of the plan, in the remainder's names and clock.
  cp::Plan& rest = out.rest;
  rest.generator = "redplan simulate (rest of the plan)";
  rest.missionFile = plan.missionFile;
  rest.options = plan.options;
  rest.status = cp::PlanStatus::Feasible;
  rest.costReported = false;
  for (const auto& tp : rem.timepoints()) {
    double time = 0.0;
    if (tp.name == out.nowName) time = 0.0;
    else if (tp.name == resumeName) time = 1.0;
    else if (auto h = holdOf.find(tp.name); h != holdOf.end()) time = h->second;
    else if (auto it = timeOf.find(tp.name); it != timeOf.end()) time = it->second - t;
    rest.times.push_back({tp.name, time});
  }
  auto rename = [&](const std::vector<std::string>& names) {
    std::vector<std::string> outNames;
    for (const auto& n : names)
      if (auto it = newName.find(n); it != newName.end()) outNames.push_back(it->second);
    return outNames;
  };
  for (const auto& r : rem.requirements()) {
    cp::RequirementAssignment ra;
    ra.id = r.fileIds.front();
    ra.location = rem.location(r.location).name;
    ra.from = rem.timepoint(r.from).name;
    ra.to = rem.timepoint(r.to).name;
    ra.reliabilityReported = false;
    if (r.start) {
      for (const auto& a : rem.agents())
        if (a.available() && a.startRequirement == r.id) ra.agents.push_back(a.name);
    } else {
      const auto old = mission.requirementOfFileId(r.fileIds.front());
      if (const auto* oa = old.valid() ? index.assignment(old) : nullptr) ra.agents = rename(oa->agents);
    }
    rest.requirements.push_back(std::move(ra));
  }
  for (const auto& [old, now] : newName) {
    const auto a = index.agent(old);
    const auto p = positionAt(mission, index.route(a), a, t);
    cp::AgentRoute route;
    route.agent = now;
    route.type = mission.poolEntry(mission.agent(a).type).type;
    cp::Stay first{p.location, 0.0, std::nullopt};
    if (std::isfinite(p.departure)) first.departure = p.departure - t;
    route.stays.push_back(first);
    if (const auto* r = index.route(a); r != nullptr && p.stay != std::string::npos) {
      for (std::size_t i = p.stay + 1; i < r->stays.size(); ++i) {
        cp::Stay st = r->stays[i];
        st.arrival -= t;
        if (st.departure) *st.departure -= t;
        route.stays.push_back(st);
      }
    }
    rest.agents.push_back(std::move(route));
  }
  for (const auto& leg : plan.legs) {
    if (leg.departure < t - kEps) continue;
    cp::Leg l = leg;
    l.departure -= t;
    l.arrival -= t;
    l.carriers = rename(leg.carriers);
    l.carried = rename(leg.carried);
    if (!l.carriers.empty() || !l.carried.empty()) rest.legs.push_back(std::move(l));
  }
  return out;
}

}  // namespace redplan::sim
