#pragma once

/// Mapping between the sensor_sim core types and the DDS contract (BathyPing, SensorInfo; the truth comes
/// in through common/node/truth_message.h).

#include "sensor_sim/sensor_config.h"
#include "sensor_sim/sensor_simulator.h"
#include "terrlab_msgs/bathy_ping.h"
#include "terrlab_msgs/sensor_info.h"

namespace terrlab::sensor {

msg::BathyPing to_message(const SimPing& ping, const std::string& sensor);
msg::SensorInfo to_message(const SensorConfig& config);

}  // namespace terrlab::sensor
