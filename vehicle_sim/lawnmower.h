#pragma once

/// Lawnmower (boustrophedon) survey pattern: `legs` parallel legs of `leg_length_m`, `spacing_m`
/// apart, the first leg from the first corner along `heading_rad`, the following ones stepping to
/// starboard (or port) of it, alternating direction.

#include <vector>

#include "common/core/geo_point.h"

namespace terrlab::vehicle {

/// A horizontal point in the terrain frame [m].
using Waypoint = geo::NorthEast;

struct LawnmowerPattern {
  Waypoint first_corner;
  double heading_rad = 0;
  double leg_length_m = 400;
  double spacing_m = 50;
  int legs = 4;
  bool to_starboard = true;
};

/// The waypoints of the pattern: for each leg its start and its end (2 * legs points).
std::vector<Waypoint> lawnmower_waypoints(const LawnmowerPattern& pattern);

}  // namespace terrlab::vehicle
