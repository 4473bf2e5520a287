// SPDX-License-Identifier: BSD-3-Clause
// LayerDistance: lower bounds on the duration of layer intervals from the longest path through
// the layers. The times of a mission are layer times tau_0 <= ... <= tau_{K-1} with gaps
// g_k = tau_{k+1} - tau_k. Some facts bound a sum of consecutive gaps from below without bounding
// any single gap: an agent serving two requirements (layers i < j apart) needs its travel between
// them, sum g_i..g_{j-1} >= w (cp/model/cost_bounds, agent sequencing). Gecode's bounds
// propagation sees such a fact on the times (tau_j.min >= tau_i.min + w) but not on a duration
// d = tau_b - tau_a that contains it, and the reliability bound of a requirement reads exactly
// that duration. This propagator computes, for each interval [a, b], the longest path from layer a
// to layer b over the edges k -> k+1 (weight g_k.min) and the active facts i -> j (weight w), and
// raises d.min to it. Meaning (the checker): gaps >= 0, every active fact holds, and each d >= the
// sum of its gaps (the model posts d = that sum). An inactive fact whose gaps cannot reach w is switched off.
#pragma once

#include <gecode/int.hh>

#include <memory>
#include <utility>
#include <vector>

namespace redplan::propagators {

/// Constant data.
struct LayerDistanceData {
  /// b => g_from + ... + g_{to-1} >= weight (from <= to; from == to means "never active").
  struct Fact {
    int from = 0;
    int to = 0;
    int weight = 0;
  };
  int gaps = 0;                               ///< number of gap views (layers - 1)
  std::vector<Fact> facts;                    ///< parallel to the Boolean views
  std::vector<std::pair<int, int>> intervals;  ///< [a, b] layer pairs, parallel to the duration views
};

/// Checker on a full assignment.
[[nodiscard]] bool layerDistanceHolds(const LayerDistanceData& data, const std::vector<int>& gaps,
                                      const std::vector<int>& active, const std::vector<int>& durations);

/// The propagator (views: gaps, fact Booleans, durations).
class LayerDistance : public Gecode::Propagator {
 public:
  static Gecode::ExecStatus post(Gecode::Home home, Gecode::ViewArray<Gecode::Int::IntView>& gaps,
                                 Gecode::ViewArray<Gecode::Int::BoolView>& active,
                                 Gecode::ViewArray<Gecode::Int::IntView>& durations,
                                 std::shared_ptr<const LayerDistanceData> data);
  LayerDistance(Gecode::Space& home, LayerDistance& other);
  Gecode::Propagator* copy(Gecode::Space& home) override;
  Gecode::PropCost cost(const Gecode::Space& home, const Gecode::ModEventDelta& med) const override;
  void reschedule(Gecode::Space& home) override;
  Gecode::ExecStatus propagate(Gecode::Space& home, const Gecode::ModEventDelta& med) override;
  std::size_t dispose(Gecode::Space& home) override;

 private:
  LayerDistance(Gecode::Home home, Gecode::ViewArray<Gecode::Int::IntView>& gaps,
                Gecode::ViewArray<Gecode::Int::BoolView>& active, Gecode::ViewArray<Gecode::Int::IntView>& durations,
                std::shared_ptr<const LayerDistanceData> data);
  Gecode::ViewArray<Gecode::Int::IntView> gaps_;
  Gecode::ViewArray<Gecode::Int::BoolView> active_;
  Gecode::ViewArray<Gecode::Int::IntView> durations_;
  std::shared_ptr<const LayerDistanceData> data_;
};

/// Post the propagator. Throws ArgumentError on sizes or layer indices that do not fit.
void layerDistance(Gecode::Home home, const Gecode::IntVarArgs& gaps, const Gecode::BoolVarArgs& active,
                   const Gecode::IntVarArgs& durations, LayerDistanceData data);

}  // namespace redplan::propagators
