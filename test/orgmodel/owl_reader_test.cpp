// SPDX-License-Identifier: BSD-3-Clause
// RDF reading (raptor2: DTD entities, blank nodes, lists, literals) and the inference rules on
// small synthetic ontologies, plus the malformed / unusable inputs of missions/invalid/orgmodel.
#include <doctest/doctest.h>

#include <string>

#include "orgmodel/inference.hpp"
#include "orgmodel/loader.hpp"
#include "orgmodel/owl_reader.hpp"
#include "orgmodel/rdf_graph.hpp"
#include "orgmodel/vocabulary.hpp"
#include "test_paths.hpp"

using namespace redplan;
using namespace redplan::orgmodel;

namespace {

const std::string kPrefixes = R"(
@prefix rdf: <http://www.w3.org/1999/02/22-rdf-syntax-ns#> .
@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .
@prefix owl: <http://www.w3.org/2002/07/owl#> .
@prefix xsd: <http://www.w3.org/2001/XMLSchema#> .
@prefix S: <http://www.rock-robotics.org/2014/01/om-schema#> .
@prefix B: <http://www.rock-robotics.org/2014/01/om-base#> .
S:Actor a owl:Class ; rdfs:subClassOf S:Resource .
S:Functionality a owl:Class ; rdfs:subClassOf S:Resource .
)";

std::shared_ptr<const OrganizationModel> fromTurtle(const std::string& body, Diagnostics& diags) {
  RdfGraph graph;
  if (!parseRdfText(kPrefixes + body, "test.ttl", "turtle", "http://example.org/test", graph, diags)) return nullptr;
  return inferOrganizationModel(graph, {"http://example.org/test", "test.ttl", {}}, diags);
}

std::string S(const char* local) { return vocab::schema(local); }

Catalog bundledCatalog() { return Catalog{{test::kMissionsDir / "orgmodels" / "owl"}, {}}; }

}  // namespace

TEST_SUITE("orgmodel") {
  TEST_CASE("owl reader: RDF/XML internal DTD entities are expanded inside attribute values") {
    const std::string xml = R"(<?xml version="1.0"?>
<!DOCTYPE rdf:RDF [ <!ENTITY om "http://www.rock-robotics.org/2014/01/om-schema#" > ]>
<rdf:RDF xmlns:rdf="http://www.w3.org/1999/02/22-rdf-syntax-ns#" xmlns:owl="http://www.w3.org/2002/07/owl#"
         xmlns:rdfs="http://www.w3.org/2000/01/rdf-schema#">
  <owl:Class rdf:about="&om;Rover"><rdfs:subClassOf rdf:resource="&om;Actor"/></owl:Class>
</rdf:RDF>)";
    RdfGraph g;
    Diagnostics d;
    REQUIRE(parseRdfText(xml, "mem.owl", "rdfxml", "http://example.org/x", g, d));
    const auto* parent = g.object(S("Rover"), "http://www.w3.org/2000/01/rdf-schema#subClassOf");
    REQUIRE(parent);
    CHECK(parent->value == S("Actor"));
    CHECK(g.triples().front().line == 5);
  }

  TEST_CASE("owl reader: literals, blank nodes and collections") {
    RdfGraph g;
    Diagnostics d;
    REQUIRE(parseRdfText(kPrefixes + R"(S:X S:v "2.5"^^xsd:double ; S:b true ; S:l ( S:A S:B ) ; S:n [ S:v "x" ] .)",
                         "t.ttl", "turtle", "http://e/", g, d));
    CHECK(g.object(S("X"), S("v"))->number() == doctest::Approx(2.5));
    CHECK(g.object(S("X"), S("b"))->number() == doctest::Approx(1.0));
    const auto members = g.list(g.object(S("X"), S("l"))->value);
    REQUIRE(members.size() == 2);
    CHECK(members[1]->value == S("B"));
    const auto* blank = g.object(S("X"), S("n"));
    REQUIRE(blank);
    CHECK(blank->isBlank());
    CHECK_FALSE(g.object(blank->value, S("v"))->number().has_value());
  }

  TEST_CASE("owl inference: a functionality named in a requirement is replaced by its own requirement") {
    Diagnostics d;
    auto m = fromTurtle(R"(
S:Go rdfs:subClassOf S:Functionality ;
  owl:equivalentClass [ owl:intersectionOf (
    [ a owl:Restriction ; owl:onProperty S:has ; owl:onClass S:Wheel ; owl:minQualifiedCardinality "2"^^xsd:nonNegativeInteger ]
    [ a owl:Restriction ; owl:onProperty S:has ; owl:onClass S:Battery ; owl:minQualifiedCardinality "1"^^xsd:nonNegativeInteger ] ) ] .
S:Deliver rdfs:subClassOf S:Functionality ,
  [ a owl:Restriction ; owl:onProperty S:has ; owl:onClass S:Go ; owl:minQualifiedCardinality "3"^^xsd:nonNegativeInteger ] ,
  [ a owl:Restriction ; owl:onProperty S:has ; owl:onClass S:Battery ; owl:minQualifiedCardinality "2"^^xsd:nonNegativeInteger ] .
S:Loop1 rdfs:subClassOf S:Functionality , [ a owl:Restriction ; owl:onProperty S:has ; owl:onClass S:Loop2 ; owl:minQualifiedCardinality 1 ] .
S:Loop2 rdfs:subClassOf S:Functionality , [ a owl:Restriction ; owl:onProperty S:has ; owl:onClass S:Loop1 ; owl:minQualifiedCardinality 1 ] .
)", d);
    INFO(d.format());
    REQUIRE(m);
    const auto& deliver = m->functionalities.at(S("Deliver")).requirements;
    // Go's wrapper count 3 is ignored (upstream semantics); Battery: max(1 from Go, 2 own).
    CHECK(deliver == std::map<Iri, std::uint32_t>{{S("Wheel"), 2}, {S("Battery"), 2}});
    CHECK(m->functionalities.count(S("Loop1")) == 1);  // a requirement cycle terminates
  }

  TEST_CASE("owl inference: restrictions and data values are inherited, own ones win") {
    Diagnostics d;
    auto m = fromTurtle(R"(
S:Base rdfs:subClassOf S:Actor , [ a owl:Restriction ; owl:onProperty S:has ; owl:onClass S:Port ; owl:maxQualifiedCardinality 3 ] .
S:Child rdfs:subClassOf S:Base , [ a owl:Restriction ; owl:onProperty S:has ; owl:onClass S:Port ; owl:maxQualifiedCardinality 2 ] ,
  [ a owl:Restriction ; owl:onProperty S:has ; owl:onClass S:Cam ; owl:maxQualifiedCardinality 1 ] .
S:Base a owl:NamedIndividual ; S:mass "10.0"^^xsd:double ; S:nominalVelocity "1.0"^^xsd:double .
S:Child a owl:NamedIndividual ; S:mass "4.0"^^xsd:double .
)", d);
    INFO(d.format());
    REQUIRE(m);
    const auto& child = m->agentTypes.at(S("Child"));
    CHECK(child.resources == std::map<Iri, std::uint32_t>{{S("Port"), 2}, {S("Cam"), 1}});
    CHECK(child.properties.at(vocab::kMass) == doctest::Approx(4.0));
    CHECK(child.properties.at(vocab::kNominalVelocity) == doctest::Approx(1.0));  // ancestor fallback
    CHECK(m->agentTypes.at(S("Base")).resources.at(S("Port")) == 3);
  }

  TEST_CASE("owl inference: PDF individuals and legacy probabilityOfFailure give failure models") {
    Diagnostics d;
    auto m = fromTurtle(R"(
B:ProbabilityDensityFunction a owl:Class . B:ExponentialPDF rdfs:subClassOf B:ProbabilityDensityFunction .
B:ConstantPDF rdfs:subClassOf B:ProbabilityDensityFunction .
S:Motor a owl:Class , owl:NamedIndividual ; S:has S:PDF_E .
S:PDF_E a owl:NamedIndividual , B:ExponentialPDF ; B:lambda "0.001"^^xsd:double .
S:Old a owl:Class , owl:NamedIndividual ; S:probabilityOfFailure "0.05"^^xsd:double .
)", d);
    REQUIRE(m);
    const auto& motor = m->failureModels.at(S("Motor"));
    CHECK(motor.kind == FailureModel::Kind::Exponential);
    CHECK(motor.lambda == doctest::Approx(0.001));
    CHECK(motor.source == S("PDF_E"));
    CHECK(m->failureModels.at(S("Old")).kind == FailureModel::Kind::Constant);
    CHECK(m->failureModels.at(S("Old")).p == doctest::Approx(0.05));
  }

  TEST_CASE("owl inference: shortName and resolve on the inferred model") {
    Diagnostics d;
    auto m = fromTurtle(R"(S:Rover rdfs:subClassOf S:Actor ; rdfs:label "rover" . <http://other.org/x#Rover> a owl:Class .
S:Rover a owl:NamedIndividual ; S:mass 1.0 .)", d);
    REQUIRE(m);
    CHECK(m->shortName(S("Rover")) == "rover");
    CHECK(m->shortName("http://other.org/x#Nope") == "Nope");
    CHECK(m->resolve("Actor") == S("Actor"));
    CHECK(m->resolve(S("Rover")) == S("Rover"));
    CHECK_FALSE(m->resolve("Rover").has_value());  // ambiguous between two namespaces
    CHECK_FALSE(m->resolve("Nothing").has_value());
    CHECK(m->isSubClassOf(S("Rover"), S("Resource")));
  }

  TEST_CASE("owl reader: malformed RDF gives one positioned error (missions/invalid/orgmodel)") {
    const auto file = test::kMissionsDir / "invalid/orgmodel/malformed-rdf.owl";
    auto r = loadOrganizationModel(file.string(), bundledCatalog());
    CHECK_FALSE(r.model);
    REQUIRE(r.diagnostics.errorCount() == 1);
    const auto& e = r.diagnostics.items().front();
    CHECK(e.pos.file == file.string());
    CHECK(e.pos.line == 11);
    CHECK(e.message.find("malformed RDF") != std::string::npos);
    CHECK(e.message.find("owl:Klass") != std::string::npos);
  }

  TEST_CASE("owl reader: a has restriction without owl:onClass is rejected with its line") {
    const auto file = test::kMissionsDir / "invalid/orgmodel/unqualified-restriction.owl";
    auto r = loadOrganizationModel(file.string(), bundledCatalog());
    CHECK_FALSE(r.model);
    REQUIRE(r.diagnostics.errorCount() == 1);
    const auto& e = r.diagnostics.items().front();
    CHECK(e.pos.line == 16);
    CHECK(e.message.find("no owl:onClass") != std::string::npos);
    CHECK(e.message.find("unqualified#Rover") != std::string::npos);
  }

  TEST_CASE("owl reader: well-formed XML without RDF statements is rejected") {
    const auto file = test::kMissionsDir / "invalid/orgmodel/not-rdf.owl";
    auto r = loadOrganizationModel(file.string(), bundledCatalog());
    CHECK_FALSE(r.model);
    REQUIRE(r.diagnostics.errorCount() == 1);
    std::string error;
    for (const auto& d : r.diagnostics.items())
      if (d.severity == Severity::Error) error = d.message;
    CHECK(error.find("no RDF statements") != std::string::npos);
  }
}
