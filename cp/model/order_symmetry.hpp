// SPDX-License-Identifier: BSD-3-Clause
// Equivalent timepoint orders (docs/design/model.md, "Equivalent orders"). A symmetry of an
// instance renames timepoints, requirements and locations so that the instance is unchanged: two
// "twin" requirements with identical content at the same place (or at two places no distance can
// tell apart) over unordered intervals. Its image of a layer order posts a model that is the
// original one with its variables renamed, so both have the same optimum and the same feasibility;
// the order selection (cp::selectOrders) searches one order per class.
#pragma once

#include <cstddef>
#include <vector>

namespace redplan::cp {

struct ModelInstance;

/// A permutation of an instance's timepoints, requirements and locations (index -> image) that
/// maps the instance onto itself.
struct InstanceSymmetry {
  std::vector<int> timepoint;
  std::vector<int> requirement;
  std::vector<int> location;
};

/// The involutions that swap two twin requirements (non-start, identical counts, rows,
/// compositions and reliability factors; at the same location, or at two locations that a
/// distance-preserving swap exchanges and no agent starts at), with their endpoints, checked to
/// map every requirement, relation, duration and model constraint onto one of the same kind.
/// Empty for missions without twins (every corpus mission).
[[nodiscard]] std::vector<InstanceSymmetry> twinSymmetries(const ModelInstance& in);

/// Whether `g` maps `in` onto itself (the check twinSymmetries applies to each candidate).
[[nodiscard]] bool isSymmetry(const ModelInstance& in, const InstanceSymmetry& g);

/// A key equal for two layer orders (timepoint sequences) iff one is an image of the other under
/// the group the generators span, as far as the orbit is explored: the lexicographically smallest
/// image among at most `cap` images (breadth first). A truncated orbit can only split a class,
/// never join two orders that are not images of each other.
[[nodiscard]] std::vector<int> canonicalLayerOrder(const std::vector<int>& layerOrder,
                                                   const std::vector<InstanceSymmetry>& generators,
                                                   std::size_t cap = 5040);

}  // namespace redplan::cp
