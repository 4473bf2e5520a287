// SPDX-License-Identifier: BSD-3-Clause
// The immutable Mission value: pool, atomic agents, locations, timepoints, the merged
// spatio-temporal requirements, temporal and model constraints, the organisation model with the
// mission's overrides applied, and the distance / travel-time matrices.
//
// A Mission is made once by Mission::create from a MissionSpec (the file's content as written,
// names unresolved; the XML reader produces one, tests and generators build one in code).
// create() validates everything and returns either a Mission or all diagnostics; afterwards
// nothing changes it (with...() functions return modified copies). Semantics: spec/semantics.md §2.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/diagnostic.hpp"
#include "common/strong_id.hpp"
#include "cp/mission/mission_spec.hpp"
#include "orgmodel/organization_model.hpp"

namespace redplan::cp {

/// One entry of the agent pool: an atomic agent type and how many instances exist.
struct PoolEntry {
  AgentTypeId id;          ///< index in Mission::pool()
  orgmodel::Iri type;      ///< full IRI of the agent type
  std::string name;        ///< short name (SherpaTT)
  std::uint32_t count = 0; ///< number of atomic agents of this type
  bool mobile = false;     ///< supports MoveTo on its own
  SourcePos pos;           ///< where the pool entry was declared
};

/// One atomic agent (role `Type#i`).
struct Agent {
  AgentId id;                ///< index in Mission::agents()
  AgentTypeId type;          ///< its type
  std::uint32_t instance = 0;///< i in Type#i (0-based)
  std::string name;          ///< "SherpaTT#0"
  bool mobile = false;       ///< copy of the type's flag
  LocationId start;          ///< start location; invalid if no start requirement names it
  RequirementId startRequirement;  ///< the start requirement that names it (invalid if none)
  /// Whether the agent takes part at all (semantics §2: unnamed agents are not available).
  [[nodiscard]] bool available() const { return start.valid(); }
};

/// A location constant, with its coordinates resolved.
struct Location {
  LocationId id;              ///< index in Mission::locations()
  std::string name;           ///< id attribute of the file
  CoordinateKind kind = CoordinateKind::Cartesian;  ///< cartesian or lat/long
  double x = 0, y = 0, z = 0; ///< cartesian metres (kind Cartesian)
  double latitude = 0, longitude = 0;  ///< degrees (kind LatLong)
  double radius = 0;          ///< body radius in metres (kind LatLong)
  bool used = false;          ///< referenced by a requirement (or an access constraint)
  SourcePos pos;              ///< declaration
};

/// A timepoint name.
struct Timepoint {
  TimepointIndex id;  ///< index in Mission::timepoints()
  std::string name;   ///< label as written
  SourcePos pos;      ///< first use
};

/// A property bound attached to a functionality of a requirement (from min/max-property).
struct PropertyBound {
  orgmodel::Iri functionality;  ///< the functionality whose providers are constrained
  orgmodel::Iri property;       ///< data property IRI
  bool isMin = true;            ///< true: property >= value; false: property <= value
  double value = 0;             ///< bound
  SourcePos pos;                ///< the model constraint it came from
};

/// A (merged) spatio-temporal requirement s = (F_s, min/max per type) @ (l_s, [from, to]).
struct Requirement {
  RequirementId id;                          ///< index in Mission::requirements()
  LocationId location;                       ///< l_s
  TimepointIndex from;                       ///< ts
  TimepointIndex to;                         ///< te (ts < te implied)
  std::vector<orgmodel::Iri> functionalities;///< F_s, sorted, unique (incl. min-function additions)
  std::vector<PropertyBound> propertyBounds; ///< min/max-property constraints on F_s providers
  std::vector<std::uint32_t> minCount;       ///< per AgentTypeId: at least this many
  std::vector<std::uint32_t> maxCount;       ///< per AgentTypeId: at most this many (<= pool count)
  std::vector<int> fileIds;                  ///< ids of the file's requirements merged into this one
  bool start = false;                        ///< from is an earliest timepoint: names start locations
  /// A start requirement whose agents start docked as one coalition (<start-coalition/>): the
  /// verifier charges no reconfiguration when they leave together (docs/mission-format.md).
  bool startCoalition = false;
  SourcePos pos;                             ///< first merged requirement's declaration
};

/// A qualitative relation between two timepoints, resolved.
struct TemporalRelation {
  TimepointIndex lhs;        ///< left timepoint
  TemporalRelationKind kind; ///< lhs kind rhs
  TimepointIndex rhs;        ///< right timepoint
  bool implied = false;      ///< true: from a requirement interval or a duration, not the file
  SourcePos pos;             ///< where it was written (or the requirement / duration)
};

/// duration(from, to) in [min, max] seconds.
struct DurationBound {
  TimepointIndex from;          ///< start
  TimepointIndex to;            ///< end
  std::optional<Duration> min;  ///< lower bound, if given
  std::optional<Duration> max;  ///< upper bound, if given
  SourcePos pos;                ///< declaration
};

/// A model constraint (semantics §2) with its references resolved.
struct ModelConstraint {
  ModelConstraintKind kind = ModelConstraintKind::MinCard;  ///< which constraint
  orgmodel::Iri model;                ///< agent type or functionality IRI as resolved
  AgentTypeId type;                   ///< pool entry of `model` if it is an agent type of the pool
  double value = 0;                   ///< the value attribute (integer kinds hold whole numbers)
  orgmodel::Iri property;             ///< min/max-property: data property IRI
  std::vector<RequirementId> requirements;  ///< referenced (merged) requirements, sorted, unique
  std::vector<LocationId> locations;  ///< location references as written (access constraints)
  SourcePos pos;                      ///< declaration
};

/// A data-property override applied to the organisation model.
struct PropertyOverride {
  orgmodel::Iri subject;   ///< agent type IRI
  orgmodel::Iri property;  ///< data property IRI
  double value = 0;        ///< new value
  SourcePos pos;           ///< declaration
};

/// Options that change how a spec becomes a Mission.
struct MissionOptions {
  DistanceMetric metric = DistanceMetric::Auto;  ///< distance for lat/long locations
};

class Mission;
/// Result of Mission::create: a mission, or none plus errors (warnings in both cases).
struct MissionResult {
  std::shared_ptr<const Mission> mission;  ///< null iff diagnostics.hasErrors()
  Diagnostics diagnostics;                 ///< errors and warnings, in file order
};

/// The immutable mission. Obtain one from Mission::create or the XML reader.
class Mission {
 public:
  /// Validate `spec` against `model` (overrides are applied to a copy), merge requirements,
  /// place agents, compute distances. Collects every error up to the diagnostics cap.
  [[nodiscard]] static MissionResult create(const MissionSpec& spec,
                                            std::shared_ptr<const orgmodel::OrganizationModel> model,
                                            const MissionOptions& options = {});

  [[nodiscard]] const std::string& name() const { return name_; }          ///< <name>
  [[nodiscard]] const std::string& sourceFile() const { return spec_.file; }  ///< file read from
  [[nodiscard]] const MissionSpec& spec() const { return spec_; }  ///< normalised spec (writer input)
  [[nodiscard]] const MissionOptions& options() const { return options_; }  ///< creation options
  /// Organisation model with the mission's overrides applied.
  [[nodiscard]] const std::shared_ptr<const orgmodel::OrganizationModel>& model() const { return model_; }

  [[nodiscard]] const std::vector<PoolEntry>& pool() const { return pool_; }        ///< agent types
  [[nodiscard]] const PoolEntry& poolEntry(AgentTypeId t) const { return pool_.at(t.index()); }
  /// Pool index of an agent type IRI (invalid id if not in the pool).
  [[nodiscard]] AgentTypeId findType(const orgmodel::Iri& iri) const;
  [[nodiscard]] const std::vector<Agent>& agents() const { return agents_; }        ///< roles
  [[nodiscard]] const Agent& agent(AgentId a) const { return agents_.at(a.index()); }
  [[nodiscard]] std::size_t mobileAgentCount() const;    ///< agents of mobile types
  [[nodiscard]] std::size_t immobileAgentCount() const;  ///< agents of immobile types

  [[nodiscard]] const std::vector<Location>& locations() const { return locations_; }  ///< all declared
  [[nodiscard]] const Location& location(LocationId l) const { return locations_.at(l.index()); }
  [[nodiscard]] LocationId findLocation(const std::string& name) const;  ///< invalid if unknown
  [[nodiscard]] std::vector<LocationId> usedLocations() const;  ///< referenced ones, in id order

  [[nodiscard]] const std::vector<Timepoint>& timepoints() const { return timepoints_; }
  [[nodiscard]] const Timepoint& timepoint(TimepointIndex t) const { return timepoints_.at(t.index()); }
  [[nodiscard]] TimepointIndex findTimepoint(const std::string& name) const;  ///< invalid if unknown

  [[nodiscard]] const std::vector<Requirement>& requirements() const { return requirements_; }
  [[nodiscard]] const Requirement& requirement(RequirementId r) const { return requirements_.at(r.index()); }
  /// The merged requirement a file requirement id ended up in (invalid if unknown / inactive).
  [[nodiscard]] RequirementId requirementOfFileId(int fileId) const;

  /// Qualitative relations: the file's, plus implied from < to of requirements and durations.
  [[nodiscard]] const std::vector<TemporalRelation>& temporalRelations() const { return relations_; }
  [[nodiscard]] const std::vector<DurationBound>& durations() const { return durations_; }
  [[nodiscard]] const std::vector<ModelConstraint>& modelConstraints() const { return modelConstraints_; }
  [[nodiscard]] const std::vector<PropertyOverride>& overrides() const { return overrides_; }

  /// Distance metric actually used (Auto resolved: Euclidean or GreatCircle).
  [[nodiscard]] DistanceMetric metric() const { return metric_; }
  /// Distance between two locations under metric().
  [[nodiscard]] Distance distance(LocationId from, LocationId to) const {
    return Distance(distances_(from.value, to.value));
  }
  /// Travel time of an agent type moving on its own: distance / nominal velocity;
  /// +infinity for a type with velocity 0 (immobile) unless from == to.
  [[nodiscard]] Duration travelTime(AgentTypeId type, LocationId from, LocationId to) const {
    return Duration(travelTimes_.at(type.index())(from.value, to.value));
  }
  /// Nominal velocity (m/s) of a type after overrides (0 if the model gives none).
  [[nodiscard]] double velocity(AgentTypeId type) const { return velocities_.at(type.index()); }
  [[nodiscard]] const Eigen::MatrixXd& distanceMatrix() const { return distances_; }  ///< metres

  /// Copy with a different pool count for one type (agents and requirement maxima re-derived).
  [[nodiscard]] MissionResult withPoolCount(const orgmodel::Iri& type, std::uint32_t count) const;
  /// Copy computed with another distance metric.
  [[nodiscard]] MissionResult withMetric(DistanceMetric metric) const;

  /// Same content (spec, options and model IRI) — what read->write->read must preserve.
  [[nodiscard]] bool sameContent(const Mission& other) const;

 private:
  Mission() = default;
  friend class MissionBuilder;  // the validating builder (mission_builder.hpp) fills the fields once

  std::string name_;
  MissionSpec spec_;
  MissionOptions options_;
  std::shared_ptr<const orgmodel::OrganizationModel> model_;
  std::shared_ptr<const orgmodel::OrganizationModel> baseModel_;  // before overrides, for with...()
  std::vector<PoolEntry> pool_;
  std::vector<Agent> agents_;
  std::vector<Location> locations_;
  std::vector<Timepoint> timepoints_;
  std::vector<Requirement> requirements_;
  std::vector<TemporalRelation> relations_;
  std::vector<DurationBound> durations_;
  std::vector<ModelConstraint> modelConstraints_;
  std::vector<PropertyOverride> overrides_;
  DistanceMetric metric_ = DistanceMetric::Auto;
  Eigen::MatrixXd distances_;
  std::vector<Eigen::MatrixXd> travelTimes_;
  std::vector<double> velocities_;
};

/// Printable name of a model constraint kind as written in XML ("min-distinct").
[[nodiscard]] const char* toString(ModelConstraintKind kind);
/// Printable name of a relation as written in XML ("lessThan").
[[nodiscard]] const char* toString(TemporalRelationKind kind);
/// Printable / CLI name of a metric ("great-circle", "legacy-swapped-mercator").
[[nodiscard]] const char* toString(DistanceMetric metric);
/// Parse a CLI metric name (auto, cartesian, great-circle, legacy-swapped-mercator).
[[nodiscard]] std::optional<DistanceMetric> parseDistanceMetric(const std::string& name);

}  // namespace redplan::cp
