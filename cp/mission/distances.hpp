// SPDX-License-Identifier: BSD-3-Clause
// Distances between mission locations (semantics §2): Euclidean for cartesian coordinates,
// great-circle (haversine) on a body sphere for latitude/longitude, and the legacy metric
// upstream TemPl used 2015-2021 (spherical Mercator with latitude and longitude swapped), kept
// only to reproduce the paper's energy numbers.
#pragma once

#include <Eigen/Core>

#include <vector>

#include "cp/mission/mission_spec.hpp"

namespace redplan::cp {

/// Euclidean distance of two cartesian points (metres).
[[nodiscard]] double euclideanDistance(double x1, double y1, double z1, double x2, double y2, double z2);
/// Great-circle distance (haversine) between two lat/long points in degrees on a sphere of `radius` m.
[[nodiscard]] double greatCircleDistance(double lat1, double lon1, double lat2, double lon2, double radius);
/// Legacy metric: both points projected with a spherical Mercator of `radius` that is given the
/// latitude as longitude and vice versa; the planar distance of the projections. Defined only
/// for |longitude| < 90 (NaN otherwise; Mission::create rejects such locations).
[[nodiscard]] double legacySwappedMercatorDistance(double lat1, double lon1, double lat2, double lon2,
                                                   double radius);

struct Location;
/// Symmetric distance matrix (metres) of `locations` under `metric` (Auto is not allowed here:
/// resolve it first). Euclidean uses x/y/z, the others latitude/longitude on each location's radius.
[[nodiscard]] Eigen::MatrixXd distanceMatrix(const std::vector<Location>& locations, DistanceMetric metric);

}  // namespace redplan::cp
