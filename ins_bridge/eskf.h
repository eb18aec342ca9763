#pragma once

/// The error-state Kalman filter of the aided INS (Groves 2013 §14.2, local-navigation-frame
/// formulation; Titterton & Weston 2004 §12.3 for the error equations).
///
/// Error state (true − estimate), 18 elements:
///   δr_N [0..2]  position error north, east, down [m]
///   δv_N [3..5]  velocity error [m/s]
///   δθ_N [6..8]  attitude error, C_N_B,true = Exp(δθ) · C_N_B,est [rad]
///   δb_a [9..11] accelerometer bias error (in B) [m/s²]
///   δb_g [12..14] gyro bias error (in B) [rad/s]
///   δs_g [15..17] gyro scale factor error per axis (constant; 300 ppm in 3°/s turns is 3 deg/h, more
///                 than a tactical gyro's bias: without these states the filter is optimistic over an hour)
/// Continuous error dynamics (the "psi-angle"-free form with the Schuler, Earth-rate and vertical
/// terms):  δṙ = δv;  δv̇ = −[f_N×] δθ − C δb_a − (2ω_ie + ω_en) × δv + (2γ/R) δr_D e_D;
///          δθ̇ = −ω_in × δθ − δω_in(δr, δv) − C (δb_g + ω_B ⊙ δs_g);  δḃ = −δb/τ + w;  δṡ_g = 0.
/// Discretised as Φ = I + F dt, Q = G Q_c Gᵀ dt (fine at IMU rates of 10 Hz and more).
/// After every update the error is injected into the nominal state and reset to zero.

#include <Eigen/Core>

#include "ins_bridge/imu_errors.h"
#include "ins_bridge/strapdown.h"

namespace terrlab::ins {

inline constexpr int kErrorStates = 18;
using ErrorVector = Eigen::Matrix<double, kErrorStates, 1>;
using ErrorCov = Eigen::Matrix<double, kErrorStates, kErrorStates>;

namespace err {
inline constexpr int kPos = 0, kVel = 3, kAtt = 6, kAccBias = 9, kGyroBias = 12, kGyroScale = 15;
}

/// The filter's model of the IMU noise, from the grade's figures.
struct EskfNoise {
  double vrw_mps_per_sqrt_s = 0;
  double arw_rad_per_sqrt_s = 0;
  double accel_bias_sigma_mps2 = 0;  ///< stationary σ of the bias error (turn-on and instability)
  double accel_bias_tau_s = 300;
  double gyro_bias_sigma_rps = 0;
  double gyro_bias_tau_s = 300;
  /// Turn-on bias and instability together (σ² summed, τ their variance-weighted mean, eskf.cc).
  static EskfNoise from(const ImuErrorParams& p);
};

/// Covariance propagation over one IMU interval of length dt, linearised about `x` at the start of
/// the interval and the mean corrected specific force f_B and angular rate w_B over it.
void eskf_predict(const NavState& x, const Eigen::Vector3d& f_B_mps2, const Eigen::Vector3d& w_B_rps, double dt_s,
                  const EskfNoise& noise, ErrorCov& P);

/// Applies an error estimate to the nominal state (position, velocity, attitude, biases, scale factors).
void eskf_inject(NavState& x, const ErrorVector& dx);

struct UpdateResult {
  bool accepted = false;
  double nis = 0;  ///< yᵀ S⁻¹ y
};

/// Kalman update with innovation y = z − h(x), Jacobian H, noise R (Joseph form), then injection.
/// When nis > gate the update is skipped and reported as not accepted. gate = +inf accepts all.
template <int M>
UpdateResult eskf_update(NavState& x, ErrorCov& P, const Eigen::Matrix<double, M, 1>& y,
                         const Eigen::Matrix<double, M, kErrorStates>& H, const Eigen::Matrix<double, M, M>& R,
                         double gate);

/// Measurement models: fill y, H, R for the state x.
/// DVL bottom-track velocity in B.
void velocity_B_model(const NavState& x, const Eigen::Vector3d& v_B_meas, double std_mps, Eigen::Vector3d& y,
                      Eigen::Matrix<double, 3, kErrorStates>& H, Eigen::Matrix3d& R);
/// Depth (positive down).
void depth_model(const NavState& x, double depth_meas_m, double std_m, Eigen::Matrix<double, 1, 1>& y,
                 Eigen::Matrix<double, 1, kErrorStates>& H, Eigen::Matrix<double, 1, 1>& R);
/// Heading from a heading reference (ZYX heading of C_N_B).
void heading_model(const NavState& x, double heading_meas_rad, double std_rad, Eigen::Matrix<double, 1, 1>& y,
                   Eigen::Matrix<double, 1, kErrorStates>& H, Eigen::Matrix<double, 1, 1>& R);
/// Horizontal position (GNSS, TRN), valid `ahead_s` seconds after the state's epoch (the state is
/// extrapolated with its velocity; 0 <= ahead_s < one IMU interval).
void horizontal_position_model(const NavState& x, double lat_rad, double lon_rad, const Eigen::Matrix2d& cov_NE_m2,
                               double ahead_s, Eigen::Vector2d& y, Eigen::Matrix<double, 2, kErrorStates>& H,
                               Eigen::Matrix2d& R);

/// The 2-dof chi-square quantile for probability p (closed form −2 ln(1 − p)): the NIS gate of a
/// horizontal position fix.
double chi2_2dof_quantile(double p);

}  // namespace terrlab::ins
