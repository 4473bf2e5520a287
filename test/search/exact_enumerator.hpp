// SPDX-License-Identifier: BSD-3-Clause
// Exhaustive optimum of a tiny mission over the plans semantics §3 allows (every timepoint order,
// any number of legs per agent between two timepoints), independent of the Gecode model: no
// cp/model, propagators or search code. Every candidate is written as a cp::Plan; the independent
// verifier (cp/plan/verifier.hpp) decides validity and cp::scorePlan the cost. Issue 10 item 4.
//
// What it enumerates. A plan's *structure* is: the agent subset of every requirement (every set
// whose type counts are valid and within the psi caps of a minimal composition, the caps of the
// solver run compared with: its `optimal` holds within them; agents of one type and start are
// interchangeable, so only assignments sorted along their indices are tried); every
// agent's route as a sequence of stays joined by legs (who carries whom on each leg); and, per
// assigned agent and requirement, the stay that covers the requirement. No timepoint order and no
// layer appears: for a fixed structure the valid times are exactly the solutions of a simple
// temporal network (STN) over the timepoints and the legs' departures and arrivals:
//   qualitative relations (`<` = 1 s) and duration bounds of the mission; min-activity;
//   arrival >= departure + travel (the carrier's distance / v, rounded up to whole seconds);
//   departure >= each member's previous arrival, + rho = t_a |CS| + t_b |GA| when the group is
//   formed from |CS| > 1 coalitions (a start stay is its own coalition, semantics §1/§3);
//   a stay covering requirement s starts by tau(ts) and ends no earlier than tau(te).
// Its least solution (longest paths from time 0, Bellman-Ford) is computed here, turned into a
// Plan and verified. Every order of the timepoints the network allows, equal times included, is
// thereby covered: the order is whatever the least solution of each structure gives.
//
// Why the least solution is the structure's best plan (checked in the constructor, else it
// throws): alpha >= 0, beta <= 0, epsilon <= 0, no allow-partial; every failure model has a
// non-decreasing hazard (constant, exponential, Weibull beta >= 1); and every constraint that
// can push a non-start requirement's end te later comes from its own start ts (ts < te, a
// duration minimum, min-activity; te is no other requirement's start). Then any solution x is >=
// the least x* everywhere, H(x) >= H(x*), and each requirement starts no earlier and lasts no less
// than in x*, so it survives no better (Weibull beta >= 1: S(ts+L)/S(ts) falls with ts and L);
// E and SAF, hence the cost, are no better than at x*.
//
// Why the routes enumerated cover an optimal plan (whole-second resolution, as the solver's,
// docs/design/model.md "Resolution"). Two families, checked in the constructor:
// (a) every available agent is mobile and of one type. Riding along then never helps (same
//     speed, and a joint leg only adds rho), and a stay that covers no requirement can be cut out
//     (triangle inequality: ceil(d(a,c)/v) <= ceil(d(a,b)/v) + ceil(d(b,c)/v)). So each agent
//     travels alone between the stays of its requirements: every order of its requirements is tried.
// (b) one mobile agent (the carrier) and immobile agents, which move only on the carrier's legs.
//     The carrier's walk is searched leg by leg (any number of legs between two timepoints, e.g.
//     a ferry: out with two base camps, back empty, out with the third). Cuts, each losing no
//     optimal plan: an agent that serves no requirement away from its start is never carried
//     (removing it from every leg keeps the plan valid and rho no larger); a stop where nothing
//     changes (same carried set in and out, and no agent on board has a requirement there) is
//     merged into one leg (triangle inequality, no rho at such a stop); carried subsets are taken
//     within the carrier's capacity and class limits, and interchangeable immobile agents (same
//     type, place, arrival leg and requirements) are taken in index order; a branch is cut when
//     alpha P H_lb / E_max + beta + epsilon cannot beat the best plan, where H_lb is its last leg's
//     earliest arrival: a plan whose last leg serves nothing drops it and costs no more, so
//     H >= the arrival of every leg. Depth is raised one leg at a time (iterative deepening) until
//     that bound closes every branch the depth cut; if `legCap` is reached first the result says
//     `complete = false` (no claim).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "cp/mission/mission.hpp"
#include "cp/plan/plan.hpp"
#include "cp/plan/scoring.hpp"
#include "cp/plan/verifier.hpp"
#include "orgmodel/agent_properties.hpp"
#include "orgmodel/support.hpp"
#include "orgmodel/vocabulary.hpp"

namespace redplan::test {

/// Result of an exact enumeration.
struct ExactEnumeration {
  std::optional<double> optimum;  ///< minimum cost over the valid plans; empty: none found
  std::optional<cp::Plan> best;   ///< a plan reaching it (verified)
  bool complete = true;           ///< false: the leg cap cut a branch the cost bound did not close
  int depth = 0;                  ///< legs of the carrier's walk searched up to (family b)
  std::uint64_t structures = 0;   ///< structures whose STN was solved
  std::uint64_t verified = 0;     ///< plans handed to the verifier
};

class ExactEnumerator {
 public:
  /// Throws std::invalid_argument when `mission` / `options` are outside the conditions above.
  /// `caps`: the psi caps of the solver run compared with (`optimal` holds within them).
  ExactEnumerator(const cp::Mission& mission, cp::SemanticOptions options, cp::RedundancyCaps caps = {}, int legCap = 8)
      : m_(mission), options_(options), caps_(caps), legCap_(legCap) {
    options_.legPolicy = cp::LegPolicy::Free;
    checkConditions();
    eMax_ = cp::eMaxKwh(m_, options_);
    for (const auto& a : m_.agents()) {
      power_.push_back(orgmodel::atomicProperty(*m_.model(), m_.poolEntry(a.type).type,
                                                orgmodel::vocab::kNominalPowerConsumption, 0.0));
    }
  }

  /// Enumerate and return the optimum.
  ExactEnumeration run() {
    out_ = {};
    const auto& reqs = m_.requirements();
    const int A = static_cast<int>(m_.agents().size());
    subsets_.assign(reqs.size(), {});
    for (std::size_t r = 0; r < reqs.size(); ++r) {
      for (std::uint32_t mask = 0; mask < (1u << A); ++mask) {
        std::vector<std::uint32_t> n(m_.pool().size(), 0);
        bool ok = true;
        for (int a = 0; a < A; ++a) {
          if (!(mask >> a & 1u)) continue;
          ok = ok && m_.agents()[static_cast<std::size_t>(a)].available();
          ++n[m_.agents()[static_cast<std::size_t>(a)].type.index()];
        }
        if (ok && withinCaps(reqs[r], n)) subsets_[r].push_back(mask);
      }
    }
    choice_.assign(reqs.size(), 0);
    if (carrier_ < 0) {
      assign(0, -1);
      return out_;
    }
    for (int cap = 0; cap <= legCap_; ++cap) {
      cutBound_ = std::numeric_limits<double>::infinity();
      out_.depth = cap;
      assign(0, cap);
      const bool closed = !std::isfinite(cutBound_) || (out_.optimum && *out_.optimum <= cutBound_ + 1e-9);
      if (closed) return out_;
    }
    out_.complete = false;
    return out_;
  }

 private:
  struct LegSpec {
    int from = 0, to = 0;
    std::vector<int> carriers, carried;
  };
  struct StaySpec {
    int location = 0;
    int in = -1, out = -1;  // arrival / departure leg; -1: start stay / stays to the end
  };

  void checkConditions() {
    if (options_.alpha < 0 || options_.beta > 0 || options_.epsilon > 0 || options_.allowPartial ||
        options_.rho != cp::RhoVariant::Paper)
      throw std::invalid_argument("exact enumerator: needs alpha >= 0, beta <= 0, epsilon <= 0, no allow-partial, paper rho");
    if (!m_.modelConstraints().empty()) throw std::invalid_argument("exact enumerator: model constraints not covered");
    for (const auto& r : m_.requirements())
      if (!r.propertyBounds.empty()) throw std::invalid_argument("exact enumerator: property bounds not covered");
    for (const auto& [cls, f] : m_.model()->failureModels)
      if (f.kind == orgmodel::FailureModel::Kind::Weibull && f.beta < 1.0)
        throw std::invalid_argument("exact enumerator: a Weibull failure model with beta < 1 (falling hazard)");
    std::vector<int> startOf(m_.timepoints().size(), -1), endOf(m_.timepoints().size(), -1);
    for (const auto& r : m_.requirements()) {
      startOf[static_cast<std::size_t>(r.from.value)] = r.id.value;
      if (!r.start) endOf[static_cast<std::size_t>(r.to.value)] = r.id.value;
    }
    for (std::size_t t = 0; t < endOf.size(); ++t)
      if (endOf[t] >= 0 && startOf[t] >= 0) throw std::invalid_argument("exact enumerator: a requirement ends where another starts");
    auto intoEnd = [&](TimepointIndex from, TimepointIndex to) {
      const int s = endOf[static_cast<std::size_t>(to.value)];
      if (s >= 0 && m_.requirements()[static_cast<std::size_t>(s)].from != from)
        throw std::invalid_argument("exact enumerator: a requirement's end is pushed by another timepoint");
    };
    for (const auto& rel : m_.temporalRelations()) {
      using K = cp::TemporalRelationKind;
      if (rel.kind == K::Distinct) throw std::invalid_argument("exact enumerator: != relations not covered");
      if (rel.kind == K::Less || rel.kind == K::LessOrEqual || rel.kind == K::Equal) intoEnd(rel.lhs, rel.rhs);
      if (rel.kind == K::Greater || rel.kind == K::GreaterOrEqual || rel.kind == K::Equal) intoEnd(rel.rhs, rel.lhs);
    }
    for (const auto& d : m_.durations()) {
      if (d.min) intoEnd(d.from, d.to);
      if (d.max) intoEnd(d.to, d.from);
    }
    int mobile = 0, immobile = 0;
    std::set<int> mobileTypes;
    for (const auto& a : m_.agents()) {
      if (!a.available()) continue;
      if (a.mobile) {
        ++mobile;
        mobileTypes.insert(a.type.value);
        carrier_ = a.id.value;
      } else {
        ++immobile;
      }
    }
    if (immobile == 0 && mobileTypes.size() <= 1) {
      carrier_ = -1;  // family (a)
    } else if (mobile != 1) {
      throw std::invalid_argument("exact enumerator: only one mobile type without immobile agents, or one carrier");
    }
  }

  /// Per-type counts that satisfy r: within min/max, every functionality of F_r supported.
  bool validCounts(const cp::Requirement& r, const std::vector<std::uint32_t>& n) const {
    orgmodel::ModelPool pool;
    for (std::size_t t = 0; t < n.size(); ++t) {
      if (n[t] < r.minCount[t] || n[t] > r.maxCount[t]) return false;
      if (n[t] > 0) pool[m_.pool()[t].type] = n[t];
    }
    for (const auto& f : r.functionalities)
      if (!orgmodel::hasFunctionality(*m_.model(), pool, f)) return false;
    return true;
  }
  /// Valid counts within the psi caps of some minimal composition (valid, no single decrement
  /// valid) below them: the agent sets a solver run with these caps may assign (semantics §3).
  bool withinCaps(const cp::Requirement& r, const std::vector<std::uint32_t>& n) const {
    if (!validCounts(r, n)) return false;
    std::vector<std::uint32_t> c(n.size(), 0);
    while (true) {
      if (validCounts(r, c)) {
        bool minimal = true;
        for (std::size_t t = 0; t < c.size() && minimal; ++t) {
          if (c[t] == 0) continue;
          --c[t];
          minimal = !validCounts(r, c);
          ++c[t];
        }
        int extraMobile = 0, extraImmobile = 0;
        for (std::size_t t = 0; t < c.size(); ++t)
          (m_.pool()[t].mobile ? extraMobile : extraImmobile) += static_cast<int>(n[t] - c[t]);
        if (minimal && extraMobile <= caps_.psiMobile && extraImmobile <= caps_.psiImmobile) return true;
      }
      std::size_t t = 0;
      while (t < c.size() && ++c[t] > n[t]) c[t++] = 0;
      if (t == c.size()) return false;
    }
  }

  const cp::Requirement& req(std::size_t r) const { return m_.requirements()[r]; }
  const cp::Agent& agent(int a) const { return m_.agents()[static_cast<std::size_t>(a)]; }
  bool assigned(std::size_t r, int a) const { return choice_[r] >> a & 1u; }
  double travel(int a, int from, int to) const {
    return std::ceil(m_.travelTime(agent(a).type, LocationId(from), LocationId(to)).value - 1e-9);
  }

  /// Requirement subsets, then the routes of family (a) or (b).
  void assign(std::size_t r, int cap) {
    if (r < subsets_.size()) {
      for (std::uint32_t mask : subsets_[r]) {
        choice_[r] = mask;
        assign(r + 1, cap);
      }
      return;
    }
    if (!canonical()) return;
    // Agents serving a non-start requirement take part in every plan of this assignment (scoring.cpp).
    serving_.assign(m_.agents().size(), false);
    for (std::size_t a = 0; a < serving_.size(); ++a)
      for (std::size_t q = 0; q < choice_.size(); ++q) serving_[a] = serving_[a] || (!req(q).start && assigned(q, static_cast<int>(a)));
    if (carrier_ < 0) {
      routes_.assign(m_.agents().size(), {});
      loneRoutes(0);
    } else {
      legs_.clear();
      walk(cap);
    }
  }

  /// Agents of one type with one start (and start group) are interchangeable (swap their assignments and routes):
  /// only assignments whose requirement sets do not decrease along such agents' indices are tried.
  bool canonical() const {
    const int A = static_cast<int>(m_.agents().size());
    auto servedSet = [&](int a) {
      std::uint64_t mask = 0;
      for (std::size_t q = 0; q < choice_.size(); ++q) mask |= std::uint64_t(assigned(q, a)) << q;
      return mask;
    };
    for (int a = 0; a < A; ++a)
      for (int b = a + 1; b < A; ++b)
        if (agent(a).type == agent(b).type && agent(a).start == agent(b).start && startGroup(a) == startGroup(b) &&
            servedSet(a) > servedSet(b))
          return false;
    return true;
  }

  // ---- family (a): every agent alone, its requirements in every order -------------------------
  void loneRoutes(int a) {
    const int A = static_cast<int>(m_.agents().size());
    if (a == A) {
      std::vector<std::vector<StaySpec>> stays(static_cast<std::size_t>(A));
      std::vector<LegSpec> legs;
      std::vector<std::vector<int>> cover(m_.requirements().size(), std::vector<int>(static_cast<std::size_t>(A), -1));
      for (int b = 0; b < A; ++b) {
        if (!agent(b).available()) continue;
        auto& st = stays[static_cast<std::size_t>(b)];
        st.push_back({agent(b).start.value, -1, -1});
        for (std::size_t q : routes_[static_cast<std::size_t>(b)]) {
          const int loc = req(q).location.value;
          if (loc != st.back().location) {
            st.back().out = static_cast<int>(legs.size());
            legs.push_back({st.back().location, loc, {b}, {}});
            st.push_back({loc, static_cast<int>(legs.size()) - 1, -1});
          }
          cover[q][static_cast<std::size_t>(b)] = static_cast<int>(st.size()) - 1;
        }
      }
      evaluate(legs, stays, cover);
      return;
    }
    auto& order = routes_[static_cast<std::size_t>(a)];
    order.clear();
    for (std::size_t q = 0; q < choice_.size(); ++q)
      if (assigned(q, a)) order.push_back(q);
    do {
      loneRoutes(a + 1);
    } while (std::next_permutation(order.begin(), order.end()));
  }

  // ---- family (b): the carrier's walk, leg by leg ---------------------------------------------
  /// Does agent `a` serve a requirement at `loc` (start ones included)?
  bool servesAt(int a, int loc) const {
    for (std::size_t q = 0; q < choice_.size(); ++q)
      if (assigned(q, a) && req(q).location.value == loc) return true;
    return false;
  }
  /// Does agent `a` serve a requirement away from its start? (Otherwise it is never carried.)
  bool needsToMove(int a) const {
    for (std::size_t q = 0; q < choice_.size(); ++q)
      if (assigned(q, a) && req(q).location != agent(a).start) return true;
    return false;
  }

  /// Where each agent is and when it arrived there at the earliest (legs only, no timepoints).
  struct WalkState {
    std::vector<int> loc, inLeg;
    std::vector<double> arrival;
  };

  WalkState replay() const {
    WalkState s;
    for (const auto& a : m_.agents()) {
      s.loc.push_back(a.start.value);
      s.inLeg.push_back(-1);
      s.arrival.push_back(0.0);
    }
    for (std::size_t i = 0; i < legs_.size(); ++i) {
      const auto& leg = legs_[i];
      std::vector<int> members = leg.carriers;
      members.insert(members.end(), leg.carried.begin(), leg.carried.end());
      double dep = 0;
      for (int b : members) dep = std::max(dep, s.arrival[static_cast<std::size_t>(b)]);
      dep += rho(members, s.inLeg);
      const double arr = dep + travel(leg.carriers.front(), leg.from, leg.to);
      for (int b : members) {
        s.loc[static_cast<std::size_t>(b)] = leg.to;
        s.inLeg[static_cast<std::size_t>(b)] = static_cast<int>(i);
        s.arrival[static_cast<std::size_t>(b)] = arr;
      }
    }
    return s;
  }

  /// The start requirement agent b starts docked in (<start-coalition/>), or -1: it starts alone.
  int startGroup(int b) const {
    const auto sr = agent(b).startRequirement;
    return sr.valid() && m_.requirement(sr).startCoalition ? sr.value : -1;
  }

  /// rho of a group leaving together, given the leg each member arrived on (-1: start stay, its
  /// own coalition unless it started docked, then one per start group).
  double rho(const std::vector<int>& members, const std::vector<int>& inLeg) const {
    std::set<int> coalitions;
    const int A = static_cast<int>(m_.agents().size());
    for (int b : members) {
      const int in = inLeg[static_cast<std::size_t>(b)];
      coalitions.insert(in >= 0 ? in : startGroup(b) >= 0 ? -1 - A - startGroup(b) : -1 - b);
    }
    if (coalitions.size() <= 1) return 0.0;
    return options_.rhoCoalitionSeconds() * double(coalitions.size()) + options_.rhoAgentSeconds() * double(members.size());
  }

  /// Power of the agents taking part: those serving a non-start requirement, and `movers`.
  double powerTakingPart(const std::set<int>& movers) const {
    double p = 0;
    for (std::size_t a = 0; a < serving_.size(); ++a)
      if (serving_[a] || movers.count(static_cast<int>(a))) p += power_[a];
    return p;
  }

  /// Cost lower bound of every plan whose last leg arrives no earlier than `arrival`.
  double costBound(double arrival, double power) const {
    const double e = power * arrival / 3.6e6;
    return options_.alpha * (eMax_ > 0 ? e / eMax_ : 0.0) + options_.beta + options_.epsilon;
  }

  bool fits(int carrier, const std::vector<int>& carried) const {
    const auto& model = *m_.model();
    const auto& ct = m_.poolEntry(agent(carrier).type).type;
    double demand = 0;
    for (int b : carried) demand += orgmodel::atomicProperties(model, m_.poolEntry(agent(b).type).type).transportDemand;
    if (demand > orgmodel::atomicProperties(model, ct).transportCapacity + 1e-9) return false;
    for (const auto& [cls, limit] : model.agentTypes.at(ct).transportLimits) {
      std::uint32_t n = 0;
      for (int b : carried) n += model.isSubClassOf(m_.poolEntry(agent(b).type).type, cls) ? 1 : 0;
      if (n > limit) return false;
    }
    return true;
  }

  void walk(int cap) {
    const WalkState s = replay();
    const int c = carrier_;
    const int here = s.loc[static_cast<std::size_t>(c)];
    std::set<int> movers = {c};  // the carrier takes part in every extension
    for (const auto& leg : legs_) movers.insert(leg.carried.begin(), leg.carried.end());
    const double power = powerTakingPart(movers);
    if (static_cast<int>(legs_.size()) == cap) {
      // A leaf: evaluated only if its last leg brings someone to one of their requirements.
      bool useful = legs_.empty();
      if (!useful) {
        const auto& last = legs_.back();
        for (int b : last.carriers) useful = useful || servesAt(b, last.to);
        for (int b : last.carried) useful = useful || servesAt(b, last.to);
      }
      if (useful) leafMappings();
      // Every extension arrives after one more leg from here.
      double next = std::numeric_limits<double>::infinity();
      for (int l = 0; l < static_cast<int>(m_.locations().size()); ++l)
        if (l != here) next = std::min(next, s.arrival[static_cast<std::size_t>(c)] + travel(c, here, l));
      if (std::isfinite(next)) cutBound_ = std::min(cutBound_, costBound(next, power));
      return;
    }
    // Interchangeable immobile agents here: same type, arrival leg (or start group) and requirements.
    std::map<std::pair<std::pair<int, int>, std::uint64_t>, std::vector<int>> groups;
    for (int b = 0; b < static_cast<int>(m_.agents().size()); ++b) {
      if (b == c || !agent(b).available() || agent(b).mobile || s.loc[static_cast<std::size_t>(b)] != here || !needsToMove(b)) continue;
      std::uint64_t mask = 0;
      for (std::size_t q = 0; q < choice_.size(); ++q) mask |= std::uint64_t(assigned(q, b)) << q;
      const int in = s.inLeg[static_cast<std::size_t>(b)];
      groups[{{agent(b).type.value, in >= 0 ? in : -2 - startGroup(b)}, mask}].push_back(b);
    }
    std::vector<std::vector<int>> g;
    for (auto& [key, members] : groups) g.push_back(members);
    std::vector<std::vector<int>> subsets = {{}};
    for (const auto& members : g) {
      std::vector<std::vector<int>> next;
      for (const auto& base : subsets)
        for (std::size_t k = 0; k <= members.size(); ++k) {
          auto sub = base;
          sub.insert(sub.end(), members.begin(), members.begin() + static_cast<long>(k));
          next.push_back(std::move(sub));
        }
      subsets = std::move(next);
    }
    std::sort(subsets.begin(), subsets.end(), [](const auto& x, const auto& y) { return x.size() > y.size(); });
    for (int to = 0; to < static_cast<int>(m_.locations().size()); ++to) {
      if (to == here || !std::isfinite(travel(c, here, to))) continue;
      for (auto carried : subsets) {
        std::sort(carried.begin(), carried.end());
        if (!fits(c, carried)) continue;
        if (!legs_.empty() && legs_.back().carried == carried) {
          bool idle = !servesAt(c, here);
          for (int b : carried) idle = idle && !servesAt(b, here);
          if (idle) continue;  // merged into one leg elsewhere in the enumeration
        }
        std::vector<int> members = carried;
        members.push_back(c);
        double dep = 0;
        for (int b : members) dep = std::max(dep, s.arrival[static_cast<std::size_t>(b)]);
        const double arr = dep + rho(members, s.inLeg) + travel(c, here, to);
        std::set<int> withThese = movers;
        withThese.insert(carried.begin(), carried.end());
        if (out_.optimum && costBound(arr, powerTakingPart(withThese)) >= *out_.optimum - 1e-9) continue;
        legs_.push_back({here, to, {c}, carried});
        walk(cap);
        legs_.pop_back();
      }
    }
  }

  /// The stays of every agent along legs_, then every choice of covering stay per requirement.
  void leafMappings() {
    const std::size_t A = m_.agents().size();
    std::vector<std::vector<StaySpec>> stays(A);
    for (std::size_t b = 0; b < A; ++b)
      if (agent(static_cast<int>(b)).available()) stays[b].push_back({agent(static_cast<int>(b)).start.value, -1, -1});
    for (std::size_t i = 0; i < legs_.size(); ++i) {
      std::vector<int> members = legs_[i].carriers;
      members.insert(members.end(), legs_[i].carried.begin(), legs_[i].carried.end());
      for (int b : members) {
        auto& st = stays[static_cast<std::size_t>(b)];
        st.back().out = static_cast<int>(i);
        st.push_back({legs_[i].to, static_cast<int>(i), -1});
      }
    }
    // Options per (requirement, agent): the stays at its location.
    std::vector<std::pair<std::size_t, int>> slots;
    std::vector<std::vector<int>> options;
    for (std::size_t q = 0; q < choice_.size(); ++q)
      for (int b = 0; b < static_cast<int>(A); ++b) {
        if (!assigned(q, b)) continue;
        std::vector<int> o;
        for (std::size_t k = 0; k < stays[static_cast<std::size_t>(b)].size(); ++k)
          if (stays[static_cast<std::size_t>(b)][k].location == req(q).location.value) o.push_back(static_cast<int>(k));
        if (o.empty()) return;
        slots.push_back({q, b});
        options.push_back(std::move(o));
      }
    std::vector<std::vector<int>> cover(choice_.size(), std::vector<int>(A, -1));
    std::vector<std::size_t> pick(slots.size(), 0);
    while (true) {
      for (std::size_t i = 0; i < slots.size(); ++i) cover[slots[i].first][static_cast<std::size_t>(slots[i].second)] = options[i][pick[i]];
      evaluate(legs_, stays, cover);
      std::size_t i = 0;
      while (i < pick.size() && ++pick[i] == options[i].size()) pick[i++] = 0;
      if (i == pick.size()) return;
    }
  }

  // ---- the STN of a structure, its least solution, the plan and the verifier -----------------
  void evaluate(const std::vector<LegSpec>& legs, const std::vector<std::vector<StaySpec>>& stays,
                const std::vector<std::vector<int>>& cover) {
    const int T = static_cast<int>(m_.timepoints().size());
    const int V = T + 2 * static_cast<int>(legs.size());
    auto dep = [&](int i) { return T + 2 * i; };
    auto arr = [&](int i) { return T + 2 * i + 1; };
    struct Edge { int from, to; double w; };  // x[to] >= x[from] + w
    std::vector<Edge> edges;
    std::vector<double> x(static_cast<std::size_t>(V), 0.0);  // all times >= 0
    for (const auto& rel : m_.temporalRelations()) {
      const int l = rel.lhs.value, r = rel.rhs.value;
      switch (rel.kind) {
        case cp::TemporalRelationKind::Less: edges.push_back({l, r, 1}); break;
        case cp::TemporalRelationKind::LessOrEqual: edges.push_back({l, r, 0}); break;
        case cp::TemporalRelationKind::Equal: edges.push_back({l, r, 0}); edges.push_back({r, l, 0}); break;
        case cp::TemporalRelationKind::GreaterOrEqual: edges.push_back({r, l, 0}); break;
        case cp::TemporalRelationKind::Greater: edges.push_back({r, l, 1}); break;
        default: break;  // Distinct refused in the constructor; Universal says nothing
      }
    }
    for (const auto& d : m_.durations()) {
      if (d.min) edges.push_back({d.from.value, d.to.value, std::ceil(d.min->value - 1e-9)});
      if (d.max) edges.push_back({d.to.value, d.from.value, -std::floor(d.max->value + 1e-9)});
    }
    for (const auto& r : m_.requirements())
      if (options_.minActivitySeconds > 0) edges.push_back({r.from.value, r.to.value, std::ceil(options_.minActivitySeconds - 1e-9)});
    // Legs: travel, and departure after every member's arrival (+ rho when coalitions join).
    std::vector<std::vector<int>> inLegAt(m_.agents().size());
    for (std::size_t b = 0; b < stays.size(); ++b)
      for (const auto& st : stays[b]) inLegAt[b].push_back(st.in);
    std::vector<int> inLeg(m_.agents().size(), -1);
    for (std::size_t i = 0; i < legs.size(); ++i) {
      const auto& leg = legs[i];
      const int li = static_cast<int>(i);
      edges.push_back({dep(li), arr(li), travel(leg.carriers.front(), leg.from, leg.to)});
      std::vector<int> members = leg.carriers;
      members.insert(members.end(), leg.carried.begin(), leg.carried.end());
      for (int b : members)
        for (const auto& st : stays[static_cast<std::size_t>(b)])
          if (st.out == li) inLeg[static_cast<std::size_t>(b)] = st.in;
      const double wait = rho(members, inLeg);
      for (int b : members) {
        const int in = inLeg[static_cast<std::size_t>(b)];
        if (in >= 0) edges.push_back({arr(in), dep(li), wait});
        else x[static_cast<std::size_t>(dep(li))] = std::max(x[static_cast<std::size_t>(dep(li))], wait);
      }
    }
    // Presence: the covering stay starts by tau(ts) and lasts until tau(te).
    for (std::size_t q = 0; q < cover.size(); ++q)
      for (std::size_t b = 0; b < cover[q].size(); ++b) {
        if (cover[q][b] < 0) continue;
        const auto& st = stays[b][static_cast<std::size_t>(cover[q][b])];
        if (st.location != req(q).location.value) return;
        if (st.in >= 0) edges.push_back({arr(st.in), req(q).from.value, 0});
        if (st.out >= 0) edges.push_back({req(q).to.value, dep(st.out), 0});
      }
    ++out_.structures;
    // Least solution: longest paths (Bellman-Ford); still changing after V rounds: no solution.
    bool changed = true;
    for (int round = 0; changed; ++round) {
      if (round > V) return;
      changed = false;
      for (const auto& e : edges) {
        const double v = x[static_cast<std::size_t>(e.from)] + e.w;
        if (v > x[static_cast<std::size_t>(e.to)] + 1e-9) {
          x[static_cast<std::size_t>(e.to)] = v;
          changed = true;
        }
      }
    }
    double horizon = 0;
    for (int t = 0; t < T; ++t) horizon = std::max(horizon, x[static_cast<std::size_t>(t)]);
    std::set<int> movers;
    for (const auto& leg : legs) {
      movers.insert(leg.carriers.begin(), leg.carriers.end());
      movers.insert(leg.carried.begin(), leg.carried.end());
    }
    if (out_.optimum && costBound(horizon, powerTakingPart(movers)) >= *out_.optimum - 1e-9) return;  // cannot beat it
    cp::Plan plan = build(legs, stays, x);
    ++out_.verified;
    const auto report = cp::verifyPlan(m_, plan, options_);
    if (!report.valid()) return;
    if (!out_.optimum || report.score.cost < *out_.optimum) {
      out_.optimum = report.score.cost;
      out_.best = std::move(plan);
    }
  }

  cp::Plan build(const std::vector<LegSpec>& legs, const std::vector<std::vector<StaySpec>>& stays,
                 const std::vector<double>& x) const {
    const int T = static_cast<int>(m_.timepoints().size());
    const auto& locs = m_.locations();
    cp::Plan plan;
    plan.generator = "exact-enumerator";
    plan.options = options_;
    plan.costReported = false;
    for (const auto& tp : m_.timepoints()) plan.times.push_back({tp.name, x[static_cast<std::size_t>(tp.id.value)]});
    for (std::size_t q = 0; q < choice_.size(); ++q) {
      const auto& r = req(q);
      cp::RequirementAssignment ra;
      ra.id = *std::min_element(r.fileIds.begin(), r.fileIds.end());
      ra.location = locs[static_cast<std::size_t>(r.location.value)].name;
      ra.from = m_.timepoint(r.from).name;
      ra.to = m_.timepoint(r.to).name;
      std::vector<AgentId> ids;
      for (int b = 0; b < static_cast<int>(m_.agents().size()); ++b)
        if (assigned(q, b)) {
          ra.agents.push_back(agent(b).name);
          ids.push_back(AgentId(b));
        }
      ra.reliability = cp::requirementReliability(m_, r, ids, x[static_cast<std::size_t>(r.from.value)],
                                                  x[static_cast<std::size_t>(r.to.value)]);
      plan.requirements.push_back(std::move(ra));
    }
    for (std::size_t b = 0; b < stays.size(); ++b) {
      if (stays[b].empty()) continue;
      cp::AgentRoute route;
      route.agent = agent(static_cast<int>(b)).name;
      route.type = m_.poolEntry(agent(static_cast<int>(b)).type).type;
      for (const auto& st : stays[b]) {
        cp::Stay s;
        s.location = locs[static_cast<std::size_t>(st.location)].name;
        s.arrival = st.in >= 0 ? x[static_cast<std::size_t>(T + 2 * st.in + 1)] : 0.0;
        if (st.out >= 0) s.departure = x[static_cast<std::size_t>(T + 2 * st.out)];
        route.stays.push_back(std::move(s));
      }
      plan.agents.push_back(std::move(route));
    }
    for (std::size_t i = 0; i < legs.size(); ++i) {
      cp::Leg leg;
      leg.from = locs[static_cast<std::size_t>(legs[i].from)].name;
      leg.to = locs[static_cast<std::size_t>(legs[i].to)].name;
      leg.departure = x[static_cast<std::size_t>(T + 2 * static_cast<int>(i))];
      leg.arrival = x[static_cast<std::size_t>(T + 2 * static_cast<int>(i) + 1)];
      for (int b : legs[i].carriers) leg.carriers.push_back(agent(b).name);
      for (int b : legs[i].carried) leg.carried.push_back(agent(b).name);
      plan.legs.push_back(std::move(leg));
    }
    return plan;
  }

  const cp::Mission& m_;
  cp::SemanticOptions options_;
  cp::RedundancyCaps caps_;
  int legCap_;
  int carrier_ = -1;                 // family (b): the one mobile agent; -1: family (a)
  double eMax_ = 0;
  std::vector<double> power_;        // nominal power per agent [W]
  std::vector<bool> serving_;        // agent serves a non-start requirement (takes part)
  std::vector<std::vector<std::uint32_t>> subsets_;  // admissible agent subsets per requirement
  std::vector<std::uint32_t> choice_;                // the chosen subset per requirement
  std::vector<std::vector<std::size_t>> routes_;     // family (a): requirement order per agent
  std::vector<LegSpec> legs_;                        // family (b): the carrier's walk so far
  double cutBound_ = 0;                              // least cost bound of a branch the depth cut
  ExactEnumeration out_;
};

}  // namespace redplan::test
