#pragma once
/// The two horizontal position types every TerrLab component shares: a geodetic point and a north/east
/// position (or displacement) in a local level frame. Plain values; the conversions live in wgs84.h (the
/// small-displacement chart) and common/terrain/local_frame.h (a terrain's tangent plane).

namespace terrlab::geo {

/// A geodetic position on the WGS84 ellipsoid, angles in radians (lon in (-π, π]).
struct GeoPoint {
  double lat_rad = 0.0;
  double lon_rad = 0.0;
};

/// A horizontal position or displacement in a local level frame: metres north and east.
struct NorthEast {
  double north_m = 0.0;
  double east_m = 0.0;
};

}  // namespace terrlab::geo
