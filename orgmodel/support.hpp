// SPDX-License-Identifier: BSD-3-Clause
// Functional support of a general agent (semantics §1): resources of a pool, the flattened
// requirement of a functionality set, support(A,c,f), support(A,f), has_f, efficacy and the
// none/partial/full classification. The paper's definitions are the default; the upstream
// MoreOrg classification ("partial" = some required resource is present at all) is offered
// separately for comparisons (docs/orgmodel-toml.md, "Differences to upstream").
#pragma once

#include <cstdint>
#include <set>

#include "orgmodel/agent_pool.hpp"
#include "orgmodel/organization_model.hpp"

namespace redplan::orgmodel {

/// A requirement: component class -> minimum number of instances.
using Requirement = ComponentCounts;

/// Classification of support.
enum class SupportKind {
  None,     ///< support == 0 (paper) / nothing required is available (upstream)
  Partial,  ///< 0 < support < 1 (paper) / something required is available but not enough (upstream)
  Full,     ///< support >= 1, i.e. has_f
};

/// "none", "partial", "full" (not named toString: doctest calls an unqualified toString).
[[nodiscard]] const char* supportKindName(SupportKind kind);

/// Resources of a general agent: the sum over its members of their `has` max cardinalities
/// (the told classes; subclass-awareness is applied by availability()).
[[nodiscard]] ComponentCounts resourcesOf(const OrganizationModel& model, const ModelPool& pool);
/// avail(A,c): instances in A of class c or of a subclass of c. An agent type also counts as one
/// instance of itself (and its ancestors), so requirements naming agent types work.
[[nodiscard]] std::uint32_t availability(const OrganizationModel& model, const ModelPool& pool,
                                         const Iri& componentClass);
/// Flattened requirement of one functionality; a functionality without component requirements
/// requires one instance of itself (e.g. LogisticHubProvider, provided by BaseCamp).
[[nodiscard]] Requirement requirementOf(const OrganizationModel& model, const Iri& functionality);
/// Requirement of a set (shared use): per class the max over the functionalities.
[[nodiscard]] Requirement requirementOf(const OrganizationModel& model, const std::set<Iri>& functionalities);
/// Requirement of a set plus the components of required agent types (count x that type's resources),
/// used for the reliability of a mission requirement that names agent types.
[[nodiscard]] Requirement requirementOf(const OrganizationModel& model, const std::set<Iri>& functionalities,
                                        const ModelPool& requiredTypes);

/// support(A,c,f) = avail(A,c) / req(f,c); +infinity if f does not require c.
[[nodiscard]] double componentSupport(const OrganizationModel& model, const ModelPool& pool,
                                      const Iri& componentClass, const Iri& functionality);
/// support(A,f) = min over the classes f requires of support(A,c,f).
[[nodiscard]] double support(const OrganizationModel& model, const ModelPool& pool, const Iri& functionality);
/// support of a requirement = min over its classes of avail/req (+infinity for an empty requirement).
[[nodiscard]] double support(const OrganizationModel& model, const ModelPool& pool, const Requirement& requirement);
/// has_f(A,f) <=> support(A,f) >= 1.
[[nodiscard]] bool hasFunctionality(const OrganizationModel& model, const ModelPool& pool, const Iri& functionality);
/// efficacy(A,F) = 1 iff has_f for every f in F (true for an empty F).
[[nodiscard]] bool efficacy(const OrganizationModel& model, const ModelPool& pool, const std::set<Iri>& functionalities);
/// Paper classification: Full iff support >= 1, Partial iff 0 < support < 1, else None.
[[nodiscard]] SupportKind supportKind(const OrganizationModel& model, const ModelPool& pool, const Iri& functionality);
/// Paper classification of a set: Full iff efficacy, else by min over f of support.
[[nodiscard]] SupportKind supportKind(const OrganizationModel& model, const ModelPool& pool,
                                      const std::set<Iri>& functionalities);
/// Upstream MoreOrg classification: Full iff efficacy, else Partial iff some required class has
/// non-zero availability, else None (e.g. BaseCamp is Partial for TransportProvider).
[[nodiscard]] SupportKind upstreamSupportKind(const OrganizationModel& model, const ModelPool& pool,
                                              const std::set<Iri>& functionalities);

}  // namespace redplan::orgmodel
