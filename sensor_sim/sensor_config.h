#pragma once

/// The scenario's `sensors:` list (DESIGN.md §7): one entry per bathymetric sensor, for example
///
///   sensors:
///     - {name: dvl, type: dvl, rate_hz: 5, lever_arm_m: [0.3, 0, 0.2], error: {range_std_pct: 0.5}}
///     - {name: mbes, type: multibeam, beam_count: 256, swath_deg: 120, rays_per_beam: 16,
///        svp: {depth_m: [0, 50, 200], speed_mps: [1500, 1490, 1485]}, error: {model: hare1995}}
///
/// Every key with its type, default, unit, range and meaning: `terrlab scenario keys sensors` (declared once
/// in sensor_keys.cc; read_sensors_config reads only those). A sensor with `source: external` is published by
/// a lockstep participant terrlab does not start (docs/DDS_CONTRACT.md, "Connecting real equipment").
///
/// The sensor frame S is B rotated by R_B_S: with no misalignment, S = B (x forward, y starboard,
/// z down) and a zenith of 0 looks straight down.

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/config/config.h"

namespace terrlab::sensor {

enum class SensorType { kAltimeter, kSingleBeam, kDvl, kMultibeam };
enum class SensorSource { kSimulated, kReplay, kExternal };
enum class OutputGeometry { kRangeB, kVectorBm };
enum class Detection { kClosest, kCentreOfGravity };
enum class BeamSpacing { kEquiangular, kEquidistant };
enum class ErrorModelKind { kGeneric, kHare1995 };

const char* to_string(SensorType type);
const char* to_string(OutputGeometry geometry);
const char* to_string(ErrorModelKind kind);

/// Parameters of every error model (each model uses its own; see error_model.h).
struct ErrorConfig {
  ErrorModelKind model = ErrorModelKind::kGeneric;
  double range_std_pct = 0.2;   ///< generic: sigma_r = pct/100 * r (paper §III.B)
  double angle_std_pct = 5.0;   ///< sigma_alpha = sigma_beta = pct/100 * beam width
  double incidence_gain = 0.0;  ///< incidence-angle dependent range noise (beyond the paper)
  double outlier_rate = 0.0;    ///< per beam, [0, 1]
  double no_detection_prob = 0.0;  ///< per beam, [0, 1]
  double range_resolution_m = 0.02;  ///< hare1995
  double phase_switch_rad = 0.2094395102393195;  ///< hare1995: 12 deg
  double pulse_length_s = 150e-6;    ///< hare1995
};

/// A layered sound-velocity profile: speed linear in depth between the points (constant gradient
/// layers), constant above the first and below the last point. Empty: no ray bending.
struct SvpConfig {
  std::vector<double> depth_m;
  std::vector<double> speed_mps;
  bool empty() const { return depth_m.empty(); }
};

/// One `sensors:` entry, SI units and radians.
struct SensorConfig {
  std::string name;
  SensorType type = SensorType::kAltimeter;
  SensorSource source = SensorSource::kSimulated;
  std::string external_participant;  ///< source: external: who publishes it (docs/DDS_CONTRACT.md, "Connecting real equipment")
  double rate_hz = 1.0;
  OutputGeometry geometry = OutputGeometry::kRangeB;
  Eigen::Vector3d p_B_S_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d rpy_B_S_rad = Eigen::Vector3d::Zero();  ///< roll, pitch, yaw of R_B_S
  double max_range_m = 200.0;
  double beam_width_rad = 0.0;  ///< full width; read_sensors_config defaults it to default_beam_width_rad(type)
  int rays_per_beam = 1;
  Detection detection = Detection::kClosest;
  double dvl_beam_angle_rad = 0.4363323129985824;  ///< 25 deg
  double dvl_rotation_rad = 0.7853981633974483;    ///< 45 deg
  int beam_count = 1;                               ///< read_sensors_config: multibeam default 256, dvl 4, others 1
  double swath_rad = 2.0943951023931953;            ///< 120 deg
  BeamSpacing spacing = BeamSpacing::kEquiangular;
  double sound_speed_mps = 1500.0;
  SvpConfig svp;
  ErrorConfig error;
};

/// Default full beam width of a type: altimeter 10 deg, sbe 8 deg, dvl 3 deg, multibeam 1.5 deg.
double default_beam_width_rad(SensorType type);

/// The vehicle length the lever arms are checked against (REMUS 100 class: 1.6 m).
inline constexpr double kDefaultVehicleLengthM = 1.6;

/// Reads and validates `sensors:` under the scenario root (absent: no sensors). Errors are
/// config::Error naming the key and file:line: duplicate names, beam angles outside the physical
/// range, zero beam width with rays_per_beam > 1, a lever arm longer than the vehicle, a rate that
/// is not positive, an SVP that is not increasing in depth or has non-positive speeds.
std::vector<SensorConfig> read_sensors_config(terrlab::config::Section root,
                                              double vehicle_length_m = kDefaultVehicleLengthM);

}  // namespace terrlab::sensor
