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
inline std::string tinyMissionHead(const std::string& name, int sherpa, int coyote, int payload) {
  static const std::string kSchema = "http://www.rock-robotics.org/2014/01/om-schema#";
  std::string xml = "<?xml version=\"1.0\"?>\n<mission>\n";
  xml += fmt::format("  <name>{}</name>\n", name);
  xml += "  <organization_model>http://www.rock-robotics.org/2015/12/projects/TransTerrA</organization_model>\n  <resources>\n";
  for (const auto& [type, n] : {std::pair<const char*, int>{"SherpaTT", sherpa}, {"CoyoteIII", coyote}, {"Payload", payload}})
    if (n > 0) xml += fmt::format("    <resource><model>{}{}</model><maxCardinality>{}</maxCardinality></resource>\n", kSchema, type, n);
  xml += "  </resources>\n";
  return xml;
}

/// The mission of `seed` (deterministic: std::mt19937 with explicit integer draws).
inline TinyMission generateTinyMission(std::uint32_t seed) {
  static const std::string kSchema = "http://www.rock-robotics.org/2014/01/om-schema#";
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
                         const std::vector<std::pair<std::string, int>>& res) {
    xml += fmt::format("    <requirement id=\"{}\">\n      <spatial-requirement><location><id>{}</id></location></spatial-requirement>\n"
                       "      <temporal-requirement><from>{}</from><to>{}</to></temporal-requirement>\n      <resource-requirement>\n",
                       id, loc, from, to);
    for (const auto& [model, n] : res)
      xml += fmt::format("        <resource><model>{}{}</model><minCardinality>{}</minCardinality></resource>\n", kSchema, model, n);
    xml += "      </resource-requirement>\n    </requirement>\n";
  };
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

}  // namespace redplan::test
