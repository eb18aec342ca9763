#pragma once

#include <GeographicLib/LocalCartesian.hpp>

#include "common/core/geo_point.h"

namespace terrlab::terrain {

/// A geodetic position (common/core/geo_point.h).
using geo::GeoPoint;
/// A horizontal position in a LocalFrame: metres north and east of the frame origin.
using geo::NorthEast;

/// The local level N/E frame of a terrain (x north, y east, z down) at a geodetic origin.
///
/// Built on GeographicLib::LocalCartesian (WGS84 tangent plane at the origin). to_local() drops
/// the vertical component; to_geodetic() returns the point of the ellipsoid (height 0) whose
/// tangent-plane projection is the given N/E, so the two are inverse to sub-millimetre within
/// tens of kilometres. The N axis is true north at the origin only: it turns by about
/// distance/R * sin(lat) away from it (0.05 deg at 5 km), which callers working in a vehicle-local
/// frame far from the origin must account for.
class LocalFrame {
 public:
  LocalFrame();
  explicit LocalFrame(const GeoPoint& origin);

  const GeoPoint& origin() const { return origin_; }
  NorthEast to_local(const GeoPoint& p) const;
  GeoPoint to_geodetic(const NorthEast& p_ne) const;

 private:
  GeoPoint origin_;
  GeographicLib::LocalCartesian cartesian_;
};

/// Degrees to radians and back, for the CLI/YAML edge.
constexpr double deg_to_rad(double deg) { return deg * 0.017453292519943295; }
constexpr double rad_to_deg(double rad) { return rad * 57.29577951308232; }

}  // namespace terrlab::terrain
