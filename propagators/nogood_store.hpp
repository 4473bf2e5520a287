// SPDX-License-Identifier: BSD-3-Clause
// Learnt nogoods shared by every clone of a search, and the propagator that enforces them.
//
// A nogood is a conjunction of literals over the integer and Boolean variables of one
// propagator's view arrays ("x = v" or "x != v") that no solution satisfies. The flow
// feasibility check (propagators/flow_feasibility.hpp) learns them from flow explanations;
// the store is one object every clone shares (a shared_ptr handle; a mutex guards it, so Gecode
// worker threads may share it too). NogoodCheck reads the whole store at every propagation:
// all literals of a nogood hold -> fail; all but one hold -> the last one is made false. The store
// only grows and every nogood is globally valid (it holds for the model, not for one subtree),
// so reading nogoods learnt after the space was cloned is sound.
#pragma once

#include <gecode/int.hh>

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

namespace redplan::propagators {

/// One literal: variable `var` of the int (isBool false) or Bool array, "= value" or "!= value".
struct NogoodLiteral {
  bool isBool = false;  ///< which array `var` indexes
  int var = 0;          ///< index into that array
  bool equal = true;    ///< true: x = value; false: x != value
  int value = 0;        ///< the value
  auto operator<=>(const NogoodLiteral&) const = default;
};

/// Nogoods shared by the clones of one search (thread safe).
class NogoodStore {
 public:
  /// At most `capacity` nogoods are kept (later ones are dropped: the store stays cheap to scan).
  explicit NogoodStore(std::size_t capacity = 4096) : capacity_(capacity) {}
  /// Add a nogood (literals are sorted and deduplicated); false if dropped (full or empty).
  bool add(std::vector<NogoodLiteral> literals);
  /// Number of nogoods stored.
  [[nodiscard]] std::size_t size() const;
  /// A copy of nogood i (i < size()).
  [[nodiscard]] std::vector<NogoodLiteral> at(std::size_t i) const;
  /// Nogoods learnt (added).
  [[nodiscard]] std::int64_t learnt() const { return learnt_.load(); }
  /// Times a stored nogood failed a node or pruned a literal.
  [[nodiscard]] std::int64_t used() const { return used_.load(); }
  /// Count one use (called by NogoodCheck).
  void countUse() { used_.fetch_add(1); }
  /// Visit every nogood under the lock; f(const std::vector<NogoodLiteral>&) returns false to stop.
  template <class F>
  void forEach(F&& f) const {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& ng : nogoods_)
      if (!f(ng)) return;
  }

 private:
  std::size_t capacity_;
  mutable std::mutex mutex_;
  std::vector<std::vector<NogoodLiteral>> nogoods_;
  std::atomic<std::int64_t> learnt_{0};
  std::atomic<std::int64_t> used_{0};
};

/// The truth of a literal under current domains: 1 holds, 0 false, -1 undecided.
[[nodiscard]] int literalState(const NogoodLiteral& l, const Gecode::ViewArray<Gecode::Int::IntView>& ints,
                               const Gecode::ViewArray<Gecode::Int::BoolView>& bools);

/// Enforces every nogood of a store over two view arrays.
class NogoodCheck : public Gecode::Propagator {
 public:
  static Gecode::ExecStatus post(Gecode::Home home, Gecode::ViewArray<Gecode::Int::IntView>& ints,
                                 Gecode::ViewArray<Gecode::Int::BoolView>& bools,
                                 std::shared_ptr<NogoodStore> store);
  NogoodCheck(Gecode::Space& home, NogoodCheck& other);
  Gecode::Propagator* copy(Gecode::Space& home) override;
  Gecode::PropCost cost(const Gecode::Space& home, const Gecode::ModEventDelta& med) const override;
  void reschedule(Gecode::Space& home) override;
  Gecode::ExecStatus propagate(Gecode::Space& home, const Gecode::ModEventDelta& med) override;
  std::size_t dispose(Gecode::Space& home) override;

 private:
  NogoodCheck(Gecode::Home home, Gecode::ViewArray<Gecode::Int::IntView>& ints,
              Gecode::ViewArray<Gecode::Int::BoolView>& bools, std::shared_ptr<NogoodStore> store);
  Gecode::ViewArray<Gecode::Int::IntView> ints_;
  Gecode::ViewArray<Gecode::Int::BoolView> bools_;
  std::shared_ptr<NogoodStore> store_;
};

/// Post the nogood check of `store` over ints and bools (literal indices refer to these arrays).
/// Throws ArgumentError without a store or when a stored nogood indexes outside the arrays;
/// nogoods added later must index them too.
void nogoodCheck(Gecode::Home home, const Gecode::IntVarArgs& ints, const Gecode::BoolVarArgs& bools,
                 std::shared_ptr<NogoodStore> store);

}  // namespace redplan::propagators
