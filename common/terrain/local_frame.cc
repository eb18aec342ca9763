#include "common/terrain/local_frame.h"

namespace terrlab::terrain {

LocalFrame::LocalFrame() : LocalFrame(GeoPoint{}) {}

LocalFrame::LocalFrame(const GeoPoint& origin)
    : origin_(origin), cartesian_(rad_to_deg(origin.lat_rad), rad_to_deg(origin.lon_rad), 0.0) {}

NorthEast LocalFrame::to_local(const GeoPoint& p) const {
  double east_m = 0.0;
  double north_m = 0.0;
  double up_m = 0.0;
  cartesian_.Forward(rad_to_deg(p.lat_rad), rad_to_deg(p.lon_rad), 0.0, east_m, north_m, up_m);
  return {north_m, east_m};
}

GeoPoint LocalFrame::to_geodetic(const NorthEast& p_ne) const {
  // Find the tangent-plane height at which the geodetic height is zero (the ellipsoid point that
  // to_local() maps to this N/E); two corrections bring it below a micrometre at 50 km.
  double up_m = 0.0;
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  double h_m = 0.0;
  for (int iteration = 0; iteration < 3; ++iteration) {
    cartesian_.Reverse(p_ne.east_m, p_ne.north_m, up_m, lat_deg, lon_deg, h_m);
    up_m -= h_m;
  }
  return {deg_to_rad(lat_deg), deg_to_rad(lon_deg)};
}

}  // namespace terrlab::terrain
