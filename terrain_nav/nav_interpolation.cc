#include "terrain_nav/nav_interpolation.h"

namespace terrlab::nav {

Nav interpolate(const Nav& a, const Nav& b, double u, std::int64_t stamp_ns) {
  Nav n = u < 0.5 ? a : b;
  n.stamp_ns = stamp_ns;
  n.lat_rad = lerp(a.lat_rad, b.lat_rad, u);
  n.lon_rad = lerp_longitude(a.lon_rad, b.lon_rad, u);
  n.depth_m = lerp(a.depth_m, b.depth_m, u);
  n.attitude = lerp_euler(a.attitude, b.attitude, u);
  return n;
}

}  // namespace terrlab::nav
