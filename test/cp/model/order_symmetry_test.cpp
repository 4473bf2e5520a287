// SPDX-License-Identifier: BSD-3-Clause
// Equivalent timepoint orders (cp/model/order_symmetry.hpp): twin requirements give a symmetry of
// the instance exactly where nothing tells them apart, the canonical key joins an order with its
// images and nothing else, and cp::selectOrders searches one order per class (counts asserted on
// constructed missions).
#include <doctest/doctest.h>

#include <set>
#include <string>

#include <fmt/format.h>

#include "../../search/tiny_mission_generator.hpp"
#include "cp/mission/mission_reader.hpp"
#include "cp/model/order_symmetry.hpp"
#include "cp/model/restrictions.hpp"
#include "cp/model/timepoint_order.hpp"

using namespace redplan;
using namespace redplan::cp;

namespace {

/// One SherpaTT at the depot; visits 1 and 2 ask for it at `site1` / `site2` over [t2,t3] and
/// [t4,t5] after t1; `extra` adds XML constraints.
std::string twoVisits(const std::string& site1, const std::string& site2, const std::string& extra = "",
                      const std::string& what2 = "SherpaTT") {
  std::string xml = test::tinyMissionHead("twins", 1, 0, 0);
  xml += "  <constants>\n    <location><id>depot</id><x>0</x><y>0</y><z>0</z></location>\n"
         "    <location><id>east</id><x>1500</x><y>0</y><z>0</z></location>\n"
         "    <location><id>west</id><x>-1500</x><y>0</y><z>0</z></location>\n"
         "    <location><id>far</id><x>4000</x><y>0</y><z>0</z></location>\n  </constants>\n  <requirements>\n";
  xml += test::tinyRequirement(0, "depot", "t0", "t1", {{"SherpaTT", 1}});
  xml += test::tinyRequirement(1, site1, "t2", "t3", {{"SherpaTT", 1}});
  xml += test::tinyRequirement(2, site2, "t4", "t5", {{what2, 1}});
  xml += "  </requirements>\n  <constraints>\n    <temporal-constraints>\n";
  for (const auto& [a, b] : {std::pair{"t0", "t1"}, {"t1", "t2"}, {"t2", "t3"}, {"t1", "t4"}, {"t4", "t5"}})
    xml += fmt::format("      <lessThan lval=\"{}\" rval=\"{}\"/>\n", a, b);
  return xml + extra + "    </temporal-constraints>\n  </constraints>\n</mission>\n";
}

std::shared_ptr<const ModelInstance> instanceOf(const std::string& xml, bool merge = true) {
  LoadOptions load;
  load.catalog = orgmodel::Catalog::fromEnvironment();
  auto loaded = loadMissionText(xml, "twins.xml", load);
  INFO(loaded.diagnostics.format());
  REQUIRE(loaded.mission);
  ModelOptions options;
  options.mergeOrders = merge;
  auto built = buildModelInstance(loaded.mission, options);
  INFO(built.diagnostics.format());
  REQUIRE(built.instance);
  return built.instance;
}

int tp(const ModelInstance& in, const std::string& name) {
  for (std::size_t t = 0; t < in.timepoints.size(); ++t)
    if (in.timepoints[t] == name) return static_cast<int>(t);
  FAIL("no timepoint " << name);
  return -1;
}

}  // namespace

TEST_SUITE("cp/model") {
TEST_CASE("order symmetry: twin visits at one site swap with their timepoints; the six orders fall into three classes") {
  const auto in = instanceOf(twoVisits("east", "east"));
  const auto gens = twinSymmetries(*in);
  REQUIRE(gens.size() == 1);
  const auto& g = gens[0];
  CHECK(isSymmetry(*in, g));
  CHECK(g.timepoint[static_cast<std::size_t>(tp(*in, "t2"))] == tp(*in, "t4"));
  CHECK(g.timepoint[static_cast<std::size_t>(tp(*in, "t3"))] == tp(*in, "t5"));
  CHECK(g.timepoint[static_cast<std::size_t>(tp(*in, "t1"))] == tp(*in, "t1"));
  // The key: an order and its image share it; of the six interleavings, pairs share one.
  const auto order = timepointOrderOf(*in);
  std::set<std::vector<int>> keys;
  int orders = 0;
  order.forEachExtension([&](const std::vector<int>& classOrder) {
    const auto layers = order.layerOrder(classOrder);
    std::vector<int> image;
    for (int t : layers) image.push_back(g.timepoint[static_cast<std::size_t>(t)]);
    CHECK(canonicalLayerOrder(layers, gens) == canonicalLayerOrder(image, gens));
    keys.insert(canonicalLayerOrder(layers, gens));
    ++orders;
    return true;
  });
  CHECK(orders == 6);
  CHECK(keys.size() == 3);
  // At one site the visits may overlap (one rover serves both): all six admitted, three searched.
  const auto merged = selectOrders(*in, 200);
  CHECK(merged.complete);
  CHECK(merged.orders.size() == 3);
  CHECK(merged.merged == 3);
  const auto all = selectOrders(*instanceOf(twoVisits("east", "east"), false), 200);
  CHECK(all.orders.size() == 6);
  CHECK(all.merged == 0);
}

TEST_CASE("order symmetry: twins at mirrored sites swap the sites too; one rover's two orders are one class") {
  const auto in = instanceOf(twoVisits("east", "west"));
  const auto gens = twinSymmetries(*in);
  REQUIRE(gens.size() == 1);
  std::vector<int> sameLocations(in->locations.size());
  for (std::size_t l = 0; l < sameLocations.size(); ++l) sameLocations[l] = static_cast<int>(l);
  CHECK(gens[0].location != sameLocations);
  // Overlapping visits at two sites need two rovers: occupancyAdmits leaves east-first and west-first.
  const auto s = selectOrders(*in, 200);
  CHECK(s.orders.size() == 1);
  CHECK(s.merged == 1);
  CHECK(selectOrders(*instanceOf(twoVisits("east", "west"), false), 200).orders.size() == 2);
}

TEST_CASE("order symmetry: nothing is merged where something tells the twins apart") {
  // Different distances from the depot.
  CHECK(twinSymmetries(*instanceOf(twoVisits("east", "far"))).empty());
  // Different content.
  CHECK(twinSymmetries(*instanceOf(twoVisits("east", "east", "", "LocationImageProvider"))).empty());
  // A relation that names one twin only, a duration on one twin.
  CHECK(twinSymmetries(*instanceOf(twoVisits("east", "east", "      <lessThan lval=\"t3\" rval=\"t5\"/>\n"))).empty());
  CHECK(twinSymmetries(*instanceOf(twoVisits("east", "east", "      <duration min=\"60\"><from>t2</from><to>t3</to></duration>\n"))).empty());
  // The same duration on both keeps the symmetry.
  CHECK(twinSymmetries(*instanceOf(twoVisits("east", "east",
                                             "      <duration min=\"60\"><from>t2</from><to>t3</to></duration>\n"
                                             "      <duration min=\"60\"><from>t4</from><to>t5</to></duration>\n")))
            .size() == 1);
  // A permutation that is not a symmetry is refused by the check: t2 <-> t4 alone.
  const auto in = instanceOf(twoVisits("east", "east"));
  auto identity = [](std::size_t n) {
    std::vector<int> v(n);
    for (std::size_t i = 0; i < n; ++i) v[i] = static_cast<int>(i);
    return v;
  };
  InstanceSymmetry half{identity(in->timepoints.size()), identity(in->requirements.size()), identity(in->locations.size())};
  std::swap(half.timepoint[static_cast<std::size_t>(tp(*in, "t2"))], half.timepoint[static_cast<std::size_t>(tp(*in, "t4"))]);
  CHECK_FALSE(isSymmetry(*in, half));
  // A chain has one order: nothing to merge.
  const auto chain = instanceOf(twoVisits("east", "east", "      <lessThan lval=\"t3\" rval=\"t4\"/>\n"));
  CHECK(selectOrders(*chain, 200).orders.empty());
}

TEST_CASE("order symmetry: merging brings a mission under model.max-orders") {
  // Six admitted orders, three classes: with max-orders 4 only the merged selection is complete.
  CHECK(selectOrders(*instanceOf(twoVisits("east", "east")), 4).complete);
  CHECK_FALSE(selectOrders(*instanceOf(twoVisits("east", "east"), false), 4).complete);
}
}
