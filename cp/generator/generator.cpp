// SPDX-License-Identifier: BSD-3-Clause
// generateMission: scenario -> schedule -> witness plan -> requirements read off the plan.
//
// Schedule (docs/generator.md "Witness"): timepoints form the chain t0 < t1 < ... ; the start
// requirement holds [t0, t1] at the depot, wave w holds [t(2w+2), t(2w+3)]. Between two waves a
// unit that changes site makes one leg (carrier plus its payloads), departing when the previous
// wave ends (plus the reconfiguration time rho when the unit is first formed at the depot) and
// arriving after the carrier's travel time, rounded up to whole seconds. A wave starts once its
// last unit has arrived (at least 1 s after the previous wave) and lasts its drawn duration. So
// each agent makes at most one leg per timepoint slot, the restriction the solver's layered
// model works under, and the plan is within the solver's search space.
#include "cp/generator/generator.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>

#include "cp/generator/scenario.hpp"
#include "cp/plan/scoring.hpp"
#include "cp/plan/verifier.hpp"
#include "orgmodel/model_queries.hpp"
#include "orgmodel/reconfiguration.hpp"
#include "orgmodel/vocabulary.hpp"

namespace redplan::cp {

namespace {

using generator::Scenario;
using orgmodel::vocab::schema;

/// Functionalities a task may ask for in the --functionalities family, in draw order.
const std::vector<std::string> kTaskFunctionalities = {"LocationImageProvider", "StereoImageProvider", "EmiPowerProvider",
                                                       "TransportProvider", "ManipulationProvider"};

/// The paper mission's lander: the moon family is placed around it.
constexpr double kMoonLatitude = -83.82009, kMoonLongitude = 87.53932;

std::string tp(int i) { return fmt::format("t{}", i); }

MissionSpec::LocationItem location(const generator::SitePosition& site, GeneratorCoordinates coords) {
  MissionSpec::LocationItem l;
  l.name = site.name;
  if (coords == GeneratorCoordinates::Cartesian) {
    l.kind = CoordinateKind::Cartesian;
    l.x = site.x;
    l.y = site.y;
  } else {
    constexpr double deg = 180.0 / std::numbers::pi;
    l.kind = CoordinateKind::LatLong;
    l.radiusName = "moon";
    l.latitude = kMoonLatitude + site.y / kMoonRadius * deg;
    l.longitude = kMoonLongitude + site.x / (kMoonRadius * std::cos(kMoonLatitude / deg)) * deg;
  }
  return l;
}

MissionSpec::ResourceItem resource(const std::string& shortName, int count) {
  MissionSpec::ResourceItem r;
  r.model = schema(shortName);
  r.minCount = count;
  return r;
}

/// The spec without task requirements: pool, locations, start requirement. Task requirements and
/// the timeline are added once the schedule is known.
MissionSpec baseSpec(const GeneratorOptions& o, const Scenario& s, const std::string& modelIri) {
  MissionSpec spec;
  spec.file = o.missionFile;
  spec.name = fmt::format("generated-{}-{}-{}-{}-seed{}", o.mobile, o.payloads, o.sites, o.requirements, o.seed);
  spec.description = fmt::format(
      "redplan generate --mobile {} --payloads {} --sites {} --requirements {} --seed {} --coords {}{} --concurrency {}",
      o.mobile, o.payloads, o.sites, o.requirements, o.seed,
      o.coordinates == GeneratorCoordinates::Cartesian ? "cartesian" : "moon", o.functionalities ? " --functionalities" : "",
      o.concurrency);
  spec.organizationModel = modelIri;
  for (const auto& [type, n] : s.pool) spec.pool.push_back({schema(type), n, {}});
  for (const auto& site : s.sites) spec.locations.push_back(location(site, o.coordinates));
  MissionSpec::RequirementItem start;
  start.id = 0;
  start.location = "depot";
  start.from = tp(0);
  start.to = tp(1);
  for (const auto& [type, n] : s.pool) start.resources.push_back(resource(type, n));
  spec.requirements.push_back(std::move(start));
  return spec;
}

/// The unit's agents: carrier first, then its payloads.
std::vector<std::string> members(const generator::Unit& u) {
  std::vector<std::string> all{u.carrier};
  all.insert(all.end(), u.payloads.begin(), u.payloads.end());
  return all;
}

/// The resources a task's requirement asks for: the team's mobile types with their counts (or,
/// in the functionalities family, one or two functionalities the team provides), plus the
/// drawn number of payloads.
std::vector<MissionSpec::ResourceItem> taskResources(const GeneratorOptions& o, const Scenario& s,
                                                     const generator::Task& task,
                                                     const orgmodel::OrganizationModel& model, std::mt19937& rng) {
  std::map<std::string, int> mobiles;
  orgmodel::ModelPool team;
  for (int u : task.units) {
    const auto& unit = s.units[static_cast<std::size_t>(u)];
    ++mobiles[unit.carrierType];
    team[schema(unit.carrierType)] += 1;
    if (!unit.payloads.empty()) team[schema("Payload")] += static_cast<std::uint32_t>(unit.payloads.size());
  }
  std::vector<MissionSpec::ResourceItem> out;
  std::vector<std::string> offered;
  if (o.functionalities) {
    for (const auto& f : kTaskFunctionalities)
      if (model.functionalities.count(schema(f)) && orgmodel::hasFunctionality(model, team, schema(f))) offered.push_back(f);
  }
  if (offered.empty()) {
    for (const auto& [type, n] : mobiles) out.push_back(resource(type, n));
  } else {
    const int first = generator::draw(rng, 0, static_cast<int>(offered.size()) - 1);
    out.push_back(resource(offered[static_cast<std::size_t>(first)], 1));
    if (offered.size() > 1 && generator::draw(rng, 0, 1) == 0) {
      const int second = (first + generator::draw(rng, 1, static_cast<int>(offered.size()) - 1)) % static_cast<int>(offered.size());
      out.push_back(resource(offered[static_cast<std::size_t>(second)], 1));
    }
  }
  if (task.payloadsAsked > 0) out.push_back(resource("Payload", task.payloadsAsked));
  return out;
}

/// Routes, legs and times of the scenario (file comment), plus the task requirements.
struct Schedule {
  std::vector<double> times;                       ///< per timepoint t0, t1, ...
  std::map<std::string, AgentRoute> routes;        ///< per agent
  std::vector<Leg> legs;
  std::vector<std::vector<std::string>> teams;     ///< per task requirement (file id - 1): the agents present (the witness assigns a minimal subset)
};

Schedule schedule(const Scenario& s, const Mission& m, const SemanticOptions& sem) {
  Schedule out;
  const auto rho = sem.rho == RhoVariant::Paper ? orgmodel::ReconfigurationParams::paper()
                                                : orgmodel::ReconfigurationParams::upstream();
  for (const auto& a : m.agents()) {
    AgentRoute r;
    r.agent = a.name;
    r.type = m.poolEntry(a.type).type;
    r.stays.push_back({"depot", 0.0, std::nullopt});
    out.routes[a.name] = std::move(r);
  }
  out.times = {0.0, 1.0};
  std::vector<int> at(s.units.size(), 0);            // site index of each unit
  std::vector<bool> formed(s.units.size(), false);   // left the depot as one group already
  for (const auto& wave : s.waves) {
    const double slotStart = out.times.back();
    double ts = slotStart + 1.0;
    for (const auto& task : wave.tasks) {
      std::vector<std::string> team;
      for (int ui : task.units) {
        const auto u = static_cast<std::size_t>(ui);
        const auto& unit = s.units[u];
        const auto group = members(unit);
        team.insert(team.end(), group.begin(), group.end());
        if (at[u] == task.site) continue;
        Leg leg;
        leg.from = s.sites[static_cast<std::size_t>(at[u])].name;
        leg.to = s.sites[static_cast<std::size_t>(task.site)].name;
        leg.departure = slotStart;
        if (!formed[u] && group.size() > 1) {  // formed from one coalition per agent at the depot
          orgmodel::CoalitionStructure singles;
          for (const auto& n : group) singles.push_back({n});
          leg.departure += std::ceil(orgmodel::formationTime({group.begin(), group.end()}, singles, rho).value);
        }
        const auto type = m.findType(schema(unit.carrierType));
        const auto travel = m.travelTime(type, m.findLocation(leg.from), m.findLocation(leg.to)).value;
        leg.arrival = leg.departure + std::ceil(travel);
        leg.carriers = {unit.carrier};
        leg.carried = unit.payloads;
        for (const auto& n : group) {
          auto& stays = out.routes[n].stays;
          stays.back().departure = leg.departure;
          stays.push_back({leg.to, leg.arrival, std::nullopt});
        }
        ts = std::max(ts, leg.arrival);
        out.legs.push_back(std::move(leg));
        at[u] = task.site;
        formed[u] = true;
      }
      out.teams.push_back(std::move(team));
    }
    out.times.push_back(ts);
    out.times.push_back(ts + wave.durationSeconds);
  }
  return out;
}

std::string errorPrefix() { return "redplan generate"; }

/// Whether `agents` meet r's type minima and provide every functionality of r.
bool meets(const Mission& m, const Requirement& r, const std::vector<AgentId>& agents) {
  std::vector<std::uint32_t> counts(m.pool().size(), 0);
  orgmodel::ModelPool pool;
  for (auto a : agents) {
    ++counts[m.agent(a).type.index()];
    pool[m.poolEntry(m.agent(a).type).type] += 1;
  }
  for (std::size_t t = 0; t < counts.size(); ++t)
    if (counts[t] < r.minCount[t]) return false;
  for (const auto& f : r.functionalities)
    if (!orgmodel::hasFunctionality(*m.model(), pool, f)) return false;
  return true;
}

/// The team without every agent the requirement can do without, payloads first: an
/// inclusion-minimal assignment, so the witness lies in the solver's default space (psi_m =
/// psi_notm = 0, no agents beyond a minimal composition). Team members that are not assigned
/// still travel with their unit.
std::vector<AgentId> minimalAssignment(const Mission& m, const Requirement& r, std::vector<AgentId> team) {
  for (std::size_t i = team.size(); i-- > 0;) {
    auto without = team;
    without.erase(without.begin() + static_cast<std::ptrdiff_t>(i));
    if (meets(m, r, without)) team = std::move(without);
  }
  return team;
}

}  // namespace

GeneratorResult generateMission(const GeneratorOptions& options,
                                std::shared_ptr<const orgmodel::OrganizationModel> model) {
  GeneratorResult result;
  auto& diags = result.diagnostics;
  const SourcePos here{errorPrefix(), 0, 0};
  auto atLeast = [&](const char* name, int value, int min) {
    if (value < min) diags.error({fmt::format("--{}", name), 0, 0}, fmt::format("must be at least {} (got {})", min, value));
  };
  atLeast("mobile", options.mobile, 1);
  atLeast("payloads", options.payloads, 0);
  atLeast("sites", options.sites, 1);
  atLeast("requirements", options.requirements, 1);
  atLeast("concurrency", options.concurrency, 0);
  const int maxConcurrency = std::min(options.mobile, options.sites);
  if (options.concurrency > maxConcurrency && options.mobile >= 1 && options.sites >= 1)
    diags.error({"--concurrency", 0, 0}, fmt::format("{} exceeds min(--mobile, --sites) = {}: every task of a wave needs its "
                                  "own site and at least one mobile agent", options.concurrency, maxConcurrency));
  if (!model) diags.error(here, "no organisation model");
  for (const char* t : {"SherpaTT", "CoyoteIII", "CREX", "Payload"})
    if (model && !model->agentTypes.count(schema(t)))
      diags.error(here, fmt::format("organisation model {} has no agent type {} (the generator's fleet needs it)",
                                    model->iri, schema(t)));
  if (diags.hasErrors()) return result;

  GeneratorOptions o = options;
  if (o.concurrency == 0) o.concurrency = std::min(o.sites, std::max(1, o.mobile / 2));
  std::mt19937 rng(o.seed);
  const Scenario scenario = generator::drawScenario(o, *model, rng);
  SemanticOptions sem;
  sem.legPolicy = LegPolicy::OnePerTimepointSlot;  // the witness makes one leg per slot (file comment)

  // Distances come from the mission itself, so the witness and the verifier agree on them.
  MissionSpec spec = baseSpec(o, scenario, model->iri);
  auto base = Mission::create(spec, model);
  if (!base.mission) {
    diags.error(here, "internal: the generated pool or locations do not validate:\n" + base.diagnostics.format());
    return result;
  }
  const Schedule plan = schedule(scenario, *base.mission, sem);

  int id = 1, wave = 0;
  for (const auto& w : scenario.waves) {
    const auto from = tp(2 * wave + 2), to = tp(2 * wave + 3);
    for (const auto& task : w.tasks) {
      MissionSpec::RequirementItem r;
      r.id = id++;
      r.location = scenario.sites[static_cast<std::size_t>(task.site)].name;
      r.from = from;
      r.to = to;
      r.resources = taskResources(o, scenario, task, *model, rng);
      spec.requirements.push_back(std::move(r));
    }
    MissionSpec::DurationItem d;
    d.from = from;
    d.to = to;
    d.min = static_cast<double>(w.durationSeconds);
    spec.durations.push_back(std::move(d));
    ++wave;
  }
  for (std::size_t t = 0; t + 1 < plan.times.size(); ++t) spec.relations.push_back({tp(static_cast<int>(t)), tp(static_cast<int>(t + 1)), TemporalRelationKind::Less, {}});
  auto created = Mission::create(spec, model);
  if (!created.mission) {
    diags.error(here, "internal: the generated mission does not validate:\n" + created.diagnostics.format());
    return result;
  }
  const Mission& m = *created.mission;

  Plan witness;
  witness.generator = "redplan generate";
  witness.missionFile = o.missionFile;
  witness.options = sem;
  witness.status = PlanStatus::Feasible;
  for (std::size_t t = 0; t < plan.times.size(); ++t) witness.times.push_back({tp(static_cast<int>(t)), plan.times[t]});
  for (const auto& r : m.requirements()) {
    RequirementAssignment ra;
    ra.id = r.fileIds.front();
    ra.location = m.location(r.location).name;
    ra.from = m.timepoint(r.from).name;
    ra.to = m.timepoint(r.to).name;
    std::set<std::string> names;
    if (r.start) {
      for (const auto& a : m.agents()) names.insert(a.name);
    } else {
      for (int fid : r.fileIds) names.insert(plan.teams[static_cast<std::size_t>(fid - 1)].begin(), plan.teams[static_cast<std::size_t>(fid - 1)].end());
    }
    std::vector<AgentId> ids;
    for (const auto& a : m.agents())
      if (names.count(a.name)) ids.push_back(a.id);
    if (!r.start) ids = minimalAssignment(m, r, std::move(ids));
    for (auto a : ids) ra.agents.push_back(m.agent(a).name);
    ra.reliability = requirementReliability(m, r, ids, plan.times[r.from.index()], plan.times[r.to.index()]);
    witness.requirements.push_back(std::move(ra));
  }
  for (const auto& a : m.agents()) witness.agents.push_back(plan.routes.at(a.name));
  witness.legs = plan.legs;
  const auto score = scorePlan(m, witness, sem);
  witness.cost.cost = score.cost;
  witness.cost.sat = score.sat;
  witness.cost.saf = score.saf;
  witness.cost.energyKwh = score.energyKwh;
  witness.cost.eMaxKwh = score.eMaxKwh;
  const auto report = verifyPlan(m, witness, sem);
  if (!report.valid()) {
    std::string list;
    for (const auto& v : report.violations) list += "\n  " + v.message;
    diags.error(here, "internal: the witness plan violates the mission:" + list);
    return result;
  }
  result.generated = GeneratedMission{std::move(spec), created.mission, std::move(witness)};
  return result;
}

}  // namespace redplan::cp
