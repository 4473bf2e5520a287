// SPDX-License-Identifier: BSD-3-Clause
// Process exit codes of the `redplan` executable, shared by every subcommand.
#pragma once

namespace redplan {

/// What a subcommand's exit status means. Infeasible is a normal answer, not an error.
enum class ExitCode : int {
  Ok = 0,             ///< success: plan found, plan valid, model/mission fine
  NegativeResult = 1, ///< proved infeasible (solve) or violations found (verify)
  BadInput = 2,       ///< malformed or inconsistent input; diagnostics printed
  LimitNoPlan = 3,    ///< limit reached before any plan was found
  InternalError = 4,  ///< a bug: an invariant broke (please report)
  /// verify: the plan file records no plan (a solve that found none: infeasible or a limit), so
  /// there is nothing to check; a claim of infeasibility is not something the verifier checks
  NothingToVerify = 5,
  /// solve: stopped by SIGINT (Ctrl-C) / SIGTERM; the summary and the plan file are as of the
  /// interruption (128 + the signal number, as a shell reports a killed command)
  Interrupted = 130,
  Terminated = 143,
  /// solve: a verified plan, best only among the plans the named restrictions leave (a better plan
  /// may exist outside them; docs/plan-format.md "Restrictions")
  RestrictedOptimal = 8,
  /// solve: no plan within the named restrictions; the mission may still have one
  RestrictedInfeasible = 9,
};

}  // namespace redplan
