// SPDX-License-Identifier: BSD-3-Clause
// Physical connectability of a general agent: can its atomic agents be joined into one tree of
// interface links, each link using one free slot on each side of two compatible interface
// types (moreorg.md §7.3)? Slots are the `has` max cardinalities of interface classes (subclasses
// of the model's interfaceBase). Active/passive-only models use the exact closed form; general
// compatibility graphs a small memoised backtracking search. Deterministic, no timeouts.
#pragma once

#include <cstdint>
#include <map>

#include "orgmodel/agent_pool.hpp"
#include "orgmodel/organization_model.hpp"

namespace redplan::orgmodel {

/// Interface slots of an atomic agent type: interface class -> number of slots.
[[nodiscard]] std::map<Iri, std::uint32_t> interfaceSlots(const OrganizationModel& model, const Iri& agentType);
/// Whether interface classes a and b can be linked (compatibleWith, symmetric, inherited by subclasses).
[[nodiscard]] bool interfacesCompatible(const OrganizationModel& model, const Iri& a, const Iri& b);
/// True iff the pool has at most one agent, or a spanning tree of compatible interface links exists.
/// An empty pool is connectable (nothing to join).
[[nodiscard]] bool isConnectable(const OrganizationModel& model, const ModelPool& pool);

}  // namespace redplan::orgmodel
