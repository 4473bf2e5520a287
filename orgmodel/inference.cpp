// SPDX-License-Identifier: BSD-3-Clause
// The reasoner-free inference of docs/design/orgmodel.md over told axioms. Why no DL reasoner: every
// subsumption and requirement TemPl relies on follows from told axioms plus a small recursive
// flattening of cardinality restrictions (reference moreorg.md §1.7), and the result is then
// deterministic and fast.
#include "orgmodel/inference.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <unordered_map>
#include <unordered_set>

#include "orgmodel/vocabulary.hpp"

namespace redplan::orgmodel {

namespace {

constexpr std::string_view kRdf = "http://www.w3.org/1999/02/22-rdf-syntax-ns#";
constexpr std::string_view kRdfs = "http://www.w3.org/2000/01/rdf-schema#";
constexpr std::string_view kOwl = "http://www.w3.org/2002/07/owl#";
constexpr std::string_view kXsd = "http://www.w3.org/2001/XMLSchema#";

std::string rdf(std::string_view l) { return std::string(kRdf) + std::string(l); }
std::string rdfs(std::string_view l) { return std::string(kRdfs) + std::string(l); }
std::string owl(std::string_view l) { return std::string(kOwl) + std::string(l); }
std::string base(std::string_view l) { return std::string(vocab::kBase) + std::string(l); }

bool startsWith(std::string_view s, std::string_view p) { return s.substr(0, p.size()) == p; }

/// Cardinality bounds of one (property, qualification) pair; intersecting two bounds keeps the
/// stronger min and the stronger max (MIN n + MAX n = EXACT n).
struct Bound {
  std::optional<std::uint32_t> min;
  std::optional<std::uint32_t> max;
};
using CardMap = std::map<Iri, Bound>;  // qualification -> bound, for one property

struct Restriction {
  Iri property;
  Iri qualification;
  Bound bound;
};

class Inference {
 public:
  Inference(const RdfGraph& g, Diagnostics& d) : g_(g), diags_(d) {}

  std::shared_ptr<const OrganizationModel> run(const ModelHeader& header);

 private:
  void collectClasses();
  void readClassAxioms(const Iri& cls);
  void readExpression(const Iri& cls, const RdfTerm& node, const RdfTriple& where);
  void closeAncestors();
  const CardMap& own(const Iri& cls, const std::set<Iri>& props);
  CardMap full(const Iri& cls, const std::set<Iri>& props);
  void meet(CardMap& into, const CardMap& from, const Iri& cls);
  std::set<Iri> propertiesNamed(std::string_view local) const;
  Iri root(std::string_view local) const;
  std::map<Iri, double> directData(const Iri& subject);
  std::optional<FailureModel> failureModelOf(const Iri& cls, const std::set<Iri>& hasProps);
  bool isA(const Iri& individual, const Iri& cls) const;

  const RdfGraph& g_;
  Diagnostics& diags_;
  OrganizationModel m_;
  std::map<Iri, std::vector<Restriction>> restrictions_;
  std::set<Iri> annotationProps_;
  std::map<std::pair<Iri, std::string>, CardMap> ownMemo_;
  std::set<Iri> inProgress_;
  int unqualified_ = 0;
  SourcePos firstUnqualified_;
  Iri firstUnqualifiedClass_;
};

void Inference::collectClasses() {
  const auto add = [&](const RdfTerm& t) {
    if (t.isIri() && t.value != owl("Thing") && t.value != owl("Nothing")) m_.classes[t.value].iri = t.value;
  };
  // Anonymous class expressions (blank nodes typed owl:Class) are read where they are used, never
  // as classes of their own: nothing can name them, and `om convert` would write them out.
  for (const auto* t : g_.withObject(rdf("type"), owl("Class")))
    if (!startsWith(t->subject, "_:")) add(RdfTerm{RdfTerm::Kind::Iri, t->subject, {}});
  for (const auto* t : g_.withObject(rdf("type"), rdfs("Class")))
    if (!startsWith(t->subject, "_:")) add(RdfTerm{RdfTerm::Kind::Iri, t->subject, {}});
  for (const auto& pred : {rdfs("subClassOf"), owl("equivalentClass")})
    for (const auto* t : g_.withPredicate(pred)) {
      if (!startsWith(t->subject, "_:")) add(RdfTerm{RdfTerm::Kind::Iri, t->subject, {}});
      add(t->object);
    }
  for (const auto* t : g_.withPredicate(owl("onClass"))) add(t->object);
  for (const auto* t : g_.withPredicate(owl("intersectionOf")))
    for (const auto* member : g_.list(t->object.value)) add(*member);
  for (const auto* t : g_.withObject(rdf("type"), owl("AnnotationProperty"))) annotationProps_.insert(t->subject);
}

void Inference::readExpression(const Iri& cls, const RdfTerm& node, const RdfTriple& where) {
  if (node.isIri()) {
    if (node.value != cls && m_.classes.count(node.value)) m_.classes[cls].parents.insert(node.value);
    return;
  }
  if (!node.isBlank()) return;
  if (const RdfTerm* prop = g_.object(node.value, owl("onProperty"))) {
    Restriction r{prop->value, owl("Thing"), {}};
    const RdfTerm* q = g_.object(node.value, owl("onClass"));
    if (q) r.qualification = q->value;
    const auto card = [&](std::string_view pred) -> std::optional<std::uint32_t> {
      const RdfTerm* v = g_.object(node.value, owl(pred));
      if (!v) return std::nullopt;
      const auto n = v->number();
      if (!n || *n < 0 || *n != std::floor(*n)) {
        diags_.error(g_.position(where), fmt::format("class <{}>: cardinality '{}' is not a non-negative integer", cls, v->value));
        return std::nullopt;
      }
      return static_cast<std::uint32_t>(*n);
    };
    bool any = false;
    for (const auto& [pred, isMin, isMax, qualified] :
         std::initializer_list<std::tuple<const char*, bool, bool, bool>>{
             {"minQualifiedCardinality", true, false, true}, {"maxQualifiedCardinality", false, true, true},
             {"qualifiedCardinality", true, true, true},     {"minCardinality", true, false, false},
             {"maxCardinality", false, true, false},         {"cardinality", true, true, false}}) {
      const auto n = card(pred);
      if (!n) continue;
      any = true;
      const auto local = iriFragment(r.property);
      if (!qualified && !q && (local == "has" || local == "hasTransportCapacity")) {
        if (unqualified_++ == 0) {
          firstUnqualified_ = g_.position(where);
          firstUnqualifiedClass_ = cls;
        }
      }
      if (isMin) r.bound.min = *n;
      if (isMax) r.bound.max = *n;
    }
    if (const RdfTerm* some = g_.object(node.value, owl("someValuesFrom")); some && some->isIri()) {
      r.qualification = some->value;  // "some X" is "min 1 X"
      r.bound.min = 1;
      any = true;
    }
    if (any) restrictions_[cls].push_back(std::move(r));
    return;
  }
  if (const RdfTerm* inter = g_.object(node.value, owl("intersectionOf")))
    for (const auto* member : g_.list(inter->value)) readExpression(cls, *member, where);
  // unionOf, complementOf, oneOf: not used by any organisation model; ignored (docs/design/orgmodel.md).
}

void Inference::readClassAxioms(const Iri& cls) {
  for (const auto* t : g_.about(cls)) {
    if (t->predicate == rdfs("subClassOf")) {
      readExpression(cls, t->object, *t);
    } else if (t->predicate == owl("equivalentClass")) {
      readExpression(cls, t->object, *t);
      if (t->object.isIri() && m_.classes.count(t->object.value) && t->object.value != cls)
        m_.classes[t->object.value].parents.insert(cls);  // named equivalence: both directions
    } else if (t->predicate == rdfs("label") && t->object.isLiteral() && m_.classes[cls].label.empty()) {
      m_.classes[cls].label = t->object.value;
    }
  }
}

void Inference::closeAncestors() {
  for (auto& [iri, info] : m_.classes) {
    std::vector<Iri> stack(info.parents.begin(), info.parents.end());
    while (!stack.empty()) {
      Iri next = std::move(stack.back());
      stack.pop_back();
      if (next == iri || !info.ancestors.insert(next).second) continue;
      if (auto it = m_.classes.find(next); it != m_.classes.end())
        stack.insert(stack.end(), it->second.parents.begin(), it->second.parents.end());
    }
    if (info.label.empty()) info.label = iriFragment(iri);
  }
}

void Inference::meet(CardMap& into, const CardMap& from, const Iri& cls) {
  for (const auto& [q, b] : from) {
    Bound& target = into[q];
    if (b.min) target.min = target.min ? std::max(*target.min, *b.min) : *b.min;
    if (b.max) target.max = target.max ? std::min(*target.max, *b.max) : *b.max;
    if (target.min && target.max && *target.min > *target.max)
      diags_.warning({m_.source, 0, 0}, fmt::format("class <{}>: conflicting cardinalities for <{}> (min {} > max {})",
                                                    cls, q, *target.min, *target.max));
  }
}

// Own restrictions of `cls` on `props`, each replaced by the (full) requirement of its filler if
// the filler has one: "has >= 1 MoveTo" becomes MoveTo's components (the wrapper's n is ignored,
// as upstream does).
const CardMap& Inference::own(const Iri& cls, const std::set<Iri>& props) {
  const auto key = std::make_pair(cls, *props.begin());
  if (auto it = ownMemo_.find(key); it != ownMemo_.end()) return it->second;
  CardMap result;
  if (auto it = restrictions_.find(cls); it != restrictions_.end()) {
    for (const auto& r : it->second) {
      if (!props.count(r.property)) continue;
      CardMap inherited = full(r.qualification, props);
      if (inherited.empty()) inherited[r.qualification] = r.bound;
      meet(result, inherited, cls);
    }
  }
  return ownMemo_[key] = std::move(result);
}

CardMap Inference::full(const Iri& cls, const std::set<Iri>& props) {
  if (!inProgress_.insert(cls).second) return {};  // a cycle through fillers contributes nothing
  CardMap result = own(cls, props);
  if (auto it = m_.classes.find(cls); it != m_.classes.end())
    for (const auto& a : it->second.ancestors) meet(result, own(a, props), cls);
  inProgress_.erase(cls);
  return result;
}

std::set<Iri> Inference::propertiesNamed(std::string_view local) const {
  std::set<Iri> out{vocab::schema(local)};
  for (const auto* t : g_.withPredicate(owl("onProperty")))
    if (iriFragment(t->object.value) == local) out.insert(t->object.value);
  return out;
}

Iri Inference::root(std::string_view local) const {
  if (m_.classes.count(vocab::schema(local))) return vocab::schema(local);
  for (const auto& [iri, info] : m_.classes)
    if (iriFragment(iri) == local) return iri;
  return vocab::schema(local);
}

std::map<Iri, double> Inference::directData(const Iri& subject) {
  std::map<Iri, double> out;
  for (const auto* t : g_.about(subject)) {
    if (!t->object.isLiteral() || annotationProps_.count(t->predicate)) continue;
    if (startsWith(t->predicate, kRdf) || startsWith(t->predicate, kRdfs) || startsWith(t->predicate, kOwl) ||
        startsWith(t->predicate, kXsd))
      continue;
    const auto v = t->object.number();
    if (!v) continue;
    auto [it, fresh] = out.emplace(t->predicate, *v);
    if (!fresh && it->second != *v) {
      // Two values for one property (vrp:Vehicle transportCapacity 0 and 100): keep the larger.
      diags_.warning(g_.position(*t), fmt::format("<{}> has several values for <{}> ({} and {}); using {}", subject,
                                                  t->predicate, it->second, *v, std::max(it->second, *v)));
      it->second = std::max(it->second, *v);
    }
  }
  return out;
}

bool Inference::isA(const Iri& individual, const Iri& cls) const {
  for (const auto* type : g_.objects(individual, rdf("type")))
    if (type->isIri() && m_.isSubClassOf(type->value, cls)) return true;
  return false;
}

std::optional<FailureModel> Inference::failureModelOf(const Iri& cls, const std::set<Iri>& hasProps) {
  const Iri pdf = base("ProbabilityDensityFunction");
  for (const auto* t : g_.about(cls)) {
    if (!hasProps.count(t->predicate) || !t->object.isIri() || !isA(t->object.value, pdf)) continue;
    const Iri& ind = t->object.value;
    const auto param = [&](std::string_view local) -> std::optional<double> {
      for (const auto* p : g_.about(ind))
        if (iriFragment(p->predicate) == local && p->object.isLiteral()) return p->object.number();
      return std::nullopt;
    };
    FailureModel fm;
    fm.source = ind;
    if (isA(ind, base("WeibullPDF"))) {
      fm.kind = FailureModel::Kind::Weibull;
      fm.eta = param("eta").value_or(0.0);
      fm.beta = param("beta").value_or(1.0);
    } else if (isA(ind, base("ExponentialPDF"))) {
      fm.kind = FailureModel::Kind::Exponential;
      fm.lambda = param("lambda").value_or(0.0);
    } else {
      fm.kind = FailureModel::Kind::Constant;
      fm.p = param("p").value_or(0.0);
    }
    return fm;  // the first PDF filler (upstream reads parameters of the first listed PDF: bug)
  }
  for (const auto* t : g_.about(cls))  // legacy schemas: a static probabilityOfFailure value
    if (iriFragment(t->predicate) == "probabilityOfFailure" && t->object.isLiteral())
      if (const auto p = t->object.number()) return FailureModel{FailureModel::Kind::Constant, *p, 0, 0, 1, {}};
  return std::nullopt;
}

std::shared_ptr<const OrganizationModel> Inference::run(const ModelHeader& header) {
  m_.iri = header.iri;
  m_.source = header.source;
  m_.imports = header.imports;
  collectClasses();
  for (const auto& [iri, _] : m_.classes) readClassAxioms(iri);
  closeAncestors();
  if (unqualified_ > 0) {
    diags_.error(firstUnqualified_,
                 fmt::format("{} cardinality restriction(s) have no owl:onClass (first on class <{}>): without the "
                             "qualifying class no component or functionality reasoning is possible",
                             unqualified_, firstUnqualifiedClass_));
    return nullptr;
  }

  const auto hasProps = propertiesNamed("has");
  const auto transportProps = propertiesNamed("hasTransportCapacity");
  const Iri actor = root("Actor");
  const Iri functionality = root("Functionality");
  const std::set<Iri> excluded{functionality, root("Service"), root("Capability")};
  const auto& actorAncestors = m_.classes.count(actor) ? m_.classes[actor].ancestors : std::set<Iri>{};
  const auto& funcAncestors =
      m_.classes.count(functionality) ? m_.classes[functionality].ancestors : std::set<Iri>{};

  std::map<Iri, std::map<Iri, double>> data;
  for (const auto& [iri, info] : m_.classes) {
    if (auto d = directData(iri); !d.empty()) data[iri] = std::move(d);
  }
  for (const auto& [iri, info] : m_.classes) {
    if (iri != actor && info.ancestors.count(actor) && !actorAncestors.count(iri)) {
      AgentType agent{iri, {}, {}, {}};
      for (const auto& [q, b] : full(iri, hasProps))
        if (b.max) agent.resources[q] = *b.max;
      for (const auto& [q, b] : full(iri, transportProps))
        if (b.max) agent.transportLimits[q] = *b.max;
      if (auto it = data.find(iri); it != data.end()) agent.properties = it->second;
      for (const auto& a : info.ancestors)  // IRI order, as upstream's ancestor fallback
        if (auto it = data.find(a); it != data.end())
          for (const auto& [p, v] : it->second) agent.properties.emplace(p, v);
      if (!agent.resources.empty() || !agent.properties.empty() || !agent.transportLimits.empty())
        m_.agentTypes.emplace(iri, std::move(agent));
    }
    if (!excluded.count(iri) && info.ancestors.count(functionality) && !funcAncestors.count(iri)) {
      Functionality f{iri, {}};
      for (const auto& [q, b] : full(iri, hasProps))
        if (b.min && *b.min > 0) f.requirements[q] = *b.min;
      m_.functionalities.emplace(iri, std::move(f));
    }
    if (auto fm = failureModelOf(iri, hasProps)) m_.failureModels.emplace(iri, *fm);
  }
  for (const auto& p : propertiesNamed("compatibleWith"))
    for (const auto* t : g_.withPredicate(p))
      if (t->object.isIri() && !startsWith(t->subject, "_:")) {
        m_.compatible.emplace(t->subject, t->object.value);
        m_.compatible.emplace(t->object.value, t->subject);
      }
  m_.interfaceBase = m_.classes.count(vocab::kElectroMechanicalInterface) ? vocab::kElectroMechanicalInterface
                     : m_.classes.count(vocab::kInterface)                 ? vocab::kInterface
                                                                           : Iri{};
  return std::make_shared<const OrganizationModel>(std::move(m_));
}

}  // namespace

std::string iriFragment(const std::string& iri) {
  auto pos = iri.find_last_of('#');
  if (pos == std::string::npos || pos + 1 == iri.size()) pos = iri.find_last_of('/');
  return pos == std::string::npos ? iri : iri.substr(pos + 1);
}

std::shared_ptr<const OrganizationModel> inferOrganizationModel(const RdfGraph& graph, const ModelHeader& header,
                                                                Diagnostics& diags) {
  return Inference(graph, diags).run(header);
}

}  // namespace redplan::orgmodel
