// SPDX-License-Identifier: BSD-3-Clause
// Mobility (semantics §1): a general agent is mobile iff it fully supports MoveTo and its members
// are physically connectable. An immobile agent moves only when carried.
#pragma once

#include "orgmodel/agent_pool.hpp"
#include "orgmodel/organization_model.hpp"

namespace redplan::orgmodel {

/// The MoveTo functionality IRI of the model (vocab::kMoveTo).
[[nodiscard]] const Iri& moveToIri();
/// An atomic agent type that supports MoveTo on its own.
[[nodiscard]] bool isMobileType(const OrganizationModel& model, const Iri& agentType);
/// has_f(pool, MoveTo) and isConnectable(pool).
[[nodiscard]] bool isMobile(const OrganizationModel& model, const ModelPool& pool);

}  // namespace redplan::orgmodel
