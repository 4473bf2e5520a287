// SPDX-License-Identifier: BSD-3-Clause
// The constructive first plan (see constructive.hpp for what and why).
#include "search/constructive.hpp"

#include <algorithm>
#include <numeric>
#include <tuple>

namespace redplan::search {
namespace {

constexpr int kMaxAttempts = 64;  // orders the squeaky-wheel loop of constructPlan tries

/// A mobile agent and the immobile agents it carries; they are always at the same place.
struct Unit {
  int carrier = -1;
  std::vector<int> members;  ///< carrier first
  int loc = 0;               ///< location of its last route segment
  int lock = 0;              ///< its route is fixed up to this layer
  std::vector<int> pos;      ///< per layer (-1 until fixed)
};

/// The greedy's state while requirements are taken in time order.
class Greedy {
 public:
  Greedy(const cp::MissionVars& vars, const std::vector<bool>& park)
      : vars_(vars), in_(vars.instance()), A_(in_.agentCount()), K_(in_.layerCount()), R_(in_.requirementCount()),
        T_(in_.typeCount()) {
    unitOf_.assign(static_cast<std::size_t>(A_), -1);
    spanning_.assign(static_cast<std::size_t>(std::max(1, K_)), 0);
    for (int r = 0; r < R_; ++r)
      if (!in_.requirement(r).start)
        for (int k = first(r); k < last(r); ++k) ++spanning_[static_cast<std::size_t>(k)];
    busy_.resize(static_cast<std::size_t>(A_));
    deal(park);
  }

  /// The requirements in time order (start layer, end layer, index).
  std::vector<int> timeOrder() const {
    std::vector<int> order;
    for (int r = 0; r < R_; ++r)
      if (!in_.requirement(r).start) order.push_back(r);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      return std::pair(first(a), last(a)) < std::pair(first(b), last(b));
    });
    return order;
  }

  /// Serve the requirements in `order` (nondecreasing start layer); on failure `failed` names the
  /// requirement that found no agents.
  [[nodiscard]] int startLayer(int r) const { return first(r); }

  std::optional<ConstructivePlan> run(const std::vector<int>& order, int& failed) {
    ConstructivePlan plan;
    plan.composition.assign(static_cast<std::size_t>(R_ * T_), -1);
    plan.assignment.assign(static_cast<std::size_t>(R_ * A_), -1);
    for (int r : order) {
      for (int a = 0; a < A_; ++a) plan.assignment[idx(r, a, A_)] = 0;
      Choice best;
      int tried = 0;
      for (const auto& c : in_.requirement(r).compositions) {
        if (!compositionAllowed(r, c)) continue;
        if (++tried > kMaxCompositions) break;
        Choice ch = choose(r, c);
        if (ch.ok && (!best.ok || ch.key() < best.key())) best = std::move(ch);
      }
      if (!best.ok) {
        failed = r;
        return std::nullopt;
      }
      for (int t = 0; t < T_; ++t) plan.composition[idx(r, t, T_)] = best.composition[static_cast<std::size_t>(t)];
      apply(r, best, plan);
    }
    finish(plan);
    return plan;
  }

 private:
  static constexpr int kMaxCompositions = 32;  // enough for every corpus and generated mission

  /// One way to serve a requirement: its composition, agents and how soon they are there.
  struct Choice {
    bool ok = false;
    std::vector<int> composition;
    std::vector<int> agents;
    int maxTravel = 0;
    long long sumTravel = 0;
    [[nodiscard]] std::tuple<int, std::size_t, long long> key() const { return {maxTravel, agents.size(), sumTravel}; }
  };

  static std::size_t idx(int row, int col, int cols) { return static_cast<std::size_t>(row * cols + col); }
  int first(int r) const { return in_.layerOf(in_.requirement(r).from); }
  int last(int r) const { return in_.layerOf(in_.requirement(r).to); }

  /// Deal immobile agents round-robin to mobile agents of the same start with room for them
  /// (every transport dimension: units, then each transport-limit class).
  void deal(const std::vector<bool>& park) {
    std::vector<int> mobiles;
    for (int a = 0; a < A_; ++a)
      if (in_.isMobile(a)) mobiles.push_back(a);
    const std::size_t D = 1 + in_.limitClasses.size();
    std::vector<std::vector<int>> room(static_cast<std::size_t>(A_), std::vector<int>(D, 0));
    for (int c : mobiles) {
      const auto& ty = in_.typeOf(c);
      room[static_cast<std::size_t>(c)][0] = std::max(0, ty.capacity);
      for (std::size_t d = 1; d < D; ++d)
        room[static_cast<std::size_t>(c)][d] = d - 1 < ty.limitCapacity.size() ? ty.limitCapacity[d - 1] : 0;
      Unit u;
      u.carrier = c;
      u.members = {c};
      u.loc = in_.agent(c).start;
      unitOf_[static_cast<std::size_t>(c)] = static_cast<int>(units_.size());
      units_.push_back(std::move(u));
    }
    auto need = [&](int a, std::size_t d) {
      const auto& ty = in_.typeOf(a);
      if (d == 0) return std::max(1, ty.demand);
      return d - 1 < ty.limitMember.size() ? ty.limitMember[d - 1] : 0;
    };
    std::size_t cursor = 0;
    for (int a = 0; a < A_; ++a) {
      if (in_.isMobile(a) || mobiles.empty()) continue;
      for (std::size_t step = 0; step < mobiles.size(); ++step) {
        const int c = mobiles[(cursor + step) % mobiles.size()];
        if (in_.agent(c).start != in_.agent(a).start) continue;
        auto& left = room[static_cast<std::size_t>(c)];
        bool fits = true;
        for (std::size_t d = 0; d < D; ++d) fits = fits && need(a, d) <= left[d];
        if (!fits) continue;
        for (std::size_t d = 0; d < D; ++d) left[d] -= need(a, d);
        cursor = (cursor + step + 1) % mobiles.size();
        // A parked agent still takes its room: the units keep the first pass's make-up.
        if (static_cast<std::size_t>(a) < park.size() && park[static_cast<std::size_t>(a)]) break;
        const int u = unitOf_[static_cast<std::size_t>(c)];
        units_[static_cast<std::size_t>(u)].members.push_back(a);
        unitOf_[static_cast<std::size_t>(a)] = u;
        break;
      }
    }
    // Everybody stays at the start until the start requirements end.
    int startLock = 0;
    for (int r = 0; r < R_; ++r)
      if (in_.requirement(r).start) startLock = std::max(startLock, last(r));
    for (auto& u : units_) {
      u.pos.assign(static_cast<std::size_t>(K_), -1);
      u.lock = std::min(startLock, K_ - 1);
      for (int k = 0; k <= u.lock; ++k) u.pos[static_cast<std::size_t>(k)] = u.loc;
    }
  }

  bool compositionAllowed(int r, const std::vector<int>& c) const {
    for (int t = 0; t < T_; ++t)
      if (!vars_.composition(r, t).in(c[static_cast<std::size_t>(t)])) return false;
    return true;
  }

  /// Agent a serves nothing else during layers [ks, ke] and may serve r.
  bool agentFree(int a, int r, int ks, int ke) const {
    if (vars_.assigned(r, a).zero()) return false;
    for (auto [s, e] : busy_[static_cast<std::size_t>(a)])
      if (s <= ke && ks <= e) return false;
    for (int k = ks; k <= ke; ++k)
      if (!vars_.position(a, k).in(in_.requirement(r).location)) return false;
    return true;
  }

  /// Seconds unit u needs to be at l for layers [ks, ...]; -1 if its route cannot get there.
  int unitTravel(int u, int l, int ks) const {
    const Unit& unit = units_[static_cast<std::size_t>(u)];
    if (unit.loc == l) return 0;
    if (unit.lock >= ks) return -1;
    return in_.travelSeconds(in_.agent(unit.carrier).type, unit.loc, l);
  }

  /// Agents for composition c of requirement r, soonest there first.
  Choice choose(int r, const std::vector<int>& c) const {
    Choice ch;
    ch.composition = c;
    const int l = in_.requirement(r).location, ks = first(r), ke = last(r);
    std::vector<int> unitTravelled(units_.size(), -1);  // units going to l (their travel)
    auto pick = [&](bool mobile) {
      for (int t = 0; t < T_; ++t) {
        if (in_.types[static_cast<std::size_t>(t)].mobile != mobile) continue;
        const int n = c[static_cast<std::size_t>(t)];
        if (n == 0) continue;
        // (extra travel, not yet going there, agent, travel): a unit already going costs nothing more
        std::vector<std::tuple<int, int, int, int>> cand;
        for (int a = 0; a < A_; ++a) {
          if (in_.agent(a).type != t || !agentFree(a, r, ks, ke)) continue;
          const int u = unitOf_[static_cast<std::size_t>(a)];
          if (u < 0) {
            if (in_.agent(a).start == l) cand.emplace_back(0, 1, a, 0);  // parked here
            continue;
          }
          const int going = unitTravelled[static_cast<std::size_t>(u)];
          const int tr = going >= 0 ? going : unitTravel(u, l, ks);
          if (tr < 0) continue;
          cand.emplace_back(going >= 0 ? 0 : tr, going >= 0 ? 0 : 1, a, tr);
        }
        if (static_cast<int>(cand.size()) < n) return false;
        std::sort(cand.begin(), cand.end());
        for (int i = 0; i < n; ++i) {
          const int a = std::get<2>(cand[static_cast<std::size_t>(i)]);
          const int tr = std::get<3>(cand[static_cast<std::size_t>(i)]);
          ch.agents.push_back(a);
          ch.maxTravel = std::max(ch.maxTravel, tr);
          ch.sumTravel += tr;
          if (const int u = unitOf_[static_cast<std::size_t>(a)]; u >= 0) unitTravelled[static_cast<std::size_t>(u)] = tr;
        }
      }
      return true;
    };
    ch.ok = pick(true) && pick(false);
    return ch;
  }

  void apply(int r, const Choice& ch, ConstructivePlan& plan) {
    const int l = in_.requirement(r).location, ks = first(r), ke = last(r);
    for (int a : ch.agents) {
      plan.assignment[idx(r, a, A_)] = 1;
      busy_[static_cast<std::size_t>(a)].emplace_back(ks, ke);
      const int ui = unitOf_[static_cast<std::size_t>(a)];
      if (ui < 0) continue;
      Unit& u = units_[static_cast<std::size_t>(ui)];
      // The leg goes in the gap g -> g+1 (lock <= g < ks) inside the fewest requirements: a leg
      // lengthens its gap, and every requirement spanning that gap lasts longer and is less reliable.
      int g = u.lock;
      if (u.loc != l) {
        g = ks - 1;
        for (int k = ks - 1; k >= u.lock; --k)
          if (spanning_[static_cast<std::size_t>(k)] < spanning_[static_cast<std::size_t>(g)]) g = k;
        for (int k = u.lock + 1; k <= g; ++k) u.pos[static_cast<std::size_t>(k)] = u.loc;
      }
      for (int k = g + 1; k <= ke; ++k) u.pos[static_cast<std::size_t>(k)] = l;
      u.loc = l;
      u.lock = std::max(u.lock, ke);
    }
  }

  /// Routes to the end, every agent's positions, and the order of the symmetry breaking.
  void finish(ConstructivePlan& plan) {
    plan.positions.assign(static_cast<std::size_t>(A_ * K_), -1);
    for (auto& u : units_)
      for (int k = u.lock + 1; k < K_; ++k) u.pos[static_cast<std::size_t>(k)] = u.loc;
    for (int a = 0; a < A_; ++a) {
      const int ui = unitOf_[static_cast<std::size_t>(a)];
      for (int k = 0; k < K_; ++k)
        plan.positions[idx(a, k, K_)] = ui < 0 ? in_.agent(a).start : units_[static_cast<std::size_t>(ui)].pos[static_cast<std::size_t>(k)];
    }
    orderInterchangeable(plan);
  }

  /// MissionVars::postSymmetryBreaking: of two interchangeable agents (same type, start and start group), the
  /// lower index has the lexicographically larger (assignment column, route from layer 1). Their
  /// plans are exchanged to meet it; the plan as a whole is the same (they are interchangeable).
  void orderInterchangeable(ConstructivePlan& plan) const {
    std::vector<bool> done(static_cast<std::size_t>(A_), false);
    for (int a = 0; a < A_; ++a) {
      if (done[static_cast<std::size_t>(a)]) continue;
      std::vector<int> group;
      for (int b = a; b < A_; ++b)
        if (in_.agent(b).type == in_.agent(a).type && in_.agent(b).start == in_.agent(a).start &&
            in_.agent(b).startGroup == in_.agent(a).startGroup) {
          group.push_back(b);
          done[static_cast<std::size_t>(b)] = true;
        }
      if (group.size() < 2) continue;
      std::vector<std::vector<int>> sig;
      for (int b : group) {
        std::vector<int> s;
        for (int r = 0; r < R_; ++r) s.push_back(std::max(0, plan.assignment[idx(r, b, A_)]));
        for (int k = 0; k < K_; ++k) s.push_back(plan.positions[idx(b, k, K_)]);
        sig.push_back(std::move(s));
      }
      std::sort(sig.begin(), sig.end(), std::greater<>());
      for (std::size_t i = 0; i < group.size(); ++i) {
        const int b = group[i];
        for (int r = 0; r < R_; ++r)
          if (plan.assignment[idx(r, b, A_)] >= 0) plan.assignment[idx(r, b, A_)] = sig[i][static_cast<std::size_t>(r)];
        for (int k = 0; k < K_; ++k) plan.positions[idx(b, k, K_)] = sig[i][static_cast<std::size_t>(R_ + k)];
      }
    }
  }

  const cp::MissionVars& vars_;
  const cp::ModelInstance& in_;
  const int A_, K_, R_, T_;
  std::vector<Unit> units_;
  std::vector<int> unitOf_;                              ///< unit of each agent (-1: parked)
  std::vector<int> spanning_;  ///< per gap k -> k+1: non-start requirements active on both layers
  std::vector<std::vector<std::pair<int, int>>> busy_;  ///< layers of the requirements it serves
};

}  // namespace

std::optional<ConstructivePlan> constructPlan(const cp::MissionVars& vars, const std::vector<bool>& parkUnused) {
  // Squeaky wheel: a requirement that found no agents is served first among those starting at the
  // same layer in the next attempt (reordering across layers would break the units' routes, which
  // are built forward in time). Deterministic; each attempt costs milliseconds.
  std::vector<int> order = Greedy(vars, parkUnused).timeOrder();
  for (int attempt = 0; attempt < kMaxAttempts; ++attempt) {
    Greedy g(vars, parkUnused);
    int failed = -1;
    if (auto plan = g.run(order, failed)) return plan;
    const auto at = std::find(order.begin(), order.end(), failed);
    auto front = at;
    while (front != order.begin() && g.startLayer(*(front - 1)) == g.startLayer(failed)) --front;
    if (front == at) return std::nullopt;  // already first of its layer: no other order helps here
    std::rotate(front, at, at + 1);
  }
  return std::nullopt;
}

std::optional<ConstructivePlan> constructFirstPlan(const cp::MissionVars& vars) {
  auto firstPass = constructPlan(vars);
  if (!firstPass) return std::nullopt;
  const auto& in = vars.instance();
  std::vector<bool> park(static_cast<std::size_t>(in.agentCount()), false);
  bool any = false;
  for (int a = 0; a < in.agentCount(); ++a) {
    if (in.isMobile(a)) continue;
    bool used = false;
    for (int r = 0; r < in.requirementCount() && !used; ++r)
      used = firstPass->assignment[static_cast<std::size_t>(r * in.agentCount() + a)] == 1;
    park[static_cast<std::size_t>(a)] = !used;
    any = any || !used;
  }
  if (!any) return firstPass;
  auto second = constructPlan(vars, park);
  return second ? second : firstPass;
}

bool postConstructivePlan(Gecode::Space& home, const cp::MissionVars& vars, const ConstructivePlan& plan) {
  const auto& in = vars.instance();
  const int R = in.requirementCount(), T = in.typeCount(), A = in.agentCount(), K = in.layerCount();
  for (int r = 0; r < R; ++r) {
    for (int t = 0; t < T; ++t)
      if (const int v = plan.composition[static_cast<std::size_t>(r * T + t)]; v >= 0)
        Gecode::rel(home, vars.composition(r, t), Gecode::IRT_EQ, v);
    for (int a = 0; a < A; ++a)
      if (const int v = plan.assignment[static_cast<std::size_t>(r * A + a)]; v >= 0)
        Gecode::rel(home, vars.assigned(r, a), Gecode::IRT_EQ, v);
  }
  for (int a = 0; a < A; ++a)
    for (int k = 0; k < K; ++k)
      if (const int v = plan.positions[static_cast<std::size_t>(a * K + k)]; v >= 0)
        Gecode::rel(home, vars.position(a, k), Gecode::IRT_EQ, v);
  return home.status() != Gecode::SS_FAILED;
}

std::unique_ptr<cp::MissionModel> constructiveStart(const cp::MissionModel& root) {
  const auto plan = constructFirstPlan(root.vars);
  if (!plan) return nullptr;
  std::unique_ptr<cp::MissionModel> s(static_cast<cp::MissionModel*>(root.clone()));
  if (postConstructivePlan(*s, s->vars, *plan)) return s;
  // The routes did not propagate (a constraint the greedy does not model): keep who serves what.
  ConstructivePlan teams = *plan;
  std::fill(teams.positions.begin(), teams.positions.end(), -1);
  s.reset(static_cast<cp::MissionModel*>(root.clone()));
  if (postConstructivePlan(*s, s->vars, teams)) return s;
  return nullptr;
}

}  // namespace redplan::search
