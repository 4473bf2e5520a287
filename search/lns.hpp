// SPDX-License-Identifier: BSD-3-Clause
// Large neighbourhood search as an outer loop of small engines (included by engine.hpp).
//
// Each neighbourhood is a clone of the root with a random part of the best solution's decisions
// kept (Gecode::relax, probability lnsRelaxProbability of freeing a decision, from a seeded Rnd)
// and the cost bound posted; a BAB with a fail budget explores it. Every lnsProofEvery
// neighbourhoods a complete run follows (the whole root under the cost bound, with a fail budget
// that doubles each time), so LNS can still prove optimality or infeasibility when the search
// space is small enough. The Space needs no master()/slave() cooperation: the neighbourhood is
// chosen here, from the decision variables the caller names.
#pragma once

#include <gecode/int.hh>

namespace redplan::search {

template <MinimizeSpace S>
EngineResult<S> runLns(S& root, const SearchOptions& opts, std::uint64_t seed,
                       const SolutionCallback<S>& onSolution, const DecisionVars<S>& decisions,
                       LimitStop& stop) {
  EngineResult<S> r;
  Gecode::Search::Options o = gecodeOptions(opts, &stop);
  Gecode::Rnd rnd(deriveSeed(seed, 0x4c4e53));  // "LNS"
  std::uint64_t proofBudget = static_cast<std::uint64_t>(opts.lnsIterationFails) * 4;
  std::uint64_t sinceProof = 0;

  // A complete run under the current bound; true if it exhausted its space.
  auto completeRun = [&](std::uint64_t budget) {
    std::unique_ptr<S> s(static_cast<S*>(root.clone()));
    if (r.best) s->constrain(*r.best);
    stop.setLocalFailBudget(budget);
    Gecode::BAB<S> e(s.get(), o);
    bool stopped = detail::drain(e, r, stop, onSolution, false);
    stop.setLocalFailBudget(0);
    r.stats.lnsProofRuns++;
    return !stopped;
  };

  // First plan: a complete DFS-like run (BAB stopped at its first solution) under the global limits.
  {
    std::unique_ptr<S> s(static_cast<S*>(root.clone()));
    Gecode::BAB<S> e(s.get(), o);
    bool stopped = detail::drain(e, r, stop, onSolution, /*firstOnly=*/true);
    if (!r.best) {
      r.outcome = stopped ? EngineOutcome::Incomplete : EngineOutcome::Complete;
      return r;
    }
  }

  while (!stop.globalLimitReached()) {
    if (opts.lnsProofEvery > 0 && sinceProof >= static_cast<std::uint64_t>(opts.lnsProofEvery)) {
      sinceProof = 0;
      if (completeRun(proofBudget)) {
        r.outcome = EngineOutcome::Complete;
        return r;
      }
      proofBudget *= 2;
      continue;
    }
    sinceProof++;
    r.stats.restarts++;
    std::unique_ptr<S> s(static_cast<S*>(root.clone()));
    Gecode::IntVarArgs xi, bi;
    Gecode::BoolVarArgs xb, bb;
    decisions(*s, xi, xb);
    decisions(*r.best, bi, bb);
    Gecode::relax(*s, xi, bi, rnd, opts.lnsRelaxProbability);
    Gecode::relax(*s, xb, bb, rnd, opts.lnsRelaxProbability);
    s->constrain(*r.best);
    if (s->status() == Gecode::SS_FAILED) continue;
    stop.setLocalFailBudget(static_cast<std::uint64_t>(opts.lnsIterationFails));
    Gecode::BAB<S> e(s.get(), o);
    detail::drain(e, r, stop, onSolution, false);
    stop.setLocalFailBudget(0);
  }
  r.outcome = EngineOutcome::Incomplete;
  return r;
}

}  // namespace redplan::search
