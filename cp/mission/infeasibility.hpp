// SPDX-License-Identifier: BSD-3-Clause
// Why a mission cannot be planned, as far as that is known without search: a requirement asks for
// functionalities that no composition of the available agents provides, for more agents of a type
// than are available, or for an immobile agent at a place it cannot reach because nothing can
// carry it, or for more arrivals at a location than a max-access constraint allows (agents serving
// a requirement there that do not start there must arrive). Each reason points at the mission element it comes from (a MissionElement, an index
// into the MissionSpec), so that callers can drop elements and re-check (search/explain.hpp) and
// tests can confirm that the element is necessary. These checks are sound, not complete: an empty
// answer means only that the reason, if any, needs the search.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "common/diagnostic.hpp"
#include "cp/mission/mission.hpp"

namespace redplan::cp {

/// One element of a mission as written: an entry of one of the MissionSpec lists.
struct MissionElement {
  enum class Kind { Requirement, ModelConstraint, Relation, Duration };
  Kind kind = Kind::Requirement;
  std::size_t index = 0;  ///< index into spec.requirements / modelConstraints / relations / durations
  friend bool operator==(const MissionElement&, const MissionElement&) = default;
};
/// "requirement" | "model-constraint" | "temporal-constraint" | "duration"
[[nodiscard]] const char* toString(MissionElement::Kind kind);

/// One reason a mission has no plan.
struct InfeasibilityReason {
  std::string kind;         ///< "unprovidable", "too-few-agents", "no-carrier", "too-many-arrivals", or an element kind
  std::string message;      ///< one sentence naming the requirement, types and functionalities
  SourcePos pos;            ///< where the element is written
  MissionElement element;   ///< the element the reason rests on (besides the start requirements)
};

/// Reasons known before search (sound: each one alone proves that no plan satisfies every
/// requirement). With allow-partial they are not proofs, only requirements that stay unsatisfied.
[[nodiscard]] std::vector<InfeasibilityReason> reasonsBeforeSearch(const Mission& mission);

/// Index in spec.requirements of the file requirement with id `fileId` (spec.requirements.size() if none).
[[nodiscard]] std::size_t specIndexOfRequirement(const MissionSpec& spec, int fileId);

/// A copy of `spec` without the given elements. Model constraints lose their references to dropped
/// requirements and are dropped themselves when nothing is left to constrain.
[[nodiscard]] MissionSpec withoutElements(const MissionSpec& spec, const std::vector<MissionElement>& drop);

/// Short description of an element as written ("requirement 1 at site over [t2, t3]").
[[nodiscard]] std::string describe(const MissionSpec& spec, const MissionElement& element);

}  // namespace redplan::cp
