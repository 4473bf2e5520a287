// SPDX-License-Identifier: BSD-3-Clause
// LimitStop: the time/node/fail limits of a run, checked by every Gecode engine it starts.
#include "search/limits.hpp"

namespace redplan::search {

Limits Limits::from(const SearchOptions& o) {
  Limits l;
  l.timeSeconds = o.timeLimitSeconds;
  l.nodes = static_cast<std::uint64_t>(o.nodeLimit);
  l.fails = static_cast<std::uint64_t>(o.failLimit);
  return l;
}

bool LimitStop::timeUp() const {
  return limits_.timeSeconds > 0 && elapsed() >= limits_.timeSeconds;
}

double LimitStop::elapsed() const {
  return std::chrono::duration<double>(Clock::now() - start_).count();
}

bool LimitStop::stop(const Gecode::Search::Statistics& s, const Gecode::Search::Options&) {
  if (localFails_ > 0 && s.fail >= localFails_) return true;
  if (limits_.nodes > 0 && nodes_ + s.node >= limits_.nodes) return true;
  if (limits_.fails > 0 && fails_ + s.fail >= limits_.fails) return true;
  return timeUp();
}

void LimitStop::charge(const Gecode::Search::Statistics& s) {
  nodes_ += s.node;
  fails_ += s.fail;
}

bool LimitStop::globalLimitReached() const {
  if (limits_.nodes > 0 && nodes_ >= limits_.nodes) return true;
  if (limits_.fails > 0 && fails_ >= limits_.fails) return true;
  return timeUp();
}

}  // namespace redplan::search
