#include "vehicle_sim/lawnmower.h"

#include <cmath>

namespace terrlab::vehicle {

std::vector<Waypoint> lawnmower_waypoints(const LawnmowerPattern& p) {
  const double dn = std::cos(p.heading_rad), de = std::sin(p.heading_rad);
  // Starboard of the first leg's direction is (-sin, cos) in (north, east).
  const double side = p.to_starboard ? 1.0 : -1.0;
  const double sn = -de * side, se = dn * side;
  std::vector<Waypoint> out;
  out.reserve(2 * static_cast<std::size_t>(p.legs));
  for (int i = 0; i < p.legs; ++i) {
    const Waypoint a{p.first_corner.north_m + i * p.spacing_m * sn, p.first_corner.east_m + i * p.spacing_m * se};
    const Waypoint b{a.north_m + p.leg_length_m * dn, a.east_m + p.leg_length_m * de};
    if (i % 2 == 0) {
      out.push_back(a);
      out.push_back(b);
    } else {
      out.push_back(b);
      out.push_back(a);
    }
  }
  return out;
}

}  // namespace terrlab::vehicle
