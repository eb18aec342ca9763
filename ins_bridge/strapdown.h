#pragma once

/// Strapdown inertial navigation on the WGS84 ellipsoid in the local navigation frame N (north, east,
/// down), Groves 2013 §5.4 (attitude, velocity, position updates) with the Earth rate and the transport
/// rate; Titterton & Weston 2004 ch. 3 for the same equations.
///
/// One step takes the IMU's integrated increments over (t, t + dt] -- attitude increment Δθ_B (rate
/// of B relative to inertial space, integrated) and velocity increment Δv_B (specific force,
/// integrated) -- and moves the state from t to t + dt:
///   C(+) = Exp(−ω_in^N dt) · C · Exp(Δθ)                               (Groves eq. 5.45 form)
///   v(+) = v + C_mid Δv + (g^N − (2 ω_ie^N + ω_en^N) × v) dt,  C_mid = Exp(−ω_in dt/2) C Exp(Δθ/2)
///   h, lat, lon by the trapezoidal rule of Groves eq. 5.56,
/// with ω_ie, ω_en and the normal gravity g^N = [0, 0, γ(lat, h)] taken at the start of the step.
/// imu_simulator.h inverts exactly this step, so a perfect IMU reproduces its truth to rounding.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace terrlab::ins {

/// The nominal navigation state: position, velocity, attitude and the IMU bias estimates.
struct NavState {
  double lat_rad = 0;
  double lon_rad = 0;
  double height_m = 0;  ///< above the ellipsoid; depth = −height
  Eigen::Vector3d v_N_mps = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_N_B = Eigen::Quaterniond::Identity();  ///< R_N_B as a unit quaternion
  Eigen::Vector3d b_a_mps2 = Eigen::Vector3d::Zero();  ///< accelerometer bias estimate (in B)
  Eigen::Vector3d b_g_rps = Eigen::Vector3d::Zero();   ///< gyro bias estimate (in B)
  Eigen::Vector3d gyro_scale_factor = Eigen::Vector3d::Zero();  ///< gyro scale factor estimate per axis

  /// The measured increments corrected by the estimates: (Δθ − b_g dt) ⊘ (1 + s_g), Δv − b_a dt.
  Eigen::Vector3d corrected_dtheta(const Eigen::Vector3d& dtheta_B_rad, double dt_s) const {
    return (dtheta_B_rad - b_g_rps * dt_s).cwiseQuotient(Eigen::Vector3d::Ones() + gyro_scale_factor);
  }
  Eigen::Vector3d corrected_dv(const Eigen::Vector3d& dv_B_mps, double dt_s) const { return dv_B_mps - b_a_mps2 * dt_s; }

  double depth_m() const { return -height_m; }
};

/// The Earth terms at a position and velocity (Groves eqs. 2.105-2.106, 5.44).
struct EarthTerms {
  double R_M_m = 0;  ///< meridian radius of curvature
  double R_E_m = 0;  ///< prime-vertical (transverse) radius of curvature
  Eigen::Vector3d w_ie_N_rps;  ///< Earth rate in N
  Eigen::Vector3d w_en_N_rps;  ///< transport rate in N
  Eigen::Vector3d g_N_mps2;    ///< normal gravity in N
};

/// Meridian and prime-vertical radii of curvature (closed forms, WGS84).
void wgs84_radii(double lat_rad, double& R_M_m, double& R_E_m);
EarthTerms earth_terms(double lat_rad, double height_m, const Eigen::Vector3d& v_N_mps);

/// One strapdown step with the (bias-compensated) increments over dt. Throws nothing; dt > 0.
void strapdown_step(NavState& x, const Eigen::Vector3d& dtheta_B_rad, const Eigen::Vector3d& dv_B_mps,
                    double dt_s);

/// C_mid of the velocity update, shared with the IMU simulator.
Eigen::Quaterniond mid_attitude(const Eigen::Quaterniond& q_N_B, const Eigen::Vector3d& w_in_N_rps,
                                const Eigen::Vector3d& dtheta_B_rad, double dt_s);

/// The trapezoidal position update (Groves eq. 5.56) from the velocities at both ends.
void update_position(double& lat_rad, double& lon_rad, double& height_m, const Eigen::Vector3d& v_old_N,
                     const Eigen::Vector3d& v_new_N, double dt_s);

}  // namespace terrlab::ins
