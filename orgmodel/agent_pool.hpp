// SPDX-License-Identifier: BSD-3-Clause
// ModelPool: the type of a general agent (agent-type IRI -> count), its small algebra, and the
// parser for the command-line form "SherpaTT:1,Payload:2". Every query takes pools by value
// semantics; maps are ordered by IRI so results are deterministic.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "common/diagnostic.hpp"
#include "orgmodel/organization_model.hpp"

namespace redplan::orgmodel {

/// A general agent's type: agent-type IRI -> number of atomic agents (zero entries are dropped).
using ModelPool = std::map<Iri, std::uint32_t>;
/// A multiset of component (resource) classes: class IRI -> number of instances.
using ComponentCounts = std::map<Iri, std::uint32_t>;

/// Total number of atomic agents in a pool.
[[nodiscard]] std::uint32_t poolSize(const ModelPool& pool);
/// The pool without zero entries.
[[nodiscard]] ModelPool compact(const ModelPool& pool);
/// Elementwise sum over the key union.
[[nodiscard]] ModelPool poolSum(const ModelPool& a, const ModelPool& b);
/// Elementwise max over the key union (a missing key takes the other operand's value).
[[nodiscard]] ModelPool poolMax(const ModelPool& a, const ModelPool& b);
/// Elementwise min over the key union; as upstream, a key missing in one operand takes the other's value.
[[nodiscard]] ModelPool poolMin(const ModelPool& a, const ModelPool& b);
/// Elementwise max of a list (empty list -> empty pool).
[[nodiscard]] ModelPool poolMax(const std::vector<ModelPool>& pools);
/// Elementwise min of a list (empty list -> empty pool).
[[nodiscard]] ModelPool poolMin(const std::vector<ModelPool>& pools);
/// a is a sub-multiset of b (empty is a subset of everything).
[[nodiscard]] bool isSubPool(const ModelPool& a, const ModelPool& b);
/// pool restricted to at most bound[t] per type; types absent from the bound are dropped.
[[nodiscard]] ModelPool applyUpperBound(const ModelPool& pool, const ModelPool& bound);
/// {max(a,b) | a in A, b in B}, deduplicated and sorted; if one side is empty, the other side.
[[nodiscard]] std::vector<ModelPool> maxCompositions(const std::vector<ModelPool>& a,
                                                     const std::vector<ModelPool>& b);
/// Every non-empty sub-multiset of `pool` (sizes 1..poolSize), in a deterministic order.
[[nodiscard]] std::vector<ModelPool> subPools(const ModelPool& pool);

/// Parse "Type:count,Type:count" (short names resolved via OrganizationModel::resolve; a name
/// that is not an agent type, a negative or non-numeric count, a repeated type or an empty item
/// is an error in `diags` and yields nullopt). `source` names the input in diagnostics
/// (e.g. "--agents").
[[nodiscard]] std::optional<ModelPool> parseModelPool(const std::string& text,
                                                      const OrganizationModel& model,
                                                      const std::string& source, Diagnostics& diags);
/// Parse "F1,F2" into functionality IRIs (each must be a functionality of the model).
[[nodiscard]] std::optional<std::set<Iri>> parseFunctionalities(const std::string& text,
                                                                const OrganizationModel& model,
                                                                const std::string& source,
                                                                Diagnostics& diags);
/// "{Sherpa 1, CREX 2}" with short names.
[[nodiscard]] std::string formatModelPool(const ModelPool& pool, const OrganizationModel& model);

}  // namespace redplan::orgmodel
