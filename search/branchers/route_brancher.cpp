// SPDX-License-Identifier: BSD-3-Clause
// RouteBrancher (see route_brancher.hpp): a PositionBrancher whose value is "stay, else nearest"
// (cp/model/position_value.hpp) over a distance table.
#include "search/branchers/route_brancher.hpp"

#include "cp/model/position_value.hpp"
#include "search/branchers/position_choice.hpp"

namespace redplan::search {
namespace {

using Gecode::Int::IntView;

class RouteBrancher : public PositionBrancher {
 public:
  RouteBrancher(Gecode::Home home, Gecode::ViewArray<IntView>& x, int layers, Gecode::SharedArray<int>& distance,
                int locations)
      : PositionBrancher(home, x, layers), locations_(locations), distance_(distance) {
    home.notice(*this, Gecode::AP_DISPOSE);
  }

  RouteBrancher(Gecode::Space& home, RouteBrancher& b)
      : PositionBrancher(home, b), locations_(b.locations_), distance_(b.distance_) {}

  Gecode::Brancher* copy(Gecode::Space& home) override { return new (home) RouteBrancher(home, *this); }

  std::size_t dispose(Gecode::Space& home) override {
    home.ignore(*this, Gecode::AP_DISPOSE);
    distance_.~SharedArray<int>();
    (void)PositionBrancher::dispose(home);
    return sizeof(*this);
  }

 protected:
  int value(int i) override {
    return cp::stayElseNearest(x_[i], previousLocation(i), distance_.size() > 0 ? &distance_[0] : nullptr, locations_);
  }
  const char* label() const override { return "position"; }

 private:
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
  (void)new (home) RouteBrancher(home, x, layers, d, locations);
}

}  // namespace redplan::search
