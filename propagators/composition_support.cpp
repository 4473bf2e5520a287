// SPDX-License-Identifier: BSD-3-Clause
// Bounds reasoning on the linear support rows of one requirement (see the header for why one
// propagator carries all rows).
#include "propagators/composition_support.hpp"

#include "propagators/argument_error.hpp"

namespace redplan::propagators {

using namespace Gecode;
using Int::IntView;

bool satisfiesRows(const std::vector<LinearRow>& rows, const std::vector<int>& n) {
  for (const auto& row : rows) {
    long long s = 0;
    for (std::size_t m = 0; m < n.size(); ++m) s += static_cast<long long>(row.coef[m]) * n[m];
    if (row.atLeast ? s < row.bound : s > row.bound) return false;
  }
  return true;
}

namespace {
long long floorDiv(long long a, long long b) {  // b > 0
  return a >= 0 ? a / b : -((-a + b - 1) / b);
}
long long ceilDiv(long long a, long long b) { return -floorDiv(-a, b); }
}  // namespace

CompositionSupport::CompositionSupport(Home home, ViewArray<IntView>& n,
                                       std::shared_ptr<const std::vector<LinearRow>> rows)
    : Propagator(home), n_(n), rows_(std::move(rows)) {
  n_.subscribe(home, *this, Int::PC_INT_BND);
  home.notice(*this, AP_DISPOSE);
}

CompositionSupport::CompositionSupport(Space& home, CompositionSupport& other)
    : Propagator(home, other), rows_(other.rows_) {
  n_.update(home, other.n_);
}

Propagator* CompositionSupport::copy(Space& home) { return new (home) CompositionSupport(home, *this); }

PropCost CompositionSupport::cost(const Space&, const ModEventDelta&) const {
  return PropCost::linear(PropCost::LO, n_.size() * static_cast<int>(rows_->size()));
}

void CompositionSupport::reschedule(Space& home) { n_.reschedule(home, *this, Int::PC_INT_BND); }

std::size_t CompositionSupport::dispose(Space& home) {
  home.ignore(*this, AP_DISPOSE);
  n_.cancel(home, *this, Int::PC_INT_BND);
  rows_.~shared_ptr();
  (void)Propagator::dispose(home);
  return sizeof(*this);
}

ExecStatus CompositionSupport::propagate(Space& home, const ModEventDelta&) {
  const int size = n_.size();
  bool changed = true;
  bool allEntailed = false;
  while (changed) {
    changed = false;
    allEntailed = true;
    for (const auto& row : *rows_) {
      // Normalise to sum c*x >= b: a <= row is -sum c*x >= -b.
      const long long sign = row.atLeast ? 1 : -1;
      const long long b = sign * row.bound;
      long long maxSum = 0, minSum = 0;
      for (int m = 0; m < size; ++m) {
        const long long c = sign * row.coef[m];
        if (c > 0) {
          maxSum += c * n_[m].max();
          minSum += c * n_[m].min();
        } else if (c < 0) {
          maxSum += c * n_[m].min();
          minSum += c * n_[m].max();
        }
      }
      if (maxSum < b) return ES_FAILED;
      if (minSum >= b) continue;
      allEntailed = false;
      for (int m = 0; m < size; ++m) {
        const long long c = sign * row.coef[m];
        if (c == 0) continue;
        // Slack of the other terms at their best: the term must make up b - rest.
        if (c > 0) {
          const long long rest = maxSum - c * n_[m].max();
          const long long need = ceilDiv(b - rest, c);
          if (need > n_[m].min()) {
            ModEvent me = n_[m].gq(home, static_cast<int>(need));
            if (me_failed(me)) return ES_FAILED;
            if (me_modified(me)) changed = true;
          }
        } else {
          const long long rest = maxSum - c * n_[m].min();
          const long long most = floorDiv(rest - b, -c);
          if (most < n_[m].max()) {
            ModEvent me = n_[m].lq(home, static_cast<int>(most));
            if (me_failed(me)) return ES_FAILED;
            if (me_modified(me)) changed = true;
          }
        }
      }
      if (changed) break;  // recompute sums from the narrowed bounds
    }
  }
  if (allEntailed) return home.ES_SUBSUMED(*this);
  return ES_FIX;
}

ExecStatus CompositionSupport::post(Home home, ViewArray<IntView>& n,
                                    std::shared_ptr<const std::vector<LinearRow>> rows) {
  if (rows->empty()) return ES_OK;
  (void) new (home) CompositionSupport(home, n, std::move(rows));
  return ES_OK;
}

void compositionSupport(Home home, const IntVarArgs& n, std::vector<LinearRow> rows) {
  for (const auto& row : rows) {
    if (static_cast<int>(row.coef.size()) != n.size())
      throw ArgumentError("compositionSupport", "row size differs from the number of counts");
  }
  GECODE_POST;
  ViewArray<IntView> views(home, n);
  GECODE_ES_FAIL(CompositionSupport::post(home, views,
                                          std::make_shared<const std::vector<LinearRow>>(std::move(rows))));
}

}  // namespace redplan::propagators
