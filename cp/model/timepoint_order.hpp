// SPDX-License-Identifier: BSD-3-Clause
// The qualitative order of a mission's timepoints as the layered model sees it (docs/model.md,
// "Timepoint order"): classes of timepoints that must be equal (`=`, or a cycle of `<=`), and the
// precedence DAG between classes (`<`, `<=`, durations and requirement intervals). The layer order
// is a linear extension of this DAG; the search covers one or all of them.
#pragma once

#include <cstdint>
#include <functional>
#include <set>
#include <string>
#include <vector>

namespace redplan::cp {

/// An edge a -> b of the qualitative network (timepoint indices): tau(a) <= tau(b), strictly
/// (`<`, a duration, a requirement's from -> to) or not (`<=`, `=` gives both directions).
struct PrecedenceEdge {
  int from = 0;
  int to = 0;
  bool strict = false;
};

/// Classes of equal timepoints and the precedence DAG between them.
struct TimepointOrder {
  std::vector<int> classOf;               ///< timepoint -> class
  std::vector<std::vector<int>> members;  ///< class -> its timepoints, ascending
  std::vector<std::set<int>> succ;        ///< class -> direct successor classes
  bool strictCycle = false;               ///< some class holds a strict edge: no time assignment exists

  [[nodiscard]] int classes() const { return static_cast<int>(members.size()); }
  /// Timepoints in layer order for a class order (members of a class consecutive, ascending).
  [[nodiscard]] std::vector<int> layerOrder(const std::vector<int>& classOrder) const;
  /// The topological class order with ties broken by the smallest member index.
  [[nodiscard]] std::vector<int> firstExtension() const;
  /// True iff the DAG has exactly one linear extension (consecutive classes of any topological
  /// order are joined by an edge).
  [[nodiscard]] bool unique() const;
  /// Number of linear extensions, counted exactly up to `cap` (returns cap when there are more, or
  /// when the DAG is too wide to count: more than 24 classes and more than one extension).
  [[nodiscard]] std::uint64_t countExtensions(std::uint64_t cap) const;
  /// Calls `visit(classOrder)` for every linear extension in lexicographic order of the smallest
  /// members, until it returns false. Returns false iff stopped early.
  bool forEachExtension(const std::function<bool(const std::vector<int>&)>& visit) const;
};

/// Build the order of `n` timepoints from the network's edges.
[[nodiscard]] TimepointOrder timepointOrder(int n, const std::vector<PrecedenceEdge>& edges);

struct ModelInstance;
/// The order of an instance's timepoints: its relations (`!=` adds no edge), durations and
/// requirement intervals.
[[nodiscard]] TimepointOrder timepointOrderOf(const ModelInstance& in);

/// "t0 -> t1 = t2 -> t3" (layer order; `=` joins a class) for a class order, with the given timepoint names.
[[nodiscard]] std::string describeOrder(const TimepointOrder& order, const std::vector<int>& classOrder,
                                        const std::vector<std::string>& names);

}  // namespace redplan::cp
