// SPDX-License-Identifier: BSD-3-Clause
// Numeric properties of atomic and composite agents (semantics §1, the paper's inference rules):
// atomic values come from the model (with defaults); a composite's velocity is that of its
// transport provider with the largest transport capacity, its remaining transport capacity is
// the providers' capacities minus the transport demand of the members they carry; energy
// capacity is Ah x V. Per-class carrying limits come from hasTransportCapacity restrictions.
#pragma once

#include <cstdint>

#include "orgmodel/agent_pool.hpp"
#include "orgmodel/organization_model.hpp"

namespace redplan::orgmodel {

/// Numeric properties of an agent (atomic or composite).
struct AgentProperties {
  double velocity = 0.0;           ///< nominal velocity [m/s]
  double transportCapacity = 0.0;  ///< (remaining) transport capacity [units]
  double transportDemand = 1.0;    ///< transport demand [units] (default 1 per atomic agent)
  double powerConsumption = 0.0;   ///< nominal power consumption [W]
  double powerSourceCapacity = 0.0;  ///< [Ah] (composite: sum)
  double supplyVoltage = 0.0;      ///< [V] (composite: max)
  double energyCapacity = 0.0;     ///< [Wh] = Ah x V per atomic agent, summed
  double mass = 0.0;               ///< [kg]
};

/// A data property of an atomic type, or `fallback` if the model has no value.
[[nodiscard]] double atomicProperty(const OrganizationModel& model, const Iri& agentType, const Iri& property,
                                    double fallback = 0.0);
/// Properties of one atomic agent of the type (defaults: 0, transportDemand 1).
[[nodiscard]] AgentProperties atomicProperties(const OrganizationModel& model, const Iri& agentType);
/// Whether an atomic type provides transport on its own (supports TransportProvider; in models
/// without that functionality: supports MoveTo).
[[nodiscard]] bool isTransportProviderType(const OrganizationModel& model, const Iri& agentType);
/// Properties of a composite agent: velocity of the transport provider member with max tcap
/// (0 if none), tcap = sum of providers' tcap - sum of the others' tcon, demand = sum of tcon,
/// power/mass/energy/Ah summed, voltage max. A single atomic agent gives atomicProperties.
[[nodiscard]] AgentProperties compositeProperties(const OrganizationModel& model, const ModelPool& pool);
/// Value of a data property for a pool: the named properties above by their rule, any other
/// property as the count-weighted sum of atomic values.
[[nodiscard]] double propertyValue(const OrganizationModel& model, const ModelPool& pool, const Iri& property);
/// How many agents of `target` type one `carrier` can take: min of the carrier's transportCapacity
/// and every hasTransportCapacity limit whose class contains the target (Sherpa: CREX 2, Payload 10).
[[nodiscard]] std::uint32_t transportLimit(const OrganizationModel& model, const Iri& carrier, const Iri& target);
/// Share of one member type's energy capacity in the composite's (0 if the composite has none).
[[nodiscard]] double energyShare(const OrganizationModel& model, const ModelPool& pool, const Iri& memberType);

}  // namespace redplan::orgmodel
