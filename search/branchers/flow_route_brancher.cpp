// SPDX-License-Identifier: BSD-3-Clause
// FlowRouteBrancher (see flow_route_brancher.hpp). The suggestion is cached per clone: it stays
// valid while every suggested position is still in its domain (the mobile routes and the
// assignments it was computed from are fixed below the node that computed it).
#include "search/branchers/flow_route_brancher.hpp"

#include <chrono>
#include <limits>

#include "search/branchers/position_choice.hpp"

namespace redplan::search {
namespace {

using Gecode::ExecStatus;
using Gecode::Int::BoolView;
using Gecode::Int::IntView;

class FlowRouteBrancher : public Gecode::Brancher {
 public:
  using PosVal = PositionChoice;

  FlowRouteBrancher(Gecode::Home home, Gecode::ViewArray<IntView>& mobile, Gecode::ViewArray<IntView>& immobile,
                    Gecode::ViewArray<BoolView>& bools, propagators::FlowFeasibility::Shared shared,
                    std::shared_ptr<const std::vector<int>> distance)
      : Gecode::Brancher(home), mobile_(mobile), immobile_(immobile), bools_(bools), shared_(std::move(shared)),
        distance_(std::move(distance)) {
    home.notice(*this, Gecode::AP_DISPOSE);
  }

  FlowRouteBrancher(Gecode::Space& home, FlowRouteBrancher& b)
      : Gecode::Brancher(home, b), shared_(b.shared_), distance_(b.distance_), suggestion_(b.suggestion_) {
    mobile_.update(home, b.mobile_);
    immobile_.update(home, b.immobile_);
    bools_.update(home, b.bools_);
  }

  Gecode::Brancher* copy(Gecode::Space& home) override { return new (home) FlowRouteBrancher(home, *this); }

  std::size_t dispose(Gecode::Space& home) override {
    home.ignore(*this, Gecode::AP_DISPOSE);
    shared_.~Shared();
    distance_.~shared_ptr();
    suggestion_.~shared_ptr();
    (void)Gecode::Brancher::dispose(home);
    return sizeof(*this);
  }

  bool status(const Gecode::Space&) const override { return nextIndex() >= 0; }

  const Gecode::Choice* choice(Gecode::Space&) override {
    const int i = nextIndex();
    refreshSuggestion();
    int v = -1;
    if (suggestion_) {
      const int s = (*suggestion_)[static_cast<std::size_t>(i)];
      if (s >= 0 && immobile_[i].in(s)) v = s;
    }
    if (v < 0) v = fallbackValue(i);
    return new PosVal(*this, i, v);
  }

  const Gecode::Choice* choice(const Gecode::Space&, Gecode::Archive& e) override {
    int p = 0, v = 0;
    e >> p >> v;
    return new PosVal(*this, p, v);
  }

  ExecStatus commit(Gecode::Space& home, const Gecode::Choice& c, unsigned int a) override {
    const auto& pv = static_cast<const PosVal&>(c);
    Gecode::ModEvent me = a == 0 ? immobile_[pv.pos].eq(home, pv.val) : immobile_[pv.pos].nq(home, pv.val);
    return Gecode::me_failed(me) ? Gecode::ES_FAILED : Gecode::ES_OK;
  }

  void print(const Gecode::Space&, const Gecode::Choice& c, unsigned int a, std::ostream& o) const override {
    const auto& pv = static_cast<const PosVal&>(c);
    const int K = shared_.data->layers;
    o << "immobile position[" << pv.pos / K << "," << pv.pos % K << "] " << (a == 0 ? "=" : "!=") << " " << pv.val;
  }

 private:
  int nextIndex() const {
    for (int i = 0; i < immobile_.size(); ++i)
      if (!immobile_[i].assigned()) return i;
    return -1;
  }

  /// Keep the cached routes while they fit the domains; else ask the flow (when it is exact).
  void refreshSuggestion() {
    if (suggestion_) {
      bool fits = true;
      for (int p = 0; p < immobile_.size() && fits; ++p) fits = immobile_[p].in((*suggestion_)[static_cast<std::size_t>(p)]);
      if (fits) return;
      suggestion_.reset();
    }
    const auto& d = *shared_.data;
    // Without integral flows (flow.integral = false) there are no routes to suggest.
    if (!d.flow.integral || !mobile_.assigned() || !bools_.assigned()) return;
    std::vector<int> mobile(static_cast<std::size_t>(mobile_.size())), immobile(static_cast<std::size_t>(immobile_.size()), -1);
    for (int p = 0; p < mobile_.size(); ++p) mobile[static_cast<std::size_t>(p)] = mobile_[p].val();
    for (int p = 0; p < immobile_.size(); ++p)
      if (immobile_[p].assigned()) immobile[static_cast<std::size_t>(p)] = immobile_[p].val();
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

  /// The route brancher's order: stay, else the nearest location, else the smallest value.
  int fallbackValue(int i) const {
    const IntView& x = immobile_[i];
    const int K = shared_.data->layers, L = shared_.data->locations;
    if (i % K == 0 || !immobile_[i - 1].assigned()) return x.min();
    const int prev = immobile_[i - 1].val();
    if (x.in(prev)) return prev;
    int best = x.min();
    int bestDist = std::numeric_limits<int>::max();
    for (Gecode::Int::ViewValues<IntView> v(x); v(); ++v) {
      const int d = (prev >= 0 && prev < L && v.val() >= 0 && v.val() < L)
                        ? (*distance_)[static_cast<std::size_t>(prev * L + v.val())]
                        : std::numeric_limits<int>::max() - 1;
      if (d < bestDist) {
        bestDist = d;
        best = v.val();
      }
    }
    return best;
  }

  Gecode::ViewArray<IntView> mobile_, immobile_;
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
