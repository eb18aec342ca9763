#include "vehicle_sim/autopilot.h"

#include <algorithm>
#include <cmath>

#include "common/core/rotations.h"

namespace terrlab::vehicle {
namespace {

/// Conditional integration: skip when the output is saturated and integrating `error` would push it
/// further into saturation; `sign` is d(output)/d(integral)'s sign.
void integrate(double& integral, double error, double sign, double dt, double unsaturated, double saturated) {
  if (unsaturated != saturated && (error * sign > 0) == (unsaturated > saturated)) return;
  integral += error * dt;
}

}  // namespace

Autopilot::Autopilot(const VehicleParams& params)
    : g_(params.autopilot),
      params_(params),
      // A positive demand must turn the vehicle to starboard / pitch the nose up.
      rudder_sign_(params.hydro.N_uudr > 0 ? 1.0 : -1.0),
      stern_sign_(params.hydro.M_uuds > 0 ? 1.0 : -1.0) {}

void Autopilot::reset() {
  i_speed_ = i_heading_ = i_pitch_ = i_depth_ = 0;
  pitch_cmd_ = 0;
}

Actuators Autopilot::update(const AutopilotCommand& cmd, const AutopilotMeasurement& meas, double dt_s) {
  Actuators act;
  const double fin_max = params_.fins.max_angle_rad;
  const double u = std::max(meas.speed_mps, 0.3);
  const double schedule = std::min(4.0, std::pow(g_.reference_speed_mps / u, 2));

  // Speed: feed-forward from the surge equilibrium plus PI.
  {
    const double e = cmd.speed_mps - meas.speed_mps;
    const double raw = rpm_for_surge_speed(params_, cmd.speed_mps) + g_.speed_kp * e + g_.speed_ki * i_speed_;
    act.rpm = std::clamp(raw, 0.0, params_.propeller.max_rpm);
    integrate(i_speed_, e, 1.0, dt_s, raw, act.rpm);
  }
  // Heading: PID on the wrapped error, D on the yaw rate gyro.
  {
    const double e = wrap_pi(cmd.heading_rad - meas.heading_rad);
    const double demand = g_.heading_kp * e + g_.heading_ki * i_heading_ - g_.heading_kd * meas.yaw_rate_rps;
    const double raw = rudder_sign_ * schedule * demand;
    act.rudder_rad = std::clamp(raw, -fin_max, fin_max);
    integrate(i_heading_, e, rudder_sign_, dt_s, raw, act.rudder_rad);
  }
  // Depth: outer PI to a pitch command (deeper = nose down), inner PID on pitch with the q gyro.
  {
    const double e = cmd.depth_m - meas.depth_m;
    const double raw = -(g_.depth_kp * e + g_.depth_ki * i_depth_);
    pitch_cmd_ = std::clamp(raw, -g_.max_pitch_rad, g_.max_pitch_rad);
    integrate(i_depth_, e, -1.0, dt_s, raw, pitch_cmd_);
  }
  {
    const double e = pitch_cmd_ - meas.pitch_rad;
    const double demand = g_.pitch_kp * e + g_.pitch_ki * i_pitch_ - g_.pitch_kd * meas.pitch_rate_rps;
    const double raw = stern_sign_ * schedule * demand;
    act.stern_rad = std::clamp(raw, -fin_max, fin_max);
    integrate(i_pitch_, e, stern_sign_, dt_s, raw, act.stern_rad);
  }
  return act;
}

}  // namespace terrlab::vehicle
