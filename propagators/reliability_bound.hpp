// SPDX-License-Identifier: BSD-3-Clause
// ReliabilityBound: r = floor(K * R(A_s, F_s)) from the current domains, so that branch and bound
// prunes on safety before a composition is complete (semantics §1, §4).
// R(n, [ts,te]) = prod_i rsub(req_i, sum_m perType_i[m] * n_m, p_i(ts,te)) is non-decreasing in
// every count and in each instance's survival p_i = S(te)/S(ts), which is non-increasing in te and
// non-decreasing in ts for any failure distribution (the cumulative hazard never decreases). Hence
// R at (max counts, ts as late and te as early as the domains allow) bounds r from above and
// R at (min counts, earliest ts, latest te) from below; at a full assignment r is exact.
// A duration view d = te - ts (its lower bound fed by the legs inside the requirement) tightens
// the upper bound for models whose survival over a fixed length is largest at the earliest start
// (constant, exponential, Weibull with beta >= 1): S(ts.min + d.min) / S(ts.min).
// Backwards, for those models, r >= r.min caps d: the largest d whose upper bound still reaches
// r.min (bisection; the bound is non-increasing in d), so a cost bound that demands high safety
// shortens requirements before their times are branched on.
#pragma once

#include <gecode/int.hh>

#include <memory>
#include <string>
#include <vector>

namespace redplan::propagators {

/// One factor rsub(required, avail, p) of R.
struct ReliabilityFactor {
  std::vector<int> perType;  ///< instances of the component class per counted agent of each type
  int required = 1;          ///< req_i >= 1
  int failureKind = 0;       ///< 0 constant (p = failure probability), 1 exponential, 2 Weibull
  double p = 0.0;            ///< constant failure probability
  double lambda = 0.0;       ///< exponential rate [1/s]
  double eta = 0.0;          ///< Weibull scale [s]
  double beta = 1.0;         ///< Weibull shape
  std::string component;     ///< class IRI (explanations)
  /// Survival of one instance over [ts, te] seconds (S(te)/S(ts); 1-p for constant models).
  [[nodiscard]] double survival(double ts, double te) const;
  /// An upper bound of survival(ts, te) over ts in [tsMin, tsMax], te >= teMin, te - ts >= durMin.
  [[nodiscard]] double survivalUpper(double tsMin, double tsMax, double teMin, double durMin) const;
};

/// rsub(r, n, p) = 1 - (1 - p^r)^(n/r) if n >= r else 0.
[[nodiscard]] double rsub(int required, int available, double p);
/// R for counts n over [ts, te].
[[nodiscard]] double reliabilityOf(const std::vector<ReliabilityFactor>& factors, const std::vector<int>& n,
                                   double ts, double te);
/// floor(resolution * R), the integer the propagator assigns to r.
[[nodiscard]] int scaledReliability(const std::vector<ReliabilityFactor>& factors, const std::vector<int>& n,
                                    double ts, double te, int resolution);

/// The propagator (views: counts, ts, te, r).
class ReliabilityBound : public Gecode::Propagator {
 public:
  static Gecode::ExecStatus post(Gecode::Home home, Gecode::ViewArray<Gecode::Int::IntView>& n,
                                 Gecode::Int::IntView ts, Gecode::Int::IntView te, Gecode::Int::IntView dur,
                                 Gecode::Int::IntView r,
                                 std::shared_ptr<const std::vector<ReliabilityFactor>> factors, int resolution);
  ReliabilityBound(Gecode::Space& home, ReliabilityBound& other);
  Gecode::Propagator* copy(Gecode::Space& home) override;
  Gecode::PropCost cost(const Gecode::Space& home, const Gecode::ModEventDelta& med) const override;
  void reschedule(Gecode::Space& home) override;
  Gecode::ExecStatus propagate(Gecode::Space& home, const Gecode::ModEventDelta& med) override;
  std::size_t dispose(Gecode::Space& home) override;

 private:
  ReliabilityBound(Gecode::Home home, Gecode::ViewArray<Gecode::Int::IntView>& n, Gecode::Int::IntView ts,
                   Gecode::Int::IntView te, Gecode::Int::IntView dur, Gecode::Int::IntView r,
                   std::shared_ptr<const std::vector<ReliabilityFactor>> factors, int resolution);
  Gecode::ViewArray<Gecode::Int::IntView> n_;
  Gecode::Int::IntView ts_, te_, dur_, r_;
  std::shared_ptr<const std::vector<ReliabilityFactor>> factors_;
  int resolution_;
};

/// Post r = floor(resolution * R(n, [ts, te])) (bounds of r narrowed from the domains of n, ts, te,
/// and of dur, which the caller keeps equal to te - ts).
void reliabilityBound(Gecode::Home home, const Gecode::IntVarArgs& n, Gecode::IntVar ts, Gecode::IntVar te,
                      Gecode::IntVar dur, Gecode::IntVar r, std::vector<ReliabilityFactor> factors, int resolution);
/// Same, with dur = te - ts posted here.
void reliabilityBound(Gecode::Home home, const Gecode::IntVarArgs& n, Gecode::IntVar ts, Gecode::IntVar te,
                      Gecode::IntVar r, std::vector<ReliabilityFactor> factors, int resolution);

}  // namespace redplan::propagators
