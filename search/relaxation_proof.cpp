// SPDX-License-Identifier: BSD-3-Clause
// Proof by relaxation (relaxation_proof.hpp).
#include "search/relaxation_proof.hpp"

#include <chrono>

#include "cp/model/mission_model.hpp"
#include "cp/model/relaxation.hpp"
#include "cp/model/restrictions.hpp"
#include "search/branching.hpp"

namespace redplan::search {

std::string_view toString(RelaxationOutcome o) {
  switch (o) {
    case RelaxationOutcome::NotTried: return "not-tried";
    case RelaxationOutcome::NotApplicable: return "not-applicable";
    case RelaxationOutcome::Proved: return "proved";
    case RelaxationOutcome::Refuted: return "refuted";
    case RelaxationOutcome::LimitReached: return "limit-reached";
  }
  return "not-tried";
}

RelaxationProof proveByRelaxation(const std::vector<std::shared_ptr<const cp::ModelInstance>>& orders,
                                  std::optional<int> costBelow, const SearchOptions& limits, std::uint64_t seed) {
  using Clock = std::chrono::steady_clock;
  RelaxationProof out;
  // Build every relaxation first: one that is not exact for itself proves nothing for any order.
  std::vector<std::shared_ptr<const cp::ModelInstance>> relaxed;
  for (const auto& in : orders) {
    std::string why;
    auto r = cp::carryFreeRelaxation(*in, &why);
    if (!r) {
      out.outcome = RelaxationOutcome::NotApplicable;
      out.detail = why;
      return out;
    }
    // Its horizon bound and compositions are the original's, which the caller found unrestricted;
    // the relaxation's own horizon lemma is checked all the same (its agents are all mobile).
    if (!cp::horizonLemmaHolds(*r)) {
      out.outcome = RelaxationOutcome::NotApplicable;
      out.detail = "the horizon lemma does not hold for the relaxation";
      return out;
    }
    relaxed.push_back(std::move(r));
  }
  const auto start = Clock::now();
  auto finish = [&](RelaxationOutcome outcome) {
    out.outcome = outcome;
    out.stats.elapsedSeconds = std::chrono::duration<double>(Clock::now() - start).count();
    return out;
  };
  for (const auto& in : relaxed) {
    cp::MissionModel root(in);
    SearchOptions so = limits;
    so.strategy = Strategy::Dfs;  // any plan below the cutoff refutes; none, exhausted, proves
    if (limits.timeLimitSeconds > 0) {
      const double left = limits.timeLimitSeconds - std::chrono::duration<double>(Clock::now() - start).count();
      if (left <= 0) return finish(RelaxationOutcome::LimitReached);
      so.timeLimitSeconds = left;
    }
    if (so.nodeLimit > 0) so.nodeLimit = std::max<std::int64_t>(1, so.nodeLimit - static_cast<std::int64_t>(out.stats.nodes));
    if (so.failLimit > 0) so.failLimit = std::max<std::int64_t>(1, so.failLimit - static_cast<std::int64_t>(out.stats.fails));
    // First who delivers each carried agent (cp/model/mission_vars.cpp, postRelaxedDelivery; -1:
    // it serves there not at all): the delivery windows then bound the times before they are
    // branched, instead of failing only once they are all fixed.
    if (root.vars.deliveryWho().size() > 0)
      Gecode::branch(root, root.vars.deliveryWho(), Gecode::INT_VAR_NONE(), Gecode::INT_VAL_MAX());
    // Then the times, halving their domains: a relaxed plan's times are not the earliest ones its
    // positions allow (deliveries and release times bound them too), so trying one value after
    // the other, as the mission's branching does, can walk a domain second by second
    // (0_deviation-0: 609 k nodes; split: 6 421).
    Gecode::branch(root, root.vars.times(), Gecode::INT_VAR_NONE(), Gecode::INT_VAL_SPLIT_MIN());
    postMissionBranching(root, so, seed);
    if (costBelow) Gecode::rel(root, root.cost(), Gecode::IRT_LE, *costBelow);
    if (root.status() == Gecode::SS_FAILED) continue;  // no relaxed plan in this order
    auto r = runEngine<cp::MissionModel>(root, so, seed, {});
    out.stats.nodes += r.stats.nodes;
    out.stats.fails += r.stats.fails;
    out.stats.propagations += r.stats.propagations;
    out.stats.depth = std::max(out.stats.depth, r.stats.depth);
    if (r.best) return finish(RelaxationOutcome::Refuted);
    if (r.outcome != EngineOutcome::Complete) return finish(RelaxationOutcome::LimitReached);
  }
  return finish(RelaxationOutcome::Proved);
}

}  // namespace redplan::search
