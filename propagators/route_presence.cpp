// SPDX-License-Identifier: BSD-3-Clause
// Route/presence consistency for one agent (see the header).
#include "propagators/route_presence.hpp"

#include "propagators/argument_error.hpp"

namespace redplan::propagators {

using namespace Gecode;
using Int::BoolView;
using Int::IntView;

bool presenceHolds(const PresenceData& data, const std::vector<int>& x, const std::vector<int>& pos) {
  for (std::size_t r = 0; r < x.size(); ++r) {
    if (!x[r]) continue;
    for (int k = data.first[r]; k <= data.last[r]; ++k)
      if (pos[static_cast<std::size_t>(k)] != data.location[r]) return false;
  }
  return true;
}

RoutePresence::RoutePresence(Home home, ViewArray<BoolView>& x, ViewArray<IntView>& pos, int* location,
                             int* first, int* last)
    : Propagator(home), x_(x), pos_(pos), location_(location), first_(first), last_(last) {
  x_.subscribe(home, *this, Int::PC_BOOL_VAL);
  pos_.subscribe(home, *this, Int::PC_INT_DOM);
}

RoutePresence::RoutePresence(Space& home, RoutePresence& other) : Propagator(home, other) {
  x_.update(home, other.x_);
  pos_.update(home, other.pos_);
  const int n = other.x_.size();
  location_ = home.alloc<int>(n);
  first_ = home.alloc<int>(n);
  last_ = home.alloc<int>(n);
  for (int r = 0; r < n; ++r) {
    location_[r] = other.location_[r];
    first_[r] = other.first_[r];
    last_[r] = other.last_[r];
  }
}

Propagator* RoutePresence::copy(Space& home) { return new (home) RoutePresence(home, *this); }

PropCost RoutePresence::cost(const Space&, const ModEventDelta&) const {
  return PropCost::linear(PropCost::LO, x_.size() + pos_.size());
}

void RoutePresence::reschedule(Space& home) {
  x_.reschedule(home, *this, Int::PC_BOOL_VAL);
  pos_.reschedule(home, *this, Int::PC_INT_DOM);
}

std::size_t RoutePresence::dispose(Space& home) {
  x_.cancel(home, *this, Int::PC_BOOL_VAL);
  pos_.cancel(home, *this, Int::PC_INT_DOM);
  (void)Propagator::dispose(home);
  return sizeof(*this);
}

ExecStatus RoutePresence::propagate(Space& home, const ModEventDelta&) {
  bool changed = true;
  while (changed) {
    changed = false;
    for (int r = 0; r < x_.size(); ++r) {
      if (x_[r].zero()) continue;
      if (x_[r].one()) {
        for (int k = first_[r]; k <= last_[r]; ++k) {
          ModEvent me = pos_[k].eq(home, location_[r]);
          if (me_failed(me)) return ES_FAILED;
          if (me_modified(me)) changed = true;
        }
        continue;
      }
      for (int k = first_[r]; k <= last_[r]; ++k) {
        if (!pos_[k].in(location_[r])) {
          GECODE_ME_CHECK(x_[r].zero(home));
          break;
        }
      }
    }
  }
  bool done = true;
  for (int r = 0; r < x_.size() && done; ++r) {
    if (x_[r].none()) done = false;
    else if (x_[r].one())
      for (int k = first_[r]; k <= last_[r]; ++k)
        if (!pos_[k].assigned()) done = false;
  }
  if (done) return home.ES_SUBSUMED(*this);
  return ES_FIX;
}

ExecStatus RoutePresence::post(Home home, ViewArray<BoolView>& x, ViewArray<IntView>& pos,
                               const PresenceData& data) {
  const int n = x.size();
  int* location = static_cast<Space&>(home).alloc<int>(n);
  int* first = static_cast<Space&>(home).alloc<int>(n);
  int* last = static_cast<Space&>(home).alloc<int>(n);
  for (int r = 0; r < n; ++r) {
    location[r] = data.location[static_cast<std::size_t>(r)];
    first[r] = data.first[static_cast<std::size_t>(r)];
    last[r] = data.last[static_cast<std::size_t>(r)];
  }
  (void) new (home) RoutePresence(home, x, pos, location, first, last);
  return ES_OK;
}

void routePresence(Home home, const BoolVarArgs& x, const IntVarArgs& pos, const PresenceData& data) {
  const auto n = static_cast<std::size_t>(x.size());
  if (data.location.size() != n || data.first.size() != n || data.last.size() != n)
    throw ArgumentError("routePresence", "presence data does not list every requirement");
  for (std::size_t r = 0; r < n; ++r)
    if (data.first[r] < 0 || data.last[r] < data.first[r] || data.last[r] >= pos.size())
      throw ArgumentError("routePresence", "layer range outside the route");
  GECODE_POST;
  ViewArray<BoolView> xv(home, x);
  ViewArray<IntView> pv(home, pos);
  GECODE_ES_FAIL(RoutePresence::post(home, xv, pv, data));
}

}  // namespace redplan::propagators
