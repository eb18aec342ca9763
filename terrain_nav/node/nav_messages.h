#pragma once
/// Mapping between the terrain_nav core and the DDS contract (idl/nav_solution.idl, bathy_ping.idl,
/// sensor_info.idl in; position_fix.idl, filter_snapshot.idl out).
#include <string>

#include "terrain_nav/estimator.h"
#include "terrain_nav/meas.h"
#include "terrain_nav/terrain_navigator.h"
#include "terrlab_msgs/bathy_ping.h"
#include "terrlab_msgs/filter_snapshot.h"
#include "terrlab_msgs/nav_solution.h"
#include "terrlab_msgs/position_fix.h"
#include "terrlab_msgs/sensor_info.h"

namespace terrlab::nav {

Nav from_message(const msg::NavSolution& s);
Bat from_message(const msg::BathyPing& p);
/// Lever arm, misalignment (ZYX roll/pitch/yaw) and the generic error model. RANGE_B angles are
/// defined in B by the IDL, so R_B_S is applied only to a sensor whose beams are given in S
/// (`misaligned_beams`); the calibrated misalignment is otherwise already in the angles.
SensorModel sensor_model(const msg::SensorInfo& info, bool beams_in_sensor_frame = false);

msg::PositionFix to_message(const Fix& fix, const std::string& estimator, const std::string& source);
msg::FilterSnapshot to_message(const Snapshot& snap, const Fix& fix, const std::string& estimator,
                               const terrain::Map& map, std::size_t max_particles);

}  // namespace terrlab::nav
