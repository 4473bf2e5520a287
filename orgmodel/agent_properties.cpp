// SPDX-License-Identifier: BSD-3-Clause
// Numeric properties of atomic and composite agents (see agent_properties.hpp).
//
// The composite rules follow the paper, not upstream's facade: upstream takes the max velocity
// over all members and sums velocities in its rule fallback ({Sherpa 2} would move at 1 m/s);
// the paper's agent moves at its transport provider's speed.
#include "orgmodel/agent_properties.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "orgmodel/support.hpp"
#include "orgmodel/vocabulary.hpp"

namespace redplan::orgmodel {

double atomicProperty(const OrganizationModel& model, const Iri& agentType, const Iri& property, double fallback) {
  auto it = model.agentTypes.find(agentType);
  if (it == model.agentTypes.end()) return fallback;
  auto p = it->second.properties.find(property);
  return p == it->second.properties.end() ? fallback : p->second;
}

AgentProperties atomicProperties(const OrganizationModel& model, const Iri& agentType) {
  AgentProperties a;
  a.velocity = atomicProperty(model, agentType, vocab::kNominalVelocity);
  a.transportCapacity = atomicProperty(model, agentType, vocab::kTransportCapacity);
  a.transportDemand = atomicProperty(model, agentType, vocab::kTransportDemand, 1.0);
  a.powerConsumption = atomicProperty(model, agentType, vocab::kNominalPowerConsumption);
  a.powerSourceCapacity = atomicProperty(model, agentType, vocab::kPowerSourceCapacity);
  a.supplyVoltage = atomicProperty(model, agentType, vocab::kSupplyVoltage);
  a.mass = atomicProperty(model, agentType, vocab::kMass);
  a.energyCapacity = a.powerSourceCapacity * a.supplyVoltage;
  return a;
}

bool isTransportProviderType(const OrganizationModel& model, const Iri& agentType) {
  const ModelPool one{{agentType, 1}};
  if (model.functionalities.count(vocab::kTransportProvider))
    return hasFunctionality(model, one, vocab::kTransportProvider);
  return hasFunctionality(model, one, vocab::kMoveTo);
}

AgentProperties compositeProperties(const OrganizationModel& model, const ModelPool& pool) {
  const ModelPool p = compact(pool);
  if (p.size() == 1 && p.begin()->second == 1) return atomicProperties(model, p.begin()->first);
  AgentProperties c;
  c.transportDemand = 0.0;
  double bestTcap = -1.0;
  double providersTcap = 0.0;
  double carriedDemand = 0.0;
  for (const auto& [type, count] : p) {
    const AgentProperties a = atomicProperties(model, type);
    c.transportDemand += count * a.transportDemand;
    c.powerConsumption += count * a.powerConsumption;
    c.powerSourceCapacity += count * a.powerSourceCapacity;
    c.supplyVoltage = std::max(c.supplyVoltage, a.supplyVoltage);
    c.energyCapacity += count * a.energyCapacity;
    c.mass += count * a.mass;
    if (isTransportProviderType(model, type)) {
      providersTcap += count * a.transportCapacity;
      if (a.transportCapacity > bestTcap) {  // ties: first in IRI order
        bestTcap = a.transportCapacity;
        c.velocity = a.velocity;
      }
    } else {
      carriedDemand += count * a.transportDemand;
    }
  }
  c.transportCapacity = providersTcap - carriedDemand;
  return c;
}

double propertyValue(const OrganizationModel& model, const ModelPool& pool, const Iri& property) {
  const AgentProperties c = compositeProperties(model, pool);
  if (property == vocab::kNominalVelocity) return c.velocity;
  if (property == vocab::kTransportCapacity) return c.transportCapacity;
  if (property == vocab::kTransportDemand) return c.transportDemand;
  if (property == vocab::kNominalPowerConsumption) return c.powerConsumption;
  if (property == vocab::kPowerSourceCapacity) return c.powerSourceCapacity;
  if (property == vocab::kSupplyVoltage) return c.supplyVoltage;
  if (property == vocab::kEnergyCapacity) return c.energyCapacity;
  if (property == vocab::kMass) return c.mass;
  double sum = 0.0;
  for (const auto& [type, count] : pool) sum += count * atomicProperty(model, type, property);
  return sum;
}

std::uint32_t transportLimit(const OrganizationModel& model, const Iri& carrier, const Iri& target) {
  const double tcap = atomicProperty(model, carrier, vocab::kTransportCapacity);
  double limit = std::max(0.0, std::floor(tcap + 1e-9));
  auto it = model.agentTypes.find(carrier);
  if (it != model.agentTypes.end()) {
    for (const auto& [cls, n] : it->second.transportLimits)
      if (model.isSubClassOf(target, cls)) limit = std::min(limit, static_cast<double>(n));
  }
  return static_cast<std::uint32_t>(limit);
}

double energyShare(const OrganizationModel& model, const ModelPool& pool, const Iri& memberType) {
  const double total = compositeProperties(model, pool).energyCapacity;
  if (total <= 0.0) return 0.0;
  return atomicProperties(model, memberType).energyCapacity / total;
}

}  // namespace redplan::orgmodel
