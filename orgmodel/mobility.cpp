// SPDX-License-Identifier: BSD-3-Clause
// Mobility of atomic types and general agents (see mobility.hpp).
#include "orgmodel/mobility.hpp"

#include "orgmodel/connectivity.hpp"
#include "orgmodel/support.hpp"
#include "orgmodel/vocabulary.hpp"

namespace redplan::orgmodel {

const Iri& moveToIri() { return vocab::kMoveTo; }

bool isMobileType(const OrganizationModel& model, const Iri& agentType) {
  return hasFunctionality(model, ModelPool{{agentType, 1}}, vocab::kMoveTo);
}

bool isMobile(const OrganizationModel& model, const ModelPool& pool) {
  const ModelPool p = compact(pool);
  if (p.empty()) return false;
  return hasFunctionality(model, p, vocab::kMoveTo) && isConnectable(model, p);
}

}  // namespace redplan::orgmodel
