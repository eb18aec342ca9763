#pragma once

/// Where a planned path crosses land: the true terrain above the datum (depth < 0), as a survey's
/// land becomes with `terrain.truth.nodata: land`. Guidance does not plan around land; this is what
/// the vehicle_sim node warns about before the run (the hull would hit the coast).

#include <cstddef>
#include <vector>

#include "common/terrain/grid.h"
#include "vehicle_sim/lawnmower.h"
#include "vehicle_sim/vehicle_config.h"

namespace terrlab::vehicle {

/// The path guidance follows, in the terrain frame (north/east from the frame origin): the waypoints or
/// the lawnmower's, from the terrain centre (what VehicleSimulator steers along). Empty without either.
std::vector<Waypoint> guidance_path(const GuidanceConfig& guidance, const Waypoint& terrain_centre);

/// The whole planned track: the start position (vehicle.start) and then guidance_path.
std::vector<Waypoint> planned_track(const VehicleConfig& config, const terrain::Grid& truth);

/// The first land point of one leg of the path.
struct LandCrossing {
  std::size_t leg = 0;  ///< leg i goes from path[i] to path[i + 1]
  Waypoint at;          ///< first sampled point of the leg over land (terrain frame)
  double depth_m = 0;   ///< the terrain's depth there (negative: height above the datum)
};

/// Samples each leg of `path` every half node spacing against the grid's nearest node and returns
/// the first land point of every leg that has one (legs in order). Points outside the grid are not
/// land. A path of fewer than two points has no legs.
std::vector<LandCrossing> find_land_crossings(const std::vector<Waypoint>& path, const terrain::Grid& truth);

}  // namespace terrlab::vehicle
