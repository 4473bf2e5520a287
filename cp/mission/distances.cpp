// SPDX-License-Identifier: BSD-3-Clause
// Distance formulas of semantics §2 (see distances.hpp). Haversine rather than the spherical law
// of cosines upstream uses: the same great circle, but well conditioned for the short legs
// (a few km on a 1737 km sphere) that lunar missions have.
#include "cp/mission/distances.hpp"

#include "cp/mission/mission.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace redplan::cp {

namespace {
constexpr double kDegree = std::numbers::pi / 180.0;
}

double euclideanDistance(double x1, double y1, double z1, double x2, double y2, double z2) {
  return std::sqrt((x1 - x2) * (x1 - x2) + (y1 - y2) * (y1 - y2) + (z1 - z2) * (z1 - z2));
}

double greatCircleDistance(double lat1, double lon1, double lat2, double lon2, double radius) {
  const double p1 = lat1 * kDegree, p2 = lat2 * kDegree;
  const double dp = p2 - p1, dl = (lon2 - lon1) * kDegree;
  const double h = std::sin(dp / 2) * std::sin(dp / 2) +
                   std::cos(p1) * std::cos(p2) * std::sin(dl / 2) * std::sin(dl / 2);
  return 2.0 * radius * std::asin(std::min(1.0, std::sqrt(h)));
}

double legacySwappedMercatorDistance(double lat1, double lon1, double lat2, double lon2, double radius) {
  // Spherical Mercator: x = R*lambda, y = R*ln(tan(pi/4 + phi/2)). Upstream handed (lat, lon)
  // to a projection expecting (lon, lat), so lambda := latitude and phi := longitude.
  auto project = [radius](double lat, double lon, double& x, double& y) {
    x = radius * lat * kDegree;
    y = radius * std::log(std::tan(std::numbers::pi / 4 + lon * kDegree / 2));
  };
  double x1, y1, x2, y2;
  project(lat1, lon1, x1, y1);
  project(lat2, lon2, x2, y2);
  return std::hypot(x1 - x2, y1 - y2);
}

Eigen::MatrixXd distanceMatrix(const std::vector<Location>& locs, DistanceMetric metric) {
  const auto n = static_cast<Eigen::Index>(locs.size());
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = i + 1; j < n; ++j) {
      const auto &a = locs[static_cast<std::size_t>(i)], &b = locs[static_cast<std::size_t>(j)];
      double v = 0;
      switch (metric) {
        case DistanceMetric::GreatCircle:
          v = greatCircleDistance(a.latitude, a.longitude, b.latitude, b.longitude, a.radius);
          break;
        case DistanceMetric::LegacySwappedMercator:
          v = legacySwappedMercatorDistance(a.latitude, a.longitude, b.latitude, b.longitude, a.radius);
          break;
        default: v = euclideanDistance(a.x, a.y, a.z, b.x, b.y, b.z); break;
      }
      d(i, j) = d(j, i) = v;
    }
  }
  return d;
}

}  // namespace redplan::cp
