#pragma once

/// The autopilot: speed (propeller rpm), heading (rudder) and depth (stern planes, through a pitch
/// command) loops, PID with actuator saturation and conditional-integration anti-windup
/// (Fossen 2011, autopilot design; Åström & Hägglund 2006, anti-windup). Fin loops are gain-scheduled with
/// (reference speed / u)², since fin authority grows with u² (Prestero 2001: Y_uudr u² δr).
///
/// Inputs: a command (heading, depth, speed) and what the vehicle measures (its belief of heading,
/// pitch, depth and speed, and the rate gyros). Output: saturated Actuators. Call update() at a
/// fixed period; reset() clears the integrators.

#include "vehicle_sim/hydrodynamics.h"
#include "vehicle_sim/vehicle_params.h"

namespace terrlab::vehicle {

struct AutopilotCommand {
  double heading_rad = 0;
  double depth_m = 0;
  double speed_mps = 1.5;
};

struct AutopilotMeasurement {
  double heading_rad = 0;
  double pitch_rad = 0;
  double depth_m = 0;
  double speed_mps = 0;       ///< forward speed (body x) over ground
  double yaw_rate_rps = 0;    ///< r (gyro)
  double pitch_rate_rps = 0;  ///< q (gyro)
};

class Autopilot {
 public:
  explicit Autopilot(const VehicleParams& params);

  Actuators update(const AutopilotCommand& cmd, const AutopilotMeasurement& meas, double dt_s);
  void reset();

  /// The pitch the depth loop asked for at the last update.
  double pitch_command_rad() const { return pitch_cmd_; }

 private:
  AutopilotGains g_;
  VehicleParams params_;
  double rudder_sign_;
  double stern_sign_;
  double i_speed_ = 0, i_heading_ = 0, i_pitch_ = 0, i_depth_ = 0;
  double pitch_cmd_ = 0;
};

}  // namespace terrlab::vehicle
