// SPDX-License-Identifier: BSD-3-Clause
// NogoodStore and NogoodCheck (see nogood_store.hpp).
#include "propagators/nogood_store.hpp"

#include <algorithm>

#include "propagators/argument_error.hpp"

namespace redplan::propagators {

using namespace Gecode;
using Int::BoolView;
using Int::IntView;

bool NogoodStore::add(std::vector<NogoodLiteral> literals) {
  if (literals.empty()) return false;
  std::sort(literals.begin(), literals.end());
  literals.erase(std::unique(literals.begin(), literals.end()), literals.end());
  std::lock_guard<std::mutex> lock(mutex_);
  if (nogoods_.size() >= capacity_) return false;
  nogoods_.push_back(std::move(literals));
  learnt_.fetch_add(1);
  return true;
}

std::size_t NogoodStore::size() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return nogoods_.size();
}

std::vector<NogoodLiteral> NogoodStore::at(std::size_t i) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return nogoods_.at(i);
}

int literalState(const NogoodLiteral& l, const ViewArray<IntView>& ints, const ViewArray<BoolView>& bools) {
  if (l.isBool) {
    const BoolView& b = bools[l.var];
    if (!b.assigned()) return -1;
    return ((b.val() == l.value) == l.equal) ? 1 : 0;
  }
  const IntView& x = ints[l.var];
  if (!x.in(l.value)) return l.equal ? 0 : 1;
  if (x.assigned()) return l.equal ? 1 : 0;
  return -1;
}

NogoodCheck::NogoodCheck(Home home, ViewArray<IntView>& ints, ViewArray<BoolView>& bools,
                         std::shared_ptr<NogoodStore> store)
    : Propagator(home), ints_(ints), bools_(bools), store_(std::move(store)) {
  ints_.subscribe(home, *this, Int::PC_INT_DOM);
  bools_.subscribe(home, *this, Int::PC_BOOL_VAL);
  home.notice(*this, AP_DISPOSE);
}

NogoodCheck::NogoodCheck(Space& home, NogoodCheck& other) : Propagator(home, other), store_(other.store_) {
  ints_.update(home, other.ints_);
  bools_.update(home, other.bools_);
}

Propagator* NogoodCheck::copy(Space& home) { return new (home) NogoodCheck(home, *this); }

PropCost NogoodCheck::cost(const Space&, const ModEventDelta&) const {
  return PropCost::linear(PropCost::HI, ints_.size() + bools_.size());
}

void NogoodCheck::reschedule(Space& home) {
  ints_.reschedule(home, *this, Int::PC_INT_DOM);
  bools_.reschedule(home, *this, Int::PC_BOOL_VAL);
}

std::size_t NogoodCheck::dispose(Space& home) {
  home.ignore(*this, AP_DISPOSE);
  ints_.cancel(home, *this, Int::PC_INT_DOM);
  bools_.cancel(home, *this, Int::PC_BOOL_VAL);
  store_.~shared_ptr();
  (void)Propagator::dispose(home);
  return sizeof(*this);
}

ExecStatus NogoodCheck::propagate(Space& home, const ModEventDelta&) {
  // Unit propagation to a fixpoint: pruning one literal may make another nogood unit.
  bool changed = true;
  while (changed) {
    changed = false;
    bool failed = false;
    std::vector<NogoodLiteral> toFalsify;
    store_->forEach([&](const std::vector<NogoodLiteral>& ng) {
      const NogoodLiteral* open = nullptr;
      for (const auto& l : ng) {
        const int s = literalState(l, ints_, bools_);
        if (s == 0) return true;  // satisfied: some literal is false
        if (s == -1) {
          if (open != nullptr) return true;  // two undecided literals: nothing to do
          open = &l;
        }
      }
      if (open == nullptr) {
        failed = true;
        return false;
      }
      toFalsify.push_back(*open);
      return true;
    });
    if (failed) {
      store_->countUse();
      return ES_FAILED;
    }
    for (const auto& l : toFalsify) {
      if (literalState(l, ints_, bools_) != -1) continue;
      store_->countUse();
      ModEvent me;
      if (l.isBool)
        me = bools_[l.var].eq(home, l.equal ? 1 - l.value : l.value);
      else
        me = l.equal ? ints_[l.var].nq(home, l.value) : ints_[l.var].eq(home, l.value);
      if (me_failed(me)) return ES_FAILED;
      changed = true;
    }
  }
  return ES_NOFIX;
}

ExecStatus NogoodCheck::post(Home home, ViewArray<IntView>& ints, ViewArray<BoolView>& bools,
                             std::shared_ptr<NogoodStore> store) {
  (void)new (home) NogoodCheck(home, ints, bools, std::move(store));
  return ES_OK;
}

void nogoodCheck(Home home, const IntVarArgs& ints, const BoolVarArgs& bools, std::shared_ptr<NogoodStore> store) {
  if (!store) throw ArgumentError("nogoodCheck", "no nogood store");
  // Nogoods already stored must index these arrays (later ones are the caller's duty: the store
  // does not know the arrays; the flow check learns only over the arrays it posts with).
  store->forEach([&](const std::vector<NogoodLiteral>& ng) {
    for (const auto& l : ng)
      if (l.var < 0 || l.var >= (l.isBool ? bools.size() : ints.size()))
        throw ArgumentError("nogoodCheck", "a stored nogood names a variable outside the arrays");
    return true;
  });
  GECODE_POST;
  ViewArray<IntView> x(home, ints);
  ViewArray<BoolView> b(home, bools);
  GECODE_ES_FAIL(NogoodCheck::post(home, x, b, std::move(store)));
}

}  // namespace redplan::propagators
