// SPDX-License-Identifier: BSD-3-Clause
// The TOML form: OWL -> TOML -> model gives an equal value and identical answers to every
// query; hand-written mistakes are reported with line and column.
#include <doctest/doctest.h>

#include "orgmodel/agent_properties.hpp"
#include "orgmodel/coalition.hpp"
#include "orgmodel/connectivity.hpp"
#include "orgmodel/minimal_compositions.hpp"
#include "orgmodel/reliability.hpp"
#include "orgmodel/saturation_bound.hpp"
#include "orgmodel/support.hpp"
#include "orgmodel/toml_io.hpp"
#include "query_fixtures.hpp"

using namespace redplan;
using namespace redplan::orgmodel;
using redplan::test::pool;
using redplan::test::S;

namespace {

bool sameFailure(const FailureModel& a, const FailureModel& b) {
  return a.kind == b.kind && a.p == b.p && a.lambda == b.lambda && a.eta == b.eta && a.beta == b.beta && a.source == b.source;
}

// Every field but `source` (the file read) must be equal.
void checkEqual(const OrganizationModel& a, const OrganizationModel& b) {
  CHECK(a.iri == b.iri);
  CHECK(a.imports == b.imports);
  CHECK(a.interfaceBase == b.interfaceBase);
  CHECK(a.compatible == b.compatible);
  REQUIRE(a.classes.size() == b.classes.size());
  for (const auto& [iri, c] : a.classes) {
    CAPTURE(iri);
    REQUIRE(b.classes.count(iri));
    const auto& d = b.classes.at(iri);
    CHECK(c.iri == d.iri);
    CHECK(c.parents == d.parents);
    CHECK(c.ancestors == d.ancestors);
    CHECK(c.label == d.label);
  }
  REQUIRE(a.agentTypes.size() == b.agentTypes.size());
  for (const auto& [iri, t] : a.agentTypes) {
    CAPTURE(iri);
    REQUIRE(b.agentTypes.count(iri));
    CHECK(t.iri == b.agentTypes.at(iri).iri);
    CHECK(t.resources == b.agentTypes.at(iri).resources);
    CHECK(t.properties == b.agentTypes.at(iri).properties);
    CHECK(t.transportLimits == b.agentTypes.at(iri).transportLimits);
  }
  REQUIRE(a.functionalities.size() == b.functionalities.size());
  for (const auto& [iri, f] : a.functionalities) {
    CAPTURE(iri);
    REQUIRE(b.functionalities.count(iri));
    CHECK(f.requirements == b.functionalities.at(iri).requirements);
  }
  REQUIRE(a.failureModels.size() == b.failureModels.size());
  for (const auto& [iri, f] : a.failureModels) {
    CAPTURE(iri);
    REQUIRE(b.failureModels.count(iri));
    CHECK(sameFailure(f, b.failureModels.at(iri)));
  }
}

void checkSameAnswers(const OrganizationModel& a, const OrganizationModel& b) {
  ReliabilityOptions p95;
  p95.constantSurvival = 0.95;
  ReliabilityOptions interval;
  interval.end = Duration{7200.0};
  for (const auto& [f, fn] : a.functionalities) {
    for (const auto& [t, at] : a.agentTypes) {
      const ModelPool one{{t, 1}};
      CHECK(saturationBound(a, f, t) == saturationBound(b, f, t));
      CHECK(supportKind(a, one, f) == supportKind(b, one, f));
      CHECK(upstreamSupportKind(a, one, {f}) == upstreamSupportKind(b, one, {f}));
      CHECK(support(a, one, f) == support(b, one, f));
      CHECK(reliability(a, one, {f}, p95).value == reliability(b, one, {f}, p95).value);
      CHECK(reliability(a, one, {f}, interval).value == reliability(b, one, {f}, interval).value);
    }
  }
  for (const auto& [t, at] : a.agentTypes) {
    const auto pa = atomicProperties(a, t), pb = atomicProperties(b, t);
    CHECK(pa.velocity == pb.velocity);
    CHECK(pa.transportCapacity == pb.transportCapacity);
    CHECK(pa.energyCapacity == pb.energyCapacity);
    for (const auto& [u, au] : a.agentTypes) {
      CHECK(transportLimit(a, t, u) == transportLimit(b, t, u));
      CHECK(isConnectable(a, {{t, 1}, {u, 2}}) == isConnectable(b, {{t, 1}, {u, 2}}));
    }
  }
  const ModelPool p = pool({{"Sherpa", 2}, {"CREX", 2}, {"Payload", 4}, {"BaseCamp", 1}});
  CHECK(functionalityMapping(a, p, allFunctionalities(a)) == functionalityMapping(b, p, allFunctionalities(b)));
  const auto ca = findCoalitionStructure(a, p), cb = findCoalitionStructure(b, p);
  CHECK(ca.feasible == cb.feasible);
  CHECK(ca.coalitions == cb.coalitions);
}

std::string errorsOf(const std::string& text) {
  Diagnostics d;
  auto m = parseOrganizationModelToml(text, "hand.toml", d);
  CHECK_FALSE(m);
  return d.format();
}

}  // namespace

TEST_SUITE("orgmodel") {
  TEST_CASE("toml io: TransTerrA converted to TOML reads back equal with identical answers") {
    const auto owl = test::transterra();
    const std::string text = writeOrganizationModelToml(*owl);
    Diagnostics d;
    const auto back = parseOrganizationModelToml(text, "transterra.toml", d);
    REQUIRE_MESSAGE(back, d.format());
    CHECK(back->source == "transterra.toml");
    checkEqual(*owl, *back);
    checkSameAnswers(*owl, *back);
    // writing is deterministic and a fixed point
    auto body = [](const std::string& t) { return t.substr(t.find('\n', t.find("Converted from"))); };
    CHECK(body(writeOrganizationModelToml(*back)) == body(text));
  }

  TEST_CASE("toml io: the bundled transterra.toml equals the OWL model") {
    const auto path = test::kMissionsDir / "orgmodels" / "transterra.toml";
    Diagnostics d;
    const auto toml = readOrganizationModelToml(path, d);
    REQUIRE_MESSAGE(toml, d.format());
    checkEqual(*test::transterra(), *toml);
  }

  TEST_CASE("toml io: paper-example.toml and the 2018 OWL model round-trip") {
    Diagnostics d;
    const auto paper = readOrganizationModelToml(test::kMissionsDir / "orgmodels" / "paper-example.toml", d);
    REQUIRE_MESSAGE(paper, d.format());
    CHECK(paper->agentTypes.size() == 2);
    CHECK(paper->isSubClassOf(S("EmiActive"), S("PhysicalEntity")));  // ancestors from parents
    const auto again = parseOrganizationModelToml(writeOrganizationModelToml(*paper), "again.toml", d);
    REQUIRE_MESSAGE(again, d.format());
    checkEqual(*paper, *again);
  }

  TEST_CASE("toml io: bad TOML and unknown references are reported with line and column") {
    CHECK(errorsOf("format_version = 1\n[agents.X\n").find("hand.toml:2:") != std::string::npos);
    const std::string unknown = errorsOf(
        "default_namespace = \"http://x.org/o#\"\n"
        "[classes]\nCamera = {}\n"
        "[agents.Bot]\nresources = { Camera = 1, Camra = 2 }\n");
    CHECK(unknown.find("hand.toml:5:") != std::string::npos);
    CHECK(unknown.find("unknown class 'Camra'") != std::string::npos);
    CHECK(errorsOf("default_namespace = \"http://x.org/o#\"\n[classes]\nCamera = {}\n[agents.Bot]\nresources = { Camera = -1 }\n")
              .find("hand.toml:5:") != std::string::npos);
    CHECK(errorsOf("[classes]\n\"q:Camera\" = {}\n").find("unknown prefix 'q'") != std::string::npos);
    CHECK(errorsOf("[classes]\nCamera = {}\n").find("no default_namespace") != std::string::npos);
    CHECK(errorsOf("default_namespace = \"http://x.org/o#\"\n[classes]\nCamera = {}\n[failure_models]\nCamera = { kind = \"gauss\" }\n")
              .find("hand.toml:5:") != std::string::npos);
    CHECK(errorsOf("default_namespace = \"http://x.org/o#\"\n[classes]\nCamera = {}\n[failure_models]\nCamera = { kind = \"weibull\", eta = 1.0 }\n")
              .find("needs 'beta'") != std::string::npos);
    CHECK(errorsOf("default_namespace = \"http://x.org/o#\"\ncompatible = [[\"A\"]]\n").find("pair of two") != std::string::npos);
    CHECK(errorsOf("format_version = 7\n").find("format_version") != std::string::npos);
    Diagnostics d;
    CHECK_FALSE(readOrganizationModelToml(test::kMissionsDir / "no-such-model.toml", d));
    CHECK(d.hasErrors());
  }

  TEST_CASE("toml io: a minimal hand-written model is usable") {
    Diagnostics d;
    const auto m = parseOrganizationModelToml(
        "default_namespace = \"http://x.org/o#\"\n"
        "compatible = [[\"Plug\", \"Plug\"]]\ninterface_base = \"Plug\"\n"
        "[classes]\nWheel = {}\nPlug = {}\n"
        "[agents.Cart]\nresources = { Wheel = 1, Plug = 2 }\n"
        "[functionalities.MoveTo]\nrequires = { Wheel = 1 }\n",
        "mini.toml", d);
    REQUIRE_MESSAGE(m, d.format());
    CHECK(hasFunctionality(*m, {{"http://x.org/o#Cart", 1}}, "http://x.org/o#MoveTo"));
    CHECK(isConnectable(*m, {{"http://x.org/o#Cart", 5}}));  // a chain of self-compatible plugs
  }
}
