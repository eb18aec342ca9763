#pragma once

#include <memory>
#include <string_view>

#include <Eigen/Core>

#include "sensor_sim/beam_pattern.h"
#include "sensor_sim/sensor_config.h"

namespace terrlab::sensor {

/// What an error model may depend on for one beam.
struct BeamContext {
  double range_m = 0.0;         ///< detected range (apparent: c at the transducer times half the two-way time)
  double steering_rad = 0.0;    ///< angle of the beam axis from the sensor's z axis (its zenith in S)
  double beam_width_rad = 0.0;  ///< nominal full width
  double incidence_rad = 0.0;   ///< angle between the beam axis and the seabed normal at the footprint
};

/// Standard deviations of the measured (range, azimuth, zenith) of a beam: C_S = diag(sr^2, sa^2, sb^2).
struct BeamStd {
  double range_m = 0.0;
  double azimuth_rad = 0.0;
  double zenith_rad = 0.0;
};

/// A sensor error model: the Gaussian std of each beam's measured range and angles. Outliers and
/// no-detections are drawn by the simulator on top (ErrorConfig::outlier_rate, no_detection_prob).
/// Implementations are stateless and thread-safe.
class ErrorModel {
 public:
  ErrorModel() = default;
  virtual ~ErrorModel() = default;
  ErrorModel(const ErrorModel&) = delete;
  ErrorModel& operator=(const ErrorModel&) = delete;

  virtual std::string_view name() const = 0;
  virtual BeamStd beam_std(const BeamContext& beam) const = 0;
};

/// The TerrLab paper's generic model (§III.B, eq. (9)): sigma_r = range_std_pct % of the range,
/// sigma_alpha = sigma_beta = angle_std_pct % of the beam width. Beyond the paper, an incidence-angle
/// dependent range noise: sigma_r *= sqrt(1 + incidence_gain tan^2(incidence)) (incidence capped at 85 deg).
class GenericErrorModel final : public ErrorModel {
 public:
  explicit GenericErrorModel(const ErrorConfig& config) : config_(config) {}
  std::string_view name() const override { return "generic"; }
  BeamStd beam_std(const BeamContext& beam) const override;

 private:
  ErrorConfig config_;
};

/// A multibeam model after Hare (1995), "Depth and position error budgets for multibeam echosounding"
/// (IHR LXXII(2)), in the simplified form used for EM3000-class systems:
/// - steered beams widen: w_eff = w / cos(steering);
/// - amplitude detection inside phase_switch (near nadir): the echo spreads over the footprint's range
///   extent dR = r (1 / cos(w_eff / 2) - 1) + r tan(incidence) w_eff, range std from a uniform spread:
///   sigma_r^2 = (dR^2 + dr_s^2) / 12 + (pct r)^2, angle std pct of w_eff;
/// - phase detection outside (the angle is found at a zero phase crossing, the time is sampled):
///   sigma_r^2 = (dr_s^2 + (c tau / 2)^2) / 12 + (pct r)^2, angle std pct of w_eff / cos(steering), i.e.
///   growing off nadir;
/// where dr_s is range_resolution_m, tau pulse_length_s, c 1500 m/s; the incidence gain of the generic
/// model applies as well.
class Hare1995ErrorModel final : public ErrorModel {
 public:
  explicit Hare1995ErrorModel(const ErrorConfig& config) : config_(config) {}
  std::string_view name() const override { return "hare1995"; }
  BeamStd beam_std(const BeamContext& beam) const override;

 private:
  ErrorConfig config_;
};

/// The model named by config.model.
std::unique_ptr<ErrorModel> make_error_model(const ErrorConfig& config);

/// A = d f / d(r, alpha, beta) of f = r [cos a sin b, sin a sin b, cos b] (eq. (7)-(8)).
Eigen::Matrix3d beam_jacobian(double range_m, const BeamAngles& angles);
/// C = A C_S A^T (eq. (9)): the covariance of the footprint vector in the frame of `angles`.
Eigen::Matrix3d beam_covariance(double range_m, const BeamAngles& angles, const BeamStd& std);

}  // namespace terrlab::sensor
