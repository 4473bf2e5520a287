// SPDX-License-Identifier: BSD-3-Clause
// FleetProfile: a joint lower bound on z = e + safetyCoef * safety (e the scaled energy term, safety
// the scaled SAF, safetyCoef <= 0) over the number of used agents of each enumerated type.
// E = P_used * H is a product: fewer agents draw less power but make the plan longer and its
// requirements last longer, so bounding P and H (and SAF) separately is weak. The model side
// (cp/model/fleet_bounds) enumerates the used-count vectors u and derives, for each, a power floor
// P(u), a horizon floor H(u) and a safety ceiling S(u) valid in every plan whose used counts are u.
// Then in every solution, for its own u: z >= floor(scale * P(u) * max(H.min, H(u))) +
// safetyCoef * min(safety.max, S(u)). The propagator takes the least of this over the entries
// still possible (every U_m in its domain, H(u) <= H.max, S(u) >= safety.min, bound <= z.max),
// raises z to it, raises H and lowers safety to the possible entries' extremes, and removes used
// counts that no possible entry supports.
#pragma once

#include <gecode/int.hh>

#include <memory>
#include <vector>

namespace redplan::propagators {

/// Constant data.
struct FleetProfileData {
  struct Entry {
    std::vector<int> used;  ///< used agents per enumerated type (parallel to the U views)
    double watts = 0.0;     ///< power floor of plans with these used counts [W]
    int horizon = 0;        ///< horizon floor of such plans [s]
    int safety = 0;         ///< ceiling of their scaled SAF
  };
  std::vector<Entry> entries;
  double scale = 0.0;  ///< e = floor(scale * watts * H) (propagators/energy_bound.hpp)
  int safetyCoef = 0;  ///< <= 0
};

/// The bound on z of the entries consistent with the given domains (least over the possible
/// entries; Gecode::Int::Limits::max + 1 as long long when none is possible). Exposed for tests.
[[nodiscard]] long long fleetProfileBound(const FleetProfileData& data, const std::vector<std::pair<int, int>>& usedRanges,
                                          int hMin, int hMax, int safetyMin, int safetyMax, long long zMax);

/// The propagator (views: used counts U per enumerated type, H, safety, z).
class FleetProfile : public Gecode::Propagator {
 public:
  static Gecode::ExecStatus post(Gecode::Home home, Gecode::ViewArray<Gecode::Int::IntView>& used,
                                 Gecode::Int::IntView h, Gecode::Int::IntView safety, Gecode::Int::IntView z,
                                 std::shared_ptr<const FleetProfileData> data);
  FleetProfile(Gecode::Space& home, FleetProfile& other);
  Gecode::Propagator* copy(Gecode::Space& home) override;
  Gecode::PropCost cost(const Gecode::Space& home, const Gecode::ModEventDelta& med) const override;
  void reschedule(Gecode::Space& home) override;
  Gecode::ExecStatus propagate(Gecode::Space& home, const Gecode::ModEventDelta& med) override;
  std::size_t dispose(Gecode::Space& home) override;

 private:
  FleetProfile(Gecode::Home home, Gecode::ViewArray<Gecode::Int::IntView>& used, Gecode::Int::IntView h,
               Gecode::Int::IntView safety, Gecode::Int::IntView z, std::shared_ptr<const FleetProfileData> data);
  Gecode::ViewArray<Gecode::Int::IntView> used_;
  Gecode::Int::IntView h_, safety_, z_;
  std::shared_ptr<const FleetProfileData> data_;
};

/// Post the propagator. The caller guarantees, for every solution with used counts u: some entry
/// has used == u, and its watts, horizon and safety bound that solution's power, H and safety; and
/// z = e + safetyCoef * safety with e = floor(scale * power * H). Throws ArgumentError on sizes.
void fleetProfile(Gecode::Home home, const Gecode::IntVarArgs& used, Gecode::IntVar h, Gecode::IntVar safety,
                  Gecode::IntVar z, FleetProfileData data);

}  // namespace redplan::propagators
