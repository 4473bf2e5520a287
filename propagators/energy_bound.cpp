// SPDX-License-Identifier: BSD-3-Clause
// Energy bound propagator (see the header).
#include "propagators/energy_bound.hpp"

#include <cmath>

#include "propagators/argument_error.hpp"

namespace redplan::propagators {

using namespace Gecode;
using Int::BoolView;
using Int::IntView;

int scaledEnergy(double scale, double watts, long long h) {
  const double v = std::floor(scale * watts * static_cast<double>(h) + 1e-7);
  if (v > Int::Limits::max) return Int::Limits::max;
  return static_cast<int>(v);
}

EnergyBound::EnergyBound(Home home, ViewArray<BoolView>& used, IntView h, IntView e, double* power, double scale,
                         IntView floor)
    : Propagator(home), used_(used), h_(h), e_(e), floor_(floor), power_(power), scale_(scale) {
  used_.subscribe(home, *this, Int::PC_BOOL_VAL);
  h_.subscribe(home, *this, Int::PC_INT_BND);
  e_.subscribe(home, *this, Int::PC_INT_BND);
  floor_.subscribe(home, *this, Int::PC_INT_BND);
}

EnergyBound::EnergyBound(Space& home, EnergyBound& other) : Propagator(home, other), scale_(other.scale_) {
  used_.update(home, other.used_);
  h_.update(home, other.h_);
  e_.update(home, other.e_);
  floor_.update(home, other.floor_);
  power_ = home.alloc<double>(other.used_.size());
  for (int a = 0; a < other.used_.size(); ++a) power_[a] = other.power_[a];
}

Propagator* EnergyBound::copy(Space& home) { return new (home) EnergyBound(home, *this); }

PropCost EnergyBound::cost(const Space&, const ModEventDelta&) const {
  return PropCost::linear(PropCost::LO, used_.size() + 2);
}

void EnergyBound::reschedule(Space& home) {
  used_.reschedule(home, *this, Int::PC_BOOL_VAL);
  h_.reschedule(home, *this, Int::PC_INT_BND);
  e_.reschedule(home, *this, Int::PC_INT_BND);
  floor_.reschedule(home, *this, Int::PC_INT_BND);
}

std::size_t EnergyBound::dispose(Space& home) {
  used_.cancel(home, *this, Int::PC_BOOL_VAL);
  h_.cancel(home, *this, Int::PC_INT_BND);
  e_.cancel(home, *this, Int::PC_INT_BND);
  floor_.cancel(home, *this, Int::PC_INT_BND);
  (void)Propagator::dispose(home);
  return sizeof(*this);
}

ExecStatus EnergyBound::propagate(Space& home, const ModEventDelta&) {
  bool changed = true;
  while (changed) {
    changed = false;
    double pMin = 0, pMax = 0;
    for (int a = 0; a < used_.size(); ++a) {
      if (used_[a].one()) pMin += power_[a];
      if (!used_[a].zero()) pMax += power_[a];
    }
    // The floor never exceeds the power of the used agents, so neither does max(committed, floor).
    GECODE_ME_CHECK(floor_.lq(home, static_cast<int>(std::min<double>(std::floor(pMax + 1e-9), Int::Limits::max))));
    const double pLow = std::max(pMin, static_cast<double>(floor_.min()));
    GECODE_ME_CHECK(e_.gq(home, scaledEnergy(scale_, pLow, h_.min())));
    GECODE_ME_CHECK(e_.lq(home, scaledEnergy(scale_, pMax, h_.max())));
    // Horizon: the largest h with scaledEnergy(pLow, h) <= e.max (monotone in h: bisection).
    if (pLow > 0 && scale_ > 0 && scaledEnergy(scale_, pLow, h_.max()) > e_.max()) {
      long long lo = h_.min(), hi = h_.max();  // scaledEnergy(lo) <= e.max holds after the gq above
      while (lo < hi) {
        const long long mid = lo + (hi - lo + 1) / 2;
        if (scaledEnergy(scale_, pLow, mid) <= e_.max()) lo = mid;
        else hi = mid - 1;
      }
      GECODE_ME_CHECK(h_.lq(home, static_cast<int>(lo)));
      changed = true;
    }
    // Floor: the largest f with scaledEnergy(f, H.min) <= e.max (monotone in f: bisection).
    if (scale_ > 0 && h_.min() > 0 && scaledEnergy(scale_, floor_.max(), h_.min()) > e_.max()) {
      long long lo = floor_.min(), hi = floor_.max();  // lo fits after the gq above
      while (lo < hi) {
        const long long mid = lo + (hi - lo + 1) / 2;
        if (scaledEnergy(scale_, static_cast<double>(mid), h_.min()) <= e_.max()) lo = mid;
        else hi = mid - 1;
      }
      GECODE_ME_CHECK(floor_.lq(home, static_cast<int>(lo)));
      changed = true;
    }
    // Agents that no longer fit at the horizon's lower bound.
    for (int a = 0; a < used_.size(); ++a) {
      if (!used_[a].none() || power_[a] <= 0) continue;
      if (scaledEnergy(scale_, pMin + power_[a], h_.min()) > e_.max()) {
        GECODE_ME_CHECK(used_[a].zero(home));
        changed = true;
      }
    }
  }
  if (used_.assigned() && h_.assigned() && floor_.assigned()) return home.ES_SUBSUMED(*this);
  return ES_FIX;
}

ExecStatus EnergyBound::post(Home home, ViewArray<BoolView>& used, IntView h, IntView e,
                             const std::vector<double>& power, double scale, IntView floor) {
  double* p = static_cast<Space&>(home).alloc<double>(used.size());
  for (int a = 0; a < used.size(); ++a) p[a] = power[static_cast<std::size_t>(a)];
  (void) new (home) EnergyBound(home, used, h, e, p, scale, floor);
  return ES_OK;
}

void energyBound(Home home, const BoolVarArgs& used, IntVar h, IntVar e, const std::vector<double>& power,
                 double scale) {
  energyBound(home, used, h, e, power, scale, IntVar(home, 0, 0));
}

void energyBound(Home home, const BoolVarArgs& used, IntVar h, IntVar e, const std::vector<double>& power,
                 double scale, IntVar powerFloor) {
  if (static_cast<int>(power.size()) != used.size())
    throw ArgumentError("energyBound", "power does not list every agent");
  for (double p : power)
    if (!(p >= 0)) throw ArgumentError("energyBound", "negative or NaN power");
  if (!(scale >= 0)) throw ArgumentError("energyBound", "negative or NaN scale");
  GECODE_POST;
  if (h.min() < 0) GECODE_ME_FAIL(IntView(h).gq(home, 0));
  ViewArray<BoolView> u(home, used);
  if (powerFloor.min() < 0) GECODE_ME_FAIL(IntView(powerFloor).gq(home, 0));
  GECODE_ES_FAIL(EnergyBound::post(home, u, IntView(h), IntView(e), power, scale, IntView(powerFloor)));
}

}  // namespace redplan::propagators
