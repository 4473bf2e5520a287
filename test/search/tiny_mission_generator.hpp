// SPDX-License-Identifier: BSD-3-Clause
// Generator of tiny random TransTerrA missions (fixed seeds) for the enumeration test: 2-4 agents
// (SherpaTT / CoyoteIII mobile, Payload immobile), 2-3 cartesian locations, a start requirement
// at [t0,t1] naming every agent at the depot, and 1-3 requirements on [t2,t3] at distinct
// locations asking for agent types or a functionality; timepoints form the chain t0<t1<t2<t3.
// Every requirement spans one gap of the chain, so the earliest times of a fixed route and
// assignment are found gap by gap (exhaustive_enumerator.hpp relies on it).
#pragma once

#include <algorithm>
#include <cstdint>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

namespace redplan::test {

/// One generated mission: its XML text and the timepoint names in chain order.
struct TinyMission {
  std::uint32_t seed = 0;             ///< generator seed
  std::string xml;                    ///< mission XML
  std::vector<std::string> timeline;  ///< timepoint names, chain order
};

/// The opening of a generated TransTerrA mission: name, organisation model and the pool.
inline std::string tinyMissionHead(const std::string& name, int sherpa, int coyote, int payload, int baseCamp = 0) {
  static const std::string kSchema = "http://www.rock-robotics.org/2014/01/om-schema#";
  std::string xml = "<?xml version=\"1.0\"?>\n<mission>\n";
  xml += fmt::format("  <name>{}</name>\n", name);
  xml += "  <organization_model>http://www.rock-robotics.org/2015/12/projects/TransTerrA</organization_model>\n  <resources>\n";
  for (const auto& [type, n] : {std::pair<const char*, int>{"SherpaTT", sherpa}, {"CoyoteIII", coyote}, {"Payload", payload},
                                {"BaseCamp", baseCamp}})
    if (n > 0) xml += fmt::format("    <resource><model>{}{}</model><maxCardinality>{}</maxCardinality></resource>\n", kSchema, type, n);
  xml += "  </resources>\n";
  return xml;
}

/// One requirement element: `res` lists (agent type or functionality short name, min count).
inline std::string tinyRequirement(int id, const std::string& loc, const std::string& from, const std::string& to,
                                   const std::vector<std::pair<std::string, int>>& res) {
  static const std::string kSchema = "http://www.rock-robotics.org/2014/01/om-schema#";
  std::string xml = fmt::format("    <requirement id=\"{}\">\n      <spatial-requirement><location><id>{}</id></location></spatial-requirement>\n"
                                "      <temporal-requirement><from>{}</from><to>{}</to></temporal-requirement>\n      <resource-requirement>\n",
                                id, loc, from, to);
  for (const auto& [model, n] : res)
    xml += fmt::format("        <resource><model>{}{}</model><minCardinality>{}</minCardinality></resource>\n", kSchema, model, n);
  return xml + "      </resource-requirement>\n    </requirement>\n";
}

/// The mission of `seed` (deterministic: std::mt19937 with explicit integer draws).
inline TinyMission generateTinyMission(std::uint32_t seed) {
  std::mt19937 rng(seed);
  auto draw = [&](int lo, int hi) { return lo + static_cast<int>(rng() % static_cast<std::uint32_t>(hi - lo + 1)); };

  // Pool: 1-2 SherpaTT, 0-1 CoyoteIII, 0-2 Payload, 2..4 agents in total.
  int sherpa = draw(1, 2), coyote = draw(0, 1), payload = draw(0, 2);
  while (sherpa + coyote + payload > 4) --payload;
  if (sherpa + coyote + payload < 2) ++coyote;
  const int locations = draw(2, 3);
  std::vector<std::string> locNames = {"depot", "a", "b"};
  locNames.resize(static_cast<std::size_t>(locations));

  std::string xml = tinyMissionHead(fmt::format("tiny-{}", seed), sherpa, coyote, payload);
  xml += "  <constants>\n";
  for (int l = 0; l < locations; ++l) {
    const int x = l == 0 ? 0 : draw(2, 20) * 100, y = l == 0 ? 0 : draw(0, 20) * 100;
    xml += fmt::format("    <location><id>{}</id><x>{}</x><y>{}</y><z>0</z></location>\n", locNames[static_cast<std::size_t>(l)], x, y);
  }
  xml += "  </constants>\n  <requirements>\n";
  auto requirement = [&](int id, const std::string& loc, const std::string& from, const std::string& to,
                         const std::vector<std::pair<std::string, int>>& res) { xml += tinyRequirement(id, loc, from, to, res); };
  std::vector<std::pair<std::string, int>> start;
  if (sherpa) start.push_back({"SherpaTT", sherpa});
  if (coyote) start.push_back({"CoyoteIII", coyote});
  if (payload) start.push_back({"Payload", payload});
  requirement(0, "depot", "t0", "t1", start);
  // 1-3 further requirements on [t2,t3], each at its own location (no merging).
  const int extra = draw(1, locations);
  std::vector<int> order(static_cast<std::size_t>(locations));
  for (int l = 0; l < locations; ++l) order[static_cast<std::size_t>(l)] = l;
  std::shuffle(order.begin(), order.end(), rng);
  for (int i = 0; i < extra; ++i) {
    std::vector<std::pair<std::string, int>> res;
    switch (draw(0, 4)) {
      case 0: res = {{"SherpaTT", 1}}; break;
      case 1: if (payload) res = {{"Payload", 1}}; else res = {{"SherpaTT", 1}}; break;
      case 2: res = {{"LocationImageProvider", 1}}; break;
      case 3: if (coyote) res = {{"CoyoteIII", 1}}; else res = {{"LocationImageProvider", 1}}; break;
      default: if (payload) res = {{"Payload", 1}, {"LocationImageProvider", 1}}; else res = {{"SherpaTT", 1}}; break;
    }
    requirement(i + 1, locNames[static_cast<std::size_t>(order[static_cast<std::size_t>(i)])], "t2", "t3", res);
  }
  xml += "  </requirements>\n  <constraints>\n    <temporal-constraints>\n"
         "      <lessThan lval=\"t0\" rval=\"t1\"/>\n      <lessThan lval=\"t1\" rval=\"t2\"/>\n"
         "      <lessThan lval=\"t2\" rval=\"t3\"/>\n    </temporal-constraints>\n  </constraints>\n</mission>\n";
  return {seed, std::move(xml), {"t0", "t1", "t2", "t3"}};
}

/// Family "partial order" (issue 10): a start requirement at the depot on [t0,t1] naming every
/// agent, then 2-3 visits, visit i at its own site on [t(2i), t(2i+1)], each after t1 (`<` or
/// `<=`). Between two visits i < j the generator adds nothing (their order is free), `te_i < ts_j`,
/// `te_i <= ts_j` (equal times allowed) or `ts_i <= ts_j`; with two SherpaTT also `ts_i = ts_j`.
/// Pools: one SherpaTT, two SherpaTT, or one SherpaTT and one Payload (seed % 3), so every
/// mission lies in a family exact_enumerator.hpp is exact for: no constraint pushes a visit's end
/// but its own start. `timeline` is empty: there is no single order.
inline TinyMission generatePartialOrderMission(std::uint32_t seed) {
  std::mt19937 rng(seed * 7919u + 101u);
  auto draw = [&](int lo, int hi) { return lo + static_cast<int>(rng() % static_cast<std::uint32_t>(hi - lo + 1)); };
  const int variant = static_cast<int>(seed % 3);
  const int sherpa = variant == 1 ? 2 : 1, payload = variant == 2 ? 1 : 0;
  const int visits = draw(2, 3);
  std::string xml = tinyMissionHead(fmt::format("partial-order-{}", seed), sherpa, 0, payload);
  xml += "  <constants>\n    <location><id>depot</id><x>0</x><y>0</y><z>0</z></location>\n";
  for (int i = 1; i <= visits; ++i) {
    int x = draw(-20, 20) * 100, y = draw(-20, 20) * 100;
    if (x == 0 && y == 0) x = 100 * i;
    xml += fmt::format("    <location><id>s{}</id><x>{}</x><y>{}</y><z>0</z></location>\n", i, x, y);
  }
  xml += "  </constants>\n  <requirements>\n";
  std::vector<std::pair<std::string, int>> start = {{"SherpaTT", sherpa}};
  if (payload) start.push_back({"Payload", payload});
  xml += tinyRequirement(0, "depot", "t0", "t1", start);
  auto ts = [](int i) { return fmt::format("t{}", 2 * i); };
  auto te = [](int i) { return fmt::format("t{}", 2 * i + 1); };
  for (int i = 1; i <= visits; ++i) {
    std::vector<std::pair<std::string, int>> res;
    if (payload && i == 1) res = {{"Payload", 1}};
    else res = draw(0, 2) == 1 ? std::vector<std::pair<std::string, int>>{{"LocationImageProvider", 1}}
                               : std::vector<std::pair<std::string, int>>{{"SherpaTT", 1}};
    xml += tinyRequirement(i, fmt::format("s{}", i), ts(i), te(i), res);
  }
  xml += "  </requirements>\n  <constraints>\n    <temporal-constraints>\n      <lessThan lval=\"t0\" rval=\"t1\"/>\n";
  auto relation = [&](const char* kind, const std::string& a, const std::string& b) {
    xml += fmt::format("      <{} lval=\"{}\" rval=\"{}\"/>\n", kind, a, b);
  };
  for (int i = 1; i <= visits; ++i) relation(draw(0, 3) == 0 ? "lessOrEqual" : "lessThan", "t1", ts(i));
  for (int i = 1; i <= visits; ++i)
    for (int j = i + 1; j <= visits; ++j) {
      switch (draw(0, 6)) {
        case 3: relation("lessThan", te(i), ts(j)); break;
        case 4: relation("lessOrEqual", te(i), ts(j)); break;
        case 5: relation("lessOrEqual", ts(i), ts(j)); break;
        case 6: if (sherpa == 2) relation("equals", ts(i), ts(j)); break;
        default: break;  // unordered
      }
    }
  xml += "    </temporal-constraints>\n  </constraints>\n</mission>\n";
  return {seed, std::move(xml), {}};
}

/// Family "ferry" (issue 10): one SherpaTT (TransTerrA: at most two BulkyAgents per leg) and 3-4
/// immobile agents (BaseCamps, sometimes one Payload) at the depot on [t0,t1]; a site 300-2000 m
/// away needs 3 or 4 BaseCamps (and sometimes the Payload) on [t2,t3], so the carrier must make
/// two loaded trips within the gap [t1,t2]; sometimes a second site needs the SherpaTT or a
/// BaseCamp on [t4,t5] after t3 (or unordered against [t2,t3]), and sometimes [t2,t3] must last a
/// minimum. Chain missions give their `timeline` (the layered one-leg-per-gap reference,
/// exhaustive_enumerator.hpp, applies to them); unordered ones an empty one.
inline TinyMission generateFerryMission(std::uint32_t seed) {
  std::mt19937 rng(seed * 104729u + 7u);
  auto draw = [&](int lo, int hi) { return lo + static_cast<int>(rng() % static_cast<std::uint32_t>(hi - lo + 1)); };
  const int camps = draw(3, 4), payload = camps == 3 ? draw(0, 1) : 0;
  const int needed = camps == 4 ? draw(3, 4) : 3;
  const int second = draw(0, 2);  // 0: none, 1: the SherpaTT at site b, 2: one BaseCamp at site b
  std::string xml = tinyMissionHead(fmt::format("ferry-{}", seed), 1, 0, payload, camps);
  xml += "  <constants>\n    <location><id>depot</id><x>0</x><y>0</y><z>0</z></location>\n";
  xml += fmt::format("    <location><id>a</id><x>{}</x><y>{}</y><z>0</z></location>\n", draw(3, 20) * 100, draw(-5, 5) * 100);
  if (second) xml += fmt::format("    <location><id>b</id><x>{}</x><y>{}</y><z>0</z></location>\n", draw(-10, 10) * 100, draw(3, 15) * 100);
  xml += "  </constants>\n  <requirements>\n";
  std::vector<std::pair<std::string, int>> start = {{"SherpaTT", 1}, {"BaseCamp", camps}};
  if (payload) start.push_back({"Payload", 1});
  xml += tinyRequirement(0, "depot", "t0", "t1", start);
  std::vector<std::pair<std::string, int>> site = {{"BaseCamp", needed}};
  if (payload) site.push_back({"Payload", 1});
  xml += tinyRequirement(1, "a", "t2", "t3", site);
  if (second == 1) xml += tinyRequirement(2, "b", "t4", "t5", {{"SherpaTT", 1}});
  if (second == 2) xml += tinyRequirement(2, "b", "t4", "t5", {{"BaseCamp", 1}});
  xml += "  </requirements>\n  <constraints>\n    <temporal-constraints>\n";
  std::vector<std::string> timeline = {"t0", "t1", "t2", "t3"};
  if (second) {
    timeline.push_back("t4");
    timeline.push_back("t5");
  }
  // A third of the missions with a second site leave its visit unordered against [t2,t3] (t1 < t4
  // only): no chain then. Drawn from its own generator so the chain missions stay as they were.
  const bool unordered = second && std::mt19937(seed * 31u + 5u)() % 3 == 0;
  for (std::size_t k = 0; k + 1 < timeline.size(); ++k) {
    const bool free = unordered && timeline[k] == "t3";
    xml += fmt::format("      <lessThan lval=\"{}\" rval=\"{}\"/>\n", free ? "t1" : timeline[k], timeline[k + 1]);
  }
  if (draw(0, 2) == 0) xml += fmt::format("      <duration min=\"{}\"><from>t2</from><to>t3</to></duration>\n", draw(1, 10) * 60);
  xml += "    </temporal-constraints>\n  </constraints>\n</mission>\n";
  if (unordered) timeline.clear();
  return {seed, std::move(xml), std::move(timeline)};
}

}  // namespace redplan::test
