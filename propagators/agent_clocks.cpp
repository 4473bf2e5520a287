// SPDX-License-Identifier: BSD-3-Clause
// Agent clocks: legs that may span layers (agent_clocks.hpp).
#include "propagators/agent_clocks.hpp"

#include <gecode/minimodel.hh>

#include <algorithm>
#include <map>

#include "propagators/argument_error.hpp"

namespace redplan::propagators {

using namespace Gecode;
using Int::IntView;

namespace {

/// The legs of gap k of a full position matrix: move (from * L + to) -> members.
std::map<int, std::vector<int>> movesOf(const AgentClocksData& d, const std::vector<std::vector<int>>& pos, int k) {
  std::map<int, std::vector<int>> out;
  const int L = d.timing.locations;
  for (int a = 0; a < static_cast<int>(pos.size()); ++a) {
    const int l = pos[static_cast<std::size_t>(a)][static_cast<std::size_t>(k)];
    const int l2 = pos[static_cast<std::size_t>(a)][static_cast<std::size_t>(k + 1)];
    if (l != l2) out[l * L + l2].push_back(a);
  }
  return out;
}

/// Coalition key of agent a after its own leg in gap k (a mobile agent travelling alone): apart
/// from every shared leg key (>= 0) and every start key (> -2^40).
long long ownLegKey(int a, int k, int K) { return -(1LL << 40) - static_cast<long long>(a) * K - k; }

bool allMobile(const AgentClocksData& d, const std::vector<int>& members) {
  return std::all_of(members.begin(), members.end(), [&](int a) { return d.timing.mobile[static_cast<std::size_t>(a)]; });
}

int releaseOf(const AgentClocksData& d, int a) {
  return static_cast<std::size_t>(a) < d.release.size() ? d.release[static_cast<std::size_t>(a)] : 0;
}

int travelOf(const AgentClocksData& d, int a, int move) {
  const auto& t = d.timing;
  return t.travel[static_cast<std::size_t>(t.type[static_cast<std::size_t>(a)])][static_cast<std::size_t>(move)];
}

/// The slowest mobile member's travel.
int groupTravel(const AgentClocksData& d, const std::vector<int>& members, int move) {
  int tt = 0;
  for (int a : members)
    if (d.timing.mobile[static_cast<std::size_t>(a)]) tt = std::max(tt, travelOf(d, a, move));
  return tt;
}

/// The forward pass over full positions, generic in the clock value: `Ops` gives zero(), layer(k)
/// (the layer time tau_k), later(x, y) (max) and plus(x, c). Returns ready[a][k] for every agent
/// and layer.
template <class Ops>
std::vector<std::vector<typename Ops::Value>> forward(const AgentClocksData& d, const std::vector<std::vector<int>>& pos,
                                                      const Ops& ops) {
  using V = typename Ops::Value;
  const int A = static_cast<int>(pos.size()), K = d.layers, L = d.timing.locations;
  std::vector<std::vector<V>> ready(static_cast<std::size_t>(A), std::vector<V>(static_cast<std::size_t>(K), ops.zero()));
  // Coalition key of each agent: the leg it last arrived on (a leg of a mobile-only group is the
  // agent's own), a key of its own before its first move.
  std::vector<long long> key(static_cast<std::size_t>(A));
  for (int a = 0; a < A; ++a) key[static_cast<std::size_t>(a)] = startCoalitionKey(a, d.timing);
  for (int k = 0; k + 1 < K; ++k) {
    for (int a = 0; a < A; ++a) ready[static_cast<std::size_t>(a)][static_cast<std::size_t>(k + 1)] = ready[static_cast<std::size_t>(a)][static_cast<std::size_t>(k)];
    std::vector<std::pair<int, long long>> newKeys;
    for (const auto& [move, members] : movesOf(d, pos, k)) {
      if (allMobile(d, members)) {
        for (int a : members) {
          const auto ai = static_cast<std::size_t>(a);
          const V departure = ops.later(ops.later(ops.layer(k), ready[ai][static_cast<std::size_t>(k)]), ops.constant(releaseOf(d, a)));
          ready[ai][static_cast<std::size_t>(k + 1)] = ops.plus(departure, travelOf(d, a, move));
          newKeys.push_back({a, ownLegKey(a, k, K)});
        }
        continue;
      }
      std::vector<long long> keys;
      for (int a : members) keys.push_back(key[static_cast<std::size_t>(a)]);
      const int rho = reconfigurationSeconds(keys, d.timing);
      V departure = ops.layer(k);
      for (int a : members) {
        departure = ops.later(departure, ops.plus(ready[static_cast<std::size_t>(a)][static_cast<std::size_t>(k)], rho));
        departure = ops.later(departure, ops.constant(releaseOf(d, a)));
      }
      const V arrival = ops.plus(departure, groupTravel(d, members, move));
      for (int a : members) {
        ready[static_cast<std::size_t>(a)][static_cast<std::size_t>(k + 1)] = arrival;
        newKeys.push_back({a, (static_cast<long long>(k) * L * L + move)});
      }
    }
    for (const auto& [a, kk] : newKeys) key[static_cast<std::size_t>(a)] = kk;
  }
  return ready;
}

/// Numeric clocks from layer times.
struct NumericOps {
  using Value = double;
  const std::vector<double>& tau;
  Value zero() const { return 0.0; }
  Value constant(int c) const { return c; }
  Value layer(int k) const { return tau[static_cast<std::size_t>(k)]; }
  Value later(Value x, Value y) const { return std::max(x, y); }
  Value plus(Value x, int c) const { return x + c; }
};

/// Symbolic clocks: max over terms tau_j + c (j = -1: the constant c), one term per layer j.
struct SymbolicOps {
  using Value = std::map<int, long long>;
  Value zero() const { return {{-1, 0}}; }
  Value constant(int c) const { return {{-1, c}}; }
  Value layer(int k) const { return {{k, 0}}; }
  Value later(Value x, const Value& y) const {
    for (const auto& [j, c] : y) {
      auto it = x.find(j);
      if (it == x.end() || it->second < c) x[j] = c;
    }
    return x;
  }
  Value plus(Value x, int c) const {
    for (auto& [j, v] : x) v += c;
    return x;
  }
};

/// Layer at which agent a is needed: the first layers of the requirements it serves, and K-1.
std::vector<int> neededLayers(const AgentClocksData& d, const std::vector<std::vector<int>>& serves, int a) {
  std::vector<int> out{d.layers - 1};
  for (std::size_t r = 0; r < serves.size(); ++r)
    if (serves[r][static_cast<std::size_t>(a)]) out.push_back(d.firstLayer[r]);
  return out;
}

class AgentClocks : public Propagator {
 public:
  AgentClocks(Home home, ViewArray<IntView>& pos, ViewArray<IntView>& tau, ViewArray<Int::BoolView>& serves,
              std::shared_ptr<const AgentClocksData> data)
      : Propagator(home), pos_(pos), tau_(tau), serves_(serves), data_(std::move(data)) {
    pos_.subscribe(home, *this, Int::PC_INT_VAL);
    tau_.subscribe(home, *this, Int::PC_INT_BND);
    serves_.subscribe(home, *this, Int::PC_BOOL_VAL);
    home.notice(*this, AP_DISPOSE);
  }
  AgentClocks(Space& home, AgentClocks& other) : Propagator(home, other), data_(other.data_) {
    pos_.update(home, other.pos_);
    tau_.update(home, other.tau_);
    serves_.update(home, other.serves_);
  }
  Propagator* copy(Space& home) override { return new (home) AgentClocks(home, *this); }
  PropCost cost(const Space&, const ModEventDelta&) const override { return PropCost::quadratic(PropCost::HI, pos_.size()); }
  void reschedule(Space& home) override {
    pos_.reschedule(home, *this, Int::PC_INT_VAL);
    tau_.reschedule(home, *this, Int::PC_INT_BND);
    serves_.reschedule(home, *this, Int::PC_BOOL_VAL);
  }
  std::size_t dispose(Space& home) override {
    home.ignore(*this, AP_DISPOSE);
    pos_.cancel(home, *this, Int::PC_INT_VAL);
    tau_.cancel(home, *this, Int::PC_INT_BND);
    serves_.cancel(home, *this, Int::PC_BOOL_VAL);
    data_.~shared_ptr();
    (void)Propagator::dispose(home);
    return sizeof(*this);
  }
  ExecStatus propagate(Space& home, const ModEventDelta&) override;

 private:
  ExecStatus postExact(Space& home);
  ViewArray<IntView> pos_;
  ViewArray<IntView> tau_;
  ViewArray<Int::BoolView> serves_;
  std::shared_ptr<const AgentClocksData> data_;
};

ExecStatus AgentClocks::propagate(Space& home, const ModEventDelta&) {
  const AgentClocksData& d = *data_;
  const int K = d.layers, L = d.timing.locations;
  const int A = pos_.size() / K;
  const int R = static_cast<int>(d.firstLayer.size());
  auto at = [&](int a, int k) -> IntView& { return pos_[a * K + k]; };
  bool fixed = pos_.assigned() && serves_.assigned();
  if (fixed) return postExact(home);
  // Lower bounds of the clocks. A group's certain members: both positions fixed, same move.
  // Its rho uses the members whose history is fixed, each keyed by the leg it arrived on taken as
  // shared (finer keys only add coalitions), so it never exceeds the real one.
  std::vector<long long> key(static_cast<std::size_t>(A));
  std::vector<bool> historyFixed(static_cast<std::size_t>(A), true);
  for (int a = 0; a < A; ++a) key[static_cast<std::size_t>(a)] = startCoalitionKey(a, d.timing);
  // lbAt[a][k]: a lower bound of ready[a][k].
  std::vector<std::vector<long long>> lbAt(static_cast<std::size_t>(A), std::vector<long long>(static_cast<std::size_t>(K), 0));
  auto lb = [&](int a, int k) -> long long& { return lbAt[static_cast<std::size_t>(a)][static_cast<std::size_t>(k)]; };
  for (int k = 0; k + 1 < K; ++k) {
    std::map<int, std::vector<int>> moves;
    for (int a = 0; a < A; ++a) {
      IntView& p0 = at(a, k);
      IntView& p1 = at(a, k + 1);
      if (p0.assigned() && p1.assigned() && p0.val() != p1.val()) moves[p0.val() * L + p1.val()].push_back(a);
    }
    for (int a = 0; a < A; ++a) lb(a, k + 1) = lb(a, k);
    std::vector<std::pair<int, long long>> newKeys;
    const long long tk = tau_[k].min();
    for (const auto& [move, members] : moves) {
      bool carried = false;
      for (int a : members) carried = carried || !d.timing.mobile[static_cast<std::size_t>(a)];
      // Mobile members alone: their own leg is a lower bound whatever else joins.
      for (int a : members)
        if (d.timing.mobile[static_cast<std::size_t>(a)])
          lb(a, k + 1) = std::max({tk, lb(a, k), static_cast<long long>(releaseOf(d, a))}) + travelOf(d, a, move);
      if (carried) {
        std::vector<long long> keys;
        long long latest = 0, release = 0;
        for (int a : members) {
          latest = std::max(latest, lb(a, k));
          release = std::max(release, static_cast<long long>(releaseOf(d, a)));
          if (historyFixed[static_cast<std::size_t>(a)]) keys.push_back(key[static_cast<std::size_t>(a)]);
        }
        const long long departure = std::max({tk, release, latest + reconfigurationSeconds(keys, d.timing)});
        const long long arrival = departure + groupTravel(d, members, move);
        for (int a : members) lb(a, k + 1) = std::max(lb(a, k + 1), arrival);
      }
      for (int a : members) newKeys.push_back({a, static_cast<long long>(k) * L * L + move});
    }
    for (const auto& [a, kk] : newKeys) key[static_cast<std::size_t>(a)] = kk;
    for (int a = 0; a < A; ++a)
      if (!at(a, k + 1).assigned()) historyFixed[static_cast<std::size_t>(a)] = false;
  }
  // Needed layers: served requirements' first layers, and the last layer.
  for (int a = 0; a < A; ++a) {
    const long long last = lb(a, K - 1);
    if (last > Int::Limits::max) return ES_FAILED;
    GECODE_ME_CHECK(tau_[K - 1].gq(home, static_cast<int>(last)));
    for (int r = 0; r < R; ++r) {
      Int::BoolView s = serves_[r * A + a];
      if (s.zero()) continue;
      const int m = d.firstLayer[static_cast<std::size_t>(r)];
      const long long need = lb(a, m);
      if (s.one()) {
        if (need > Int::Limits::max) return ES_FAILED;
        GECODE_ME_CHECK(tau_[m].gq(home, static_cast<int>(need)));
      } else if (need > tau_[m].max()) {
        GECODE_ME_CHECK(s.zero(home));
      }
    }
  }
  return ES_NOFIX;
}

ExecStatus AgentClocks::postExact(Space& home) {
  const AgentClocksData& d = *data_;
  const int K = d.layers;
  const int A = pos_.size() / K;
  const int R = static_cast<int>(d.firstLayer.size());
  std::vector<std::vector<int>> pos(static_cast<std::size_t>(A), std::vector<int>(static_cast<std::size_t>(K)));
  for (int a = 0; a < A; ++a)
    for (int k = 0; k < K; ++k) pos[static_cast<std::size_t>(a)][static_cast<std::size_t>(k)] = pos_[a * K + k].val();
  std::vector<std::vector<int>> serves(static_cast<std::size_t>(R), std::vector<int>(static_cast<std::size_t>(A)));
  for (int r = 0; r < R; ++r)
    for (int a = 0; a < A; ++a) serves[static_cast<std::size_t>(r)][static_cast<std::size_t>(a)] = serves_[r * A + a].val();
  const auto ready = forward(d, pos, SymbolicOps{});
  // tau_m - tau_j >= c, the largest c per pair.
  std::map<std::pair<int, int>, long long> rules;
  for (int a = 0; a < A; ++a)
    for (int m : neededLayers(d, serves, a))
      for (const auto& [j, c] : ready[static_cast<std::size_t>(a)][static_cast<std::size_t>(m)]) {
        if (j == m) {
          if (c > 0) return ES_FAILED;
          continue;
        }
        auto [it, fresh] = rules.emplace(std::make_pair(m, j), c);
        if (!fresh) it->second = std::max(it->second, c);
      }
  for (const auto& [mj, c] : rules) {  // c = 0 too: the layer order is the caller's, not assumed here
    if (c > Int::Limits::max) return ES_FAILED;
    const auto [m, j] = mj;
    if (j < 0) {
      GECODE_ME_CHECK(tau_[m].gq(home, static_cast<int>(c)));
      continue;
    }
    IntVarArgs x;
    x << IntVar(tau_[m].varimp()) << IntVar(tau_[j].varimp());
    linear(home, IntArgs({1, -1}), x, IRT_GQ, static_cast<int>(c));
    if (home.failed()) return ES_FAILED;
  }
  return home.ES_SUBSUMED(*this);
}

}  // namespace

bool agentClocksHold(const AgentClocksData& d, const std::vector<std::vector<int>>& pos,
                     const std::vector<std::vector<int>>& serves, const std::vector<int>& tau) {
  std::vector<double> t(tau.begin(), tau.end());
  const auto ready = agentClockTimes(d, pos, t);
  for (int a = 0; a < static_cast<int>(pos.size()); ++a)
    for (int m : neededLayers(d, serves, a))
      if (ready[static_cast<std::size_t>(a)][static_cast<std::size_t>(m)] > t[static_cast<std::size_t>(m)] + 1e-9) return false;
  return true;
}

std::vector<std::vector<double>> agentClockTimes(const AgentClocksData& d, const std::vector<std::vector<int>>& pos,
                                                 const std::vector<double>& tau) {
  return forward(d, pos, NumericOps{tau});
}

void agentClocks(Home home, const IntVarArgs& pos, const IntVarArgs& tau, const BoolVarArgs& serves, AgentClocksData data) {
  const int K = data.layers;
  if (K <= 0 || tau.size() != K) throw ArgumentError("agentClocks", "tau must hold one time per layer");
  if (pos.size() % K != 0) throw ArgumentError("agentClocks", "positions are not agents x layers");
  const int A = pos.size() / K;
  const int R = static_cast<int>(data.firstLayer.size());
  if (serves.size() != R * A) throw ArgumentError("agentClocks", "serves is not requirements x agents");
  if (static_cast<int>(data.timing.type.size()) != A || static_cast<int>(data.timing.mobile.size()) != A)
    throw ArgumentError("agentClocks", "agent data size mismatch");
  for (int f : data.firstLayer)
    if (f < 0 || f >= K) throw ArgumentError("agentClocks", "a requirement's first layer is out of range");
  for (const auto& t : data.timing.travel)
    if (static_cast<int>(t.size()) != data.timing.locations * data.timing.locations)
      throw ArgumentError("agentClocks", "travel table is not locations x locations");
  if (!data.release.empty() && static_cast<int>(data.release.size()) != A)
    throw ArgumentError("agentClocks", "release is not one time per agent");
  for (auto t : data.timing.type)
    if (t < 0 || static_cast<std::size_t>(t) >= data.timing.travel.size()) throw ArgumentError("agentClocks", "unknown type");
  GECODE_POST;
  ViewArray<IntView> p(home, pos);
  ViewArray<IntView> t(home, tau);
  ViewArray<Int::BoolView> s(home, serves);
  (void) new (home) AgentClocks(home, p, t, s, std::make_shared<const AgentClocksData>(std::move(data)));
}

}  // namespace redplan::propagators
