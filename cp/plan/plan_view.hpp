// SPDX-License-Identifier: BSD-3-Clause
// The data behind the HTML plan viewer (`redplan view`, app/viewer/): one JSON document with the
// mission's geometry and agents, the plan, and the verifier's verdict with each violation tied to
// the plan elements it names, so the page can mark them where they happen.
//
// Kept in cp/plan (not app/) so tests can check the extraction without a browser; the page itself
// only reads this document. Agent types and functionalities are given by short name: the page
// needs no IRI, and so holds no `http:` text (its test asserts that).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "cp/mission/mission.hpp"
#include "cp/plan/plan.hpp"
#include "cp/plan/verifier.hpp"

namespace redplan::cp {

/// The plan elements one violation message names (verifier messages name them in fixed forms:
/// `requirement 3 at b1 [t2,t3]`, `agent SherpaTT#0`, `leg lander->b2 [1401 s, 11748 s]`).
struct ViolationTargets {
  std::vector<int> requirements;        ///< requirement ids (lowest file id of the merged one)
  std::vector<std::string> agents;      ///< agent names of the mission
  std::vector<std::size_t> legs;        ///< indices into plan.legs
  std::vector<std::string> locations;   ///< location ids of the mission
  std::vector<std::string> timepoints;  ///< timepoint names of the mission
};

/// The elements `message` names that exist in `mission` / `plan`, each once, in order of appearance.
[[nodiscard]] ViolationTargets violationTargets(const Mission& mission, const Plan& plan, std::string_view message);

/// The viewer's JSON document (keys: `mission`, `plan`, `verification`; docs/viewer.md).
[[nodiscard]] std::string planViewJson(const Mission& mission, const Plan& plan, const VerificationReport& report,
                                       const std::string& planFile);

}  // namespace redplan::cp
