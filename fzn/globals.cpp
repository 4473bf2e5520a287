// SPDX-License-Identifier: BSD-3-Clause
// The FlatZinc posters of redplan's globals: read and check the arguments, then call the
// propagators' own post functions (propagators/*.hpp), so FlatZinc, the C++ API and redplan's
// solver post the same propagators.
#include "fzn/globals.hpp"

#include <gecode/flatzinc.hh>
#include <gecode/flatzinc/registry.hh>

#include <cctype>
#include <functional>
#include <string>

#include "propagators/composition_support.hpp"
#include "propagators/energy_bound.hpp"
#include "propagators/leg_timing.hpp"
#include "propagators/reliability_bound.hpp"
#include "propagators/route_presence.hpp"
#include "propagators/transport_capacity.hpp"

namespace redplan::fzn {
namespace {

using Gecode::FlatZinc::AST::Node;
using Gecode::FlatZinc::ConExpr;
using Gecode::FlatZinc::FlatZincSpace;

[[noreturn]] void fail(const ConExpr& ce, const std::string& what) {
  throw Gecode::FlatZinc::Error(ce.id, what);
}

/// Argument i, after checking the arity (ConExpr does not check the index).
Node* arg(const ConExpr& ce, int i) {
  if (i >= ce.size()) fail(ce, "expects more arguments (got " + std::to_string(ce.size()) + ")");
  return ce[i];
}

int parInt(const ConExpr& ce, int i, const char* name) {
  int v = 0;
  if (!arg(ce, i)->isInt(v)) fail(ce, std::string("argument ") + name + " must be an integer constant");
  return v;
}

double parFloat(const ConExpr& ce, int i, const char* name) {
  double d = 0;
  int v = 0;
  Node* n = arg(ce, i);
  if (n->isFloat(d)) return d;
  if (n->isInt(v)) return v;
  fail(ce, std::string("argument ") + name + " must be a float constant");
}

std::vector<int> parInts(const ConExpr& ce, int i, const char* name) {
  Node* n = arg(ce, i);
  if (!n->isArray()) fail(ce, std::string("argument ") + name + " must be an array of integers");
  std::vector<int> out;
  for (Node* x : n->getArray()->a) {
    int v = 0;
    if (!x->isInt(v)) fail(ce, std::string("argument ") + name + " must be an array of integer constants");
    out.push_back(v);
  }
  return out;
}

std::vector<double> parFloats(const ConExpr& ce, int i, const char* name) {
  Node* n = arg(ce, i);
  if (!n->isArray()) fail(ce, std::string("argument ") + name + " must be an array of floats");
  std::vector<double> out;
  for (Node* x : n->getArray()->a) {
    double d = 0;
    int v = 0;
    if (x->isFloat(d)) out.push_back(d);
    else if (x->isInt(v)) out.push_back(v);
    else fail(ce, std::string("argument ") + name + " must be an array of float constants");
  }
  return out;
}

Gecode::IntVarArgs varInts(FlatZincSpace& s, const ConExpr& ce, int i, const char* name) {
  if (!arg(ce, i)->isArray()) fail(ce, std::string("argument ") + name + " must be an array of var int");
  return s.arg2intvarargs(ce[i]);
}

void checkExactly(const ConExpr& ce, int n) {
  if (ce.size() != n)
    fail(ce, "expects " + std::to_string(n) + " arguments, got " + std::to_string(ce.size()));
}

void checkSize(const ConExpr& ce, const char* name, std::size_t got, std::size_t want) {
  if (got != want)
    fail(ce, std::string("argument ") + name + " has " + std::to_string(got) + " elements, expected " +
                 std::to_string(want));
}

// redplan_composition_support(array[int] of var int: n, array[int] of int: coef,
//                             array[int] of int: bound, array[int] of int: at_least)
void postCompositionSupport(FlatZincSpace& s, const ConExpr& ce) {
  checkExactly(ce, 4);
  const auto n = varInts(s, ce, 0, "n");
  const auto coef = parInts(ce, 1, "coef");
  const auto bound = parInts(ce, 2, "bound");
  const auto atLeast = parInts(ce, 3, "at_least");
  checkSize(ce, "coef", coef.size(), bound.size() * static_cast<std::size_t>(n.size()));
  checkSize(ce, "at_least", atLeast.size(), bound.size());
  std::vector<propagators::LinearRow> rows(bound.size());
  for (std::size_t r = 0; r < rows.size(); ++r) {
    rows[r].coef.assign(coef.begin() + static_cast<long>(r * n.size()), coef.begin() + static_cast<long>((r + 1) * n.size()));
    rows[r].bound = bound[r];
    rows[r].atLeast = atLeast[r] != 0;
  }
  propagators::compositionSupport(s, n, std::move(rows));
}

// redplan_transport_capacity(array[int] of var int: from, array[int] of var int: to,
//                            int: locations, array[int] of int: demand, array[int] of int: capacity)
void postTransportCapacity(FlatZincSpace& s, const ConExpr& ce) {
  checkExactly(ce, 5);
  const auto from = varInts(s, ce, 0, "from");
  const auto to = varInts(s, ce, 1, "to");
  propagators::TransportData data;
  data.locations = parInt(ce, 2, "locations");
  const auto demand = parInts(ce, 3, "demand");
  const auto capacity = parInts(ce, 4, "capacity");
  const std::size_t agents = static_cast<std::size_t>(from.size());
  checkSize(ce, "to", static_cast<std::size_t>(to.size()), agents);
  if (agents == 0) return;
  if (demand.size() % agents != 0) fail(ce, "argument demand is not dimensions x agents");
  checkSize(ce, "capacity", capacity.size(), demand.size());
  for (std::size_t d = 0; d < demand.size() / agents; ++d) {
    data.demand.emplace_back(demand.begin() + static_cast<long>(d * agents), demand.begin() + static_cast<long>((d + 1) * agents));
    data.capacity.emplace_back(capacity.begin() + static_cast<long>(d * agents), capacity.begin() + static_cast<long>((d + 1) * agents));
  }
  propagators::transportCapacity(s, from, to, std::move(data));
}

// redplan_reliability(array[int] of var int: n, var int: ts, var int: te, var int: r,
//                     array[int] of int: per_type, array[int] of int: required,
//                     array[int] of int: kind, array[int] of float: p, array[int] of float: lambda,
//                     array[int] of float: eta, array[int] of float: beta, int: resolution)
void postReliability(FlatZincSpace& s, const ConExpr& ce) {
  checkExactly(ce, 12);
  const auto n = varInts(s, ce, 0, "n");
  Gecode::IntVar ts = s.arg2IntVar(arg(ce, 1));
  Gecode::IntVar te = s.arg2IntVar(arg(ce, 2));
  Gecode::IntVar r = s.arg2IntVar(arg(ce, 3));
  const auto perType = parInts(ce, 4, "per_type");
  const auto required = parInts(ce, 5, "required");
  const auto kind = parInts(ce, 6, "kind");
  const auto p = parFloats(ce, 7, "p");
  const auto lambda = parFloats(ce, 8, "lambda");
  const auto eta = parFloats(ce, 9, "eta");
  const auto beta = parFloats(ce, 10, "beta");
  const int resolution = parInt(ce, 11, "resolution");
  const std::size_t factors = required.size();
  checkSize(ce, "per_type", perType.size(), factors * static_cast<std::size_t>(n.size()));
  for (auto [name, size] : {std::pair{"kind", kind.size()}, {"p", p.size()}, {"lambda", lambda.size()},
                            {"eta", eta.size()}, {"beta", beta.size()}})
    checkSize(ce, name, size, factors);
  std::vector<propagators::ReliabilityFactor> fs(factors);
  for (std::size_t i = 0; i < factors; ++i) {
    auto& f = fs[i];
    f.perType.assign(perType.begin() + static_cast<long>(i * n.size()), perType.begin() + static_cast<long>((i + 1) * n.size()));
    f.required = required[i];
    f.failureKind = kind[i];
    f.p = p[i];
    f.lambda = lambda[i];
    f.eta = eta[i];
    f.beta = beta[i];
    if (f.required < 1) fail(ce, "argument required: every factor needs at least one instance");
    if (f.failureKind < 0 || f.failureKind > 2) fail(ce, "argument kind: 0 constant, 1 exponential, 2 Weibull");
  }
  if (resolution < 1) fail(ce, "argument resolution must be positive");
  propagators::reliabilityBound(s, n, ts, te, r, std::move(fs), resolution);
}

// redplan_energy_bound(array[int] of var bool: used, var int: h, var int: e,
//                      array[int] of float: power, float: scale)
void postEnergyBound(FlatZincSpace& s, const ConExpr& ce) {
  checkExactly(ce, 5);
  if (!arg(ce, 0)->isArray()) fail(ce, "argument used must be an array of var bool");
  const Gecode::BoolVarArgs used = s.arg2boolvarargs(ce[0]);
  Gecode::IntVar h = s.arg2IntVar(arg(ce, 1));
  Gecode::IntVar e = s.arg2IntVar(arg(ce, 2));
  const auto power = parFloats(ce, 3, "power");
  const double scale = parFloat(ce, 4, "scale");
  checkSize(ce, "power", power.size(), static_cast<std::size_t>(used.size()));
  propagators::energyBound(s, used, h, e, power, scale);
}

// redplan_route_presence(array[int] of var bool: x, array[int] of var int: pos,
//                        array[int] of int: location, array[int] of int: first, array[int] of int: last)
// (layers 0-based: pos[first[r]+1 .. last[r]+1] in MiniZinc's 1-based arrays)
void postRoutePresence(FlatZincSpace& s, const ConExpr& ce) {
  checkExactly(ce, 5);
  if (!arg(ce, 0)->isArray()) fail(ce, "argument x must be an array of var bool");
  const Gecode::BoolVarArgs x = s.arg2boolvarargs(ce[0]);
  const auto pos = varInts(s, ce, 1, "pos");
  propagators::PresenceData data;
  data.location = parInts(ce, 2, "location");
  data.first = parInts(ce, 3, "first");
  data.last = parInts(ce, 4, "last");
  const auto n = static_cast<std::size_t>(x.size());
  checkSize(ce, "location", data.location.size(), n);
  checkSize(ce, "first", data.first.size(), n);
  checkSize(ce, "last", data.last.size(), n);
  for (std::size_t r = 0; r < n; ++r)
    if (data.first[r] < 0 || data.last[r] < data.first[r] || data.last[r] >= pos.size())
      fail(ce, "requirement " + std::to_string(r + 1) + ": layers must satisfy 0 <= first <= last < |pos|");
  propagators::routePresence(s, x, pos, data);
}

// redplan_leg_timing(array[int] of var int: pos, var int: gap, array[int] of var int: tau,
//                    int: layer, int: locations,
//                    array[int] of int: type, array[int] of int: mobile, array[int] of int: travel,
//                    float: coalition_seconds, float: agent_seconds, int: upstream
//                    [, array[int] of int: start_group])
// pos: agents x (layer + 2), agent-major; tau: layer times 0..layer+1; travel: types x locations x
// locations [s]; start_group: per agent, >= 0 for agents that start docked together, else -1.
void postLegTiming(FlatZincSpace& s, const ConExpr& ce) {
  if (ce.size() != 12) checkExactly(ce, 11);
  const auto pos = varInts(s, ce, 0, "pos");
  Gecode::IntVar gap = s.arg2IntVar(arg(ce, 1));
  const auto tau = varInts(s, ce, 2, "tau");
  propagators::LegTimingData data;
  data.layer = parInt(ce, 3, "layer");
  data.locations = parInt(ce, 4, "locations");
  data.type = parInts(ce, 5, "type");
  const auto mobile = parInts(ce, 6, "mobile");
  const auto travel = parInts(ce, 7, "travel");
  data.coalitionSeconds = parFloat(ce, 8, "coalition_seconds");
  data.agentSeconds = parFloat(ce, 9, "agent_seconds");
  data.upstreamFormula = parInt(ce, 10, "upstream") != 0;
  const std::size_t agents = data.type.size();
  checkSize(ce, "mobile", mobile.size(), agents);
  if (data.layer < 0 || data.locations < 1) fail(ce, "layer must be >= 0 and locations >= 1");
  checkSize(ce, "pos", static_cast<std::size_t>(pos.size()), agents * static_cast<std::size_t>(data.layer + 2));
  checkSize(ce, "tau", static_cast<std::size_t>(tau.size()), static_cast<std::size_t>(data.layer + 2));
  const std::size_t square = static_cast<std::size_t>(data.locations) * static_cast<std::size_t>(data.locations);
  if (travel.size() % square != 0) fail(ce, "argument travel is not types x locations x locations");
  for (std::size_t t = 0; t < travel.size() / square; ++t)
    data.travel.emplace_back(travel.begin() + static_cast<long>(t * square), travel.begin() + static_cast<long>((t + 1) * square));
  for (std::size_t a = 0; a < agents; ++a) {
    if (data.type[a] < 0 || static_cast<std::size_t>(data.type[a]) >= data.travel.size())
      fail(ce, "argument type: agent " + std::to_string(a + 1) + " has no travel table");
    data.mobile.push_back(mobile[a] != 0);
  }
  if (ce.size() == 12) {
    data.startGroup = parInts(ce, 11, "start_group");
    checkSize(ce, "start_group", data.startGroup.size(), agents);
  }
  propagators::legTiming(s, pos, gap, tau, std::move(data));
}

/// One registered global: its name and its checked poster.
struct Global {
  const char* name;
  void (*post)(FlatZincSpace&, const ConExpr&);
};

constexpr Global kGlobals[] = {
    {"redplan_composition_support", postCompositionSupport},
    {"redplan_transport_capacity", postTransportCapacity},
    {"redplan_reliability", postReliability},
    {"redplan_energy_bound", postEnergyBound},
    {"redplan_route_presence", postRoutePresence},
    {"redplan_leg_timing", postLegTiming},
};

RefusedCall refused;         // the last refused call (single-threaded parser)
int posted[std::size(kGlobals)] = {};  // calls posted so far, per global

/// Every poster goes through here: anything a post function or the AST throws becomes a
/// FlatZinc error naming the constraint (the parser prints it with the line; no crash).
template <std::size_t I>
void guarded(FlatZincSpace& s, const ConExpr& ce, Node*) {
  const int occurrence = ++posted[I];
  try {
    kGlobals[I].post(s, ce);
  } catch (const Gecode::FlatZinc::Error&) {
    refused = {ce.id, occurrence};
    throw;
  } catch (const Gecode::FlatZinc::AST::TypeError& e) {
    refused = {ce.id, occurrence};
    fail(ce, "argument of the wrong type (" + e.what() + ")");
  } catch (const Gecode::Exception& e) {
    refused = {ce.id, occurrence};
    fail(ce, e.what());
  } catch (const std::exception& e) {
    refused = {ce.id, occurrence};
    fail(ce, e.what());
  }
}

template <std::size_t... I>
void registerAll(std::index_sequence<I...>) {
  (Gecode::FlatZinc::registry().add(kGlobals[I].name, &guarded<I>), ...);
}

}  // namespace

const std::vector<std::string>& globalNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const auto& g : kGlobals) out.emplace_back(g.name);
    return out;
  }();
  return names;
}

const RefusedCall& lastRefusedCall() { return refused; }

std::pair<int, int> locateCall(const std::string& text, const RefusedCall& call) {
  if (call.name.empty()) return {0, 0};
  const std::string needle = call.name + "(";
  std::size_t at = 0;
  for (int seen = 0;; ++at) {
    at = text.find(needle, at);
    if (at == std::string::npos) return {0, 0};
    const bool wordStart = at == 0 || !(std::isalnum(static_cast<unsigned char>(text[at - 1])) || text[at - 1] == '_');
    if (wordStart && ++seen == call.occurrence) break;
  }
  int line = 1, column = 1;
  for (std::size_t i = 0; i < at; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return {line, column};
}

void registerFlatZincGlobals() {
  static const bool once = [] {
    registerAll(std::make_index_sequence<std::size(kGlobals)>{});
    return true;
  }();
  (void)once;
}

}  // namespace redplan::fzn
