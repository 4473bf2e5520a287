// SPDX-License-Identifier: BSD-3-Clause
// Generator of tiny partial-order missions with twin requirements (cp/model/order_symmetry.hpp):
// a start requirement at the depot on [t0,t1] naming every agent, two visits with identical
// content over unordered intervals [t2,t3] and [t4,t5] after t1, either at one site or at two
// sites mirrored through the depot (same distance to the depot and to every other site), and
// sometimes a third visit at a site on the mirror axis over [t6,t7], unordered or after one twin
// (which breaks the symmetry: the test then expects nothing merged from that pair).
#pragma once

#include <cstdint>
#include <random>
#include <string>

#include <fmt/format.h>

#include "tiny_mission_generator.hpp"

namespace redplan::test {

/// One generated twin mission and what the generator built into it.
struct TwinMission {
  std::string xml;
  bool sameSite = false;     ///< the twins share a site (else mirrored sites)
  bool third = false;        ///< a third visit on [t6,t7]
  bool symmetric = true;     ///< no constraint tells the twins apart
};

inline TwinMission generateTwinMission(std::uint32_t seed) {
  std::mt19937 rng(seed * 2654435761u + 17u);
  auto draw = [&](int lo, int hi) { return lo + static_cast<int>(rng() % static_cast<std::uint32_t>(hi - lo + 1)); };
  TwinMission out;
  const int sherpa = draw(1, 2), payload = sherpa == 1 ? draw(0, 1) : 0;  // families of exact_enumerator.hpp
  out.sameSite = draw(0, 1) == 0;
  out.third = draw(0, 2) != 0;
  const int x = draw(3, 20) * 100, y = draw(-10, 10) * 100;
  std::string xml = tinyMissionHead(fmt::format("twins-{}", seed), sherpa, 0, payload);
  xml += "  <constants>\n    <location><id>depot</id><x>0</x><y>0</y><z>0</z></location>\n";
  xml += fmt::format("    <location><id>s1</id><x>{}</x><y>{}</y><z>0</z></location>\n", x, y);
  if (!out.sameSite) xml += fmt::format("    <location><id>s2</id><x>{}</x><y>{}</y><z>0</z></location>\n", -x, -y);
  // On the mirror axis (perpendicular to the depot-s1 line through the depot): equally far from
  // both mirrored sites, so the third visit does not tell them apart.
  if (out.third) {
    const int k = draw(1, 4);
    xml += fmt::format("    <location><id>s3</id><x>{}</x><y>{}</y><z>0</z></location>\n", -y * k / 2, x * k / 2);
  }
  xml += "  </constants>\n  <requirements>\n";
  std::vector<std::pair<std::string, int>> start = {{"SherpaTT", sherpa}};
  if (payload) start.push_back({"Payload", payload});
  xml += tinyRequirement(0, "depot", "t0", "t1", start);
  const std::vector<std::pair<std::string, int>> twin =
      draw(0, 1) == 0 ? std::vector<std::pair<std::string, int>>{{"LocationImageProvider", 1}}
                      : std::vector<std::pair<std::string, int>>{{"SherpaTT", 1}};
  xml += tinyRequirement(1, "s1", "t2", "t3", twin);
  xml += tinyRequirement(2, out.sameSite ? "s1" : "s2", "t4", "t5", twin);
  if (out.third) xml += tinyRequirement(3, "s3", "t6", "t7", {{"SherpaTT", 1}});
  xml += "  </requirements>\n  <constraints>\n    <temporal-constraints>\n";
  auto relation = [&](const char* kind, const char* a, const char* b) {
    xml += fmt::format("      <{} lval=\"{}\" rval=\"{}\"/>\n", kind, a, b);
  };
  relation("lessThan", "t0", "t1");
  relation("lessThan", "t1", "t2");
  relation("lessThan", "t1", "t4");
  relation("lessThan", "t2", "t3");
  relation("lessThan", "t4", "t5");
  if (out.third) {
    // Unordered, after both twins, or after the first twin only (asymmetric).
    switch (draw(0, 2)) {
      case 0: relation("lessThan", "t1", "t6"); break;
      case 1: relation("lessThan", "t3", "t6"); relation("lessThan", "t5", "t6"); break;
      default: relation("lessThan", "t3", "t6"); out.symmetric = false; break;
    }
    relation("lessThan", "t6", "t7");
  }
  xml += "    </temporal-constraints>\n  </constraints>\n</mission>\n";
  out.xml = std::move(xml);
  return out;
}

}  // namespace redplan::test
