// SPDX-License-Identifier: BSD-3-Clause
// Large neighbourhood search as an outer loop of small engines (runEngine's Strategy::Lns).
//
// Each neighbourhood is a clone of the root with part of the best solution's decisions kept (the
// caller's NeighbourhoodPost; by default Gecode::relax frees each decision with probability
// lnsRelaxProbability, from a seeded Rnd) and the cost bound posted; a BAB with a fail budget
// explores it. Every lnsProofEvery neighbourhoods a complete run follows (the whole root under the
// cost bound, with a fail budget that doubles each time), so LNS can still prove optimality or
// infeasibility when the search space is small enough. Complete runs never take more than half of
// the effort: one is only started while the fails and the propagations spent on them so far do not
// exceed those spent on neighbourhoods (measured on the paper mission: without the fail rule the
// doubling budgets took over 90 % of a 300 s run; on generated (8,64,12,64) missions a complete
// run's nodes cost several neighbourhood nodes, and by fails alone they took 8 of 10 s).
// Propagations, not seconds, so that a run with a fail or node limit repeats from its seed.
// A neighbourhood's fail budget doubles after every lnsGrowAfter neighbourhoods in a row that did
// not improve, up to lnsMaxGrowth times lnsIterationFails, and falls back to lnsIterationFails at
// the next improvement: where the next better plan lies deeper than a small neighbourhood reaches
// (corpus test5: found by a 25 600-fail neighbourhood; BAB needs 400 k fails from the root), a
// fixed budget of 200 fails repeats failing neighbourhoods until the time limit. The cap keeps
// long stagnating runs (the paper mission) making many neighbourhoods.
// The Space needs no master()/slave() cooperation: the neighbourhood is chosen here, from the
// decision variables the caller names.
#pragma once

#include <gecode/int.hh>
#include <gecode/search.hh>

#include <algorithm>
#include <cstdint>

// The engine's types and helpers (EngineResult, gecodeOptions, detail::drain, LimitStop). engine.hpp
// includes this header at its end for runEngine; included first, this header pulls in the whole of
// engine.hpp, whose declaration of runLns precedes the definition below (#pragma once ends the cycle).
#include "search/engine.hpp"

namespace redplan::search {

/// Runs from the root keep about this many clones on their path at most (see runLns).
inline constexpr std::uint64_t kClonesOnPath = 32;

template <MinimizeSpace S>
EngineResult<S> runLns(S& root, const SearchOptions& opts, std::uint64_t seed,
                       const SolutionCallback<S>& onSolution, const DecisionVars<S>& decisions,
                       LimitStop& stop, const FirstPlanStart<S>& start,
                       const NeighbourhoodPost<S>& neighbourhood) {
  EngineResult<S> r;
  Gecode::Search::Options o = gecodeOptions(opts, &stop);
  // Runs from the root (the first descent, the complete runs) go as deep as there are decisions:
  // with a clone kept every commit-distance levels their path held thousands of clones on large
  // missions (generated (8,64,12,64): 233 MB after 10 s, 60 MB without complete runs;
  // (12,128,16,128) seed 2: 2.47 GB after 60 s). Their commit distance grows with the number of
  // decisions, so that a path keeps at most about kClonesOnPath clones and the memory grows with
  // the model's size only; recomputation replays the longer stretches (commits, one propagation).
  Gecode::Search::Options deep = o;
  {
    Gecode::IntVarArgs xi;
    Gecode::BoolVarArgs xb;
    decisions(root, xi, xb);
    const auto count = static_cast<std::uint64_t>(xi.size() + xb.size());
    deep.c_d = static_cast<unsigned int>(std::max<std::uint64_t>(o.c_d, count / kClonesOnPath));
  }
  Gecode::Rnd rnd(deriveSeed(seed, 0x4c4e53));  // "LNS"
  std::uint64_t proofBudget = static_cast<std::uint64_t>(opts.lnsIterationFails) * 4;
  std::uint64_t sinceProof = 0;
  std::uint64_t proofFails = 0, neighbourhoodFails = 0;  // effort split (see the header comment)
  std::uint64_t proofProps = 0, neighbourhoodProps = 0;  // the same in propagations
  const auto baseBudget = static_cast<std::uint64_t>(opts.lnsIterationFails);
  std::uint64_t budget = baseBudget;  // of the next neighbourhood (grows while nothing improves)
  std::uint64_t stale = 0;            // neighbourhoods in a row without an improvement
  std::uint64_t iteration = 0;        // neighbourhoods posted so far
  // A neighbourhood counts at least an eighth of the base budget, so that neighbourhoods failing at
  // once (the best plan may be optimal) still make room for the complete runs that prove it.
  const std::uint64_t minCharge = std::max<std::uint64_t>(1, baseBudget / 8);
  // Count a neighbourhood without improvement; grow the budget after lnsGrowAfter of them.
  auto noImprovement = [&] {
    if (opts.lnsGrowAfter > 0 && ++stale >= static_cast<std::uint64_t>(opts.lnsGrowAfter)) {
      stale = 0;
      budget = std::min(budget * 2, baseBudget * static_cast<std::uint64_t>(opts.lnsMaxGrowth));
    }
  };

  // A complete run under the current bound; true if it exhausted its space.
  auto completeRun = [&](std::uint64_t failBudget) {
    std::unique_ptr<S> s(static_cast<S*>(root.clone()));
    if (r.best) s->constrain(*r.best);
    stop.setLocalFailBudget(failBudget);
    Gecode::BAB<S> e(s.get(), deep);
    const std::uint64_t before = r.stats.fails, propsBefore = r.stats.propagations;
    bool stopped = detail::drain(e, r, stop, onSolution, false);
    proofFails += r.stats.fails - before;
    proofProps += r.stats.propagations - propsBefore;
    stop.setLocalFailBudget(0);
    r.stats.lnsProofRuns++;
    return !stopped;
  };

  // First plan from the heuristic's start (search.constructive), within a fail budget of its own:
  // its solutions are the root's, and the complete runs below still search the whole root.
  if (start) {
    if (std::unique_ptr<S> s = start(root); s && s->status() != Gecode::SS_FAILED) {
      stop.setLocalFailBudget(static_cast<std::uint64_t>(std::max<std::int64_t>(1, opts.constructiveFails)));
      Gecode::BAB<S> e(s.get(), o);
      detail::drain(e, r, stop, onSolution, /*firstOnly=*/true);
      stop.setLocalFailBudget(0);
    }
  }
  // First plan: a complete DFS-like run (BAB stopped at its first solution) under the global limits.
  if (!r.best) {
    std::unique_ptr<S> s(static_cast<S*>(root.clone()));
    Gecode::BAB<S> e(s.get(), deep);
    bool stopped = detail::drain(e, r, stop, onSolution, /*firstOnly=*/true);
    if (!r.best) {
      r.outcome = stopped ? EngineOutcome::Incomplete : EngineOutcome::Complete;
      return r;
    }
  }

  while (!stop.globalLimitReached()) {
    if (opts.lnsProofEvery > 0 && sinceProof >= static_cast<std::uint64_t>(opts.lnsProofEvery) &&
        proofFails <= neighbourhoodFails && proofProps <= neighbourhoodProps) {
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
    if (neighbourhood)
      neighbourhood(*s, *r.best, rnd, iteration);
    else
      relaxAround(*s, *r.best, decisions, rnd, opts.lnsRelaxProbability);
    iteration++;
    s->constrain(*r.best);
    Gecode::StatusStatistics rootStatus;
    const Gecode::SpaceStatus status = s->status(rootStatus);
    neighbourhoodProps += rootStatus.propagate;
    if (status == Gecode::SS_FAILED) {
      neighbourhoodFails += minCharge;
      noImprovement();
      continue;
    }
    stop.setLocalFailBudget(budget);
    Gecode::BAB<S> e(s.get(), o);
    const std::uint64_t before = r.stats.fails, propsBefore = r.stats.propagations;
    const auto solutionsBefore = r.stats.solutions;
    detail::drain(e, r, stop, onSolution, false);
    neighbourhoodFails += std::max(minCharge, r.stats.fails - before);
    neighbourhoodProps += r.stats.propagations - propsBefore;
    stop.setLocalFailBudget(0);
    if (r.stats.solutions > solutionsBefore) {
      stale = 0;
      budget = baseBudget;
    } else {
      noImprovement();
    }
  }
  r.outcome = EngineOutcome::Incomplete;
  return r;
}

}  // namespace redplan::search
