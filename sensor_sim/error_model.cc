#include "sensor_sim/error_model.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace terrlab::sensor {
namespace {

double incidence_factor(double gain, double incidence_rad) {
  if (gain <= 0.0) return 1.0;
  const double tan_i = std::tan(std::min(std::abs(incidence_rad), 85.0 * std::numbers::pi / 180.0));
  return std::sqrt(1.0 + gain * tan_i * tan_i);
}

}  // namespace

BeamStd GenericErrorModel::beam_std(const BeamContext& b) const {
  BeamStd s;
  s.range_m = config_.range_std_pct / 100.0 * b.range_m * incidence_factor(config_.incidence_gain, b.incidence_rad);
  s.azimuth_rad = config_.angle_std_pct / 100.0 * b.beam_width_rad;
  s.zenith_rad = s.azimuth_rad;
  return s;
}

BeamStd Hare1995ErrorModel::beam_std(const BeamContext& b) const {
  constexpr double kSoundSpeedMps = 1500.0;
  const double cos_steer = std::max(std::cos(b.steering_rad), 0.1);
  const double w_eff = b.beam_width_rad / cos_steer;
  const double pct = config_.range_std_pct / 100.0 * b.range_m;
  const double dr_s = config_.range_resolution_m;
  double var_r = pct * pct;
  BeamStd s;
  if (std::abs(b.steering_rad) < config_.phase_switch_rad) {
    const double tan_i = std::tan(std::min(std::abs(b.incidence_rad), 85.0 * std::numbers::pi / 180.0));
    const double spread = b.range_m * (1.0 / std::cos(w_eff / 2.0) - 1.0) + b.range_m * tan_i * w_eff;
    var_r += (spread * spread + dr_s * dr_s) / 12.0;
    s.zenith_rad = config_.angle_std_pct / 100.0 * w_eff;
  } else {
    const double pulse = kSoundSpeedMps * config_.pulse_length_s / 2.0;
    var_r += (dr_s * dr_s + pulse * pulse) / 12.0;
    s.zenith_rad = config_.angle_std_pct / 100.0 * w_eff / cos_steer;
  }
  s.range_m = std::sqrt(var_r) * incidence_factor(config_.incidence_gain, b.incidence_rad);
  s.azimuth_rad = config_.angle_std_pct / 100.0 * b.beam_width_rad;
  return s;
}

std::unique_ptr<ErrorModel> make_error_model(const ErrorConfig& config) {
  if (config.model == ErrorModelKind::kHare1995) return std::make_unique<Hare1995ErrorModel>(config);
  return std::make_unique<GenericErrorModel>(config);
}

Eigen::Matrix3d beam_jacobian(double r, const BeamAngles& a) {
  const double ca = std::cos(a.azimuth_rad);
  const double sa = std::sin(a.azimuth_rad);
  const double cb = std::cos(a.zenith_rad);
  const double sb = std::sin(a.zenith_rad);
  Eigen::Matrix3d A;
  A << ca * sb, -r * sa * sb, r * ca * cb,
       sa * sb, r * ca * sb, r * sa * cb,
       cb, 0.0, -r * sb;
  return A;
}

Eigen::Matrix3d beam_covariance(double r, const BeamAngles& a, const BeamStd& s) {
  const Eigen::Matrix3d A = beam_jacobian(r, a);
  const Eigen::Vector3d var(s.range_m * s.range_m, s.azimuth_rad * s.azimuth_rad, s.zenith_rad * s.zenith_rad);
  return A * var.asDiagonal() * A.transpose();
}

}  // namespace terrlab::sensor
