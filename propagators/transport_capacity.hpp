// SPDX-License-Identifier: BSD-3-Clause
// TransportCapacity: per leg, carried demand within carrier capacity (semantics §3.4).
// Between two consecutive layers every agent a goes from location from[a] to to[a]. For every
// ordered pair (l, l') with l != l' and every capacity dimension d (d = 0: transport units,
// d >= 1: per-class limits such as "at most 2 BulkyAgent on a SherpaTT"):
//   sum_a demand[d][a] * [from_a = l and to_a = l'] <= sum_b capacity[d][b] * [from_b = l and to_b = l'].
// Mobile agents move themselves (demand 0) and offer capacity; immobile ones ask for it. Because all
// agents on one leg of one layer gap form one group in the layered model, this aggregate condition
// is exactly the per-leg carrying rule once positions are fixed; before that it prunes: a leg whose
// possible capacity cannot cover the demand already committed to it fails, an immobile agent that
// no longer fits is kept off the leg, and a carrier that is indispensable is forced onto it.
#pragma once

#include <gecode/int.hh>

#include <memory>
#include <vector>

namespace redplan::propagators {

/// Demands and capacities per dimension and agent.
struct TransportData {
  int locations = 0;                        ///< positions range over 0..locations-1
  std::vector<std::vector<int>> demand;     ///< [dimension][agent]
  std::vector<std::vector<int>> capacity;   ///< [dimension][agent]
};

/// The checker: does a full assignment of from/to respect every leg's capacity?
[[nodiscard]] bool legsWithinCapacity(const TransportData& data, const std::vector<int>& from,
                                      const std::vector<int>& to);

/// The propagator (views: from positions, to positions, same agent order).
class TransportCapacity : public Gecode::Propagator {
 public:
  static Gecode::ExecStatus post(Gecode::Home home, Gecode::ViewArray<Gecode::Int::IntView>& from,
                                 Gecode::ViewArray<Gecode::Int::IntView>& to,
                                 std::shared_ptr<const TransportData> data);
  TransportCapacity(Gecode::Space& home, TransportCapacity& other);
  Gecode::Propagator* copy(Gecode::Space& home) override;
  Gecode::PropCost cost(const Gecode::Space& home, const Gecode::ModEventDelta& med) const override;
  void reschedule(Gecode::Space& home) override;
  Gecode::ExecStatus propagate(Gecode::Space& home, const Gecode::ModEventDelta& med) override;
  std::size_t dispose(Gecode::Space& home) override;

 private:
  TransportCapacity(Gecode::Home home, Gecode::ViewArray<Gecode::Int::IntView>& from,
                    Gecode::ViewArray<Gecode::Int::IntView>& to, std::shared_ptr<const TransportData> data);
  Gecode::ViewArray<Gecode::Int::IntView> from_, to_;
  std::shared_ptr<const TransportData> data_;
};

/// Post the per-leg capacity rule between two layers.
void transportCapacity(Gecode::Home home, const Gecode::IntVarArgs& from, const Gecode::IntVarArgs& to,
                       TransportData data);

}  // namespace redplan::propagators
