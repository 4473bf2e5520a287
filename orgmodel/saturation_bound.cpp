// SPDX-License-Identifier: BSD-3-Clause
// Functional saturation bounds and property-constraint scaling (see saturation_bound.hpp).
#include "orgmodel/saturation_bound.hpp"

#include <algorithm>
#include <cmath>

#include "orgmodel/agent_properties.hpp"
#include "orgmodel/support.hpp"

namespace redplan::orgmodel {

std::uint32_t saturationBound(const OrganizationModel& model, const Iri& functionality, const Iri& agentType) {
  const ModelPool one{{agentType, 1}};
  std::uint32_t bound = 0;
  for (const auto& [cls, req] : requirementOf(model, functionality)) {
    const std::uint32_t avail = availability(model, one, cls);
    if (avail == 0 || req == 0) continue;  // m does not contribute to this class
    bound = std::max(bound, (req + avail - 1) / avail);
  }
  return bound;
}

ModelPool saturationBound(const OrganizationModel& model, const std::set<Iri>& functionalities, const ModelPool& pool) {
  ModelPool out;
  for (const auto& [type, count] : pool) {
    if (count == 0) continue;
    std::uint32_t b = 0;
    for (const auto& f : functionalities) b = std::max(b, saturationBound(model, f, type));
    b = std::min(b, count);
    if (b > 0) out.emplace(type, b);
  }
  return out;
}

std::optional<ValueInterval> mergeConstraints(const std::vector<PropertyConstraint>& constraints) {
  ValueInterval iv;
  for (const auto& c : constraints) {
    switch (c.op) {
      case PropertyConstraint::Op::Equal:
        iv.lo = std::max(iv.lo, c.value);
        iv.hi = std::min(iv.hi, c.value);
        break;
      case PropertyConstraint::Op::Less:
      case PropertyConstraint::Op::LessEqual: iv.hi = std::min(iv.hi, c.value); break;
      case PropertyConstraint::Op::Greater:
      case PropertyConstraint::Op::GreaterEqual: iv.lo = std::max(iv.lo, c.value); break;
    }
  }
  iv.lo = std::max(iv.lo, 0.0);
  if (iv.lo > iv.hi) return std::nullopt;
  return iv;
}

std::uint32_t scalingFactor(const OrganizationModel& model, const ModelPool& pool, const ConstrainedFunctionality& cf) {
  std::map<Iri, std::vector<PropertyConstraint>> byProperty;
  for (const auto& c : cf.constraints) byProperty[c.property].push_back(c);
  std::uint32_t factor = 1;
  for (const auto& [property, list] : byProperty) {
    const auto iv = mergeConstraints(list);
    if (!iv) return 0;
    const double v = propertyValue(model, pool, property);
    std::uint32_t k = 1;
    if (v < iv->lo) {
      if (v <= 0.0) return 0;  // no number of copies reaches the lower bound
      const double need = std::ceil(iv->lo / v - 1e-9);
      if (need > 1e6) return 0;
      k = static_cast<std::uint32_t>(need);
    }
    if (k * v > iv->hi + 1e-9) return 0;
    factor = std::max(factor, k);
  }
  return factor;
}

ModelPool saturationBound(const OrganizationModel& model, const std::vector<ConstrainedFunctionality>& functionalities,
                          const ModelPool& pool) {
  ModelPool out;
  for (const auto& [type, count] : pool) {
    if (count == 0) continue;
    std::uint32_t best = 0;
    for (const auto& cf : functionalities) {
      const std::uint32_t b = saturationBound(model, cf.functionality, type);
      if (b == 0) continue;
      std::uint32_t k = 1;
      if (!cf.constraints.empty()) k = scalingFactor(model, ModelPool{{type, b}}, cf);
      best = std::max(best, b * k);
    }
    if (best > 0) out.emplace(type, best);
  }
  return out;
}

}  // namespace redplan::orgmodel
