// SPDX-License-Identifier: BSD-3-Clause
// PositionChoice: the choice both route branchers make — position variable `pos` gets location
// `val` (alternative 0) or not (alternative 1) — with its archive form, so that both branchers
// archive and restore choices the same way.
#pragma once

#include <gecode/kernel.hh>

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

}  // namespace redplan::search
