// SPDX-License-Identifier: BSD-3-Clause
// MissionSpec: a mission as written (names, not ids; nothing resolved or merged), the common
// input of Mission::create. The XML reader fills it (legacy formats already normalised, each with
// a warning), the writer prints it, tests and generators build one in code. Every element keeps
// its source position so that validation can point at it.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/diagnostic.hpp"

namespace redplan::cp {

/// How a location's coordinates are given.
enum class CoordinateKind { Cartesian, LatLong };

/// How distances between locations are computed (semantics §2).
enum class DistanceMetric {
  Auto,                   ///< Euclidean for cartesian missions, great-circle for lat/long ones
  Euclidean,              ///< cartesian x/y/z (only for cartesian locations)
  GreatCircle,            ///< haversine on the body radius (lat/long)
  LegacySwappedMercator,  ///< upstream 2015-2021: spherical Mercator fed (lat, lon) swapped
};

/// Qualitative point relations of the XML (`lval kind rval`).
enum class TemporalRelationKind { Less, LessOrEqual, Equal, GreaterOrEqual, Greater, Distinct, Universal };

/// Model constraint kinds of templ-solver.md §7.2 / semantics §2.
enum class ModelConstraintKind {
  MinCard, MaxCard, AllDistinct, MinDistinct, MaxDistinct, AllEqual, MinEqual, MaxEqual,
  MinFunction, MaxFunction, MinProperty, MaxProperty, MinAccess, MaxAccess,
};

/// Body radii used by the mission format (metres).
inline constexpr double kMoonRadius = 1737.1e3;
inline constexpr double kEarthRadius = 6371.0e3;

/// The raw content of a mission file.
struct MissionSpec {
  struct PoolItem {
    std::string model;      ///< agent type IRI as written
    std::int64_t count = 0; ///< maxCardinality (may be negative in bad input)
    SourcePos pos;
  };
  struct Override {
    std::string subject, property;  ///< IRIs as written
    double value = 0;
    SourcePos pos;
  };
  struct LocationItem {
    std::string name;
    CoordinateKind kind = CoordinateKind::Cartesian;
    double x = 0, y = 0, z = 0;
    double latitude = 0, longitude = 0;
    std::string radiusName;  ///< "moon", "earth" (kind LatLong)
    SourcePos pos;
  };
  struct ResourceItem {
    std::string model;               ///< agent type or functionality IRI as written
    std::int64_t minCount = 0;       ///< minCardinality
    std::optional<std::int64_t> maxCount;  ///< maxCardinality, if given
    SourcePos pos;
  };
  struct RequirementItem {
    int id = -1;                 ///< file id (assigned by the reader for legacy files)
    bool active = true;          ///< active="false" drops it
    std::string location;        ///< location name
    std::string from, to;        ///< timepoint names
    std::vector<ResourceItem> resources;  ///< agent types and functionalities
    /// <start-coalition/>: the agents this start requirement names start docked as one coalition
    /// (a group that arrived together and has not split), so leaving together costs no rho.
    bool startCoalition = false;
    SourcePos pos, locationPos, fromPos, toPos, startCoalitionPos;
  };
  struct RelationItem {
    std::string lhs, rhs;
    TemporalRelationKind kind = TemporalRelationKind::Less;
    SourcePos pos;
  };
  struct DurationItem {
    std::string from, to;
    std::optional<double> min, max;  ///< seconds
    SourcePos pos;
  };
  struct ModelConstraintItem {
    ModelConstraintKind kind = ModelConstraintKind::MinCard;
    std::string model;
    double value = 0;
    bool hasValue = false;
    std::string property;                  ///< min/max-property only
    std::vector<std::string> references;   ///< requirement ids or location names, as written
    SourcePos pos;
  };

  std::string file;                 ///< path the spec was read from (for diagnostics)
  std::string name, description;    ///< informative
  std::string organizationModel;    ///< <organization_model> IRI (may be empty)
  SourcePos organizationModelPos;
  std::vector<PoolItem> pool;
  std::vector<Override> overrides;
  std::vector<LocationItem> locations;
  std::vector<RequirementItem> requirements;
  std::vector<RelationItem> relations;
  std::vector<DurationItem> durations;
  std::vector<ModelConstraintItem> modelConstraints;

  /// Field-wise equality ignoring source positions and the file name.
  [[nodiscard]] bool sameContent(const MissionSpec& other) const;
};

}  // namespace redplan::cp
