// SPDX-License-Identifier: BSD-3-Clause
// Reliability bound propagator and the closed-form R it bounds (semantics §1).
#include "propagators/reliability_bound.hpp"

#include <algorithm>
#include <cmath>

#include <gecode/minimodel.hh>

#include "propagators/argument_error.hpp"

namespace redplan::propagators {

using namespace Gecode;
using Int::IntView;

double ReliabilityFactor::survival(double ts, double te) const {
  switch (failureKind) {
    case 1:  // S(t) = exp(-lambda t)
      return std::exp(-lambda * std::max(0.0, te - ts));
    case 2: {  // S(t) = exp(-(t/eta)^beta)
      if (eta <= 0) return 0.0;
      const double h = std::pow(std::max(0.0, te) / eta, beta) - std::pow(std::max(0.0, ts) / eta, beta);
      return std::exp(-std::max(0.0, h));
    }
    default:
      return 1.0 - p;
  }
}

double ReliabilityFactor::survivalUpper(double tsMin, double tsMax, double teMin, double durMin) const {
  const double plain = survival(std::min(tsMax, teMin), teMin);
  const double d = std::max({0.0, durMin, teMin - tsMax});
  switch (failureKind) {
    case 1: return std::min(plain, std::exp(-lambda * d));
    case 2:
      if (beta >= 1.0 && eta > 0) return std::min(plain, survival(std::max(0.0, tsMin), std::max(0.0, tsMin) + d));
      return plain;
    default: return plain;
  }
}

double rsub(int required, int available, double p) {
  if (required <= 0) return 1.0;
  if (available < required) return 0.0;
  const double q = 1.0 - std::pow(p, required);
  return 1.0 - std::pow(q, static_cast<double>(available) / required);
}

double reliabilityOf(const std::vector<ReliabilityFactor>& factors, const std::vector<int>& n, double ts,
                     double te) {
  double r = 1.0;
  for (const auto& f : factors) {
    long long avail = 0;
    for (std::size_t m = 0; m < n.size() && m < f.perType.size(); ++m)
      avail += static_cast<long long>(f.perType[m]) * n[m];
    r *= rsub(f.required, static_cast<int>(avail), f.survival(ts, te));
  }
  return r;
}

namespace {
template <class Survival>
int scaledWith(const std::vector<ReliabilityFactor>& factors, const std::vector<int>& n, Survival survival,
               int resolution) {
  double r = 1.0;
  for (const auto& f : factors) {
    long long avail = 0;
    for (std::size_t m = 0; m < n.size() && m < f.perType.size(); ++m) avail += static_cast<long long>(f.perType[m]) * n[m];
    r *= rsub(f.required, static_cast<int>(avail), survival(f));
  }
  const double v = std::floor(r * resolution + 1e-9);
  return static_cast<int>(std::clamp(v, 0.0, static_cast<double>(resolution)));
}
/// Whether survivalUpper tightens with the duration bound (exponential, Weibull with beta >= 1).
bool dependsOnDuration(const std::vector<ReliabilityFactor>& factors) {
  for (const auto& f : factors)
    if (f.failureKind == 1 || (f.failureKind == 2 && f.beta >= 1.0 && f.eta > 0)) return true;
  return false;
}
}  // namespace

int scaledReliability(const std::vector<ReliabilityFactor>& factors, const std::vector<int>& n, double ts,
                      double te, int resolution) {
  // The tiny epsilon keeps values such as 0.95*0.95 that are exact in decimal from flooring one below.
  const double v = std::floor(reliabilityOf(factors, n, ts, te) * resolution + 1e-9);
  return static_cast<int>(std::clamp(v, 0.0, static_cast<double>(resolution)));
}

ReliabilityBound::ReliabilityBound(Home home, ViewArray<IntView>& n, IntView ts, IntView te, IntView dur, IntView r,
                                   std::shared_ptr<const std::vector<ReliabilityFactor>> factors,
                                   int resolution)
    : Propagator(home), n_(n), ts_(ts), te_(te), dur_(dur), r_(r), factors_(std::move(factors)), resolution_(resolution) {
  n_.subscribe(home, *this, Int::PC_INT_BND);
  ts_.subscribe(home, *this, Int::PC_INT_BND);
  te_.subscribe(home, *this, Int::PC_INT_BND);
  dur_.subscribe(home, *this, Int::PC_INT_BND);
  r_.subscribe(home, *this, Int::PC_INT_BND);
  home.notice(*this, AP_DISPOSE);
}

ReliabilityBound::ReliabilityBound(Space& home, ReliabilityBound& other)
    : Propagator(home, other), factors_(other.factors_), resolution_(other.resolution_) {
  n_.update(home, other.n_);
  ts_.update(home, other.ts_);
  te_.update(home, other.te_);
  dur_.update(home, other.dur_);
  r_.update(home, other.r_);
}

Propagator* ReliabilityBound::copy(Space& home) { return new (home) ReliabilityBound(home, *this); }

PropCost ReliabilityBound::cost(const Space&, const ModEventDelta&) const {
  return PropCost::linear(PropCost::LO, n_.size() + 3);
}

void ReliabilityBound::reschedule(Space& home) {
  n_.reschedule(home, *this, Int::PC_INT_BND);
  ts_.reschedule(home, *this, Int::PC_INT_BND);
  te_.reschedule(home, *this, Int::PC_INT_BND);
  dur_.reschedule(home, *this, Int::PC_INT_BND);
  r_.reschedule(home, *this, Int::PC_INT_BND);
}

std::size_t ReliabilityBound::dispose(Space& home) {
  home.ignore(*this, AP_DISPOSE);
  n_.cancel(home, *this, Int::PC_INT_BND);
  ts_.cancel(home, *this, Int::PC_INT_BND);
  te_.cancel(home, *this, Int::PC_INT_BND);
  dur_.cancel(home, *this, Int::PC_INT_BND);
  r_.cancel(home, *this, Int::PC_INT_BND);
  factors_.~shared_ptr();
  (void)Propagator::dispose(home);
  return sizeof(*this);
}

ExecStatus ReliabilityBound::propagate(Space& home, const ModEventDelta&) {
  std::vector<int> lo(static_cast<std::size_t>(n_.size())), hi(lo.size());
  for (int m = 0; m < n_.size(); ++m) {
    lo[static_cast<std::size_t>(m)] = n_[m].min();
    hi[static_cast<std::size_t>(m)] = n_[m].max();
  }
  const double tsMin = ts_.min(), tsMax = ts_.max(), teMin = te_.min(), durMin = dur_.min();
  const int upper = scaledWith(
      *factors_, hi, [&](const ReliabilityFactor& f) { return f.survivalUpper(tsMin, tsMax, teMin, durMin); },
      resolution_);
  const int lower = scaledReliability(*factors_, lo, ts_.min(), te_.max(), resolution_);
  GECODE_ME_CHECK(r_.lq(home, upper));
  GECODE_ME_CHECK(r_.gq(home, lower));
  if (n_.assigned() && ts_.assigned() && te_.assigned()) return home.ES_SUBSUMED(*this);
  // Backwards: a required reliability caps the duration. The upper bound at duration lower bound
  // d is non-increasing in d, so if it is below r.min for some d, every duration >= d is
  // impossible; the smallest such d is found by bisection. This is what lets a cost bound that
  // demands SAF close to 1 shorten the requirements (and with them the horizon) before the times
  // are branched on.
  if (r_.min() > 0 && dur_.max() > dur_.min() && dependsOnDuration(*factors_)) {
    auto upperAt = [&](double d) {
      return scaledWith(
          *factors_, hi, [&](const ReliabilityFactor& f) { return f.survivalUpper(tsMin, tsMax, teMin, d); },
          resolution_);
    };
    const int need = r_.min();
    if (upperAt(dur_.max()) < need) {
      int ok = dur_.min(), bad = dur_.max();  // upperAt(ok) >= need (ok = dur.min gives `upper`)
      while (bad - ok > 1) {
        const int mid = ok + (bad - ok) / 2;
        (upperAt(mid) >= need ? ok : bad) = mid;
      }
      GECODE_ME_CHECK(dur_.lq(home, ok));
      return ES_NOFIX;
    }
  }
  return ES_FIX;
}

ExecStatus ReliabilityBound::post(Home home, ViewArray<IntView>& n, IntView ts, IntView te, IntView dur, IntView r,
                                  std::shared_ptr<const std::vector<ReliabilityFactor>> factors, int resolution) {
  (void) new (home) ReliabilityBound(home, n, ts, te, dur, r, std::move(factors), resolution);
  return ES_OK;
}

void reliabilityBound(Home home, const IntVarArgs& n, IntVar ts, IntVar te, IntVar r,
                      std::vector<ReliabilityFactor> factors, int resolution) {
  GECODE_POST;
  IntVar dur(home, Int::Limits::min, Int::Limits::max);
  rel(home, dur == te - ts);
  reliabilityBound(home, n, ts, te, dur, r, std::move(factors), resolution);
}

void reliabilityBound(Home home, const IntVarArgs& n, IntVar ts, IntVar te, IntVar dur, IntVar r,
                      std::vector<ReliabilityFactor> factors, int resolution) {
  if (resolution <= 0) throw ArgumentError("reliabilityBound", "resolution must be positive");
  for (const auto& f : factors) {
    if (static_cast<int>(f.perType.size()) != n.size())
      throw ArgumentError("reliabilityBound", "factor size differs from the number of counts");
    for (int c : f.perType)
      if (c < 0) throw ArgumentError("reliabilityBound", "negative availability coefficient");
  }
  GECODE_POST;
  ViewArray<IntView> views(home, n);
  GECODE_ES_FAIL(ReliabilityBound::post(home, views, IntView(ts), IntView(te), IntView(dur), IntView(r),
                                        std::make_shared<const std::vector<ReliabilityFactor>>(std::move(factors)),
                                        resolution));
}

}  // namespace redplan::propagators
