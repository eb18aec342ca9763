#include "common/core/wgs84.h"

#include <cmath>

#include <GeographicLib/Ellipsoid.hpp>

#include "common/core/rotations.h"

namespace terrlab::geo {
namespace {

const GeographicLib::Ellipsoid& ellipsoid() { return GeographicLib::Ellipsoid::WGS84(); }

// Somigliana constant k = (b γp - a γe) / (a γe) and m = ω² a² b / GM (NIMA TR8350.2 §4).
constexpr double kSomiglianaK = 0.00193185265241;
constexpr double kM = 0.00344978650684;

}  // namespace

double meridian_radius(double lat) {
  return ellipsoid().MeridionalCurvatureRadius(rad_to_deg(lat));
}

double prime_vertical_radius(double lat) {
  return ellipsoid().TransverseCurvatureRadius(rad_to_deg(lat));
}

GeoPoint offset(const GeoPoint& origin, double north_m, double east_m, double height_m) {
  const double m = meridian_radius(origin.lat_rad) + height_m;
  const double n = prime_vertical_radius(origin.lat_rad) + height_m;
  GeoPoint p;
  p.lat_rad = origin.lat_rad + north_m / m;
  p.lon_rad = wrap_pi(origin.lon_rad + east_m / (n * std::cos(origin.lat_rad)));
  return p;
}

NorthEast displacement(const GeoPoint& from, const GeoPoint& to, double height_m) {
  const double m = meridian_radius(from.lat_rad) + height_m;
  const double n = prime_vertical_radius(from.lat_rad) + height_m;
  NorthEast d;
  d.north_m = (to.lat_rad - from.lat_rad) * m;
  d.east_m = wrap_pi(to.lon_rad - from.lon_rad) * n * std::cos(from.lat_rad);
  return d;
}

double normal_gravity(double lat, double height_m) {
  const double s2 = std::sin(lat) * std::sin(lat);
  const double gamma0 =
      kGravityEquator * (1.0 + kSomiglianaK * s2) / std::sqrt(1.0 - kEccentricitySq * s2);
  const double a = kSemiMajorAxis;
  const double h = height_m;
  return gamma0 *
         (1.0 - 2.0 / a * (1.0 + kFlattening + kM - 2.0 * kFlattening * s2) * h + 3.0 * h * h / (a * a));
}

Eigen::Vector3d earth_rate_N(double lat) {
  return Eigen::Vector3d(kEarthRate * std::cos(lat), 0.0, -kEarthRate * std::sin(lat));
}

}  // namespace terrlab::geo
