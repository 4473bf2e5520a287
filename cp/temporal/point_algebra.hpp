// SPDX-License-Identifier: BSD-3-Clause
// Qualitative point algebra over timepoints: relations are subsets of {<, =, >}; the network is
// closed by path consistency (composition + intersection, van Beek / Allen style). For the point
// algebra, path consistency decides consistency; for small networks the labels are further
// refined to the minimal ones (each basic relation kept only if some consistent order realises
// it), which is what "the set of orders the network still allows" means.
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace redplan::cp {

/// A set of basic point relations, as bits.
using PointRelation = std::uint8_t;
inline constexpr PointRelation kBefore = 1;   ///< a < b
inline constexpr PointRelation kSame = 2;     ///< a = b
inline constexpr PointRelation kAfter = 4;    ///< a > b
inline constexpr PointRelation kAnyRelation = 7;  ///< no information

/// The relation b ? a given a ? b.
[[nodiscard]] PointRelation converse(PointRelation r);
/// Composition: the possible a ? c given a r b and b s c.
[[nodiscard]] PointRelation compose(PointRelation r, PointRelation s);
/// "<", "<=", "=", ">=", ">", "!=", "?" or "{}" (empty).
[[nodiscard]] const char* relationSymbol(PointRelation r);

/// A point-algebra network over n timepoints (indices 0..n-1).
class PointAlgebraNetwork {
 public:
  explicit PointAlgebraNetwork(std::size_t n);

  /// Intersect the relation a ? b with r (and b ? a with the converse).
  void constrain(std::size_t a, std::size_t b, PointRelation r);
  /// Path consistency; false if some relation became empty (the network is inconsistent).
  bool closePathConsistency();
  /// Replace each label by the minimal one: keep a basic relation only if the network stays
  /// consistent with it. O(n^2) consistency tests; callers do this only for small n.
  void minimise();
  /// Whether the network has a consistent total (pre)order (graph test, independent of closure).
  [[nodiscard]] bool consistent() const;

  [[nodiscard]] std::size_t size() const { return n_; }
  /// The current label of a ? b.
  [[nodiscard]] PointRelation relation(std::size_t a, std::size_t b) const { return rel_[a * n_ + b]; }
  /// One consistent order: rank per timepoint (equal ranks = same time), or empty if inconsistent.
  [[nodiscard]] std::vector<int> someOrder() const;

 private:
  bool propagate(std::vector<std::pair<std::size_t, std::size_t>> queue);
  std::size_t n_;
  std::vector<PointRelation> rel_;
};

}  // namespace redplan::cp
