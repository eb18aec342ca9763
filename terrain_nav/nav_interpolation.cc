#include "terrain_nav/nav_interpolation.h"

namespace terrlab::nav {

Nav interpolate(const Nav& a, const Nav& b, double u, std::int64_t stamp_ns) {
  Nav n = u < 0.5 ? a : b;
  n.stamp_ns = stamp_ns;
  set_position_between(n, a, b, u);
  n.attitude = lerp_euler(a.attitude, b.attitude, u);
  return n;
}

}  // namespace terrlab::nav
