// SPDX-License-Identifier: BSD-3-Clause
// The GLPK backend of flow::LpSolver. The only translation unit that includes <glpk.h> is
// glpk_lp_solver.cpp. Design notes:
//  * Terminal output is off; a GLPK fatal error is intercepted by glp_error_hook and unwound with
//    longjmp, after which the (thread-local) GLPK environment is freed. Every solver created
//    before then becomes dead and answers NumericalFailure; no call aborts the process.
//  * Input is checked before GLPK sees it (indices, NaN, lower > upper), so the hook is a last
//    resort. Repeated columns in a row are summed; explicit zeros dropped.
//  * Simplex runs without presolve so the basis survives between solves (warm start after bound
//    or cost changes). A MIP solve first solves the LP relaxation, then glp_intopt (exact gap 0).
//  * Integral columns have their bounds rounded inward (ceil lower, floor upper) when set.
#pragma once

#include <memory>

#include "flow/lp_solver.hpp"

namespace redplan::flow {

/// A GLPK-backed LpSolver (same as makeGlpkLpSolver()).
[[nodiscard]] std::unique_ptr<LpSolver> makeGlpkLpSolver();

namespace detail {
/// Test support: deliberately provokes a GLPK fatal error (an out-of-range index passed straight
/// to GLPK) and reports whether the error hook contained it. Frees the thread's GLPK
/// environment, so every live GLPK solver of this thread becomes dead (NumericalFailure).
bool provokeGlpkFatalErrorForTest();
}  // namespace detail

}  // namespace redplan::flow
