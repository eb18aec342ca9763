#pragma once
/// sensor_sim's node adapter (common/node/node_main.h): the simulated bathymetric sensors, by beam-cone ray
/// tracing against the TRUE terrain (DESIGN.md §2).
///
/// Each step it appends the VehicleTruth samples released to it (stamped <= t_{k-1}) to the truth track,
/// then for every simulated sensor writes the pings stamped j / rate_hz in (previous latest truth stamp,
/// latest truth stamp], each at the truth interpolated at its exact stamp, all sensors' pings of the step in
/// (stamp, sensor) order; SensorInfo of every simulated sensor once at step 0.
///
/// --config FILE.yaml: `scenario:`, `terrain:` (terrain_config.h) and `sensors:` (sensor_config.h).
/// No metrics file (the run's metrics count the pings from the recording).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/core/sim_time.h"
#include "common/dds/step_context.h"
#include "common/node/node_file.h"
#include "common/node/ports.h"
#include "common/terrain/grid.h"
#include "sensor_sim/sensor_config.h"
#include "sensor_sim/sensor_simulator.h"
#include "sensor_sim/terrain_tracer.h"
#include "sensor_sim/truth_track.h"
#include "terrlab_msgs/bathy_ping.h"
#include "terrlab_msgs/sensor_info.h"
#include "terrlab_msgs/vehicle_truth.h"

namespace terrlab::sensor {

class SensorAdapter {
 public:
  static constexpr const char* kRole = "sensor_sim";
  static constexpr const char* kAbout =
      "TerrLab sensor_sim: bathymetric sensors by beam-cone ray tracing against the true terrain";

  struct Config {
    std::shared_ptr<const terrain::Grid> truth;
    std::vector<SensorConfig> sensors;  ///< only the simulated ones are run
    std::uint64_t seed = 1;
  };
  using Inputs = node::Inputs<msg::VehicleTruth>;
  using Outputs = node::Outputs<msg::BathyPing, msg::SensorInfo>;

  /// Reads the sections and builds the true terrain (throws config::Error naming key and file:line).
  static Config read_config(node::NodeFile& file);
  /// Builds the tracer and one simulator per simulated sensor.
  SensorAdapter(Config config, const std::string& name);

  void step(const dds::StepContext& step, const Inputs& in, Outputs& out);
  /// Logs the pings written; no metrics (null).
  nlohmann::ordered_json finish();

  std::uint64_t pings() const { return pings_; }

 private:
  Config config_;
  std::string name_;
  std::shared_ptr<const TerrainTracer> tracer_;
  std::vector<std::unique_ptr<SensorSimulator>> sims_;
  TruthTrack track_;
  std::vector<SimTime> done_;  ///< per simulator: pings up to this stamp are written
  std::uint64_t pings_ = 0;
};

}  // namespace terrlab::sensor
