#pragma once

/// IMU error parameters (Groves 2013 §4.4: biases, scale factors, random noise) and the named grades.
///
/// Each bias is a turn-on constant (drawn once per run) plus a bias instability modelled as a
/// first-order Gauss-Markov process with standard deviation σ and correlation time τ; the white
/// noise on the rates is the angle random walk (ARW) and the velocity random walk (VRW); scale
/// factor errors are drawn once per axis. All SI internally; the *_from_* helpers take the units of
/// data sheets (deg/h, deg/√h, mg, m/s/√h, ppm).

#include <string>
#include <string_view>
#include <vector>

namespace terrlab::ins {

struct ImuErrorParams {
  double gyro_bias_rps = 0;              ///< turn-on bias σ per axis
  double gyro_bias_instability_rps = 0;  ///< Gauss-Markov σ
  double gyro_bias_tau_s = 300;          ///< Gauss-Markov correlation time
  double arw_rad_per_sqrt_s = 0;         ///< angle random walk
  double gyro_scale_factor = 0;          ///< σ per axis, as a fraction (1e-6 = 1 ppm)
  double accel_bias_mps2 = 0;
  double accel_bias_instability_mps2 = 0;
  double accel_bias_tau_s = 300;
  double vrw_mps_per_sqrt_s = 0;         ///< velocity random walk
  double accel_scale_factor = 0;
};

/// The grades' names, in order of quality: "perfect", "consumer", "tactical", "navigation".
const std::vector<std::string>& imu_grade_names();
/// Typical figures of each grade (Groves 2013 Tables 4.1-4.2; Titterton & Weston 2004 Table 4.x):
///   consumer (MEMS):      gyro 200 deg/h, instability 20 deg/h, ARW 0.5 deg/√h, SF 5000 ppm;
///                         accel 10 mg, instability 1 mg, VRW 0.2 m/s/√h, SF 5000 ppm
///   tactical (FOG/RLG):   gyro 1 deg/h, 0.1 deg/h, ARW 0.05 deg/√h, SF 300 ppm;
///                         accel 1 mg, 0.1 mg, VRW 0.03 m/s/√h, SF 300 ppm
///   navigation (RLG):     gyro 0.01 deg/h, 0.003 deg/h, ARW 0.002 deg/√h, SF 10 ppm;
///                         accel 0.05 mg, 0.01 mg, VRW 0.005 m/s/√h, SF 50 ppm
///   perfect:              all zero.
/// Throws std::invalid_argument naming the grade and the known ones for an unknown name.
ImuErrorParams imu_grade(std::string_view name);

/// Range checks (the physically meaningful box; anything outside is a typo): biases >= 0, gyro bias
/// <= 36000 deg/h, accel bias <= 1000 mg, ARW <= 100 deg/√h, VRW <= 10 m/s/√h, scale factors <= 0.1
/// (100000 ppm), τ in [1, 1e7] s. Throws std::invalid_argument "IMU parameter 'NAME' must be ..., got V".
void validate(const ImuErrorParams& p);

/// Unit helpers.
double rps_from_deg_per_h(double v);
double deg_per_h_from_rps(double v);
double rad_per_sqrt_s_from_deg_per_sqrt_h(double v);
double mps_per_sqrt_s_from_mps_per_sqrt_h(double v);
double mps2_from_mg(double v);
double fraction_from_ppm(double v);

}  // namespace terrlab::ins
