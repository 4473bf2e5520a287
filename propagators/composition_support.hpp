// SPDX-License-Identifier: BSD-3-Clause
// CompositionSupport: the type-count vector n of a requirement must provide its functionalities.
// With subclass-aware availability, has_f(A,f) for every f in F_s is a conjunction of linear rows
// sum_m avail(m,c) * n_m >= req(F_s,c), one per component class c (semantics §1); min/max-property
// constraints add rows of the same shape. One propagator holds all rows of a requirement and runs
// bounds reasoning on them to a common fixpoint, which Gecode's one-propagator-per-row linear
// would reach only through repeated scheduling. Minimal compositions and saturation bounds enter
// through the composition's domain (cp/model); this propagator is the exact support check.
#pragma once

#include <gecode/int.hh>

#include <memory>
#include <string>
#include <vector>

namespace redplan::propagators {

/// sum_m coef[m] * n_m (>= if atLeast, else <=) bound.
struct LinearRow {
  std::vector<int> coef;  ///< per count variable
  int bound = 0;          ///< right-hand side
  bool atLeast = true;    ///< >= (support) or <= (max-property)
  std::string what;       ///< component class / property, for explanations
};

/// Whether a full assignment satisfies every row (the checker the tests compare against).
[[nodiscard]] bool satisfiesRows(const std::vector<LinearRow>& rows, const std::vector<int>& n);

/// Bounds propagator over all rows of one requirement.
class CompositionSupport : public Gecode::Propagator {
 public:
  /// Post: counts n, rows (each row's coef.size() == n.size()).
  static Gecode::ExecStatus post(Gecode::Home home, Gecode::ViewArray<Gecode::Int::IntView>& n,
                                 std::shared_ptr<const std::vector<LinearRow>> rows);
  CompositionSupport(Gecode::Space& home, CompositionSupport& other);
  Gecode::Propagator* copy(Gecode::Space& home) override;
  Gecode::PropCost cost(const Gecode::Space& home, const Gecode::ModEventDelta& med) const override;
  void reschedule(Gecode::Space& home) override;
  Gecode::ExecStatus propagate(Gecode::Space& home, const Gecode::ModEventDelta& med) override;
  std::size_t dispose(Gecode::Space& home) override;

 private:
  CompositionSupport(Gecode::Home home, Gecode::ViewArray<Gecode::Int::IntView>& n,
                     std::shared_ptr<const std::vector<LinearRow>> rows);
  Gecode::ViewArray<Gecode::Int::IntView> n_;
  std::shared_ptr<const std::vector<LinearRow>> rows_;
};

/// Post composition support: every row holds for the counts n.
void compositionSupport(Gecode::Home home, const Gecode::IntVarArgs& n, std::vector<LinearRow> rows);

}  // namespace redplan::propagators
