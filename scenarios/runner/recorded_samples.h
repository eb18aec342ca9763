#pragma once
/// What the evaluation needs of record.mcap, decoded in one walk (dds::for_each_recorded_sample).
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "common/dds/recording_walk.h"
#include "scenarios/runner/evaluation.h"
#include "terrlab_msgs/bathy_ping.h"
#include "terrlab_msgs/nav_solution.h"
#include "terrlab_msgs/position_fix.h"
#include "terrlab_msgs/sensor_info.h"
#include "terrlab_msgs/vehicle_truth.h"

namespace terrlab::runner {

/// What the evaluation (CSV files, metrics, the PCRB) needs of a recording, decoded in one walk.
struct RecordedRun {
  std::vector<msg::VehicleTruth> truth;
  std::vector<msg::NavSolution> nav;
  std::map<std::string, std::vector<msg::PositionFix>> fixes;  ///< by estimator
  std::vector<msg::BathyPing> pings;
  std::vector<msg::SensorInfo> sensor_info;
  std::map<std::string, uint64_t> messages;                    ///< samples per topic
};
/// Throws what dds::for_each_recorded_sample throws (naming the file).
RecordedRun read_recorded_run(const std::filesystem::path& record);

/// The truth track, an estimator's fixes and the navigation solution as the evaluation compares them.
std::vector<TruthSample> truth_series(const std::vector<msg::VehicleTruth>& truth);
std::vector<eval::EstimateSample> estimate_samples(const std::vector<msg::PositionFix>& fixes);
std::vector<eval::EstimateSample> estimate_samples(const std::vector<msg::NavSolution>& nav);

}  // namespace terrlab::runner
