// SPDX-License-Identifier: BSD-3-Clause
// IRIs of the MoreOrg vocabulary that redplan's code refers to by name (om-base v0.4, om-schema v0.21).
#pragma once

#include <string>
#include <string_view>

namespace redplan::orgmodel::vocab {

inline constexpr std::string_view kSchema = "http://www.rock-robotics.org/2014/01/om-schema#";
inline constexpr std::string_view kBase = "http://www.rock-robotics.org/2014/01/om-base#";

/// Full IRI of an om-schema name, e.g. schema("MoveTo").
inline std::string schema(std::string_view local) { return std::string(kSchema) + std::string(local); }

// Classes
inline const std::string kActor = schema("Actor");
inline const std::string kFunctionality = schema("Functionality");
inline const std::string kResource = schema("Resource");
inline const std::string kMoveTo = schema("MoveTo");
inline const std::string kTransportProvider = schema("TransportProvider");
inline const std::string kElectroMechanicalInterface = schema("ElectroMechanicalInterface");
inline const std::string kInterface = schema("Interface");

// Object properties
inline const std::string kHas = schema("has");
inline const std::string kHasTransportCapacity = schema("hasTransportCapacity");
inline const std::string kCompatibleWith = schema("compatibleWith");

// Data properties
inline const std::string kNominalVelocity = schema("nominalVelocity");
inline const std::string kTransportCapacity = schema("transportCapacity");
inline const std::string kTransportDemand = schema("transportDemand");
inline const std::string kNominalPowerConsumption = schema("nominalPowerConsumption");
inline const std::string kPowerSourceCapacity = schema("powerSourceCapacity");
inline const std::string kSupplyVoltage = schema("supplyVoltage");
inline const std::string kMass = schema("mass");
inline const std::string kEnergyCapacity = schema("energyCapacity");

/// Every data property om-schema v0.21 declares (local names). A property name in the om-schema
/// namespace that is not one of these is a typo (`nominalVelocty`), which the TOML reader rejects
/// instead of storing a property nothing reads. The planner itself reads nominalVelocity,
/// transportCapacity, transportDemand, nominalPowerConsumption, powerSourceCapacity,
/// supplyVoltage and mass, plus any property a mission's min/max-property constraint names.
inline constexpr std::string_view kSchemaDataProperties[] = {
    "comparesTo", "degreeOfFreedoms", "energyCapacity", "energyProperty", "equals", "factorValue",
    "geometricProperty", "greaterOrEqual", "greaterThan", "lessOrEqual", "lessThan", "locomotionProperty",
    "manipulationProperty", "mass", "maxAcceleration", "maxEnergyCapacity", "maxHeight", "maxLength",
    "maxPayloadMass", "maxPickingHeight", "maxVelocity", "maxWidth", "minAcceleration", "minHeight",
    "minLength", "minPickingHeight", "minVelocity", "minWidth", "nominalAcceleration", "nominalHeight",
    "nominalLength", "nominalPowerConsumption", "nominalVelocity", "nominalWidth", "physicalProperty",
    "positionalAccuracy", "powerSourceCapacity", "reliability", "safetyProperty", "supplyVoltage",
    "suspensionType", "transportCapacity", "transportDemand", "transportProperty",
};

}  // namespace redplan::orgmodel::vocab
