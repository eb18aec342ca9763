#pragma once
/// Checks of samples from the wire: a NaN, an infinity, an out-of-range enum or a sequence over its bound
/// is refused with a reason, never passed to an algorithm. std::nullopt means the sample is valid.
#include <optional>
#include <string>

#include "terrlab_msgs/bathy_ping.h"
#include "terrlab_msgs/clock.h"
#include "terrlab_msgs/filter_snapshot.h"
#include "terrlab_msgs/nav_solution.h"
#include "terrlab_msgs/participant_status.h"
#include "terrlab_msgs/position_fix.h"
#include "terrlab_msgs/scenario_config.h"
#include "terrlab_msgs/sensor_info.h"
#include "terrlab_msgs/vehicle_truth.h"

namespace terrlab::dds {

/// Upper bound on beams per ping (the IDL bound of BathyPing.beams).
inline constexpr std::size_t kMaxBeams = 4096;

std::optional<std::string> validate(const msg::VehicleTruth& s);
std::optional<std::string> validate(const msg::NavSolution& s);
std::optional<std::string> validate(const msg::BathyPing& s);
std::optional<std::string> validate(const msg::SensorInfo& s);
std::optional<std::string> validate(const msg::PositionFix& s);
std::optional<std::string> validate(const msg::FilterSnapshot& s);
std::optional<std::string> validate(const msg::ClockStep& s);
std::optional<std::string> validate(const msg::ClockAck& s);
std::optional<std::string> validate(const msg::ParticipantStatus& s);
std::optional<std::string> validate(const msg::ScenarioConfig& s);

}  // namespace terrlab::dds
