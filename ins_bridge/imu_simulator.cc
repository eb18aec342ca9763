#include "ins_bridge/imu_simulator.h"

#include <cmath>

#include "common/core/rotations.h"
#include "ins_bridge/so3.h"

namespace terrlab::ins {

NavState nav_state_from_truth(const TruthSample& truth) {
  NavState x;
  x.lat_rad = truth.lat_rad;
  x.lon_rad = truth.lon_rad;
  x.height_m = -truth.depth_m;
  x.v_N_mps = truth.v_N_mps;
  x.q_N_B = Eigen::Quaterniond(R_N_B_from_euler(truth.attitude));
  return x;
}

ImuIncrement ideal_increment(const TruthSample& a, const TruthSample& b) {
  ImuIncrement inc;
  inc.t = b.stamp;
  inc.dt_s = to_seconds(b.stamp - a.stamp);
  const double dt = inc.dt_s;
  const NavState xa = nav_state_from_truth(a);
  const NavState xb = nav_state_from_truth(b);
  const EarthTerms e = earth_terms(xa.lat_rad, xa.height_m, xa.v_N_mps);
  const Eigen::Vector3d w_in = e.w_ie_N_rps + e.w_en_N_rps;
  inc.dtheta_B_rad = quat_log(xa.q_N_B.conjugate() * quat_exp(dt * w_in) * xb.q_N_B);
  const Eigen::Quaterniond q_mid = mid_attitude(xa.q_N_B, w_in, inc.dtheta_B_rad, dt);
  inc.dv_B_mps = q_mid.conjugate() *
                 (xb.v_N_mps - xa.v_N_mps - (e.g_N_mps2 - (2.0 * e.w_ie_N_rps + e.w_en_N_rps).cross(xa.v_N_mps)) * dt);
  return inc;
}

namespace {
Eigen::Vector3d draw3(RandomStream& s, double sigma) {
  const double x = s.normal(0, sigma), y = s.normal(0, sigma), z = s.normal(0, sigma);
  return Eigen::Vector3d(x, y, z);
}
}  // namespace

ImuErrorModel::ImuErrorModel(const ImuErrorParams& params, std::uint64_t seed)
    : params_(params), bias_stream_(seed, "ins/imu/bias"), noise_stream_(seed, "ins/imu/noise") {
  validate(params_);
  RandomStream fixed(seed, "ins/imu/turn_on");
  accel_turn_on_ = draw3(fixed, params_.accel_bias_mps2);
  gyro_turn_on_ = draw3(fixed, params_.gyro_bias_rps);
  accel_sf_ = draw3(fixed, params_.accel_scale_factor);
  gyro_sf_ = draw3(fixed, params_.gyro_scale_factor);
  accel_gm_ = draw3(bias_stream_, params_.accel_bias_instability_mps2);
  gyro_gm_ = draw3(bias_stream_, params_.gyro_bias_instability_rps);
}

void ImuErrorModel::corrupt(ImuIncrement& inc) {
  const double dt = inc.dt_s;
  /// Bias over the interval: the value at its start (the Gauss-Markov process moves by much less than
  /// its σ within one IMU interval).
  const Eigen::Vector3d b_a = accel_bias_mps2();
  const Eigen::Vector3d b_g = gyro_bias_rps();
  inc.dv_B_mps = inc.dv_B_mps.cwiseProduct(Eigen::Vector3d::Ones() + accel_sf_) + b_a * dt +
                 draw3(noise_stream_, params_.vrw_mps_per_sqrt_s * std::sqrt(dt));
  inc.dtheta_B_rad = inc.dtheta_B_rad.cwiseProduct(Eigen::Vector3d::Ones() + gyro_sf_) + b_g * dt +
                     draw3(noise_stream_, params_.arw_rad_per_sqrt_s * std::sqrt(dt));
  /// Exact discrete first-order Gauss-Markov (Maybeck 1979 §4.10): b ← φ b + w,
  /// φ = exp(−dt/τ), var(w) = σ² (1 − φ²).
  const double pa = std::exp(-dt / params_.accel_bias_tau_s);
  const double pg = std::exp(-dt / params_.gyro_bias_tau_s);
  accel_gm_ = pa * accel_gm_ + draw3(bias_stream_, params_.accel_bias_instability_mps2 * std::sqrt(1 - pa * pa));
  gyro_gm_ = pg * gyro_gm_ + draw3(bias_stream_, params_.gyro_bias_instability_rps * std::sqrt(1 - pg * pg));
}

}  // namespace terrlab::ins
