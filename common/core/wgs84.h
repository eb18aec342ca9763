#pragma once

/// WGS84 ellipsoid geodesy for TerrLab: radii of curvature, small north/east displacements to and
/// from latitude/longitude, normal gravity and the Earth rate. Angles in radians, lengths in metres.
///
/// The small-displacement convention (used by every TerrLab component, so they agree to the bit):
/// with M and N the meridian and prime-vertical radii at the ORIGIN latitude and h a height above
/// the ellipsoid (for a vehicle at depth d, h = -d),
///   dlat = north / (M + h),   dlon = east / ((N + h) cos lat).
/// It is a local chart, exact as a round trip (to the resolution of a double lat/lon, a few nm).
/// Against the true geodesic it errs by about d² tan(lat) / R for an offset of length d (it ignores
/// the convergence of the meridians and the change of the radii over the offset): under 1 mm per
/// 100 m up to 45° latitude, growing with tan(lat), so keep offsets short up north; it is not valid
/// at the poles.

#include <Eigen/Core>

#include "common/core/geo_point.h"

namespace terrlab::geo {

inline constexpr double kSemiMajorAxis = 6378137.0;              ///< a [m]
inline constexpr double kFlattening = 1.0 / 298.257223563;       ///< f
inline constexpr double kSemiMinorAxis = kSemiMajorAxis * (1.0 - kFlattening);  ///< b [m]
inline constexpr double kEccentricitySq = kFlattening * (2.0 - kFlattening);    ///< e²
inline constexpr double kGM = 3.986004418e14;                    ///< [m³/s²]
inline constexpr double kEarthRate = 7.292115e-5;                ///< ω_ie [rad/s]
inline constexpr double kGravityEquator = 9.7803253359;          ///< γ_e [m/s²]
inline constexpr double kGravityPole = 9.8321849378;             ///< γ_p [m/s²]

/// Meridian radius of curvature M(lat) [m] (GeographicLib, WGS84).
double meridian_radius(double lat);
/// Prime-vertical (transverse) radius of curvature N(lat) [m] (GeographicLib, WGS84).
double prime_vertical_radius(double lat);

/// The point `north_m`, `east_m` from `origin` (TerrLab convention above), at height `height_m`.
GeoPoint offset(const GeoPoint& origin, double north_m, double east_m, double height_m = 0.0);
/// The displacement from `from` to `to` (TerrLab convention, radii at `from`); the exact inverse
/// of offset(). Longitude differences are wrapped, so it works across the antimeridian.
NorthEast displacement(const GeoPoint& from, const GeoPoint& to, double height_m = 0.0);

/// WGS84 normal gravity magnitude [m/s²] at latitude `lat` and ellipsoidal height `height_m`:
/// Somigliana's closed formula on the ellipsoid with the second-order free-air height correction
/// (NIMA TR8350.2, eqs. 4-1 and 4-3); for depth use height_m = -depth. Exact on the ellipsoid;
/// within 2e-6 m/s² (0.2 mGal) of the exact normal field (GeographicLib::NormalGravity) for
/// |height_m| <= 6 km.
double normal_gravity(double lat, double height_m = 0.0);

/// Earth rotation rate resolved in N at latitude `lat`: ω [cos lat, 0, -sin lat] [rad/s].
Eigen::Vector3d earth_rate_N(double lat);

}  // namespace terrlab::geo
