#pragma once
/// nav_sim's runs as the messages a terrain_nav node receives (SensorInfo, NavSolution, BathyPing), for
/// the adapter's unit test and the nav_feeder participant alike.
#include "terrain_nav/meas.h"
#include "terrlab_msgs/bathy_ping.h"
#include "terrlab_msgs/nav_solution.h"
#include "terrlab_msgs/sensor_info.h"
#include "tests/terrain_nav/nav_sim.h"

namespace terrlab::nav::test {

/// The SensorInfo of a simulated sensor named "sim" (nav_sim's pings), generic error model.
msg::SensorInfo sensor_info_message(const SensorSim& sensor, msg::SensorType type, double rate_hz);
/// A navigation solution claiming 100 m (1 sigma) horizontally, as nav_sim's runs do.
msg::NavSolution nav_message(const Nav& n);
/// A ping in RANGE_B geometry, beams without covariance.
msg::BathyPing ping_message(const Bat& b);

}  // namespace terrlab::nav::test
