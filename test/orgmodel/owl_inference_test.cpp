// SPDX-License-Identifier: BSD-3-Clause
// The inferred tables of reference moreorg.md §1.5 on the bundled TransTerrA model (agent
// resources, transport limits, data values, flattened functionality requirements), hierarchy
// facts, failure models, interface compatibility; the vrp model and the frozen 2018 paper model.
#include <doctest/doctest.h>

#include <map>
#include <string>

#include "orgmodel/loader.hpp"
#include "orgmodel/vocabulary.hpp"
#include "test_paths.hpp"

using namespace redplan::orgmodel;

namespace {

const std::string kTT = "http://www.rock-robotics.org/2015/12/projects/TransTerrA#";

Catalog bundledCatalog() { return Catalog{{redplan::test::kMissionsDir / "orgmodels" / "owl"}, {}}; }

const OrganizationModel& transterra() {
  static const auto model = [] {
    auto r = loadOrganizationModel("http://www.rock-robotics.org/2015/12/projects/TransTerrA", bundledCatalog());
    INFO(r.diagnostics.format());
    REQUIRE(r.model);
    return r.model;
  }();
  return *model;
}

using Counts = std::map<std::string, std::uint32_t>;

/// Short names -> full om-schema IRIs (BulkyAgent lives in the TransTerrA namespace).
Counts iris(std::initializer_list<std::pair<const char*, std::uint32_t>> entries) {
  Counts out;
  for (const auto& [name, n] : entries)
    out[std::string(name) == "BulkyAgent" ? kTT + name : vocab::schema(name)] = n;
  return out;
}

}  // namespace

TEST_SUITE("orgmodel") {
  TEST_CASE("owl inference: TransTerrA agent types are exactly the nine robots and payloads") {
    const auto& m = transterra();
    std::set<std::string> names;
    for (const auto& [iri, a] : m.agentTypes) names.insert(m.shortName(iri));
    CHECK(names == std::set<std::string>{"BaseCamp", "CREX", "CoyoteIII", "Payload", "PayloadBattery",
                                         "PayloadCamera", "PayloadSoilSampler", "Sherpa", "SherpaTT"});
    CHECK(m.iri == "http://www.rock-robotics.org/2015/12/projects/TransTerrA");
    CHECK(m.imports.size() == 8);  // six robots, om-schema, om-base
  }

  TEST_CASE("owl inference: agent resources are own plus inherited has max cardinalities") {
    const auto& m = transterra();
    const auto sherpa = iris({{"Camera", 2}, {"EmiActive", 2}, {"EmiPassive", 4}, {"ForceTorqueSensor", 1},
                              {"Locomotion", 1}, {"Manipulation", 1}, {"Manipulator", 1}, {"Mapping", 1},
                              {"MotionPlanning", 1}, {"PowerSource", 1}, {"SelfLocalization", 1}});
    CHECK(m.agentTypes.at(vocab::schema("Sherpa")).resources == sherpa);
    CHECK(m.agentTypes.at(vocab::schema("SherpaTT")).resources == sherpa);
    CHECK(m.agentTypes.at(vocab::schema("CREX")).resources ==
          iris({{"Camera", 1}, {"EmiPassive", 1}, {"LaserScanner", 1}, {"Locomotion", 1}, {"Mapping", 1},
                {"MotionPlanning", 1}, {"PowerSource", 1}, {"SelfLocalization", 1}}));
    CHECK(m.agentTypes.at(vocab::schema("CoyoteIII")).resources ==
          iris({{"Camera", 1}, {"EmiPassive", 2}, {"LaserScanner", 1}, {"Locomotion", 1}, {"Mapping", 1},
                {"MotionPlanning", 1}, {"PowerSource", 1}, {"SelfLocalization", 1}}));
    CHECK(m.agentTypes.at(vocab::schema("BaseCamp")).resources ==
          iris({{"EmiPassive", 6}, {"LogisticHubProvider", 1}}));
    CHECK(m.agentTypes.at(vocab::schema("Payload")).resources == iris({{"EmiActive", 1}, {"EmiPassive", 1}}));
    CHECK(m.agentTypes.at(vocab::schema("PayloadBattery")).resources ==
          iris({{"EmiActive", 1}, {"EmiPassive", 1}, {"PowerSource", 1}}));
    CHECK(m.agentTypes.at(vocab::schema("PayloadCamera")).resources ==
          iris({{"EmiActive", 1}, {"EmiPassive", 1}, {"Camera", 1}}));
    CHECK(m.agentTypes.at(vocab::schema("PayloadSoilSampler")).resources ==
          iris({{"EmiActive", 1}, {"EmiPassive", 1}, {"SoilSampler", 1}}));
  }

  TEST_CASE("owl inference: transport limits per carried class (BulkyAgent <= 2 on Sherpa)") {
    const auto& m = transterra();
    CHECK(m.agentTypes.at(vocab::schema("Sherpa")).transportLimits == iris({{"Actor", 10}, {"BulkyAgent", 2}}));
    CHECK(m.agentTypes.at(vocab::schema("SherpaTT")).transportLimits == iris({{"Actor", 10}, {"BulkyAgent", 2}}));
    CHECK(m.agentTypes.at(vocab::schema("CREX")).transportLimits == iris({{"Actor", 2}, {"BulkyAgent", 0}}));
    CHECK(m.agentTypes.at(vocab::schema("CoyoteIII")).transportLimits == iris({{"Actor", 4}, {"BulkyAgent", 0}}));
    CHECK(m.agentTypes.at(vocab::schema("BaseCamp")).transportLimits == iris({{"Actor", 0}}));
    CHECK(m.agentTypes.at(vocab::schema("Payload")).transportLimits == iris({{"Actor", 0}}));
  }

  TEST_CASE("owl inference: data values of punned individuals (table of moreorg.md 1.5)") {
    const auto& m = transterra();
    struct Row {
      const char* agent;
      double mass, v, tcap, tdemand, psc, volt, power;
    };
    const Row rows[] = {{"Sherpa", 160, 0.5, 10, 1, 10, 48, 120},     {"SherpaTT", 160, 0.5, 10, 1, 10, 48, 120},
                        {"CREX", 27, 0.1, 2, 1, 2.4, 48, 100},        {"CoyoteIII", 15, 0.2, 4, 1, 7, 48, 50},
                        {"Payload", 3, 0, 0, 1, 0, 48, 25},           {"PayloadBattery", 5, 0, 0, 1, 2.4, 48, 0.8},
                        {"PayloadCamera", 4, 0, 0, 1, 0, 48, 50},     {"PayloadSoilSampler", 3.5, 0, 0, 1, 0, 48, 30},
                        {"BaseCamp", 3, -1, 0, 1, 0, 48, 0}};
    for (const auto& r : rows) {
      CAPTURE(r.agent);
      const auto& p = m.agentTypes.at(vocab::schema(r.agent)).properties;
      CHECK(p.at(vocab::kMass) == doctest::Approx(r.mass));
      if (r.v >= 0) CHECK(p.at(vocab::kNominalVelocity) == doctest::Approx(r.v));
      if (r.v < 0) CHECK(p.count(vocab::kNominalVelocity) == 0);  // BaseCamp asserts none
      CHECK(p.at(vocab::kTransportCapacity) == doctest::Approx(r.tcap));
      CHECK(p.at(vocab::kTransportDemand) == doctest::Approx(r.tdemand));
      CHECK(p.at(vocab::kPowerSourceCapacity) == doctest::Approx(r.psc));
      CHECK(p.at(vocab::kSupplyVoltage) == doctest::Approx(r.volt));
      CHECK(p.at(vocab::kNominalPowerConsumption) == doctest::Approx(r.power));
    }
  }

  TEST_CASE("owl inference: flattened requirements of every functionality in moreorg.md 1.5") {
    const auto& m = transterra();
    const auto req = [&](const char* f) { return m.functionalities.at(vocab::schema(f)).requirements; };
    const auto moveTo = iris({{"Locomotion", 1}, {"Mapping", 1}, {"MotionPlanning", 1}, {"PowerSource", 1},
                              {"SelfLocalization", 1}});
    CHECK(req("MoveTo") == moveTo);
    CHECK(req("AutonomousNavigation") == moveTo);  // named equivalence
    CHECK(req("ImageProvider") == iris({{"Camera", 1}, {"PowerSource", 1}}));
    CHECK(req("StereoImageProvider") == iris({{"Camera", 2}, {"PowerSource", 1}}));
    auto lip = moveTo;
    lip[vocab::schema("Camera")] = 1;
    CHECK(req("LocationImageProvider") == lip);
    CHECK(req("EmiPowerProvider") == iris({{"ElectroMechanicalInterface", 1}, {"PowerSource", 1}}));
    auto tp = moveTo;
    tp[vocab::kElectroMechanicalInterface] = 1;
    CHECK(req("TransportProvider") == tp);
    CHECK(req("ManipulationProvider") == iris({{"Manipulation", 1}, {"Manipulator", 1}, {"PowerSource", 1}}));
    CHECK(req("SoilSamplingProvider") == iris({{"Manipulation", 1}, {"Manipulator", 1}, {"PowerSource", 1},
                                               {"ForceTorqueSensor", 1}, {"SoilSampler", 1}}));
    CHECK(req("PayloadLogisticHub") == iris({{"EmiPassive", 1}}));  // upstream quirk kept: see docs
    CHECK(req("LoadAreaProvider") == iris({{"LoadArea", 1}}));
    CHECK(req("LogisticHubProvider").empty());
    CHECK(req("Locomotion").empty());
  }

  TEST_CASE("owl inference: functionalities are Functionality subclasses minus the Service and Capability roots") {
    const auto& m = transterra();
    CHECK(m.functionalities.count(vocab::kFunctionality) == 0);
    CHECK(m.functionalities.count(vocab::schema("Service")) == 0);
    CHECK(m.functionalities.count(vocab::schema("Capability")) == 0);
    for (const auto& [iri, f] : m.functionalities) {
      CAPTURE(iri);
      CHECK(m.isSubClassOf(iri, vocab::kFunctionality));
      CHECK(m.agentTypes.count(iri) == 0);
    }
    CHECK(m.functionalities.count(vocab::kMoveTo) == 1);
    CHECK(m.functionalities.count(vocab::schema("ServiceProvider")) == 1);
  }

  TEST_CASE("owl inference: named subclass closure with equivalences and named conjuncts") {
    const auto& m = transterra();
    const auto sub = [&](const char* a, const char* b) { return m.isSubClassOf(vocab::schema(a), vocab::schema(b)); };
    CHECK(sub("LocationImageProvider", "ImageProvider"));
    CHECK(sub("LocationImageProvider", "MoveTo"));
    CHECK(sub("TransportProvider", "EmiPowerProvider"));
    CHECK(sub("TransportProvider", "MoveTo"));
    CHECK(sub("PayloadLogisticHub", "LogisticHubProvider"));
    CHECK(sub("SoilSamplingProvider", "ManipulationProvider"));
    CHECK(sub("AutonomousNavigation", "MoveTo"));
    CHECK(sub("MoveTo", "AutonomousNavigation"));
    CHECK(sub("Actor", "Agent"));
    CHECK(sub("Agent", "Actor"));
    CHECK(sub("ElectroMechanicalInterface", "ElectricalInterface"));
    CHECK(sub("ElectroMechanicalInterface", "MechanicalInterface"));
    CHECK(sub("EmiActive", "ElectroMechanicalInterface"));
    CHECK(sub("PayloadCamera", "Payload"));
    CHECK(sub("PayloadCamera", "Actor"));
    CHECK(sub("Sherpa", "Resource"));
    CHECK(m.isSubClassOf(vocab::schema("CREX"), kTT + "BulkyAgent"));
    CHECK_FALSE(m.isSubClassOf(vocab::schema("Sherpa"), kTT + "BulkyAgent"));
    CHECK_FALSE(sub("Sherpa", "Functionality"));
    CHECK_FALSE(sub("MoveTo", "LocationImageProvider"));
    CHECK_FALSE(sub("EmiActive", "EmiPassive"));
    CHECK_FALSE(sub("StereoImageProvider", "ImageProvider"));  // structural subsumption not inferred
    CHECK(m.classes.at(vocab::kMoveTo).ancestors.count(vocab::kMoveTo) == 0);
  }

  TEST_CASE("owl inference: class-level failure models and symmetric compatibleWith") {
    const auto& m = transterra();
    const auto& camera = m.failureModels.at(vocab::schema("Camera"));
    CHECK(camera.kind == FailureModel::Kind::Weibull);
    CHECK(camera.eta == doctest::Approx(720000));
    CHECK(camera.beta == doctest::Approx(10));
    const auto& locomotion = m.failureModels.at(vocab::schema("Locomotion"));
    CHECK(locomotion.kind == FailureModel::Kind::Weibull);
    CHECK(locomotion.eta == doctest::Approx(36000));
    CHECK(locomotion.beta == doctest::Approx(1.5));
    const auto& power = m.failureModels.at(vocab::schema("PowerSource"));
    CHECK(power.kind == FailureModel::Kind::Constant);
    CHECK(power.p == doctest::Approx(1e-4));
    CHECK(power.source == vocab::schema("PDF_Constant_Hardware_unfailable"));
    const auto active = vocab::schema("EmiActive"), passive = vocab::schema("EmiPassive");
    CHECK(m.compatible.count({active, passive}) == 1);
    CHECK(m.compatible.count({passive, active}) == 1);
    CHECK(m.compatible.count({active, active}) == 0);
    CHECK(m.compatible.count({passive, passive}) == 0);
    CHECK(m.interfaceBase == vocab::kElectroMechanicalInterface);
  }

  TEST_CASE("owl inference: vrp model (Vehicle moves itself, Commodity chains, Omni compatible with itself)") {
    auto r = loadOrganizationModel("http://www.rock-robotics.org/2017/11/vrp#", bundledCatalog());
    INFO(r.diagnostics.format());
    REQUIRE(r.model);
    const auto& m = *r.model;
    const std::string vrp = "http://www.rock-robotics.org/2017/11/vrp#";
    const auto& vehicle = m.agentTypes.at(vrp + "Vehicle");
    CHECK(vehicle.resources == iris({{"EmiPassive", 1}, {"Locomotion", 1}, {"Mapping", 1}, {"MotionPlanning", 1},
                                     {"PowerSource", 1}, {"SelfLocalization", 1}}));
    CHECK(vehicle.properties.at(vocab::kTransportCapacity) == doctest::Approx(100));  // larger of 0 and 100
    CHECK(m.agentTypes.at(vrp + "Commodity").resources == iris({{"EmiActive", 1}, {"EmiPassive", 1}}));
    CHECK(m.compatible.count({vrp + "Omni", vrp + "Omni"}) == 1);
    bool warned = false;
    for (const auto& d : r.diagnostics.items()) warned = warned || d.message.find("several values") != std::string::npos;
    CHECK(warned);
  }

  TEST_CASE("owl inference: the frozen 2018 paper model keeps the paper's four-resource MoveTo") {
    LoadOptions noImports;
    noImports.resolveImports = false;
    auto r = loadOrganizationModel(
        (redplan::test::kMissionsDir / "orgmodels/owl/paper-2018-organization_model.owl").string(), bundledCatalog(),
        noImports);
    INFO(r.diagnostics.format());
    REQUIRE(r.model);
    const auto& m = *r.model;
    CHECK(m.imports.empty());
    const auto moveTo = iris({{"Localization", 1}, {"Locomotion", 1}, {"Mapping", 1}, {"PowerSource", 1}});
    CHECK(m.functionalities.at(vocab::kMoveTo).requirements == moveTo);
    auto lip = moveTo;
    lip[vocab::schema("Camera")] = 1;  // the paper's five-resource LocationImageProvider table
    CHECK(m.functionalities.at(vocab::schema("LocationImageProvider")).requirements == lip);
    const auto& sherpaTT = m.agentTypes.at(vocab::schema("SherpaTT")).resources;
    CHECK(sherpaTT.at(vocab::schema("Camera")) == 2);
    CHECK(sherpaTT.at(vocab::schema("Localization")) == 1);
    CHECK(m.agentTypes.at(vocab::schema("PayloadBattery")).resources.at(vocab::schema("PowerSource")) == 1);
  }
}
