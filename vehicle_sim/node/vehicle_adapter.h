#pragma once
/// vehicle_sim's node adapter (common/node/node_main.h): the true motion of the vehicle, in one of two modes.
/// - Dynamics (TerrLab's first simulator): VehicleSimulator at the dynamics rate, steering on NavSolution
///   (subscribed only then) or on truth (`vehicle.guidance.steer_on`). Step 0 publishes the initial state;
///   step k every dynamics sample in (t_{k-1}, t_k], each exactly stamped.
/// - Trajectory (the second simulator, `vehicle.trajectory`): the files' truth at the dynamics rate, from
///   t = 0 to the end of the files; nothing steers.
///
/// --config FILE.yaml: `vehicle:` (vehicle_config.h), `terrain:` (common/terrain/terrain_config.h) and
/// `scenario:`. Metrics: {"vehicle": {seabed_contacts, path_finished, path_legs_over_land, cross_track}}.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/dds/step_context.h"
#include "common/node/node_file.h"
#include "common/node/ports.h"
#include "common/terrain/grid.h"
#include "terrlab_msgs/nav_solution.h"
#include "terrlab_msgs/vehicle_truth.h"
#include "vehicle_sim/land_crossing.h"
#include "vehicle_sim/trajectory_file.h"
#include "vehicle_sim/vehicle_config.h"
#include "vehicle_sim/vehicle_params.h"
#include "vehicle_sim/vehicle_simulator.h"

namespace terrlab::vehicle {

class VehicleAdapter {
 public:
  static constexpr const char* kRole = "vehicle_sim";
  static constexpr const char* kAbout = "TerrLab vehicle_sim: AUV dynamics, autopilot and guidance";

  struct Config {
    VehicleConfig vehicle;
    std::shared_ptr<const terrain::Grid> truth;
    std::uint64_t seed = 1;
    double duration_s = 0.0;
    std::optional<VehicleParams> params;  ///< the vehicle file (dynamics mode only)
    std::filesystem::path params_file;    ///< where it came from (for the log)
  };
  using Inputs = node::Inputs<msg::NavSolution>;
  using Outputs = node::Outputs<msg::VehicleTruth>;

  /// Reads the sections, checks that the dynamics period divides the macro step, builds the true terrain
  /// and reads the vehicle file (throws config::Error naming key and file:line).
  static Config read_config(node::NodeFile& file);
  /// Builds the simulator, or reads the trajectory files (their errors become config::Error).
  VehicleAdapter(Config config, const std::string& name);

  /// NavSolution only when the dynamics steer on it.
  bool subscribes(std::size_t input) const { return input == 0 && sim_ && sim_->steers_on_nav(); }
  void step(const dds::StepContext& step, const Inputs& in, Outputs& out);
  /// Logs the cross-track statistics of the true track and returns the metrics.
  nlohmann::ordered_json finish();

 private:
  void step_trajectory(const dds::StepContext& step, Outputs& out);
  void step_dynamics(const dds::StepContext& step, const Inputs& in, Outputs& out);

  Config config_;
  std::string name_;
  std::unique_ptr<VehicleSimulator> sim_;        ///< dynamics mode
  std::unique_ptr<TrueTrajectory> trajectory_;   ///< trajectory mode
  std::vector<LandCrossing> land_crossings_;
  SimTime next_{0};  ///< trajectory mode: the next sample's stamp
  bool warned_no_nav_ = false;
  int contacts_logged_ = 0;
};

}  // namespace terrlab::vehicle
