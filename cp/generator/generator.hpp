// SPDX-License-Identifier: BSD-3-Clause
// Mission generator (`redplan generate`, docs/generator.md): a TransTerrA-style mission of N mobile
// agents, P payloads, L sites and R task requirements that is solvable by construction. It draws
// a scenario first (fleet, payload units, sites, waves of tasks), schedules it into a plan, and
// only then writes the requirements that plan satisfies; the plan (the witness) is re-checked by
// the independent verifier before it is handed out. Deterministic for a seed: every draw comes
// from one std::mt19937 through explicit integer arithmetic (no library distributions).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "common/diagnostic.hpp"
#include "cp/mission/mission.hpp"
#include "cp/mission/mission_spec.hpp"
#include "cp/plan/plan.hpp"
#include "orgmodel/organization_model.hpp"

namespace redplan::cp {

/// How the generated sites are placed.
enum class GeneratorCoordinates {
  Cartesian,  ///< x/y in metres around the depot at the origin (Euclidean distance)
  Moon,       ///< latitude/longitude on the moon around the paper mission's lander (great circle)
};

/// What to generate. Sizes are validated by generateMission (errors, never exceptions).
struct GeneratorOptions {
  int mobile = 2;          ///< N: mobile agents (SherpaTT, CoyoteIII, CREX; the first is a SherpaTT)
  int payloads = 4;        ///< P: immobile Payload agents
  int sites = 3;           ///< L: task sites (the depot comes on top)
  int requirements = 4;    ///< R: task requirements (the start requirement comes on top)
  std::uint32_t seed = 1;  ///< the only source of randomness
  GeneratorCoordinates coordinates = GeneratorCoordinates::Cartesian;  ///< site placement
  bool functionalities = false;  ///< tasks ask for functionalities instead of mobile agent types
  int concurrency = 0;     ///< K: tasks sharing one interval (0: min(L, max(1, N / 2)))
  std::string missionFile = "mission.xml";  ///< path the witness plan names as its mission
};

/// A generated mission and its witness plan.
struct GeneratedMission {
  MissionSpec spec;                       ///< what `-o` writes
  std::shared_ptr<const Mission> mission; ///< spec validated against the model
  Plan witness;                           ///< a plan the verifier accepts, scored
};

/// The result: a mission or nothing plus errors (bad sizes, a model without the needed types).
struct GeneratorResult {
  std::optional<GeneratedMission> generated;  ///< empty iff diagnostics has errors
  Diagnostics diagnostics;                    ///< errors (positions name the option)
};

/// The agent types, payload type and functionalities the generator needs from a model, by
/// short name; a model missing one is reported as an error.
[[nodiscard]] GeneratorResult generateMission(const GeneratorOptions& options,
                                              std::shared_ptr<const orgmodel::OrganizationModel> model);

}  // namespace redplan::cp
