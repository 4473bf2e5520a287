// SPDX-License-Identifier: BSD-3-Clause
// The samplers against orgmodel's survival formulas: for every model kind and several intervals,
// the fraction of sampled components (known to work at ts) still working at te lies in the 99.9 %
// interval of survivalProbability; the formula structure with integral and fractional n/r fails
// as often as rsub predicts; streams are reproducible and distinct per run.
#include <doctest/doctest.h>

#include <set>

#include "orgmodel/reliability.hpp"
#include "sim/lifetime.hpp"
#include "sim/semantics.hpp"
#include "sim/statistics.hpp"

using namespace redplan;
using namespace redplan::sim;
using Kind = orgmodel::FailureModel::Kind;

namespace {

orgmodel::FailureModel model(Kind k, double a, double b = 1.0) {
  orgmodel::FailureModel m;
  m.kind = k;
  if (k == Kind::Constant) m.p = a;
  if (k == Kind::Exponential) m.lambda = a;
  if (k == Kind::Weibull) {
    m.eta = a;
    m.beta = b;
  }
  return m;
}

// 99.9 % interval (z = 3.29): this file makes 30 comparisons, so at 99 % one of them would fall
// outside by chance for about one seed in four; at 99.9 % for about one in thirty-five.
bool inside999(std::size_t successes, std::size_t runs, double p) {
  const auto [lo, hi] = wilsonInterval(successes, runs, 3.2905267314919);
  return lo <= p && p <= hi;
}

}  // namespace

TEST_CASE("wilson interval: contains the frequency, stays in [0,1], narrows with runs") {
  const auto [lo, hi] = wilsonInterval(50, 100, kZ95);
  CHECK(lo < 0.5);
  CHECK(hi > 0.5);
  CHECK(hi - lo == doctest::Approx(0.1923).epsilon(0.01));  // 2 * 1.96 * sqrt(.25/100) / (1 + 1.96^2/100)
  const auto [lo0, hi0] = wilsonInterval(0, 100, kZ95);
  CHECK(lo0 == 0.0);
  CHECK(hi0 > 0.0);
  CHECK(hi0 < 0.05);
  const auto [loBig, hiBig] = wilsonInterval(5000, 10000, kZ95);
  CHECK(hiBig - loBig < (hi - lo) / 5);
}

TEST_CASE("sampled conditional survival matches orgmodel::survivalProbability") {
  const std::vector<orgmodel::FailureModel> models{model(Kind::Constant, 0.2), model(Kind::Exponential, 2e-5),
                                                   model(Kind::Weibull, 40000, 2.0), model(Kind::Weibull, 36000, 0.7),
                                                   model(Kind::Weibull, 720000, 10.0)};
  const std::vector<std::pair<double, double>> intervals{{0, 5000}, {20000, 30000}, {1000, 60000}, {500000, 700000}};
  const std::size_t n = 20000;
  for (std::size_t m = 0; m < models.size(); ++m) {
    for (const auto& [ts, te] : intervals) {
      RandomStream rng(7, m * 10 + static_cast<std::size_t>(ts));
      std::size_t alive = 0;
      for (std::size_t i = 0; i < n; ++i) {
        const double t = sampleFailureTime(models[m], ts, te, rng);
        REQUIRE(t >= ts);
        alive += t > te ? 1 : 0;
      }
      const double p = orgmodel::survivalProbability(models[m], Duration(ts), Duration(te));
      INFO("model " << m << " [" << ts << ", " << te << "] predicted " << p << " observed " << double(alive) / n);
      CHECK(inside999(alive, n, p));
      CHECK(intervalSurvival(models[m], ts, te) == doctest::Approx(p).epsilon(1e-12));
    }
  }
}

TEST_CASE("formula structure: integral and fractional n/r fail as rsub predicts") {
  const auto camera = model(Kind::Weibull, 40000, 2.0);
  const double ts = 10000, te = 30000;
  const double p = orgmodel::survivalProbability(camera, Duration(ts), Duration(te));
  const std::size_t runs = 20000;
  // (r, n): n/r = 1, 2 (the redundant composition), 1.5 and 2.5 (fractional), 0.5 (not supported)
  for (auto [r, n] : std::vector<std::pair<std::uint32_t, std::uint32_t>>{{1, 1}, {2, 4}, {2, 3}, {2, 5}, {2, 1}, {1, 3}}) {
    SimRequirement req;
    req.ts = ts;
    req.te = te;
    ClassNeed need;
    need.cls = "urn:test#Camera";
    need.required = r;
    need.available = n;
    need.model = camera;
    req.needs.push_back(need);
    std::size_t held = 0;
    for (std::size_t i = 0; i < runs; ++i) {
      RandomStream rng(3, i);
      held += holds(req, formulaBreakdown(req, rng)) ? 1 : 0;
    }
    const double predicted = orgmodel::rsub(r, n, p);
    INFO("r " << r << " n " << n << " predicted " << predicted << " observed " << double(held) / runs);
    if (predicted == 0.0) {
      CHECK(held == 0);
    } else {
      CHECK(inside999(held, runs, predicted));
    }
  }
}

TEST_CASE("random streams: reproducible per (seed, run), distinct across runs and seeds") {
  RandomStream a(11, 5), b(11, 5), c(11, 6), d(12, 5);
  std::set<std::uint64_t> firsts;
  const auto x = a.next();
  CHECK(x == b.next());
  firsts.insert(x);
  firsts.insert(c.next());
  firsts.insert(d.next());
  CHECK(firsts.size() == 3);
  double lo = 1, hi = 0;
  for (int i = 0; i < 10000; ++i) {
    const double u = a.uniform();
    lo = std::min(lo, u);
    hi = std::max(hi, u);
  }
  CHECK(lo > 0.0);
  CHECK(hi < 1.0);
  CHECK(lo < 0.001);
  CHECK(hi > 0.999);
}
