// SPDX-License-Identifier: BSD-3-Clause
// EnergyBound: e = floor(scale * (sum_a power[a] * used[a]) * H), the scaled energy term of the cost
// (semantics §4: E = sum over agents taking part of P(a) * H). The product of the used set and the
// horizon is not linear, so Gecode's linear cannot bound it; this propagator does, from the agents
// that must be used (used = 1) and the horizon's lower bound, which is what lets branch and bound cut
// on energy early. It also prunes back: an agent whose power would push e beyond its maximum at the
// horizon's lower bound is not used, and H is capped by e's maximum over the power already committed.
// An optional power floor f (a variable with f <= sum P used in every solution, e.g. the power of
// the agents the requirements need, cp/model/cost_bounds) strengthens both: the power taken at
// H.min is max(committed, f.min), and f.max is capped by e.max at H.min.
#pragma once

#include <gecode/int.hh>

#include <vector>

namespace redplan::propagators {

/// floor(scale * watts * h + tiny), the value e takes at a full assignment.
[[nodiscard]] int scaledEnergy(double scale, double watts, long long h);

/// The propagator (views: used per agent, H, e).
class EnergyBound : public Gecode::Propagator {
 public:
  static Gecode::ExecStatus post(Gecode::Home home, Gecode::ViewArray<Gecode::Int::BoolView>& used,
                                 Gecode::Int::IntView h, Gecode::Int::IntView e, const std::vector<double>& power,
                                 double scale, Gecode::Int::IntView floor);
  EnergyBound(Gecode::Space& home, EnergyBound& other);
  Gecode::Propagator* copy(Gecode::Space& home) override;
  Gecode::PropCost cost(const Gecode::Space& home, const Gecode::ModEventDelta& med) const override;
  void reschedule(Gecode::Space& home) override;
  Gecode::ExecStatus propagate(Gecode::Space& home, const Gecode::ModEventDelta& med) override;
  std::size_t dispose(Gecode::Space& home) override;

 private:
  EnergyBound(Gecode::Home home, Gecode::ViewArray<Gecode::Int::BoolView>& used, Gecode::Int::IntView h,
              Gecode::Int::IntView e, double* power, double scale, Gecode::Int::IntView floor);
  Gecode::ViewArray<Gecode::Int::BoolView> used_;
  Gecode::Int::IntView h_, e_;
  Gecode::Int::IntView floor_;  // power floor [W]; a constant 0 without one
  double* power_;  // space-allocated, copied into each clone
  double scale_;
};

/// Post e = floor(scale * sum(power[a] * used[a]) * H); power >= 0, scale >= 0.
void energyBound(Gecode::Home home, const Gecode::BoolVarArgs& used, Gecode::IntVar h, Gecode::IntVar e,
                 const std::vector<double>& power, double scale);

/// As above with a power floor: the caller guarantees powerFloor <= sum(power[a] * used[a]) in
/// every solution (it is a lower bound source, not a definition); its maximum is pruned by e.
void energyBound(Gecode::Home home, const Gecode::BoolVarArgs& used, Gecode::IntVar h, Gecode::IntVar e,
                 const std::vector<double>& power, double scale, Gecode::IntVar powerFloor);

}  // namespace redplan::propagators
