// SPDX-License-Identifier: BSD-3-Clause
// FlowRouteBrancher (see flow_route_brancher.hpp). The suggestion is cached per clone: it stays
// valid while every suggested position is still in its domain (the mobile routes and the
// assignments it was computed from are fixed below the node that computed it).
#include "search/branchers/flow_route_brancher.hpp"

#include <chrono>

#include "cp/model/position_value.hpp"
#include "search/branchers/position_choice.hpp"

namespace redplan::search {
namespace {

using Gecode::Int::BoolView;
using Gecode::Int::IntView;

class FlowRouteBrancher : public PositionBrancher {
 public:
  FlowRouteBrancher(Gecode::Home home, Gecode::ViewArray<IntView>& mobile, Gecode::ViewArray<IntView>& immobile,
                    Gecode::ViewArray<BoolView>& bools, propagators::FlowFeasibility::Shared shared,
                    std::shared_ptr<const std::vector<int>> distance)
      : PositionBrancher(home, immobile, shared.data->layers), mobile_(mobile), bools_(bools), shared_(std::move(shared)),
        distance_(std::move(distance)) {
    home.notice(*this, Gecode::AP_DISPOSE);
  }

  FlowRouteBrancher(Gecode::Space& home, FlowRouteBrancher& b)
      : PositionBrancher(home, b), shared_(b.shared_), distance_(b.distance_), suggestion_(b.suggestion_) {
    mobile_.update(home, b.mobile_);
    bools_.update(home, b.bools_);
  }

  Gecode::Brancher* copy(Gecode::Space& home) override { return new (home) FlowRouteBrancher(home, *this); }

  std::size_t dispose(Gecode::Space& home) override {
    home.ignore(*this, Gecode::AP_DISPOSE);
    shared_.~Shared();
    distance_.~shared_ptr();
    suggestion_.~shared_ptr();
    (void)PositionBrancher::dispose(home);
    return sizeof(*this);
  }

 protected:
  /// Where the flow routes the payload, else stay / nearest.
  int value(int i) override {
    refreshSuggestion();
    if (suggestion_) {
      const int s = (*suggestion_)[static_cast<std::size_t>(i)];
      if (s >= 0 && x_[i].in(s)) return s;
    }
    return cp::stayElseNearest(x_[i], previousLocation(i), distance_->data(), shared_.data->locations);
  }
  const char* label() const override { return "immobile position"; }

 private:
  /// Keep the cached routes while they fit the domains; else ask the flow (when it is exact).
  void refreshSuggestion() {
    if (suggestion_) {
      bool fits = true;
      for (int p = 0; p < x_.size() && fits; ++p) fits = x_[p].in((*suggestion_)[static_cast<std::size_t>(p)]);
      if (fits) return;
      suggestion_.reset();
    }
    const auto& d = *shared_.data;
    // Without integral flows (flow.integral = false) there are no routes to suggest.
    if (!d.flow.integral || !mobile_.assigned() || !bools_.assigned()) return;
    std::vector<int> mobile(static_cast<std::size_t>(mobile_.size())), immobile(static_cast<std::size_t>(x_.size()), -1);
    for (int p = 0; p < mobile_.size(); ++p) mobile[static_cast<std::size_t>(p)] = mobile_[p].val();
    for (int p = 0; p < x_.size(); ++p)
      if (x_[p].assigned()) immobile[static_cast<std::size_t>(p)] = x_[p].val();
    std::vector<int> assigned(static_cast<std::size_t>(bools_.size()));
    for (int j = 0; j < bools_.size(); ++j) assigned[static_cast<std::size_t>(j)] = bools_[j].val();
    bool conflict = false;
    const auto w = propagators::flowWaypoints(d, immobile, assigned, conflict);
    if (conflict) return;
    std::vector<int> key = propagators::flowAnswerKey(mobile, w);
    if (shared_.cache) {
      suggestion_ = shared_.cache->find(key);
      if (suggestion_) return;  // the propagator solved this very node
    }
    const auto started = std::chrono::steady_clock::now();
    auto f = propagators::solveTransportFlow(d, propagators::legCapacities(d, mobile), w, false);
    if (shared_.stats) {
      shared_.stats->suggestions.fetch_add(1);
      shared_.stats->nanoseconds.fetch_add(
          std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - started).count());
    }
    if (f.status == flow::FlowStatus::Optimal && !f.routes.empty()) {
      suggestion_ = std::make_shared<const std::vector<int>>(std::move(f.routes));
      if (shared_.cache) shared_.cache->store(std::move(key), suggestion_);
    }
  }

  Gecode::ViewArray<IntView> mobile_;  // the immobile positions are x_
  Gecode::ViewArray<BoolView> bools_;
  propagators::FlowFeasibility::Shared shared_;
  std::shared_ptr<const std::vector<int>> distance_;
  std::shared_ptr<const std::vector<int>> suggestion_;
};

}  // namespace

void flowRouteBranch(Gecode::Home home, const Gecode::IntVarArgs& mobile, const Gecode::IntVarArgs& immobile,
                     const Gecode::BoolVarArgs& bools, const propagators::FlowFeasibility::Shared& shared,
                     const std::vector<int>& distance) {
  const auto& data = shared.data;
  if (!data || immobile.size() != data->immobileCount() * data->layers ||
      mobile.size() != data->mobileCount() * data->layers || bools.size() != static_cast<int>(data->boolAgent.size()) ||
      static_cast<int>(distance.size()) != data->locations * data->locations)
    throw Gecode::Int::ArgumentSizeMismatch("redplan::search::flowRouteBranch");
  if (home.failed()) return;
  Gecode::ViewArray<IntView> m(home, mobile), i(home, immobile);
  Gecode::ViewArray<BoolView> b(home, bools);
  (void)new (home) FlowRouteBrancher(home, m, i, b, shared, std::make_shared<const std::vector<int>>(distance));
}

}  // namespace redplan::search
