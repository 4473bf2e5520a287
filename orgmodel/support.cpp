// SPDX-License-Identifier: BSD-3-Clause
// Functional support of general agents (see support.hpp). All ratios are exact rationals of
// small integers; doubles are used only for the reported values.
#include "orgmodel/support.hpp"

#include <algorithm>
#include <limits>

namespace redplan::orgmodel {

const char* supportKindName(SupportKind kind) {
  switch (kind) {
    case SupportKind::None: return "none";
    case SupportKind::Partial: return "partial";
    case SupportKind::Full: return "full";
  }
  return "none";
}

ComponentCounts resourcesOf(const OrganizationModel& model, const ModelPool& pool) {
  ComponentCounts out;
  for (const auto& [type, count] : pool) {
    if (count == 0) continue;
    auto it = model.agentTypes.find(type);
    if (it == model.agentTypes.end()) continue;
    for (const auto& [cls, n] : it->second.resources) out[cls] += n * count;
  }
  return out;
}

std::uint32_t availability(const OrganizationModel& model, const ModelPool& pool, const Iri& componentClass) {
  std::uint32_t total = 0;
  for (const auto& [type, count] : pool) {
    if (count == 0) continue;
    std::uint32_t perAgent = model.isSubClassOf(type, componentClass) ? 1 : 0;
    auto it = model.agentTypes.find(type);
    if (it != model.agentTypes.end()) {
      for (const auto& [cls, n] : it->second.resources)
        if (model.isSubClassOf(cls, componentClass)) perAgent += n;
    }
    total += perAgent * count;
  }
  return total;
}

Requirement requirementOf(const OrganizationModel& model, const Iri& functionality) {
  auto it = model.functionalities.find(functionality);
  if (it == model.functionalities.end() || it->second.requirements.empty()) return {{functionality, 1}};
  Requirement out;
  for (const auto& [cls, n] : it->second.requirements)
    if (n > 0) out.emplace(cls, n);
  if (out.empty()) out.emplace(functionality, 1);
  return out;
}

Requirement requirementOf(const OrganizationModel& model, const std::set<Iri>& functionalities) {
  Requirement out;
  for (const auto& f : functionalities) {
    for (const auto& [cls, n] : requirementOf(model, f)) {
      auto [it, inserted] = out.emplace(cls, n);
      if (!inserted) it->second = std::max(it->second, n);
    }
  }
  return out;
}

Requirement requirementOf(const OrganizationModel& model, const std::set<Iri>& functionalities,
                          const ModelPool& requiredTypes) {
  Requirement out = requirementOf(model, functionalities);
  // A required agent type asks for its own components (count x has max cardinality); shared
  // with the functionality requirement by max, as for functionalities.
  Requirement typePart;
  for (const auto& [type, count] : requiredTypes) {
    if (count == 0) continue;
    auto it = model.agentTypes.find(type);
    if (it == model.agentTypes.end()) continue;
    for (const auto& [cls, n] : it->second.resources) typePart[cls] += n * count;
  }
  for (const auto& [cls, n] : typePart) {
    auto [it, inserted] = out.emplace(cls, n);
    if (!inserted) it->second = std::max(it->second, n);
  }
  return out;
}

double componentSupport(const OrganizationModel& model, const ModelPool& pool, const Iri& componentClass,
                        const Iri& functionality) {
  const auto req = requirementOf(model, functionality);
  auto it = req.find(componentClass);
  if (it == req.end() || it->second == 0) return std::numeric_limits<double>::infinity();
  return static_cast<double>(availability(model, pool, componentClass)) / it->second;
}

double support(const OrganizationModel& model, const ModelPool& pool, const Requirement& requirement) {
  double s = std::numeric_limits<double>::infinity();
  for (const auto& [cls, n] : requirement) {
    if (n == 0) continue;
    s = std::min(s, static_cast<double>(availability(model, pool, cls)) / n);
  }
  return s;
}

double support(const OrganizationModel& model, const ModelPool& pool, const Iri& functionality) {
  return support(model, pool, requirementOf(model, functionality));
}

bool hasFunctionality(const OrganizationModel& model, const ModelPool& pool, const Iri& functionality) {
  return support(model, pool, functionality) >= 1.0;
}

bool efficacy(const OrganizationModel& model, const ModelPool& pool, const std::set<Iri>& functionalities) {
  for (const auto& f : functionalities)
    if (!hasFunctionality(model, pool, f)) return false;
  return true;
}

SupportKind supportKind(const OrganizationModel& model, const ModelPool& pool, const Iri& functionality) {
  const double s = support(model, pool, functionality);
  if (s >= 1.0) return SupportKind::Full;
  return s > 0.0 ? SupportKind::Partial : SupportKind::None;
}

SupportKind supportKind(const OrganizationModel& model, const ModelPool& pool, const std::set<Iri>& functionalities) {
  double s = std::numeric_limits<double>::infinity();
  for (const auto& f : functionalities) s = std::min(s, support(model, pool, f));
  if (s >= 1.0) return SupportKind::Full;
  return s > 0.0 ? SupportKind::Partial : SupportKind::None;
}

SupportKind upstreamSupportKind(const OrganizationModel& model, const ModelPool& pool,
                                const std::set<Iri>& functionalities) {
  if (efficacy(model, pool, functionalities)) return SupportKind::Full;
  for (const auto& [cls, n] : requirementOf(model, functionalities))
    if (n > 0 && availability(model, pool, cls) > 0) return SupportKind::Partial;
  return SupportKind::None;
}

}  // namespace redplan::orgmodel
