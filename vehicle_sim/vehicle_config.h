#pragma once

/// The scenario's `vehicle:` section (DESIGN.md §7), for example
///
///   vehicle:
///     model: remus100                                   # vehicles/<model>.yaml, or file: my_auv.yaml
///     start: {north_m: 0, east_m: 0, depth_m: 20}       # from the terrain centre, or lat_deg/lon_deg
///     guidance: {steer_on: nav, altitude_m: 20, lawnmower: {leg_length_m: 800, spacing_m: 100, legs: 6}}
///     current: {north_mps: 0.1}                         # or profile: [{depth_m, north_mps, east_mps}, ...]
///
/// or, instead of the dynamics, the true motion read from files (trajectory_file.h; guidance must be empty):
///
///   vehicle: {trajectory: {position_csv: nav_pos.csv, attitude_csv: nav_att.csv}}
///
/// Every key with its type, default, unit, range and meaning: `terrlab scenario keys vehicle` (declared once
/// in vehicle_keys.cc; read_vehicle_config reads only those). Relative file names are relative to the YAML file
/// they are read from.
///
/// Without waypoints or lawnmower the vehicle holds its start heading.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "common/config/config.h"
#include "vehicle_sim/lawnmower.h"
#include "vehicle_sim/ocean_current.h"

namespace terrlab::vehicle {

enum class SteerOn { kNav, kTruth };

struct StartConfig {
  std::optional<double> lat_deg, lon_deg;    ///< geodetic start, or
  std::optional<double> north_m, east_m;     ///< offset from the terrain centre (default 0, 0)
  double depth_m = 10;
  double heading_deg = 0;
  double speed_mps = 1.5;
  std::string where;  ///< "file:line" of the section, for errors found against the terrain
};

struct GuidanceConfig {
  SteerOn steer_on = SteerOn::kNav;
  std::optional<double> depth_m;
  std::optional<double> altitude_m;
  double speed_mps = 1.5;
  std::vector<Waypoint> waypoints;  ///< from the terrain centre
  std::optional<LawnmowerPattern> lawnmower;  ///< its first corner from the terrain centre
  double lookahead_m = 10;
  double acceptance_radius_m = 10;
  double integral_gain = 0.0;
  double altimeter_noise_std_m = 0.0;
  double altitude_filter_s = 2.0;
};

struct CurrentConfig {
  double north_mps = 0, east_mps = 0;
  std::vector<CurrentNode> profile;  ///< when given, replaces the constant
  OceanCurrent make() const { return profile.empty() ? OceanCurrent(north_mps, east_mps) : OceanCurrent(profile); }
};

/// `vehicle.trajectory`: the truth read from files (TerrLab's simulator 2, trajectory_file.h).
struct TrajectoryFiles {
  std::filesystem::path position_csv;  ///< absolute
  std::filesystem::path attitude_csv;  ///< absolute
  std::optional<double> start_time_s;  ///< trajectory time of simulation time 0 (default: where both files begin)
  double max_gap_s = 5.0;
  std::string where;                   ///< "file:line" of the section, for errors found reading the files
};

struct VehicleConfig {
  std::string model = "remus100";
  std::string model_where;  ///< "file:line: key 'vehicle.model'", for vehicle_file() errors
  std::optional<std::filesystem::path> file;  ///< absolute
  StartConfig start;
  GuidanceConfig guidance;
  CurrentConfig current;
  double rate_hz = 100;
  std::optional<TrajectoryFiles> trajectory;  ///< set: no dynamics, the truth comes from the files

  /// Dynamics period [ns] (1e9 / rate_hz, validated to be whole).
  std::int64_t period_ns() const;
};

/// Reads and validates `vehicle:` (unknown keys, wrong types, bad values: config::Error naming the
/// key and FILE:LINE). The vehicle file itself is read by the caller (vehicle_file()).
VehicleConfig read_vehicle_config(terrlab::config::Section vehicle);

/// The vehicle file of the config: `file` when given, else <dir>/<model>.yaml in the first of
/// $TERRLAB_VEHICLE_DIR, `beside_dir`/vehicles (the executable's folder) and the source tree that has it.
/// Throws config::Error (naming `model`) when none does.
std::filesystem::path vehicle_file(const VehicleConfig& config, const std::filesystem::path& beside_dir = {});

}  // namespace terrlab::vehicle
