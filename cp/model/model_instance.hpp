// SPDX-License-Identifier: BSD-3-Clause
// ModelInstance: the immutable, solver-oriented view of a mission that the Gecode model and the
// propagators read. Everything the search needs is precomputed here once (flat integer tables:
// per-type coefficients of the functional-support rows, reliability terms, travel times in whole
// seconds, the timepoint layer order, admissible minimal compositions), so the Space stays thin and
// propagators never call the organisation model during search.
//
// It is built from a Mission by buildModelInstance(), or by hand in tests (tiny synthetic
// instances for the brute-force checks). It keeps names, not only indices, so extractPlan() can
// write a Plan that refers to mission entities by name.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "common/diagnostic.hpp"
#include "cp/model/model_options.hpp"
#include "propagators/composition_support.hpp"
#include "propagators/reliability_bound.hpp"

namespace redplan::cp {

class Mission;

/// An atomic agent type as the model sees it.
struct ModelAgentType {
  std::string iri;            ///< full IRI (written into the plan)
  std::string name;           ///< short name (SherpaTT)
  bool mobile = false;        ///< moves on its own
  double velocity = 0.0;      ///< nominal velocity [m/s] (0 if immobile)
  int capacity = 0;           ///< transport capacity [units] (mobile carriers)
  int demand = 1;             ///< transport demand [units] when carried
  double powerWatts = 0.0;    ///< nominal power consumption [W]
  /// Per transport-limit class d (ModelInstance::limitClasses): how many agents of class d one
  /// agent of this type can carry (carriers) ...
  std::vector<int> limitCapacity;
  /// ... and whether this type belongs to class d (0/1) when carried.
  std::vector<int> limitMember;
  /// Only in the carry-free relaxation (cp/model/relaxation.hpp): an immobile type that moves on
  /// its own there. It still counts as immobile for psi_notm.
  bool relaxedCarried = false;

  /// Counts against psi_m (mobile) rather than psi_notm in a requirement's redundancy cap.
  [[nodiscard]] bool psiMobile() const { return mobile && !relaxedCarried; }
};

/// One atomic agent.
struct ModelAgent {
  std::string name;   ///< "SherpaTT#0"
  int type = 0;       ///< index in ModelInstance::types
  int start = 0;      ///< start location index
  /// Starts docked with the other agents of this start group (the mission index of its start
  /// requirement, marked <start-coalition/>), or -1: on its own (LegTimingData::startGroup).
  int startGroup = -1;
  /// No leg of this agent departs before this time [s] (0 except in the carry-free relaxation,
  /// cp/model/relaxation.hpp, where it stands for the carrier's approach and the docking rho).
  int releaseSeconds = 0;
};

/// A linear row over the type counts of one requirement: sum_m coef[m] * n_m (>= | <=) bound.
/// Functional support (avail(c) >= req(c) per component class c) and min/max-property rows.
using LinearRow = propagators::LinearRow;
/// One factor rsub(required, avail, p(ts,te)) of R(A,F).
using ReliabilityTerm = propagators::ReliabilityFactor;

/// A (merged) requirement.
struct ModelRequirement {
  int id = -1;                   ///< requirement id written to the plan (lowest file id)
  int location = 0;              ///< location index
  int from = 0;                  ///< timepoint index of ts
  int to = 0;                    ///< timepoint index of te
  bool start = false;            ///< a start requirement (names start locations; always satisfied)
  std::vector<int> minCount;     ///< per type
  std::vector<int> maxCount;     ///< per type (<= number of available agents of the type)
  std::vector<LinearRow> rows;   ///< functional support and property rows (all must hold)
  /// Admissible compositions: minimal type-count vectors providing the rows, lifted to minCount,
  /// filtered by maxCount; the chosen composition variable ranges over these.
  std::vector<std::vector<int>> compositions;
  bool compositionsTruncated = false;  ///< the enumeration stopped at its cap (a named restriction)
  std::vector<ReliabilityTerm> reliability;  ///< factors of R(A_s, F_s and named types)
};

/// A qualitative relation lhs REL rhs between timepoints (indices).
struct ModelRelation {
  enum class Kind { Less, LessEqual, Equal, Distinct };  ///< > and >= are swapped into < and <=
  int lhs = 0;
  Kind kind = Kind::Less;
  int rhs = 0;
};

/// duration(from, to) in [min, max] seconds (-1: unbounded side).
struct ModelDuration {
  int from = 0, to = 0;
  long long min = -1, max = -1;
};

/// A model constraint of semantics §2 in index form.
struct ModelCardinalityConstraint {
  enum class Kind { MinCard, MaxCard, AllDistinct, MinDistinct, MaxDistinct, MinEqual, MaxEqual, AllEqual,
                    MinAccess, MaxAccess };
  Kind kind = Kind::MinCard;
  int type = 0;                      ///< agent type index
  int value = 0;                     ///< n / c
  std::vector<int> requirements;     ///< indices into ModelInstance::requirements
  int location = -1;                 ///< access constraints: location index
};

/// The instance. Immutable once built; shared between clones of the Space.
struct ModelInstance {
  ModelOptions options;                       ///< options it was built with
  std::vector<ModelAgentType> types;          ///< agent types of the pool
  std::vector<ModelAgent> agents;             ///< available agents only
  std::vector<std::string> locations;         ///< location names (index = location index)
  std::vector<std::vector<double>> distance;  ///< metres, locations x locations
  std::vector<std::string> limitClasses;      ///< transport-limit classes (e.g. BulkyAgent)
  std::vector<std::string> timepoints;        ///< timepoint names (index = timepoint index)
  /// The mission's timepoints are the first missionTimepoints entries (-1: all); the others are
  /// waypoint layers (cp/model/waypoints.hpp), which no plan names.
  int missionTimepoints = -1;
  int waypointsPerGap = 0;                    ///< waypoint layers in each gap that has them
  /// Legs may span layers: timing by agent clocks (propagators/agent_clocks.hpp) instead of one
  /// leg per gap ending by the next layer (options.transitLegs resolved, restrictions.hpp).
  bool transitLegs = false;
  /// Timepoint indices in layer order: a linear extension of the qualitative network.
  /// Layer 0 is the earliest timepoint (tau = 0). Routes make at most one leg between layers.
  std::vector<int> layerOrder;
  std::vector<ModelRelation> relations;
  std::vector<ModelDuration> durations;
  std::vector<ModelRequirement> requirements;
  std::vector<ModelCardinalityConstraint> constraints;
  int horizonMax = 0;                         ///< upper bound of every tau [s]
  double eMaxKwh = 1.0;                       ///< E_max used to normalise E
  std::string eMaxRule;                       ///< how eMaxKwh was obtained (printed by solve)
  std::string missionFile;                    ///< for the plan
  std::shared_ptr<const Mission> mission;     ///< the source mission (null for synthetic instances)

  /// Number of the mission's own timepoints (the plan's times).
  [[nodiscard]] int missionTimepointCount() const {
    return missionTimepoints >= 0 ? missionTimepoints : static_cast<int>(timepoints.size());
  }
  /// Layer of a timepoint (inverse of layerOrder).
  [[nodiscard]] int layerOf(int timepoint) const;

  /// Sizes as the int indices the Gecode model uses.
  [[nodiscard]] int requirementCount() const { return static_cast<int>(requirements.size()); }
  [[nodiscard]] int agentCount() const { return static_cast<int>(agents.size()); }
  [[nodiscard]] int typeCount() const { return static_cast<int>(types.size()); }
  [[nodiscard]] int layerCount() const { return static_cast<int>(layerOrder.size()); }
  [[nodiscard]] int locationCount() const { return static_cast<int>(locations.size()); }
  /// Requirement r, agent a (int indices).
  [[nodiscard]] const ModelRequirement& requirement(int r) const { return requirements[static_cast<std::size_t>(r)]; }
  [[nodiscard]] const ModelAgent& agent(int a) const { return agents[static_cast<std::size_t>(a)]; }
  /// The type of agent a.
  [[nodiscard]] const ModelAgentType& typeOf(int a) const { return types[static_cast<std::size_t>(agent(a).type)]; }
  /// Agent a moves on its own.
  [[nodiscard]] bool isMobile(int a) const { return typeOf(a).mobile; }
  /// Requirement r is active at layer k: layerOf(from) <= k <= layerOf(to).
  [[nodiscard]] bool activeAt(int r, int k) const {
    return layerOf(requirement(r).from) <= k && k <= layerOf(requirement(r).to);
  }
  /// Travel time [s] of agent type t from a to b on its own, rounded up; 0 if a == b;
  /// a large value if t is immobile.
  [[nodiscard]] int travelSeconds(int type, int a, int b) const;
  /// The longest travelSeconds of any mobile type between any two locations (0 without one).
  [[nodiscard]] int slowestCrossingSeconds() const;
  /// Number of agents of each type.
  [[nodiscard]] std::vector<int> agentsPerType() const;
  /// R(A,F) for a composition (type counts) of requirement r over [ts, te] seconds.
  [[nodiscard]] double reliability(int r, const std::vector<int>& counts, double ts, double te) const;
};

/// Result of building an instance.
struct ModelInstanceResult {
  std::shared_ptr<const ModelInstance> instance;  ///< null iff diagnostics has errors
  Diagnostics diagnostics;                         ///< why the mission cannot be modelled
};

/// Build the solver view of a mission (distances, compositions, rows, reliability terms, layer order,
/// horizon bound and E_max rule of docs/design/model.md).
[[nodiscard]] ModelInstanceResult buildModelInstance(std::shared_ptr<const Mission> mission,
                                                     const ModelOptions& options);

/// Complete a hand-made instance: compute compositions from rows/min/max where empty, derive
/// horizonMax and eMaxKwh if zero. Used by tests and by buildModelInstance.
[[nodiscard]] std::shared_ptr<const ModelInstance> finalizeInstance(ModelInstance instance);

}  // namespace redplan::cp
