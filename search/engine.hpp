// SPDX-License-Identifier: BSD-3-Clause
// Engine assembly outside the model: turns SearchOptions into Gecode search options (cutoff,
// stop, threads, nogoods, recomputation distances) and runs DFS (first plan), BAB,
// RBS<S, BAB> with Luby or geometric cutoffs and restart nogoods, or LNS (search/lns.hpp).
//
// It is a template over the Space so that the same code runs the mission model and the toy
// models of the unit tests. Requirements on S: a Gecode::IntMinimizeSpace (its constrain() is the
// cost bound BAB and the restarts post) with branchers already posted on the root.
// The engine never prints: each improving solution goes to a callback together with the
// statistics so far.
#pragma once

#include <gecode/int.hh>
#include <gecode/minimodel.hh>
#include <gecode/search.hh>

#include <algorithm>
#include <concepts>
#include <cstdint>
#include <functional>
#include <memory>

#include "search/limits.hpp"
#include "search/planner_options.hpp"

namespace redplan::search {

/// Counters of one run (all engines together).
struct EngineStats {
  std::uint64_t nodes = 0;         ///< search nodes
  std::uint64_t fails = 0;         ///< failed nodes
  std::uint64_t restarts = 0;      ///< RBS restarts / LNS neighbourhoods
  std::uint64_t nogoods = 0;       ///< restart nogoods posted
  std::uint64_t propagations = 0;  ///< propagator executions
  std::uint64_t solutions = 0;     ///< improving solutions
  std::uint64_t depth = 0;         ///< maximum depth of the search stack
  std::uint64_t lnsProofRuns = 0;  ///< LNS: complete runs started
  double elapsedSeconds = 0;       ///< wall clock of the run
  double timeToFirstSeconds = -1;  ///< when the first solution arrived (-1: none)
  double timeToBestSeconds = -1;   ///< when the last (best) solution arrived (-1: none)
};

/// How a run ended.
enum class EngineOutcome {
  Complete,    ///< search space exhausted: best is optimal, or no solution exists
  Incomplete,  ///< a limit stopped it, or the strategy does not prove (DFS first plan)
};

/// The best solution (if any), how the run ended and its statistics.
template <class S>
struct EngineResult {
  EngineOutcome outcome = EngineOutcome::Incomplete;  ///< complete or not
  std::unique_ptr<S> best;                            ///< last (best) solution, or null
  EngineStats stats;                                  ///< counters
};

/// Receives each improving solution (solved space) and the statistics at that moment.
template <class S>
using SolutionCallback = std::function<void(const S& solution, const EngineStats& stats)>;

/// The decision variables LNS may fix to the values of the best solution.
template <class S>
using DecisionVars = std::function<void(const S& space, Gecode::IntVarArgs& ints, Gecode::BoolVarArgs& bools)>;

/// Where the first descent starts: a clone of the root with a heuristic's decisions posted
/// (search/constructive.hpp), or null to start from the root. It only adds constraints, so its
/// solutions are the root's.
template <class S>
using FirstPlanStart = std::function<std::unique_ptr<S>(const S& root)>;

/// Posts one LNS neighbourhood on `space` (a fresh clone of the root) around `best`: which
/// decisions keep the best solution's values, and any further restriction of the neighbourhood.
/// `iteration` counts the neighbourhoods of the run (0, 1, ...). Null: relaxAround with
/// lnsRelaxProbability over the DecisionVars (the engine's default).
template <class S>
using NeighbourhoodPost = std::function<void(S& space, const S& best, Gecode::Rnd& rnd, std::uint64_t iteration)>;

/// Keep each of `decisions` at its value in `best` with probability 1 - `relax` (Gecode::relax).
template <class S>
void relaxAround(S& space, const S& best, const DecisionVars<S>& decisions, Gecode::Rnd& rnd, double relax) {
  Gecode::IntVarArgs xi, bi;
  Gecode::BoolVarArgs xb, bb;
  decisions(space, xi, xb);
  decisions(best, bi, bb);
  Gecode::relax(space, xi, bi, rnd, relax);
  Gecode::relax(space, xb, bb, rnd, relax);
}

template <class S>
concept MinimizeSpace = std::derived_from<S, Gecode::IntMinimizeSpace>;

/// Gecode search options for `opts` with `stop` as the stop object (the cutoff for RBS is added
/// by the caller because the engine takes ownership of it).
Gecode::Search::Options gecodeOptions(const SearchOptions& opts, LimitStop* stop);

namespace detail {

template <class S>
void recordSolution(EngineResult<S>& r, S* s, const LimitStop& stop,
                    const Gecode::Search::Statistics& current, const SolutionCallback<S>& cb) {
  r.best.reset(s);
  r.stats.solutions++;
  double t = stop.elapsed();
  if (r.stats.timeToFirstSeconds < 0) r.stats.timeToFirstSeconds = t;
  r.stats.timeToBestSeconds = t;
  if (cb) {
    EngineStats now = r.stats;
    now.nodes += current.node;
    now.fails += current.fail;
    now.restarts += current.restart;
    now.elapsedSeconds = t;
    cb(*r.best, now);
  }
}

inline void addStats(EngineStats& st, const Gecode::Search::Statistics& s) {
  st.nodes += s.node;
  st.fails += s.fail;
  st.restarts += s.restart;
  st.nogoods += s.nogood;
  st.propagations += s.propagate;
  st.depth = std::max<std::uint64_t>(st.depth, s.depth);
}

/// Drain an engine: every solution is an improvement (BAB / RBS-over-BAB constrain each next one).
template <class S, class E>
bool drain(E& engine, EngineResult<S>& r, LimitStop& stop, const SolutionCallback<S>& cb,
           bool firstOnly) {
  while (S* s = engine.next()) {
    recordSolution(r, s, stop, engine.statistics(), cb);
    if (firstOnly) break;
  }
  const bool stopped = engine.stopped();
  auto st = engine.statistics();
  addStats(r.stats, st);
  stop.charge(st);
  return stopped;
}

}  // namespace detail

template <MinimizeSpace S>
EngineResult<S> runLns(S& root, const SearchOptions& opts, std::uint64_t seed,
                       const SolutionCallback<S>& onSolution, const DecisionVars<S>& decisions,
                       LimitStop& stop, const FirstPlanStart<S>& start = {},
                       const NeighbourhoodPost<S>& neighbourhood = {});

/// Run the strategy of `opts` from `root` (branchers posted; root is cloned, not consumed).
/// `decisions` is needed for LNS only (without it LNS falls back to BAB); so is `start` (LNS's
/// first plan is searched from it first, within opts.constructiveFails fails), and `neighbourhood`
/// (LNS's neighbourhoods; null: relaxAround over `decisions`).
template <MinimizeSpace S>
EngineResult<S> runEngine(S& root, const SearchOptions& opts, std::uint64_t seed,
                          const SolutionCallback<S>& onSolution,
                          const DecisionVars<S>& decisions = {}, const FirstPlanStart<S>& start = {},
                          const NeighbourhoodPost<S>& neighbourhood = {}) {
  LimitStop stop(Limits::from(opts), Clock::now());
  EngineResult<S> r;
  if (root.status() == Gecode::SS_FAILED) {  // root propagation alone proves infeasibility
    r.outcome = EngineOutcome::Complete;
    r.stats.elapsedSeconds = stop.elapsed();
    return r;
  }
  Gecode::Search::Options o = gecodeOptions(opts, &stop);
  bool stopped = false;
  switch (opts.strategy) {
    case Strategy::Dfs: {
      Gecode::DFS<S> e(&root, o);
      stopped = detail::drain(e, r, stop, onSolution, /*firstOnly=*/true);
      // A first plan proves nothing about optimality; no plan and no stop proves infeasibility.
      r.outcome = (!r.best && !stopped) ? EngineOutcome::Complete : EngineOutcome::Incomplete;
      break;
    }
    case Strategy::Lns:
      if (decisions) {
        r = runLns(root, opts, seed, onSolution, decisions, stop, start, neighbourhood);
        break;
      }
      [[fallthrough]];
    case Strategy::Bab: {
      Gecode::BAB<S> e(&root, o);
      stopped = detail::drain(e, r, stop, onSolution, false);
      r.outcome = stopped ? EngineOutcome::Incomplete : EngineOutcome::Complete;
      break;
    }
    case Strategy::RbsLuby:
    case Strategy::RbsGeometric: {
      const auto scale = static_cast<unsigned long>(opts.restartScale);
      o.cutoff = opts.strategy == Strategy::RbsLuby
                     ? Gecode::Search::Cutoff::luby(scale)
                     : Gecode::Search::Cutoff::geometric(scale, opts.geometricBase);
      Gecode::RBS<S, Gecode::BAB> e(&root, o);  // the engine owns and deletes the cutoff
      stopped = detail::drain(e, r, stop, onSolution, false);
      r.outcome = stopped ? EngineOutcome::Incomplete : EngineOutcome::Complete;
      break;
    }
  }
  r.stats.elapsedSeconds = stop.elapsed();
  return r;
}

}  // namespace redplan::search

#include "search/lns.hpp"
