// SPDX-License-Identifier: BSD-3-Clause
// Support classification on the TransTerrA model (oracles 12-23) in both readings: the paper's
// (default; partial = 0 < support < 1) and upstream's (partial = something required is present).
#include <doctest/doctest.h>

#include "orgmodel/saturation_bound.hpp"
#include "orgmodel/support.hpp"
#include "query_fixtures.hpp"

using namespace redplan;
using namespace redplan::orgmodel;
using redplan::test::pool;
using redplan::test::S;

TEST_SUITE("orgmodel") {
  TEST_CASE("support: k = FSB instances of one type, oracles 12-18") {
    const auto& m = *test::transterra();
    struct Row { const char* f; const char* type; SupportKind upstream; SupportKind paper; };
    // 16: two PayloadCameras have both cameras StereoImageProvider needs but no power source:
    // upstream says PARTIAL, the paper's support is min(2/2, 0/1) = 0, i.e. none (semantics §1).
    const Row rows[] = {
        {"LocationImageProvider", "Sherpa", SupportKind::Full, SupportKind::Full},
        {"LocationImageProvider", "BaseCamp", SupportKind::None, SupportKind::None},
        {"StereoImageProvider", "Sherpa", SupportKind::Full, SupportKind::Full},
        {"StereoImageProvider", "Payload", SupportKind::None, SupportKind::None},
        {"StereoImageProvider", "PayloadCamera", SupportKind::Partial, SupportKind::None},
        {"EmiPowerProvider", "Sherpa", SupportKind::Full, SupportKind::Full},
        {"EmiPowerProvider", "CREX", SupportKind::Full, SupportKind::Full},
    };
    for (const auto& r : rows) {
      CAPTURE(r.f);
      CAPTURE(r.type);
      const ModelPool p{{S(r.type), saturationBound(m, S(r.f), S(r.type))}};
      CHECK(upstreamSupportKind(m, p, {S(r.f)}) == r.upstream);
      CHECK(supportKind(m, p, S(r.f)) == r.paper);
    }
  }

  TEST_CASE("support: pools against functionalities, oracles 19-22") {
    const auto& m = *test::transterra();
    CHECK(supportKind(m, pool({{"BaseCamp", 1}}), S("PayloadLogisticHub")) == SupportKind::Full);
    // 20: BaseCamp has passive EMIs but nothing else TransportProvider needs: upstream PARTIAL,
    // paper support = min(6/1, 0, ...) = 0 -> none.
    CHECK(upstreamSupportKind(m, pool({{"BaseCamp", 1}}), {S("TransportProvider")}) == SupportKind::Partial);
    CHECK(supportKind(m, pool({{"BaseCamp", 1}}), S("TransportProvider")) == SupportKind::None);
    CHECK(supportKind(m, pool({{"Sherpa", 1}}), S("LogisticHubProvider")) == SupportKind::None);
    CHECK_FALSE(hasFunctionality(m, pool({{"Sherpa", 1}}), S("LogisticHubProvider")));
    CHECK(hasFunctionality(m, pool({{"Sherpa", 1}}), S("TransportProvider")));
    CHECK(upstreamSupportKind(m, pool({{"Sherpa", 1}}), {S("TransportProvider")}) == SupportKind::Full);
  }

  TEST_CASE("support: a Sherpa supports 4 of LocationImageProvider, ImageProvider, MoveTo, EmiPowerProvider (oracle 23)") {
    const auto& m = *test::transterra();
    int n = 0;
    for (const char* f : {"LocationImageProvider", "ImageProvider", "MoveTo", "EmiPowerProvider"})
      n += hasFunctionality(m, pool({{"Sherpa", 1}}), S(f)) ? 1 : 0;
    CHECK(n == 4);
    CHECK(efficacy(m, pool({{"Sherpa", 1}}), {S("LocationImageProvider"), S("ImageProvider"), S("MoveTo"), S("EmiPowerProvider")}));
  }

  TEST_CASE("support: ratios, subclass substitution and the paper's partial support") {
    const auto& m = *test::transterra();
    // EmiPassive and EmiActive substitute for the ElectroMechanicalInterface EmiPowerProvider needs
    CHECK(availability(m, pool({{"Sherpa", 1}}), S("ElectroMechanicalInterface")) == 6);
    CHECK(availability(m, pool({{"Sherpa", 2}, {"Payload", 1}}), S("EmiActive")) == 5);
    // StereoImageProvider needs 2 cameras: one CREX has half of it
    CHECK(componentSupport(m, pool({{"CREX", 1}}), S("Camera"), S("StereoImageProvider")) == doctest::Approx(0.5));
    CHECK(support(m, pool({{"CREX", 1}}), S("StereoImageProvider")) == doctest::Approx(0.5));
    CHECK(supportKind(m, pool({{"CREX", 1}}), S("StereoImageProvider")) == SupportKind::Partial);
    CHECK(supportKind(m, pool({{"CREX", 2}}), S("StereoImageProvider")) == SupportKind::Full);
    // resources of a general agent are the sum over its members
    const auto r = resourcesOf(m, pool({{"Sherpa", 2}, {"Payload", 1}}));
    CHECK(r.at(S("Camera")) == 4);
    CHECK(r.at(S("EmiPassive")) == 9);
    // shared use: the requirement of a set is the max per class, not the sum
    const auto req = requirementOf(m, {S("ImageProvider"), S("StereoImageProvider")});
    CHECK(req.at(S("Camera")) == 2);
    CHECK(req.at(S("PowerSource")) == 1);
    // LocationImageProvider = MoveTo u ImageProvider: six classes in v0.21
    CHECK(requirementOf(m, S("LocationImageProvider")).size() == 6);
    // a functionality without component restrictions requires itself (BaseCamp has one)
    CHECK(requirementOf(m, S("LogisticHubProvider")) == Requirement{{S("LogisticHubProvider"), 1}});
    CHECK(hasFunctionality(m, pool({{"BaseCamp", 1}}), S("LogisticHubProvider")));
    // a required agent type brings its components into the requirement
    const auto withType = requirementOf(m, {S("ImageProvider")}, pool({{"Sherpa", 1}}));
    CHECK(withType.at(S("Camera")) == 2);
    CHECK(withType.count(S("Manipulator")) == 1);
  }
}
