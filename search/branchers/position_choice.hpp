// SPDX-License-Identifier: BSD-3-Clause
// PositionChoice and PositionBrancher: the common part of the branchers on position variables
// (route_brancher, flow_route_brancher). The choice is "position `pos` gets location `val`"
// (alternative 0) or not (alternative 1), so every such brancher is complete on any domains and
// archives its choices the same way; a brancher only says which value to try (value()).
#pragma once

#include <gecode/int.hh>

#include <ostream>

namespace redplan::search {

/// x[pos] = val, else x[pos] != val.
class PositionChoice : public Gecode::Choice {
 public:
  int pos;  ///< index into the brancher's position array
  int val;  ///< location index
  PositionChoice(const Gecode::Brancher& b, int p, int v) : Gecode::Choice(b, 2), pos(p), val(v) {}
  void archive(Gecode::Archive& e) const override {
    Gecode::Choice::archive(e);
    e << pos << val;
  }
};

/// Branches on positions (agent-major: agent * layers + layer) in index order, so the previous
/// layer of an agent is fixed when its next position is chosen.
class PositionBrancher : public Gecode::Brancher {
 public:
  bool status(const Gecode::Space&) const override { return nextIndex() >= 0; }

  const Gecode::Choice* choice(Gecode::Space&) override {
    const int i = nextIndex();
    return new PositionChoice(*this, i, value(i));
  }

  const Gecode::Choice* choice(const Gecode::Space&, Gecode::Archive& e) override {
    int p = 0, v = 0;
    e >> p >> v;
    return new PositionChoice(*this, p, v);
  }

  Gecode::ExecStatus commit(Gecode::Space& home, const Gecode::Choice& c, unsigned int a) override {
    const auto& pv = static_cast<const PositionChoice&>(c);
    const Gecode::ModEvent me = a == 0 ? x_[pv.pos].eq(home, pv.val) : x_[pv.pos].nq(home, pv.val);
    return Gecode::me_failed(me) ? Gecode::ES_FAILED : Gecode::ES_OK;
  }

  void print(const Gecode::Space&, const Gecode::Choice& c, unsigned int a, std::ostream& o) const override {
    const auto& pv = static_cast<const PositionChoice&>(c);
    o << label() << "[" << pv.pos / layers_ << "," << pv.pos % layers_ << "] " << (a == 0 ? "=" : "!=") << " "
      << pv.val;
  }

 protected:
  PositionBrancher(Gecode::Home home, Gecode::ViewArray<Gecode::Int::IntView>& x, int layers)
      : Gecode::Brancher(home), x_(x), layers_(layers) {}
  PositionBrancher(Gecode::Space& home, PositionBrancher& b) : Gecode::Brancher(home, b), layers_(b.layers_) {
    x_.update(home, b.x_);
  }

  /// The location to try first for position i (must be in its domain).
  virtual int value(int i) = 0;
  /// Name of the positions in print() ("position", "immobile position").
  [[nodiscard]] virtual const char* label() const = 0;

  /// The location of position i's agent at the previous layer, or -1 (first layer, or not fixed).
  [[nodiscard]] int previousLocation(int i) const {
    return i % layers_ == 0 || !x_[i - 1].assigned() ? -1 : x_[i - 1].val();
  }

  Gecode::ViewArray<Gecode::Int::IntView> x_;  ///< the positions, agent-major
  int layers_;                                 ///< positions per agent

 private:
  /// First unassigned position, or -1.
  [[nodiscard]] int nextIndex() const {
    for (int i = 0; i < x_.size(); ++i)
      if (!x_[i].assigned()) return i;
    return -1;
  }
};

}  // namespace redplan::search
