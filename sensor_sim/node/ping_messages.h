#pragma once

/// Mapping between the sensor_sim core types and the DDS contract (BathyPing, SensorInfo, VehicleTruth).

#include "sensor_sim/sensor_config.h"
#include "sensor_sim/sensor_simulator.h"
#include "sensor_sim/truth_track.h"
#include "terrlab_msgs/bathy_ping.h"
#include "terrlab_msgs/sensor_info.h"
#include "terrlab_msgs/vehicle_truth.h"

namespace terrlab::sensor {

msg::BathyPing to_message(const SimPing& ping, const std::string& sensor);
msg::SensorInfo to_message(const SensorConfig& config);
TruthSample from_message(const msg::VehicleTruth& truth);

}  // namespace terrlab::sensor
