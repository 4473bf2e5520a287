// SPDX-License-Identifier: BSD-3-Clause
// The option table (one row per option) and the generic operations on it: set from text, range
// checks, printing as TOML. Config-file readers are in config_files.cpp.
#include "search/planner_options.hpp"

#include "cp/mission/mission.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <limits>

namespace redplan::search {
namespace {

constexpr double kIntMax = 1e15;  // large but exactly representable in a double

std::string formatReal(double v) {
  std::string s = fmt::format("{}", v);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // TOML float, not integer
  return s;
}

std::optional<double> parseReal(std::string_view text) {
  double v = 0;
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || ptr != text.data() + text.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<std::int64_t> parseInt(std::string_view text) {
  std::int64_t v = 0;
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || ptr != text.data() + text.size()) return std::nullopt;
  return v;
}

std::optional<bool> parseBool(std::string_view text) {
  if (text == "true" || text == "1" || text == "yes" || text == "on") return true;
  if (text == "false" || text == "0" || text == "no" || text == "off") return false;
  return std::nullopt;
}

struct RowHead {
  std::string name, alias, help, templKey;
};

template <class Ref>
OptionSpec boolOpt(RowHead h, Ref ref) {
  OptionSpec s{h.name, h.alias, OptionKind::Bool, 0, 1, {}, h.help, h.templKey, {}, {}, {}};
  s.get = [ref](const PlannerOptions& o) {
    return std::string(ref(const_cast<PlannerOptions&>(o)) ? "true" : "false");
  };
  s.set = [ref](PlannerOptions& o, std::string_view t) -> std::string {
    auto v = parseBool(t);
    if (!v) return fmt::format("expected true or false, got '{}'", t);
    ref(o) = *v;
    return {};
  };
  s.numeric = [](const PlannerOptions&) -> std::optional<double> { return std::nullopt; };
  return s;
}

template <class Ref>
OptionSpec intOpt(RowHead h, Ref ref, double min, double max) {
  OptionSpec s{h.name, h.alias, OptionKind::Int, min, max, {}, h.help, h.templKey, {}, {}, {}};
  s.get = [ref](const PlannerOptions& o) {
    return fmt::format("{}", ref(const_cast<PlannerOptions&>(o)));
  };
  s.set = [ref](PlannerOptions& o, std::string_view t) -> std::string {
    auto v = parseInt(t);
    if (!v) {
      // Accept an integral real ("2.0" from TOML or XML), nothing else.
      auto r = parseReal(t);
      if (!r || std::floor(*r) != *r || std::fabs(*r) > kIntMax)
        return fmt::format("expected an integer, got '{}'", t);
      v = static_cast<std::int64_t>(*r);
    }
    ref(o) = static_cast<std::remove_reference_t<decltype(ref(o))>>(*v);
    return {};
  };
  s.numeric = [ref](const PlannerOptions& o) -> std::optional<double> {
    return static_cast<double>(ref(const_cast<PlannerOptions&>(o)));
  };
  return s;
}

template <class Ref>
OptionSpec realOpt(RowHead h, Ref ref, double min, double max) {
  OptionSpec s{h.name, h.alias, OptionKind::Real, min, max, {}, h.help, h.templKey, {}, {}, {}};
  s.get = [ref](const PlannerOptions& o) { return formatReal(ref(const_cast<PlannerOptions&>(o))); };
  s.set = [ref](PlannerOptions& o, std::string_view t) -> std::string {
    auto v = parseReal(t);
    if (!v) return fmt::format("expected a number, got '{}'", t);
    ref(o) = *v;
    return {};
  };
  s.numeric = [ref](const PlannerOptions& o) -> std::optional<double> {
    return ref(const_cast<PlannerOptions&>(o));
  };
  return s;
}

template <class Ref>
OptionSpec optionalRealOpt(RowHead h, Ref ref, double min, double max) {
  OptionSpec s{h.name, h.alias, OptionKind::OptionalReal, min, max, {}, h.help, h.templKey, {}, {}, {}};
  s.get = [ref](const PlannerOptions& o) -> std::string {
    const auto& v = ref(const_cast<PlannerOptions&>(o));
    return v ? formatReal(*v) : std::string();
  };
  s.set = [ref](PlannerOptions& o, std::string_view t) -> std::string {
    if (t.empty() || t == "auto") {
      ref(o).reset();
      return {};
    }
    auto v = parseReal(t);
    if (!v) return fmt::format("expected a number or 'auto', got '{}'", t);
    ref(o) = *v;
    return {};
  };
  s.numeric = [ref](const PlannerOptions& o) -> std::optional<double> {
    return ref(const_cast<PlannerOptions&>(o));
  };
  return s;
}

/// An enum option over its {enumerator, name} table; `parse` reads a name (an enum with
/// accepted aliases passes its own parser; by default, the table's names).
template <class Ref, class Table, class Parse>
OptionSpec choiceOpt(RowHead h, Ref ref, const Table& table, Parse parse) {
  const std::vector<std::string> names = namesOf(table);
  OptionSpec s{h.name, h.alias, OptionKind::Choice, 0, 0, names, h.help, h.templKey, {}, {}, {}};
  s.get = [ref, &table](const PlannerOptions& o) { return std::string(nameOf(table, ref(const_cast<PlannerOptions&>(o)))); };
  s.set = [ref, names, parse](PlannerOptions& o, std::string_view t) -> std::string {
    auto v = parse(t);
    if (!v) return fmt::format("expected one of {}, got '{}'", fmt::join(names, "|"), t);
    ref(o) = *v;
    return {};
  };
  s.numeric = [](const PlannerOptions&) -> std::optional<double> { return std::nullopt; };
  return s;
}

template <class Ref, class Table>
OptionSpec choiceOpt(RowHead h, Ref ref, const Table& table) {
  return choiceOpt(h, ref, table, [&table](std::string_view t) { return valueOf(table, t); });
}

template <class Ref>
OptionSpec textOpt(RowHead h, Ref ref) {
  OptionSpec s{h.name, h.alias, OptionKind::Text, 0, 0, {}, h.help, h.templKey, {}, {}, {}};
  s.get = [ref](const PlannerOptions& o) { return ref(const_cast<PlannerOptions&>(o)); };
  s.set = [ref](PlannerOptions& o, std::string_view t) -> std::string {
    ref(o) = std::string(t);
    return {};
  };
  s.numeric = [](const PlannerOptions&) -> std::optional<double> { return std::nullopt; };
  return s;
}

/// The {metric, name} table of model.distance, names from cp/mission's toString.
const std::vector<EnumName<cp::DistanceMetric>>& distanceMetricNames() {
  using M = cp::DistanceMetric;
  static const std::vector<EnumName<M>> table = [] {
    std::vector<EnumName<M>> t;
    for (M m : {M::Auto, M::Euclidean, M::GreatCircle, M::LegacySwappedMercator}) t.push_back({m, cp::toString(m)});
    return t;
  }();
  return table;
}

#define REDPLAN_REF(path) [](PlannerOptions& o) -> auto& { return o.path; }

std::vector<OptionSpec> buildTable() {
  constexpr double kNoMax = kIntMax;
  const std::string so = "search/options/";
  std::vector<OptionSpec> t;
  // search
  t.push_back(choiceOpt({"search.strategy", "strategy", "engine: dfs (first plan), bab, rbs-luby, rbs-geometric, lns", ""},
                        REDPLAN_REF(search.strategy), kStrategyNames));
  t.push_back(realOpt({"search.time-limit", "time-limit", "wall-clock limit in seconds (0 = none)", so + "total_timeout_in_s"},
                      REDPLAN_REF(search.timeLimitSeconds), 0, 1e9));
  t.push_back(intOpt({"search.node-limit", "node-limit", "node limit (0 = none)", ""},
                     REDPLAN_REF(search.nodeLimit), 0, kNoMax));
  t.push_back(intOpt({"search.fail-limit", "fail-limit", "fail limit (0 = none)", ""},
                     REDPLAN_REF(search.failLimit), 0, kNoMax));
  t.push_back(intOpt({"search.threads", "threads", "Gecode worker threads (>1 is not reproducible)", so + "threads"},
                     REDPLAN_REF(search.threads), 1, 256));
  t.push_back(intOpt({"search.restart-scale", "", "fail cutoff scale of the restart sequences", so + "cutoff"},
                     REDPLAN_REF(search.restartScale), 1, kNoMax));
  t.push_back(realOpt({"search.geometric-base", "", "base of the geometric cutoff sequence", ""},
                      REDPLAN_REF(search.geometricBase), 1.01, 100));
  t.push_back(intOpt({"search.nogoods-limit", "", "depth limit of restart nogoods (0 = no nogoods)", so + "nogoods_limit"},
                     REDPLAN_REF(search.nogoodsLimit), 0, 1e6));
  t.push_back(intOpt({"search.commit-distance", "", "recomputation commit distance", so + "computation_distance"},
                     REDPLAN_REF(search.commitDistance), 1, 1e6));
  t.push_back(intOpt({"search.adaptive-distance", "", "adaptive recomputation distance", so + "adaptive_computation_distance"},
                     REDPLAN_REF(search.adaptiveDistance), 1, 1e6));
  t.push_back(realOpt({"search.lns-relax", "", "LNS: probability that a decision is freed", ""},
                      REDPLAN_REF(search.lnsRelaxProbability), 0.01, 1.0));
  t.push_back(intOpt({"search.lns-iteration-fails", "", "LNS: fail limit of one neighbourhood", ""},
                     REDPLAN_REF(search.lnsIterationFails), 1, kNoMax));
  t.push_back(intOpt({"search.lns-proof-every", "", "LNS: a complete run every N neighbourhoods (0 = never)", ""},
                     REDPLAN_REF(search.lnsProofEvery), 0, 1e6));
  t.push_back(intOpt({"search.lns-grow-after", "",
                      "LNS: double the neighbourhood fail limit after N neighbourhoods without improvement (0 = never)", ""},
                     REDPLAN_REF(search.lnsGrowAfter), 0, 1e6));
  t.push_back(intOpt({"search.lns-max-growth", "", "LNS: the neighbourhood fail limit grows to at most this multiple of lns-iteration-fails", ""},
                     REDPLAN_REF(search.lnsMaxGrowth), 1, 1e6));
  t.push_back(realOpt({"search.lns-horizon-slack", "",
                       "LNS: a neighbourhood's horizon is at most (1 + this) times the best plan's (negative: no bound)", ""},
                      REDPLAN_REF(search.lnsHorizonSlack), -1.0, 1e6));
  t.push_back(boolOpt({"search.random-tie-break", "", "break variable-selection ties at random (seeded)", ""},
                      REDPLAN_REF(search.randomTieBreak)));
  t.push_back(boolOpt({"search.payload-affinity", "",
                       "staged branching: a payload is first kept off requirements its carriers do not serve, a carrier "
                       "first goes where a payload fixed to leave its location needs one", ""},
                      REDPLAN_REF(search.payloadAffinity)));
  t.push_back(boolOpt({"search.constructive", "",
                       "lns: the first plan is searched first from a greedy plan built requirement by requirement "
                       "(units of carriers and payloads), then from the root", ""},
                      REDPLAN_REF(search.constructive)));
  t.push_back(intOpt({"search.constructive-fails", "", "lns: fail limit of the first descent from the greedy plan", ""},
                     REDPLAN_REF(search.constructiveFails), 1, 1e9));
  t.push_back(boolOpt({"search.relaxation-proof", "",
                       "where the search ends under a leg restriction, search the carry-free relaxation for a "
                       "cheaper plan (within max(2 s, the search's time) and the limits left); if it has none, the answer is exact (optimal or infeasible)", ""},
                      REDPLAN_REF(search.relaxationProof)));
  t.push_back(choiceOpt({"search.branching", "branching",
                         "branchers: staged (compositions, agents, routes layer by layer), model-default, or "
                         "staged-agent-routes (routes agent by agent, immobile ones from the transport flow)", ""},
                        REDPLAN_REF(search.branching), kBranchingNames));
  t.push_back(textOpt({"search.warm-start", "warm-start",
                       "plan JSON (an earlier --out, or a plan of an earlier version of the mission) whose assignments "
                       "and routes seed the search; the result is never worse than a valid one (empty: none)", ""},
                      REDPLAN_REF(search.warmStartFile)));
  // flow: how the model solves the transport flow (ModelOptions::flow).
  t.push_back(boolOpt({"flow.integral", "", "integral flows (false: LP relaxation only, a bound)", ""},
                      REDPLAN_REF(model.flow.integral)));
  t.push_back(boolOpt({"flow.fast-path", "", "successive shortest paths when exact", ""},
                      REDPLAN_REF(model.flow.allowFastPath)));
  t.push_back(boolOpt({"flow.explain", "", "minimise explanations of infeasible transport (false: first sound set)", ""},
                      REDPLAN_REF(model.flow.explain)));
  t.push_back(intOpt({"flow.max-explanation-solves", "", "cap on MIP re-solves per explanation", ""},
                      REDPLAN_REF(model.flow.maxExplanationSolves), 0, 1e6));
  t.push_back(realOpt({"flow.lp-time-limit", "", "time limit per LP solve in seconds (0 = none)", ""},
                      REDPLAN_REF(model.flow.limits.timeLimitSeconds), 0, 1e9));
  t.push_back(intOpt({"flow.lp-iteration-limit", "", "simplex iterations per LP (0 = none)", ""},
                      REDPLAN_REF(model.flow.limits.iterationLimit), 0, 1e9));
  // model
  const std::string ru = so + "role-usage/";
  t.push_back(intOpt({"model.psi-mobile", "psi-mobile", "extra mobile agents per requirement beyond a minimal composition", ru + "mobile/bound-offset"},
                     REDPLAN_REF(model.psiMobile), 0, 64));
  t.push_back(intOpt({"model.psi-immobile", "psi-immobile", "extra immobile agents per requirement", ru + "immobile/bound-offset"},
                     REDPLAN_REF(model.psiImmobile), 0, 64));
  t.push_back(realOpt({"model.alpha", "", "weight of E / E_max in the cost", ""},
                      REDPLAN_REF(model.semantics.alpha), -1e9, 1e9));
  t.push_back(realOpt({"model.beta", "", "weight of SAT in the cost", ""},
                      REDPLAN_REF(model.semantics.beta), -1e9, 1e9));
  t.push_back(realOpt({"model.epsilon", "", "weight of SAF in the cost", ""},
                      REDPLAN_REF(model.semantics.epsilon), -1e9, 1e9));
  t.push_back(optionalRealOpt({"model.energy-max", "energy-max", "E_max in kWh (empty/auto: derived from the mission)", ""},
                              REDPLAN_REF(model.semantics.eMaxKwh), 1e-9, 1e12));
  t.push_back(boolOpt({"model.allow-partial", "allow-partial", "requirements may be left unsatisfied", ""},
                      REDPLAN_REF(model.semantics.allowPartial)));
  t.push_back(realOpt({"model.min-activity", "", "minimum duration of every requirement in seconds (upstream: 1800)", ""},
                      REDPLAN_REF(model.semantics.minActivitySeconds), 0, 1e9));
  t.push_back(boolOpt({"model.templ-compat", "templ-compat", "upstream readings of minCard/maxCard and min/maxDistinct", ""},
                      REDPLAN_REF(model.semantics.templCompat)));
  t.push_back(choiceOpt({"model.rho", "", "reconfiguration-time formula: paper or upstream", ""},
                        REDPLAN_REF(model.semantics.rho), cp::kRhoVariantNames));
  // Names are cp/mission's (toString); its parser also takes the alias "euclidean".
  t.push_back(choiceOpt({"model.distance", "", "distance metric: auto, cartesian, great-circle, legacy-swapped-mercator", ""},
                        REDPLAN_REF(model.semantics.distance), distanceMetricNames(),
                        [](std::string_view s) { return cp::parseDistanceMetric(std::string(s)); }));
  t.push_back(choiceOpt({"model.flow-check", "flow-check", "transport flow check: off, leaves (once mobile routes are fixed) or lp (also a relaxed flow while they are open)", ""},
                        REDPLAN_REF(model.flowCheck), propagators::kFlowCheckModeNames));
  t.push_back(boolOpt({"model.flow-nogoods", "", "learn nogoods from infeasible transport flows", ""},
                      REDPLAN_REF(model.flowNogoods)));
  t.push_back(boolOpt({"model.symmetry-breaking", "", "lex-order interchangeable agents", ""},
                      REDPLAN_REF(model.symmetryBreaking)));
  t.push_back(boolOpt({"model.agent-sequencing", "",
                       "an agent serving two requirements needs its travel time between them (bound)", ""},
                      REDPLAN_REF(model.agentSequencing)));
  t.push_back(intOpt({"model.agent-sequencing-limit", "",
                      "post agent sequencing only with at most this many (agent, requirement pair) facts (0 = no limit)", ""},
                     REDPLAN_REF(model.agentSequencingLimit), 0, 1e12));
  t.push_back(boolOpt({"model.fleet-bound", "",
                       "bounds from the fleet's size: agents two requirements must share travel between them; energy and SAF bounded per number of used agents", ""},
                      REDPLAN_REF(model.fleetBound)));
  t.push_back(intOpt({"model.horizon-max", "", "upper bound of every timepoint in seconds (0 = derived)", ""},
                     REDPLAN_REF(model.horizonMaxSeconds), 0, 2e9));
  t.push_back(intOpt({"model.safety-resolution", "", "SAF is an integer in [0, this]", ""},
                     REDPLAN_REF(model.safetyResolution), 10, 1e8));
  t.push_back(realOpt({"model.min-safety", "", "restriction SAF >= this (0 = none; 'optimal' then means among such plans)", ""},
                      REDPLAN_REF(model.minSafety), 0, 1));
  t.push_back(realOpt({"model.min-efficacy", "", "restriction SAT >= this (0 = none; 'optimal' then means among such plans)", ""},
                      REDPLAN_REF(model.minEfficacy), 0, 1));
  t.push_back(intOpt({"model.cost-resolution", "", "integer cost units per unit of the real cost", ""},
                     REDPLAN_REF(model.costResolution), 10, 1e8));
  t.push_back(intOpt({"model.max-orders", "",
                      "search every timepoint order the temporal network allows when there are at most this many "
                      "(0: one order only, named as a restriction)", ""},
                     REDPLAN_REF(model.maxOrders), 0, 100000));
  t.push_back(boolOpt({"model.merge-orders", "",
                       "search one order per class of equivalent orders (images of each other under a swap of twin "
                       "requirements; false: every order, for comparison)", ""},
                      REDPLAN_REF(model.mergeOrders)));
  t.push_back(intOpt({"model.waypoints", "",
                      "free layers per gap between timepoints, for several legs per gap (-1: as many as the "
                      "lone-carrier lemma needs, else none)", ""},
                     REDPLAN_REF(model.waypoints), -1, 64));
  t.push_back(intOpt({"model.max-waypoints", "", "at most this many waypoint layers per gap when model.waypoints "
                      "is -1 (above it the leg bound stays a named restriction)", ""},
                     REDPLAN_REF(model.maxWaypoints), 0, 64));
  t.push_back(intOpt({"model.transit-legs", "",
                      "legs may span layers, an agent not needed at a layer being on its way (1 on, 0 off, -1: "
                      "where a lemma needs it to prove exactness)", ""},
                     REDPLAN_REF(model.transitLegs), -1, 1));
  t.push_back(intOpt({"model.max-size", "", "do not post models estimated above this many variables and reified "
                      "arrivals (0 = no limit; docs/design/model.md \"Model size\")", ""},
                     REDPLAN_REF(model.maxModelSize), 0, kNoMax));
  // output
  t.push_back(textOpt({"output.plan-file", "out", "plan JSON, written atomically at the end and after each improvement", ""},
                      REDPLAN_REF(output.planFile)));
  t.push_back(boolOpt({"output.json", "json", "print the final summary as JSON on stdout", ""},
                      REDPLAN_REF(output.json)));
  t.push_back(boolOpt({"output.progress", "", "progress lines on stderr", ""},
                      REDPLAN_REF(output.progress)));
  // seed: the only top-level option; its TOML key is `seed` at the root.
  t.push_back(intOpt({"seed", "seed", "master seed of every random choice", ""},
                     REDPLAN_REF(seed), 0, kNoMax));
  return t;
}

#undef REDPLAN_REF

}  // namespace

const std::vector<OptionSpec>& optionTable() {
  static const std::vector<OptionSpec> table = buildTable();
  return table;
}

const OptionSpec* findOption(std::string_view name) {
  for (const auto& s : optionTable())
    if (s.name == name || (!s.alias.empty() && s.alias == name)) return &s;
  return nullptr;
}

bool applyOption(PlannerOptions& options, std::string_view name, std::string_view text,
                 const SourcePos& pos, Diagnostics& diags) {
  const OptionSpec* spec = findOption(name);
  if (spec == nullptr) {
    diags.error(pos, fmt::format("unknown option '{}'", name));
    return false;
  }
  if (std::string err = spec->set(options, text); !err.empty()) {
    diags.error(pos, fmt::format("option {}: {}", spec->name, err));
    return false;
  }
  return true;
}

void checkOptions(const PlannerOptions& options, Diagnostics& diags, const std::string& origin) {
  SourcePos pos{origin, 0, 0};
  for (const auto& s : optionTable()) {
    auto v = s.numeric(options);
    if (!v) continue;
    if (*v < s.min || *v > s.max)
      diags.error(pos, fmt::format("option {} = {} is outside [{}, {}]", s.name, s.get(options),
                                   s.min, s.max));
  }
  if (options.search.threads > 1 && options.search.strategy == Strategy::Lns)
    diags.warning(pos, "option search.strategy = lns runs its neighbourhoods with search.threads workers");
}

std::string printOptions(const PlannerOptions& options) {
  std::string out = "# redplan options (TOML); every option with its current value\n";
  std::string section;
  // `seed` lives at the root, so it is printed before the first table.
  for (const auto& s : optionTable()) {
    if (s.name.find('.') != std::string::npos) continue;
    out += fmt::format("# {}\n{} = {}\n", s.help, s.name, s.get(options));
  }
  for (const auto& s : optionTable()) {
    auto dot = s.name.find('.');
    if (dot == std::string::npos) continue;
    std::string sec = s.name.substr(0, dot);
    if (sec != section) {
      out += fmt::format("\n[{}]\n", sec);
      section = sec;
    }
    std::string value = s.get(options);
    std::string key = s.name.substr(dot + 1);
    switch (s.kind) {
      case OptionKind::Choice:
      case OptionKind::Text:
        out += fmt::format("# {}\n{} = \"{}\"\n", s.help, key, value);
        break;
      case OptionKind::OptionalReal:
        if (value.empty())
          out += fmt::format("# {}\n{} = \"auto\"\n", s.help, key);
        else
          out += fmt::format("# {}\n{} = {}\n", s.help, key, value);
        break;
      default:
        out += fmt::format("# {}\n{} = {}\n", s.help, key, value);
    }
  }
  return out;
}

std::string_view toString(Strategy s) { return nameOf(kStrategyNames, s); }

std::optional<Strategy> parseStrategy(std::string_view s) { return valueOf(kStrategyNames, s); }

std::uint32_t deriveSeed(std::uint64_t masterSeed, std::uint64_t stream) {
  std::uint64_t z = masterSeed + 0x9e3779b97f4a7c15ULL * (stream + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  auto s = static_cast<std::uint32_t>(z ^ (z >> 32));
  return s == 0 ? 1u : s;  // Gecode::Rnd rejects nothing, but a zero seed reads as "unseeded"
}

}  // namespace redplan::search
