// SPDX-License-Identifier: BSD-3-Clause
// RouteBrancher (see route_brancher.hpp): status / choice / commit / print of a Gecode brancher
// whose choice is (variable index, value).
#include "search/branchers/route_brancher.hpp"

#include <limits>

#include "search/branchers/position_choice.hpp"

namespace redplan::search {
namespace {

using Gecode::ExecStatus;
using Gecode::Int::IntView;

class RouteBrancher : public Gecode::Brancher {
 public:
  using PosVal = PositionChoice;

  RouteBrancher(Gecode::Home home, Gecode::ViewArray<IntView>& x, int agents, int layers,
                Gecode::SharedArray<int>& distance, int locations)
      : Gecode::Brancher(home), x_(x), agents_(agents), layers_(layers), locations_(locations),
        distance_(distance) {
    home.notice(*this, Gecode::AP_DISPOSE);
  }

  RouteBrancher(Gecode::Space& home, RouteBrancher& b)
      : Gecode::Brancher(home, b), agents_(b.agents_), layers_(b.layers_), locations_(b.locations_),
        distance_(b.distance_) {
    x_.update(home, b.x_);
  }

  Gecode::Brancher* copy(Gecode::Space& home) override { return new (home) RouteBrancher(home, *this); }

  std::size_t dispose(Gecode::Space& home) override {
    home.ignore(*this, Gecode::AP_DISPOSE);
    distance_.~SharedArray<int>();
    (void)Gecode::Brancher::dispose(home);
    return sizeof(*this);
  }

  bool status(const Gecode::Space&) const override { return nextIndex() >= 0; }

  const Gecode::Choice* choice(Gecode::Space&) override {
    int i = nextIndex();
    return new PosVal(*this, i, preferredValue(i));
  }

  const Gecode::Choice* choice(const Gecode::Space&, Gecode::Archive& e) override {
    int p = 0, v = 0;
    e >> p >> v;
    return new PosVal(*this, p, v);
  }

  ExecStatus commit(Gecode::Space& home, const Gecode::Choice& c, unsigned int a) override {
    const auto& pv = static_cast<const PosVal&>(c);
    Gecode::ModEvent me = a == 0 ? x_[pv.pos].eq(home, pv.val) : x_[pv.pos].nq(home, pv.val);
    return Gecode::me_failed(me) ? Gecode::ES_FAILED : Gecode::ES_OK;
  }

  void print(const Gecode::Space&, const Gecode::Choice& c, unsigned int a,
             std::ostream& o) const override {
    const auto& pv = static_cast<const PosVal&>(c);
    o << "position[" << pv.pos / layers_ << "," << pv.pos % layers_ << "] " << (a == 0 ? "=" : "!=")
      << " " << pv.val;
  }

 private:
  /// First unassigned position in agent-major order (so the previous layer is fixed), or -1.
  int nextIndex() const {
    for (int i = 0; i < x_.size(); ++i)
      if (!x_[i].assigned()) return i;
    return -1;
  }

  /// Stay at the previous layer's location if possible, else the nearest one (ties: lower index);
  /// without a fixed previous location, the smallest value.
  int preferredValue(int i) const {
    const IntView& x = x_[i];
    if (i % layers_ == 0 || !x_[i - 1].assigned()) return x.min();
    int prev = x_[i - 1].val();
    if (x.in(prev)) return prev;
    int best = x.min();
    int bestDist = std::numeric_limits<int>::max();
    for (Gecode::Int::ViewValues<IntView> v(x); v(); ++v) {
      int d = (prev >= 0 && prev < locations_ && v.val() >= 0 && v.val() < locations_)
                  ? distance_[prev * locations_ + v.val()]
                  : std::numeric_limits<int>::max() - 1;
      if (d < bestDist) {
        bestDist = d;
        best = v.val();
      }
    }
    return best;
  }

  Gecode::ViewArray<IntView> x_;
  int agents_;
  int layers_;
  int locations_;
  Gecode::SharedArray<int> distance_;
};

}  // namespace

void routeBranch(Gecode::Home home, const Gecode::IntVarArgs& positions, int agents, int layers,
                 const std::vector<int>& distance, int locations) {
  if (positions.size() != agents * layers ||
      static_cast<int>(distance.size()) != locations * locations)
    throw Gecode::Int::ArgumentSizeMismatch("redplan::search::routeBranch");
  if (home.failed()) return;
  Gecode::ViewArray<IntView> x(home, positions);
  Gecode::SharedArray<int> d(static_cast<int>(distance.size()));
  for (std::size_t k = 0; k < distance.size(); ++k) d[static_cast<int>(k)] = distance[k];
  (void)new (home) RouteBrancher(home, x, agents, layers, d, locations);
}

}  // namespace redplan::search
