// SPDX-License-Identifier: BSD-3-Clause
// GLPK adapter for flow::LpSolver (see glpk_lp_solver.hpp for the design notes). GLPK's two
// layers — the return code of glp_simplex/glp_intopt ("did the call work") and
// glp_get_status/glp_mip_status ("what is the model") — are folded into one FlowStatus here.
#include "flow/glpk_lp_solver.hpp"

#include <glpk.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <csetjmp>
#include <stdexcept>
#include <utility>
#include <vector>

namespace redplan::flow {
namespace {

// GLPK's environment is per thread; a fatal error frees it, which kills every problem object
// of that thread. Solvers remember the generation they were born in and refuse to touch GLPK
// once it changed.
thread_local std::uint64_t tGeneration = 0;
thread_local std::jmp_buf* tJump = nullptr;

extern "C" void onGlpkError(void* /*info*/) {
  // Called by GLPK instead of aborting; unwind to the guard that is active on this thread.
  if (tJump != nullptr) std::longjmp(*tJump, 1);
}

// Swallows everything GLPK would print, including the message of a fatal error.
extern "C" int silence(void* /*info*/, const char* /*text*/) { return 1; }

// Runs a block of GLPK C calls with the error hook armed. The block must not own C++ objects
// with destructors (longjmp skips them). Returns false if GLPK hit a fatal error.
template <class F>
bool guarded(F&& f) {
  std::jmp_buf jump;
  std::jmp_buf* previous = tJump;
  tJump = &jump;
  if (setjmp(jump) != 0) {
    tJump = previous;
    glp_error_hook(nullptr, nullptr);
    glp_free_env();  // the environment is unusable after a fatal error
    ++tGeneration;
    return false;
  }
  glp_error_hook(onGlpkError, nullptr);
  glp_term_hook(silence, nullptr);
  glp_term_out(GLP_OFF);
  f();
  glp_error_hook(nullptr, nullptr);
  tJump = previous;
  return true;
}

void requireFinite(double v, const char* what) {
  if (std::isnan(v)) throw std::invalid_argument(std::string("LpSolver: NaN ") + what);
}

int boundType(double lo, double up) {
  const bool hasLo = lo > -kInfinity, hasUp = up < kInfinity;
  if (hasLo && hasUp) return lo == up ? GLP_FX : GLP_DB;
  if (hasLo) return GLP_LO;
  if (hasUp) return GLP_UP;
  return GLP_FR;
}

// Index 1 is a dummy free row / fixed column so GLPK never sees an empty problem; user index
// i maps to GLPK index i + 2.
constexpr int kOffset = 2;

// Time cap of the integral-point search behind an unbounded relaxation (see solveUnguarded).
constexpr double kUnboundedSearchSeconds = 10.0;

class GlpkLpSolver final : public LpSolver {
 public:
  GlpkLpSolver() {
    guarded([&] {
      prob_ = glp_create_prob();
      glp_set_obj_dir(prob_, GLP_MIN);
      glp_add_rows(prob_, 1);
      glp_set_row_bnds(prob_, 1, GLP_FR, 0.0, 0.0);
      glp_add_cols(prob_, 1);
      glp_set_col_bnds(prob_, 1, GLP_FX, 0.0, 0.0);
    });
    generation_ = tGeneration;
  }
  ~GlpkLpSolver() override {
    if (alive()) guarded([&] { glp_delete_prob(prob_); });
  }
  GlpkLpSolver(const GlpkLpSolver&) = delete;
  GlpkLpSolver& operator=(const GlpkLpSolver&) = delete;

  LpColumn addColumn(double lower, double upper, double cost, bool integral) override {
    requireFinite(cost, "cost");
    if (std::isinf(cost)) throw std::invalid_argument("LpSolver: infinite cost");
    const LpColumn c(static_cast<std::int32_t>(cols_.size()));
    cols_.push_back({lower, upper, integral});
    if (alive()) {
      guarded([&] {
        glp_add_cols(prob_, 1);
        glp_set_obj_coef(prob_, c.value + kOffset, cost);
        glp_set_col_kind(prob_, c.value + kOffset, integral ? GLP_IV : GLP_CV);
      });
    }
    setColumnBounds(c, lower, upper);
    return c;
  }

  LpRow addRow(std::span<const LpColumn> cols, std::span<const double> coefs, double lower,
               double upper) override {
    if (cols.size() != coefs.size()) throw std::invalid_argument("LpSolver: row sizes differ");
    std::vector<std::pair<int, double>> entries;
    entries.reserve(cols.size());
    for (std::size_t i = 0; i < cols.size(); ++i) {
      checkColumn(cols[i]);
      requireFinite(coefs[i], "coefficient");
      if (std::isinf(coefs[i])) throw std::invalid_argument("LpSolver: infinite coefficient");
      entries.emplace_back(cols[i].value + kOffset, coefs[i]);
    }
    // GLPK treats a repeated index as a fatal error: sum repeats, drop zeros.
    std::sort(entries.begin(), entries.end());
    std::vector<int> ind{0};
    std::vector<double> val{0.0};
    for (std::size_t i = 0; i < entries.size();) {
      double sum = 0.0;
      const int j = entries[i].first;
      for (; i < entries.size() && entries[i].first == j; ++i) sum += entries[i].second;
      if (sum != 0.0) { ind.push_back(j); val.push_back(sum); }
    }
    const LpRow r(static_cast<std::int32_t>(rows_.size()));
    rows_.push_back({lower, upper});
    if (alive()) {
      guarded([&] {
        glp_add_rows(prob_, 1);
        glp_set_mat_row(prob_, r.value + kOffset, static_cast<int>(ind.size()) - 1, ind.data(),
                        val.data());
      });
    }
    setRowBounds(r, lower, upper);
    return r;
  }

  void setColumnBounds(LpColumn c, double lower, double upper) override {
    checkColumn(c);
    requireFinite(lower, "bound");
    requireFinite(upper, "bound");
    auto& col = cols_[c.index()];
    if (col.integral) {
      if (lower > -kInfinity) lower = std::ceil(lower - 1e-9);
      if (upper < kInfinity) upper = std::floor(upper + 1e-9);
    }
    col.lower = lower;
    col.upper = upper;
    // Crossed bounds never reach GLPK (it would reject them); solve() reports Infeasible.
    if (lower > upper) upper = lower;
    if (alive())
      guarded([&] { glp_set_col_bnds(prob_, c.value + kOffset, boundType(lower, upper), lower, upper); });
  }

  void setRowBounds(LpRow r, double lower, double upper) override {
    checkRow(r);
    requireFinite(lower, "bound");
    requireFinite(upper, "bound");
    rows_[r.index()] = {lower, upper};
    if (lower > upper) upper = lower;
    if (alive())
      guarded([&] { glp_set_row_bnds(prob_, r.value + kOffset, boundType(lower, upper), lower, upper); });
  }

  void setCost(LpColumn c, double cost) override {
    checkColumn(c);
    requireFinite(cost, "cost");
    if (std::isinf(cost)) throw std::invalid_argument("LpSolver: infinite cost");
    if (alive()) guarded([&] { glp_set_obj_coef(prob_, c.value + kOffset, cost); });
  }

  void setIntegral(LpColumn c, bool integral) override {
    checkColumn(c);
    cols_[c.index()].integral = integral;
    if (alive())
      guarded([&] { glp_set_col_kind(prob_, c.value + kOffset, integral ? GLP_IV : GLP_CV); });
    setColumnBounds(c, cols_[c.index()].lower, cols_[c.index()].upper);
  }

  int columnCount() const override { return static_cast<int>(cols_.size()); }
  int rowCount() const override { return static_cast<int>(rows_.size()); }

  FlowStatus solve(SolveMode mode, const LpLimits& limits) override {
    lastMode_ = mode;
    iterations_ = 0;
    if (!alive()) return FlowStatus::NumericalFailure;
    for (const auto& c : cols_)
      if (c.lower > c.upper) return FlowStatus::Infeasible;
    for (const auto& r : rows_)
      if (r.lower > r.upper) return FlowStatus::Infeasible;
    FlowStatus status = FlowStatus::NumericalFailure;
    const bool ok = guarded([&] { status = solveUnguarded(mode, limits); });
    return ok ? status : FlowStatus::NumericalFailure;
  }

  double objective() const override {
    return value([&] { return lastMode_ == SolveMode::Integral ? glp_mip_obj_val(prob_)
                                                                : glp_get_obj_val(prob_); });
  }
  double primal(LpColumn c) const override {
    checkColumn(c);
    const int j = c.value + kOffset;
    return value([&] { return lastMode_ == SolveMode::Integral ? glp_mip_col_val(prob_, j)
                                                                : glp_get_col_prim(prob_, j); });
  }
  double rowActivity(LpRow r) const override {
    checkRow(r);
    const int i = r.value + kOffset;
    return value([&] { return lastMode_ == SolveMode::Integral ? glp_mip_row_val(prob_, i)
                                                                : glp_get_row_prim(prob_, i); });
  }
  double dual(LpRow r) const override {
    checkRow(r);
    return value([&] { return glp_get_row_dual(prob_, r.value + kOffset); });
  }
  double reducedCost(LpColumn c) const override {
    checkColumn(c);
    return value([&] { return glp_get_col_dual(prob_, c.value + kOffset); });
  }
  int lastIterationCount() const override { return iterations_; }

 private:
  struct Col { double lower, upper; bool integral; };
  struct Row { double lower, upper; };

  bool alive() const { return prob_ != nullptr && generation_ == tGeneration; }
  void checkColumn(LpColumn c) const {
    if (!c.valid() || c.index() >= cols_.size()) throw std::invalid_argument("LpSolver: bad column");
  }
  void checkRow(LpRow r) const {
    if (!r.valid() || r.index() >= rows_.size()) throw std::invalid_argument("LpSolver: bad row");
  }
  template <class F>
  double value(F&& f) const {
    if (!alive()) return 0.0;
    double v = 0.0;
    guarded([&] { v = f(); });
    return v;
  }

  static int timeLimitMs(const LpLimits& limits) {
    if (limits.timeLimitSeconds <= 0.0) return INT_MAX;
    return static_cast<int>(std::min(limits.timeLimitSeconds * 1000.0, 2.0e9));
  }

  FlowStatus runSimplex(const LpLimits& limits) {
    glp_smcp parm;
    glp_init_smcp(&parm);
    parm.msg_lev = GLP_MSG_OFF;
    parm.presolve = GLP_OFF;  // keep the basis: warm start on the next call
    // Flow LPs start all-slack and primal infeasible but dual feasible (costs >= 0): the dual
    // simplex (falling back to the primal) from a crash basis was 2-3x faster on bench_flow.
    parm.meth = GLP_DUALP;
    if (!crashed_) { glp_adv_basis(prob_, 0); crashed_ = true; }
    parm.tm_lim = timeLimitMs(limits);
    if (limits.iterationLimit > 0) parm.it_lim = limits.iterationLimit;
    const int before = glp_get_it_cnt(prob_);
    int rc = glp_simplex(prob_, &parm);
    if (rc == GLP_EBADB || rc == GLP_ESING || rc == GLP_ECOND) {
      glp_adv_basis(prob_, 0);  // the warm basis went bad: restart from a fresh one
      rc = glp_simplex(prob_, &parm);
    }
    FlowStatus st = simplexStatus(rc);
    if (st == FlowStatus::NumericalFailure && rc != GLP_EITLIM && rc != GLP_ETMLIM) {
      // The dual simplex cannot classify every outcome (e.g. primal unboundedness from a dual
      // infeasible start); the primal simplex, continuing from the current basis, can.
      parm.meth = GLP_PRIMAL;
      rc = glp_simplex(prob_, &parm);
      st = simplexStatus(rc);
    }
    iterations_ += glp_get_it_cnt(prob_) - before;
    return st;
  }

  FlowStatus simplexStatus(int rc) const {
    if (rc != 0) return FlowStatus::NumericalFailure;  // limits, EFAIL, persistent basis trouble
    switch (glp_get_status(prob_)) {
      case GLP_OPT: return FlowStatus::Optimal;
      case GLP_NOFEAS: return FlowStatus::Infeasible;
      case GLP_UNBND: return FlowStatus::Unbounded;
      default: return FlowStatus::NumericalFailure;
    }
  }

  FlowStatus runIntopt(const LpLimits& limits) {
    glp_iocp parm;
    glp_init_iocp(&parm);
    parm.msg_lev = GLP_MSG_OFF;
    parm.presolve = GLP_OFF;
    parm.tm_lim = timeLimitMs(limits);
    const int rc = glp_intopt(prob_, &parm);
    const int st = glp_mip_status(prob_);
    if (st == GLP_OPT) return FlowStatus::Optimal;
    if (rc == 0 && st == GLP_NOFEAS) return FlowStatus::Infeasible;
    return FlowStatus::NumericalFailure;
  }

  FlowStatus solveUnguarded(SolveMode mode, const LpLimits& limits) {
    const FlowStatus lp = runSimplex(limits);
    if (mode == SolveMode::Relaxation || lp == FlowStatus::Infeasible ||
        lp == FlowStatus::NumericalFailure)
      return lp;
    if (lp == FlowStatus::Optimal) return runIntopt(limits);
    // Unbounded relaxation: for rational data the integer problem is then unbounded if it has
    // any integral point at all (Meyer 1974), so look for one with a zero objective. Branch
    // and bound may never close an unbounded region without integral points, so this search
    // always runs under a time limit (kUnboundedSearchSeconds unless the caller set one).
    LpLimits capped = limits;
    if (capped.timeLimitSeconds <= 0.0) capped.timeLimitSeconds = kUnboundedSearchSeconds;
    const int n = glp_get_num_cols(prob_);
    std::vector<double> costs(static_cast<std::size_t>(n) + 1);  // destroyed only on return
    for (int j = 1; j <= n; ++j) { costs[j] = glp_get_obj_coef(prob_, j); glp_set_obj_coef(prob_, j, 0.0); }
    FlowStatus st = runSimplex(capped);
    if (st == FlowStatus::Optimal) st = runIntopt(capped);
    for (int j = 1; j <= n; ++j) glp_set_obj_coef(prob_, j, costs[j]);
    if (st == FlowStatus::Optimal) return FlowStatus::Unbounded;
    return st;
  }

  glp_prob* prob_ = nullptr;
  std::uint64_t generation_ = 0;
  std::vector<Col> cols_;
  std::vector<Row> rows_;
  SolveMode lastMode_ = SolveMode::Relaxation;
  int iterations_ = 0;
  bool crashed_ = false;  // the first solve starts from glp_adv_basis, later ones warm
};

}  // namespace

std::unique_ptr<LpSolver> makeGlpkLpSolver() { return std::make_unique<GlpkLpSolver>(); }

namespace detail {
bool provokeGlpkFatalErrorForTest() {
  glp_prob* p = nullptr;
  const bool survived = guarded([&] {
    p = glp_create_prob();
    glp_set_col_bnds(p, 7, GLP_FX, 0.0, 0.0);  // column 7 does not exist: GLPK fatal error
  });
  if (survived) guarded([&] { glp_delete_prob(p); });
  return !survived;
}
}  // namespace detail

}  // namespace redplan::flow
