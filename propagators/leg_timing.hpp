// SPDX-License-Identifier: BSD-3-Clause
// LegTiming: the time between two consecutive layers must hold every leg made in that gap:
//   gap_k = tau_{k+1} - tau_k >= rho(G) + max over mobile members of G of travel(l, l')
// for every group G of agents going l -> l' in gap k (semantics §3.4: a leg takes at least
// distance / v of its slowest carrier and departs after the reconfiguration at l has finished).
// rho follows the verifier's reading: the members are partitioned by the leg they arrived on
// (agents that never moved form singleton coalitions, except those that start docked, which form
// one coalition per start group: <start-coalition/>, cp/plan/verify_motion.cpp); with more than one coalition
// rho = t_a * #coalitions + t_b * |G| (paper), or the upstream sum.
// The reconfiguration may start as soon as the last member has arrived (semantics §3.4 asks only
// that the departure follows it), possibly long before tau_k while the members still serve there.
// Given the layer times, the leg departs at max(tau_k, tau_alpha + rho), alpha being the layer at
// which the group's last member arrived (its last move ended there; 0 if it never moved):
//   tau_{k+1} >= tau_k + travel  and  tau_{k+1} >= tau_alpha + rho + travel.
// Without the layer times (the gap-only form kept for FlatZinc and old callers) the leg departs at
// tau_k + rho, which is always late enough but may be later than necessary.
// Before all positions are known the bound uses the members that are certain (rho and travel
// both grow with the group); the propagator also removes destinations a mobile agent cannot reach
// within the largest possible gap. The model posts tau_{k+1} = tau_k + gap_k; bounding the gap variable
// itself (not only the times) lets requirement durations (sums of gaps) see every leg inside them.
#pragma once

#include <gecode/int.hh>

#include <memory>
#include <vector>

namespace redplan::propagators {

/// Constant data of one gap.
struct LegTimingData {
  int locations = 0;                           ///< positions range over 0..locations-1
  int layer = 0;                               ///< k: the gap between layer k and k+1
  std::vector<int> type;                       ///< per agent: index into travel
  std::vector<bool> mobile;                    ///< per agent
  std::vector<std::vector<int>> travel;        ///< per type: locations x locations seconds (row-major)
  double coalitionSeconds = 600.0;             ///< t_a
  double agentSeconds = 100.0;                 ///< t_b
  bool upstreamFormula = false;                ///< MoreOrg's sum instead of the paper's formula
  /// Per agent: the start group it starts docked in (>= 0; agents of one group that have not moved
  /// yet are one coalition), or -1 for an agent on its own. Empty: every agent starts on its own.
  std::vector<int> startGroup;
};

/// Coalition key of an agent that has not moved yet: its start group's, else its own
/// (negative, distinct from every arrival key).
[[nodiscard]] long long startCoalitionKey(int agent, const LegTimingData& data);

/// rho of a group whose members are given by coalition key (equal keys = arrived together).
[[nodiscard]] int reconfigurationSeconds(const std::vector<long long>& keysOfMembers, const LegTimingData& data);

/// Checker: minimal gap needed by the legs of gap `layer` for a full position matrix
/// pos[agent][layer 0..layer+1].
[[nodiscard]] long long requiredGap(const LegTimingData& data, const std::vector<std::vector<int>>& pos);

/// Checker of the layer-time form: the layer times tau[0..layer+1] hold every leg of gap `layer`
/// (departure at max(tau_k, tau of the last member's arrival layer + rho), then the travel).
[[nodiscard]] bool legTimesHold(const LegTimingData& data, const std::vector<std::vector<int>>& pos,
                                const std::vector<int>& tau);

/// The propagator (views: positions agent-major with layer+2 entries per agent, gap_k, and the
/// layer times 0..k+1 or none).
class LegTiming : public Gecode::Propagator {
 public:
  static Gecode::ExecStatus post(Gecode::Home home, Gecode::ViewArray<Gecode::Int::IntView>& pos,
                                 Gecode::Int::IntView gap, Gecode::ViewArray<Gecode::Int::IntView>& tau,
                                 std::shared_ptr<const LegTimingData> data);
  LegTiming(Gecode::Space& home, LegTiming& other);
  Gecode::Propagator* copy(Gecode::Space& home) override;
  Gecode::PropCost cost(const Gecode::Space& home, const Gecode::ModEventDelta& med) const override;
  void reschedule(Gecode::Space& home) override;
  Gecode::ExecStatus propagate(Gecode::Space& home, const Gecode::ModEventDelta& med) override;
  std::size_t dispose(Gecode::Space& home) override;

 private:
  LegTiming(Gecode::Home home, Gecode::ViewArray<Gecode::Int::IntView>& pos, Gecode::Int::IntView gap,
            Gecode::ViewArray<Gecode::Int::IntView>& tau, std::shared_ptr<const LegTimingData> data);
  Gecode::ViewArray<Gecode::Int::IntView> pos_;
  Gecode::Int::IntView gap_;
  Gecode::ViewArray<Gecode::Int::IntView> tau_;  // layer times 0..k+1, or empty
  std::shared_ptr<const LegTimingData> data_;
};

/// Post gap >= need of the legs of gap data.layer; pos holds, per agent, layers 0..layer+1 (agent-major).
/// Every leg departs at tau_k + rho.
void legTiming(Gecode::Home home, const Gecode::IntVarArgs& pos, Gecode::IntVar gap, LegTimingData data);
/// The same with the layer times tau[0..layer+1] (gap = tau[layer+1] - tau[layer] is the caller's):
/// the reconfiguration may start when the group's last member arrived.
void legTiming(Gecode::Home home, const Gecode::IntVarArgs& pos, Gecode::IntVar gap, const Gecode::IntVarArgs& tau,
               LegTimingData data);

}  // namespace redplan::propagators
