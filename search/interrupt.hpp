// SPDX-License-Identifier: BSD-3-Clause
// Stopping a running search from outside: the Ctrl-C handler of `redplan solve` (async-signal-safe)
// or another thread of an embedding host. Every LimitStop (search/limits.hpp) reads the flag, so
// the engines stop at their next node as if the time limit were reached, and the result keeps
// the best plan found so far (status feasible, or unknown without a plan).
#pragma once

namespace redplan::search {

/// Ask every running search of the process to stop (async-signal-safe).
void requestInterrupt() noexcept;
/// Has requestInterrupt() been called since the last clearInterrupt()?
[[nodiscard]] bool interruptRequested() noexcept;
/// Forget an earlier request (before starting a new run).
void clearInterrupt() noexcept;

}  // namespace redplan::search
