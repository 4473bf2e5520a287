// SPDX-License-Identifier: BSD-3-Clause
// Fleet profile propagator (see the header).
#include "propagators/fleet_profile.hpp"

#include <algorithm>

#include "propagators/argument_error.hpp"
#include "propagators/energy_bound.hpp"

namespace redplan::propagators {

using namespace Gecode;
using Int::IntView;

namespace {

/// What the possible entries allow: the least bound on z, the least horizon floor, the largest
/// safety ceiling, and per type and used count whether a possible entry has it.
struct Profile {
  long long bound = static_cast<long long>(Int::Limits::max) + 1;
  int horizon = Int::Limits::max;
  int safety = Int::Limits::min;
  std::vector<std::vector<char>> supported;  // [type][count]
  bool any = false;
};

/// One pass over the entries; `inDomain(m, v)` says whether U_m can still be v.
template <class InDomain>
Profile evaluate(const FleetProfileData& d, InDomain inDomain, std::size_t types, int hMin, int hMax, int sMin,
                 int sMax, long long zMax) {
  Profile p;
  p.supported.resize(types);
  for (const auto& e : d.entries) {
    bool fits = e.horizon <= hMax && e.safety >= sMin;
    for (std::size_t m = 0; fits && m < types; ++m) fits = inDomain(m, e.used[m]);
    if (!fits) continue;
    const long long bound = static_cast<long long>(scaledEnergy(d.scale, e.watts, std::max(hMin, e.horizon))) +
                            static_cast<long long>(d.safetyCoef) * std::min(sMax, e.safety);
    if (bound > zMax) continue;
    p.any = true;
    p.bound = std::min(p.bound, bound);
    p.horizon = std::min(p.horizon, e.horizon);
    p.safety = std::max(p.safety, e.safety);
    for (std::size_t m = 0; m < types; ++m) {
      auto& s = p.supported[m];
      const auto v = static_cast<std::size_t>(e.used[m]);
      if (s.size() <= v) s.resize(v + 1, 0);
      s[v] = 1;
    }
  }
  return p;
}

}  // namespace

long long fleetProfileBound(const FleetProfileData& data, const std::vector<std::pair<int, int>>& usedRanges, int hMin,
                            int hMax, int safetyMin, int safetyMax, long long zMax) {
  auto in = [&](std::size_t m, int v) { return usedRanges[m].first <= v && v <= usedRanges[m].second; };
  return evaluate(data, in, usedRanges.size(), hMin, hMax, safetyMin, safetyMax, zMax).bound;
}

FleetProfile::FleetProfile(Home home, ViewArray<IntView>& used, IntView h, IntView safety, IntView z,
                           std::shared_ptr<const FleetProfileData> data)
    : Propagator(home), used_(used), h_(h), safety_(safety), z_(z), data_(std::move(data)) {
  used_.subscribe(home, *this, Int::PC_INT_DOM);
  h_.subscribe(home, *this, Int::PC_INT_BND);
  safety_.subscribe(home, *this, Int::PC_INT_BND);
  z_.subscribe(home, *this, Int::PC_INT_BND);
  home.notice(*this, AP_DISPOSE);
}

FleetProfile::FleetProfile(Space& home, FleetProfile& other) : Propagator(home, other), data_(other.data_) {
  used_.update(home, other.used_);
  h_.update(home, other.h_);
  safety_.update(home, other.safety_);
  z_.update(home, other.z_);
}

Propagator* FleetProfile::copy(Space& home) { return new (home) FleetProfile(home, *this); }

PropCost FleetProfile::cost(const Space&, const ModEventDelta&) const {
  return PropCost::linear(PropCost::HI, static_cast<int>(data_->entries.size()));
}

void FleetProfile::reschedule(Space& home) {
  used_.reschedule(home, *this, Int::PC_INT_DOM);
  h_.reschedule(home, *this, Int::PC_INT_BND);
  safety_.reschedule(home, *this, Int::PC_INT_BND);
  z_.reschedule(home, *this, Int::PC_INT_BND);
}

std::size_t FleetProfile::dispose(Space& home) {
  home.ignore(*this, AP_DISPOSE);
  used_.cancel(home, *this, Int::PC_INT_DOM);
  h_.cancel(home, *this, Int::PC_INT_BND);
  safety_.cancel(home, *this, Int::PC_INT_BND);
  z_.cancel(home, *this, Int::PC_INT_BND);
  data_.~shared_ptr();
  (void)Propagator::dispose(home);
  return sizeof(*this);
}

ExecStatus FleetProfile::propagate(Space& home, const ModEventDelta&) {
  const auto types = static_cast<std::size_t>(used_.size());
  for (bool changed = true; changed;) {
    changed = false;
    auto in = [&](std::size_t m, int v) { return used_[static_cast<int>(m)].in(v); };
    const Profile p = evaluate(*data_, in, types, h_.min(), h_.max(), safety_.min(), safety_.max(), z_.max());
    if (!p.any) return ES_FAILED;
    GECODE_ME_CHECK(z_.gq(home, static_cast<int>(std::max<long long>(p.bound, Int::Limits::min))));
    const ModEvent mh = h_.gq(home, p.horizon);
    GECODE_ME_CHECK(mh);
    const ModEvent ms = safety_.lq(home, p.safety);
    GECODE_ME_CHECK(ms);
    changed = me_modified(mh) || me_modified(ms);
    for (std::size_t m = 0; m < types; ++m) {
      const auto& s = p.supported[m];
      IntView u = used_[static_cast<int>(m)];
      std::vector<int> drop;
      for (Int::ViewValues<IntView> v(u); v(); ++v)
        if (v.val() < 0 || static_cast<std::size_t>(v.val()) >= s.size() || !s[static_cast<std::size_t>(v.val())])
          drop.push_back(v.val());
      for (int v : drop) {
        GECODE_ME_CHECK(u.nq(home, v));
        changed = true;
      }
    }
  }
  if (used_.assigned() && h_.assigned() && safety_.assigned() && z_.assigned()) return home.ES_SUBSUMED(*this);
  return ES_FIX;
}

ExecStatus FleetProfile::post(Home home, ViewArray<IntView>& used, IntView h, IntView safety, IntView z,
                              std::shared_ptr<const FleetProfileData> data) {
  (void) new (home) FleetProfile(home, used, h, safety, z, std::move(data));
  return ES_OK;
}

void fleetProfile(Home home, const IntVarArgs& used, IntVar h, IntVar safety, IntVar z, FleetProfileData data) {
  for (const auto& e : data.entries)
    if (static_cast<int>(e.used.size()) != used.size())
      throw ArgumentError("fleetProfile", "an entry does not list every used count");
  if (data.safetyCoef > 0) throw ArgumentError("fleetProfile", "the safety coefficient must not be positive");
  if (!(data.scale >= 0)) throw ArgumentError("fleetProfile", "negative or NaN scale");
  GECODE_POST;
  ViewArray<IntView> u(home, used);
  auto shared = std::make_shared<const FleetProfileData>(std::move(data));
  GECODE_ES_FAIL(FleetProfile::post(home, u, IntView(h), IntView(safety), IntView(z), std::move(shared)));
}

}  // namespace redplan::propagators
