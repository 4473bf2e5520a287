// SPDX-License-Identifier: BSD-3-Clause
// Redundancy-based reliability R(A,F) (see reliability.hpp). Unlike upstream, availability is
// the class-level count (semantics §1), not an assignment of individual component instances,
// and the exponential conditional is the survival ratio S(te)/S(ts) (upstream inverts it).
#include "orgmodel/reliability.hpp"

#include <algorithm>
#include <cmath>

namespace redplan::orgmodel {

double rsub(std::uint32_t required, double available, double survival) {
  if (required == 0) return 1.0;
  if (available < required) return 0.0;
  const double pr = std::pow(survival, static_cast<double>(required));
  return 1.0 - std::pow(1.0 - pr, available / required);
}

namespace {
/// Cumulative hazard H(t) = (t/eta)^beta of a Weibull model, S(t) = exp(-H(t)).
double weibullHazard(double t, double eta, double beta) {
  if (t <= 0.0 || eta <= 0.0) return 0.0;
  return std::pow(t / eta, beta);
}
}  // namespace

double survivalProbability(const FailureModel& failure, Duration ts, Duration te) {
  const double t0 = std::max(0.0, ts.value);
  const double t1 = std::max(t0, te.value);
  switch (failure.kind) {
    case FailureModel::Kind::Constant: return std::clamp(1.0 - failure.p, 0.0, 1.0);
    case FailureModel::Kind::Exponential: return std::exp(-failure.lambda * (t1 - t0));
    case FailureModel::Kind::Weibull:
      // S(t1)/S(t0) = exp(-(H(t1) - H(t0))): the ratio of the two survivals underflows to 0/0 once
      // t0 is a few hundred eta (plans of 10^7 s with eta = 36000 s), the hazard difference does not.
      return std::exp(-(weibullHazard(t1, failure.eta, failure.beta) - weibullHazard(t0, failure.eta, failure.beta)));
  }
  return 1.0;
}

const FailureModel* failureModelOf(const OrganizationModel& model, const Iri& componentClass) {
  if (auto it = model.failureModels.find(componentClass); it != model.failureModels.end()) return &it->second;
  auto cls = model.classes.find(componentClass);
  if (cls == model.classes.end()) return nullptr;
  std::vector<Iri> candidates;
  for (const auto& a : cls->second.ancestors)
    if (model.failureModels.count(a)) candidates.push_back(a);
  // the most specific candidate: no other candidate is below it (IRI order breaks ties)
  for (const auto& c : candidates) {
    const bool shadowed = std::any_of(candidates.begin(), candidates.end(),
                                      [&](const Iri& d) { return d != c && model.isSubClassOf(d, c); });
    if (!shadowed) return &model.failureModels.at(c);
  }
  return nullptr;
}

namespace {
// Upstream-style allocation: every component instance serves one requirement; requirement
// classes with more ancestors (more specific) take all matching unused instances first.
std::map<Iri, std::uint32_t> exclusiveAvailability(const OrganizationModel& model, const ModelPool& pool,
                                                   const Requirement& requirement) {
  ComponentCounts left = resourcesOf(model, pool);
  for (const auto& [type, count] : pool) left[type] += count;  // an agent is an instance of its type
  std::vector<Iri> order;
  for (const auto& [cls, req] : requirement) order.push_back(cls);
  auto depth = [&](const Iri& c) {
    auto it = model.classes.find(c);
    return it == model.classes.end() ? std::size_t{0} : it->second.ancestors.size();
  };
  std::stable_sort(order.begin(), order.end(), [&](const Iri& a, const Iri& b) { return depth(a) > depth(b); });
  std::map<Iri, std::uint32_t> out;
  for (const auto& cls : order) {
    std::uint32_t n = 0;
    for (auto& [have, k] : left)
      if (k > 0 && model.isSubClassOf(have, cls)) {
        n += k;
        k = 0;
      }
    out[cls] = n;
  }
  return out;
}
}  // namespace

ReliabilityResult reliability(const OrganizationModel& model, const ModelPool& pool, const Requirement& requirement,
                              const ReliabilityOptions& options) {
  ReliabilityResult result;
  std::map<Iri, std::uint32_t> exclusive;
  if (options.exclusiveInstances) exclusive = exclusiveAvailability(model, pool, requirement);
  for (const auto& [cls, req] : requirement) {
    if (req == 0) continue;
    ReliabilityTerm term;
    term.component = cls;
    term.required = req;
    term.available = options.exclusiveInstances ? exclusive[cls] : availability(model, pool, cls);
    if (options.constantSurvival) {
      term.survival = *options.constantSurvival;
    } else {
      const FailureModel* fm = failureModelOf(model, cls);
      term.survival = survivalProbability(fm ? *fm : options.defaultModel, options.start, options.end);
    }
    term.value = rsub(req, term.available, term.survival);
    result.value *= term.value;
    result.terms.push_back(std::move(term));
  }
  return result;
}

ReliabilityResult reliability(const OrganizationModel& model, const ModelPool& pool,
                              const std::set<Iri>& functionalities, const ReliabilityOptions& options) {
  return reliability(model, pool, requirementOf(model, functionalities), options);
}

}  // namespace redplan::orgmodel
