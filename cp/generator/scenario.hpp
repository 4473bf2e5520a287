// SPDX-License-Identifier: BSD-3-Clause
// The random part of the mission generator (docs/generator.md): the fleet, the payload units,
// the site coordinates and the waves of tasks. Nothing here knows about times or plans; the
// schedule (generator.cpp) turns a scenario into a witness plan and the requirements.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "cp/generator/generator.hpp"

namespace redplan::cp::generator {

/// Uniform integer in [lo, hi] from the generator's engine (explicit arithmetic, so the same seed
/// gives the same mission with every standard library).
int draw(std::mt19937& rng, int lo, int hi);

/// A mobile agent with the payloads it carries for the whole mission.
struct Unit {
  std::string carrierType;            ///< short type name of the mobile agent
  std::string carrier;                ///< its agent name, e.g. "CoyoteIII#1"
  std::vector<std::string> payloads;  ///< carried Payload agents
};

/// One task: a site, the units that serve it, and how much of the team the requirement asks for.
struct Task {
  int site = 0;                ///< index into Scenario::sites (0 is the depot, never a task site)
  std::vector<int> units;      ///< indices into Scenario::units
  int payloadsAsked = 0;       ///< Payload minCardinality (0: none asked)
};

/// Tasks that share one interval [ts, te]; a wave lasts at least `durationSeconds`.
struct Wave {
  std::vector<Task> tasks;     ///< at distinct sites
  int durationSeconds = 0;     ///< the duration constraint's minimum
};

/// A site position: metres east (x) and north (y) of the depot.
struct SitePosition {
  std::string name;  ///< location id
  double x = 0, y = 0;
};

/// Everything drawn before scheduling.
struct Scenario {
  std::vector<std::pair<std::string, int>> pool;  ///< short type name -> count, in pool order
  std::vector<Unit> units;                        ///< one per mobile agent
  std::vector<std::string> idlePayloads;          ///< payloads beyond the fleet's capacity (stay at the depot)
  std::vector<SitePosition> sites;                ///< depot first
  std::vector<Wave> waves;                        ///< in time order
};

/// Largest number of Payload agents one agent of `carrierType` can carry as one connectable,
/// within-capacity group under `model` (0 if none).
int payloadCapacity(const orgmodel::OrganizationModel& model, const std::string& carrierType);

/// Draw a scenario; `options` must already be valid and `model` must have the four types.
[[nodiscard]] Scenario drawScenario(const GeneratorOptions& options, const orgmodel::OrganizationModel& model,
                                    std::mt19937& rng);

}  // namespace redplan::cp::generator
