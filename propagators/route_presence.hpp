// SPDX-License-Identifier: BSD-3-Clause
// RoutePresence: an agent serving a requirement is at its location over all the requirement's
// layers (semantics §3.2: present at l_s during the whole [tau(ts), tau(te)]), and an agent whose
// route cannot be there at some such layer does not serve it. One propagator per agent covers all
// requirements: x[r] = 1 fixes pos[k] = loc[r] for k in [first[r], last[r]]; loc[r] missing from some
// pos[k] in that range sets x[r] = 0. Conflicts between requirements that overlap at different
// locations follow through the shared position variables.
#pragma once

#include <gecode/int.hh>

#include <vector>

namespace redplan::propagators {

/// Layer range and location of each requirement.
struct PresenceData {
  std::vector<int> location;  ///< per requirement
  std::vector<int> first;     ///< first layer (ts)
  std::vector<int> last;      ///< last layer (te), >= first
};

/// Checker: x[r] = 1 implies pos[k] = location[r] on the range.
[[nodiscard]] bool presenceHolds(const PresenceData& data, const std::vector<int>& x, const std::vector<int>& pos);

/// The propagator (views: x per requirement, pos per layer).
class RoutePresence : public Gecode::Propagator {
 public:
  static Gecode::ExecStatus post(Gecode::Home home, Gecode::ViewArray<Gecode::Int::BoolView>& x,
                                 Gecode::ViewArray<Gecode::Int::IntView>& pos, const PresenceData& data);
  RoutePresence(Gecode::Space& home, RoutePresence& other);
  Gecode::Propagator* copy(Gecode::Space& home) override;
  Gecode::PropCost cost(const Gecode::Space& home, const Gecode::ModEventDelta& med) const override;
  void reschedule(Gecode::Space& home) override;
  Gecode::ExecStatus propagate(Gecode::Space& home, const Gecode::ModEventDelta& med) override;
  std::size_t dispose(Gecode::Space& home) override;

 private:
  RoutePresence(Gecode::Home home, Gecode::ViewArray<Gecode::Int::BoolView>& x,
                Gecode::ViewArray<Gecode::Int::IntView>& pos, int* location, int* first, int* last);
  Gecode::ViewArray<Gecode::Int::BoolView> x_;
  Gecode::ViewArray<Gecode::Int::IntView> pos_;
  int* location_;  // space-allocated tables, copied into each clone
  int* first_;
  int* last_;
};

/// Post route/presence consistency for one agent.
void routePresence(Gecode::Home home, const Gecode::BoolVarArgs& x, const Gecode::IntVarArgs& pos,
                   const PresenceData& data);

}  // namespace redplan::propagators
