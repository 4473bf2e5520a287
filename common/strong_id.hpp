// SPDX-License-Identifier: BSD-3-Clause
// Typed indices and quantities: a location index passed where a timepoint index is expected does
// not compile, and seconds are not metres. Ids wrap an int; measures wrap a double.
#pragma once

#include <compare>
#include <cstdint>
#include <functional>

namespace redplan {

/// An index into one kind of table, distinguished by Tag.
template <class Tag>
struct StrongId {
  std::int32_t value = -1;  ///< -1: no id
  constexpr StrongId() = default;
  constexpr explicit StrongId(std::int32_t v) : value(v) {}
  [[nodiscard]] constexpr bool valid() const { return value >= 0; }  ///< refers to an entry?
  [[nodiscard]] constexpr std::size_t index() const { return static_cast<std::size_t>(value); }
  constexpr auto operator<=>(const StrongId&) const = default;
};

/// A physical quantity in one fixed unit, distinguished by Tag (units named at the alias).
template <class Tag>
struct Measure {
  double value = 0.0;  ///< in the unit named by the alias below
  constexpr Measure() = default;
  constexpr explicit Measure(double v) : value(v) {}
  constexpr auto operator<=>(const Measure&) const = default;
  constexpr Measure operator+(Measure o) const { return Measure(value + o.value); }
  constexpr Measure operator-(Measure o) const { return Measure(value - o.value); }
  constexpr Measure& operator+=(Measure o) { value += o.value; return *this; }
  constexpr Measure operator*(double k) const { return Measure(value * k); }
};

struct AgentTypeTag {};
struct AgentTag {};
struct LocationTag {};
struct TimepointTag {};
struct RequirementTag {};
using AgentTypeId = StrongId<AgentTypeTag>;      ///< index of an agent type in a mission's pool
using AgentId = StrongId<AgentTag>;              ///< index of an atomic agent (role Type#i)
using LocationId = StrongId<LocationTag>;        ///< index of a location
using TimepointIndex = StrongId<TimepointTag>;   ///< index of a timepoint
using RequirementId = StrongId<RequirementTag>;  ///< index of a (merged) requirement

struct DurationTag {};
struct DistanceTag {};
struct EnergyTag {};
using Duration = Measure<DurationTag>;  ///< seconds
using Distance = Measure<DistanceTag>;  ///< metres
using Energy = Measure<EnergyTag>;      ///< kilowatt-hours

}  // namespace redplan

template <class Tag>
struct std::hash<redplan::StrongId<Tag>> {
  std::size_t operator()(redplan::StrongId<Tag> id) const noexcept {
    return std::hash<std::int32_t>{}(id.value);
  }
};
