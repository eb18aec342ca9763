#pragma once
/// Every recorded sample of a TerrLab topic in record.mcap, in file order, with its topic; channels that are
/// not TerrLab topics are skipped. The one walk over a recording that evaluation and the report data share.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "common/dds/topics.h"
#include "common/mcap/reader.h"
#include "scenarios/runner/evaluation.h"
#include "terrlab_msgs/bathy_ping.h"
#include "terrlab_msgs/nav_solution.h"
#include "terrlab_msgs/position_fix.h"
#include "terrlab_msgs/sensor_info.h"
#include "terrlab_msgs/vehicle_truth.h"

namespace terrlab::runner {

/// Throws what mcap::Reader throws (naming the file).
void for_each_recorded_sample(const std::filesystem::path& record,
                              const std::function<void(const dds::TopicInfo&, const mcap::Message&)>& fn);

/// What the evaluation (CSV files, metrics, the PCRB) needs of a recording, decoded in one walk.
struct RecordedRun {
  std::vector<msg::VehicleTruth> truth;
  std::vector<msg::NavSolution> nav;
  std::map<std::string, std::vector<msg::PositionFix>> fixes;  ///< by estimator
  std::vector<msg::BathyPing> pings;
  std::vector<msg::SensorInfo> sensor_info;
  std::map<std::string, uint64_t> messages;                    ///< samples per topic
};
RecordedRun read_recorded_run(const std::filesystem::path& record);

/// The truth track and an estimator's fixes as the evaluation compares them.
std::vector<eval::TruthSample> truth_series(const std::vector<msg::VehicleTruth>& truth);
std::vector<eval::EstimateSample> estimate_samples(const std::vector<msg::PositionFix>& fixes);

}  // namespace terrlab::runner
