// SPDX-License-Identifier: BSD-3-Clause
// Inverse-transform samplers of the three failure models (lifetime.hpp).
#include "sim/lifetime.hpp"

#include <algorithm>
#include <cmath>

namespace redplan::sim {

double sampleFailureTime(const orgmodel::FailureModel& model, double age, double windowEnd, RandomStream& rng) {
  using Kind = orgmodel::FailureModel::Kind;
  age = std::max(0.0, age);
  switch (model.kind) {
    case Kind::Constant: {
      // One uniform decides failure, a second one places it: the same number of draws whatever
      // the outcome keeps the streams of later components aligned between semantics.
      const double u = rng.uniform();
      const double where = rng.uniform();
      if (u >= model.p) return kNever;
      return age + where * std::max(0.0, windowEnd - age);
    }
    case Kind::Exponential: {
      const double e = rng.exponential();
      if (model.lambda <= 0.0) return kNever;
      return age + e / model.lambda;
    }
    case Kind::Weibull: {
      const double e = rng.exponential();
      if (model.eta <= 0.0 || model.beta <= 0.0) return kNever;
      // S(T) = S(age) * U  <=>  (T/eta)^beta = (age/eta)^beta + E
      return model.eta * std::pow(std::pow(age / model.eta, model.beta) + e, 1.0 / model.beta);
    }
  }
  return kNever;
}

double intervalSurvival(const orgmodel::FailureModel& model, double ts, double te) {
  using Kind = orgmodel::FailureModel::Kind;
  ts = std::max(0.0, ts);
  te = std::max(ts, te);
  switch (model.kind) {
    case Kind::Constant: return std::clamp(1.0 - model.p, 0.0, 1.0);
    case Kind::Exponential: return std::exp(-model.lambda * (te - ts));
    case Kind::Weibull:
      if (model.eta <= 0.0) return 1.0;
      return std::exp(std::pow(ts / model.eta, model.beta) - std::pow(te / model.eta, model.beta));
  }
  return 1.0;
}

}  // namespace redplan::sim
