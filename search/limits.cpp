// SPDX-License-Identifier: BSD-3-Clause
// LimitStop: the time/node/fail limits of a run, checked by every Gecode engine it starts.
#include "search/limits.hpp"

#include <atomic>

#include "search/interrupt.hpp"

namespace redplan::search {

namespace {
std::atomic<bool> gInterrupt{false};  // lock-free on every platform Gecode supports
static_assert(std::atomic<bool>::is_always_lock_free, "requestInterrupt must be async-signal-safe");
}  // namespace

void requestInterrupt() noexcept { gInterrupt.store(true, std::memory_order_relaxed); }
bool interruptRequested() noexcept { return gInterrupt.load(std::memory_order_relaxed); }
void clearInterrupt() noexcept { gInterrupt.store(false, std::memory_order_relaxed); }

Limits Limits::from(const SearchOptions& o) {
  Limits l;
  l.timeSeconds = o.timeLimitSeconds;
  l.nodes = static_cast<std::uint64_t>(o.nodeLimit);
  l.fails = static_cast<std::uint64_t>(o.failLimit);
  return l;
}

bool LimitStop::timeUp() const {
  if (interruptRequested()) return true;  // an interrupt ends the run like the clock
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
