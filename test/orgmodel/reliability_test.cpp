// SPDX-License-Identifier: BSD-3-Clause
// Reliability R(A,F): the paper's worked example (oracles 129-134), the synthetic redundancy
// oracle (120), and the failure-model survival functions over an interval.
#include <doctest/doctest.h>

#include <cmath>

#include "orgmodel/reliability.hpp"
#include "orgmodel/toml_io.hpp"
#include "query_fixtures.hpp"

using namespace redplan;
using namespace redplan::orgmodel;
using redplan::test::pool;
using redplan::test::S;

namespace {
ReliabilityOptions survival(double p) {
  ReliabilityOptions o;
  o.constantSurvival = p;
  return o;
}
}  // namespace

TEST_SUITE("orgmodel") {
  TEST_CASE("reliability: rsub and the paper table as a formula, oracles 129-130") {
    CHECK(rsub(1, 1, 0.95) == doctest::Approx(0.95));
    CHECK(rsub(1, 2, 0.95) == doctest::Approx(0.9975));
    CHECK(rsub(2, 1, 0.95) == 0.0);  // not enough instances
    CHECK(rsub(0, 0, 0.5) == 1.0);
    CHECK(rsub(2, 3, 0.9) == doctest::Approx(1.0 - std::pow(1.0 - 0.81, 1.5)));  // fractional n/r
    const double sherpa = rsub(1, 1, 0.95) * rsub(1, 1, 0.95) * rsub(1, 1, 0.95) * rsub(1, 1, 0.95) * rsub(1, 2, 0.95);
    CHECK(sherpa == doctest::Approx(0.812469984375).epsilon(1e-12));
    const double withBattery = rsub(1, 1, 0.95) * rsub(1, 1, 0.95) * rsub(1, 1, 0.95) * rsub(1, 2, 0.95) * rsub(1, 2, 0.95);
    CHECK(withBattery == doctest::Approx(0.853093483594).epsilon(1e-12));
  }

  TEST_CASE("reliability: paper-example.toml gives 0.8125 and 0.8531 from its own failure models") {
    Diagnostics d;
    auto m = readOrganizationModelToml(test::kMissionsDir / "orgmodels" / "paper-example.toml", d);
    REQUIRE_MESSAGE(m, d.format());
    const auto r1 = reliability(*m, pool({{"SherpaTT", 1}}), {S("LocationImageProvider")});
    CHECK(r1.value == doctest::Approx(0.812469984375).epsilon(1e-12));
    CHECK(r1.terms.size() == 5);
    const auto r2 = reliability(*m, pool({{"SherpaTT", 1}, {"PayloadBattery", 1}}), {S("LocationImageProvider")});
    CHECK(r2.value == doctest::Approx(0.853093483594).epsilon(1e-12));
  }

  TEST_CASE("reliability: TransTerrA v0.21 with survival 0.95, oracles 131-132") {
    const auto& m = *test::transterra();
    const auto r1 = reliability(m, pool({{"SherpaTT", 1}}), {S("LocationImageProvider")}, survival(0.95));
    CHECK(r1.value == doctest::Approx(0.771846485156).epsilon(1e-12));
    CHECK(r1.terms.size() == 6);
    const auto r2 = reliability(m, pool({{"SherpaTT", 1}, {"PayloadBattery", 1}}), {S("LocationImageProvider")}, survival(0.95));
    CHECK(r2.value == doctest::Approx(0.810438809414).epsilon(1e-12));
    // with the shipped PDFs and a zero-length interval every component survives
    const auto r0 = reliability(m, pool({{"SherpaTT", 1}}), {S("LocationImageProvider")});
    CHECK(r0.value == doctest::Approx(1.0).epsilon(1e-3));
    // a requirement the agent cannot meet has reliability 0
    CHECK(reliability(m, pool({{"Payload", 1}}), {S("LocationImageProvider")}, survival(0.95)).value == 0.0);
  }

  TEST_CASE("reliability: the 2018 frozen model reproduces the paper, oracles 133-134") {
    Catalog c = test::bundledCatalog();
    LoadOptions opt;
    opt.resolveImports = false;
    auto r = loadOrganizationModel((test::kMissionsDir / "orgmodels" / "owl" / "paper-2018-organization_model.owl").string(), c, opt);
    REQUIRE_MESSAGE(r.model, r.diagnostics.format());
    const auto& m = *r.model;
    const auto sherpa = test::iriOf(m, "SherpaTT"), battery = test::iriOf(m, "PayloadBattery");
    const auto lip = test::iriOf(m, "LocationImageProvider");
    CHECK(reliability(m, {{sherpa, 1}}, {lip}, survival(0.95)).value == doctest::Approx(0.812469984375).epsilon(1e-9));
    CHECK(reliability(m, {{sherpa, 1}, {battery, 1}}, {lip}, survival(0.95)).value == doctest::Approx(0.853093483594).epsilon(1e-9));
  }

  TEST_CASE("reliability: exclusive instances reproduce the upstream redundancy oracle 120") {
    // classes c < b < a; agent types B (has one b) and C (has one c); A = {B 2, C 2}; need 2 a and 2 c
    OrganizationModel m;
    auto cls = [&](const std::string& n, std::set<Iri> parents, std::set<Iri> ancestors) {
      m.classes[n] = ClassInfo{n, std::move(parents), std::move(ancestors), n};
    };
    cls("a", {}, {});
    cls("b", {"a"}, {"a"});
    cls("c", {"b"}, {"a", "b"});
    cls("B", {}, {});
    cls("C", {}, {});
    m.agentTypes["B"] = AgentType{"B", {{"b", 1}}, {}, {}};
    m.agentTypes["C"] = AgentType{"C", {{"c", 1}}, {}, {}};
    ReliabilityOptions opt = survival(0.5);
    opt.exclusiveInstances = true;
    const Requirement req{{"a", 2}, {"c", 2}};
    CHECK(reliability(m, {{"B", 2}, {"C", 2}}, req, opt).value == doctest::Approx(0.0625).epsilon(1e-12));
    // semantics §1 counts every instance of a subclass for the superclass too: a sees 4 instances
    opt.exclusiveInstances = false;
    const double shared = rsub(2, 4, 0.5) * rsub(2, 2, 0.5);
    CHECK(reliability(m, {{"B", 2}, {"C", 2}}, req, opt).value == doctest::Approx(shared));
  }

  TEST_CASE("reliability: survival over an interval for constant, exponential and Weibull models") {
    const FailureModel constant{FailureModel::Kind::Constant, 0.05, 0, 0, 1, {}};
    CHECK(survivalProbability(constant, Duration{0}, Duration{1e6}) == doctest::Approx(0.95));
    const FailureModel expo{FailureModel::Kind::Exponential, 0, 1e-4, 0, 1, {}};
    // conditional survival S(te)/S(ts) = exp(-lambda (te - ts)); upstream inverts it
    CHECK(survivalProbability(expo, Duration{1000}, Duration{3000}) == doctest::Approx(std::exp(-0.2)));
    CHECK(survivalProbability(expo, Duration{500}, Duration{500}) == doctest::Approx(1.0));
    const FailureModel weibull{FailureModel::Kind::Weibull, 0, 0, 36000, 1.5, {}};
    auto surv = [](double t) { return std::exp(-std::pow(t / 36000.0, 1.5)); };
    CHECK(survivalProbability(weibull, Duration{3600}, Duration{7200}) == doctest::Approx(surv(7200) / surv(3600)));
    CHECK(survivalProbability(weibull, Duration{0}, Duration{0}) == 1.0);
    // late intervals: S(ts) itself underflows to 0 (exp(-1e4)), the conditional survival does not;
    // beta = 1 is memoryless, so a 3600 s interval keeps exp(-0.1) however late it starts
    const FailureModel late{FailureModel::Kind::Weibull, 0, 0, 36000, 1.0, {}};
    CHECK(survivalProbability(late, Duration{3.6e8}, Duration{3.6e8 + 3600}) == doctest::Approx(std::exp(-0.1)));
    // memoryless only for beta = 1: a later interval of the same length is less reliable for beta > 1
    CHECK(survivalProbability(weibull, Duration{36000}, Duration{39600}) < survivalProbability(weibull, Duration{0}, Duration{3600}));
    // interval-dependent reliability through the model's own failure models
    const auto& m = *test::transterra();
    ReliabilityOptions opt;
    opt.start = Duration{0};
    opt.end = Duration{36000};
    const double tenHours = reliability(m, pool({{"Sherpa", 1}}), {S("MoveTo")}, opt).value;
    opt.end = Duration{3600};
    const double oneHour = reliability(m, pool({{"Sherpa", 1}}), {S("MoveTo")}, opt).value;
    CHECK(tenHours < oneHour);
    CHECK(oneHour < 1.0);
  }
}
