#include "ins_bridge/eskf.h"

#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "common/core/rotations.h"
#include "common/core/wgs84.h"
#include "ins_bridge/so3.h"

namespace terrlab::ins {

EskfNoise EskfNoise::from(const ImuErrorParams& p) {
  /// One Gauss-Markov state per bias for the turn-on constant and the instability together: the
  /// variances add, and the correlation time is their variance-weighted mean with the turn-on part as
  /// a very slow process (kTurnOnTau_s), so a dominant turn-on bias stays nearly constant in the model
  /// (otherwise the filter would expect it to wander off and heading would look better observed).
  constexpr double kTurnOnTau_s = 3.6e5;
  auto tau = [](double on, double gm, double tau_gm) {
    const double v = on * on + gm * gm;
    return v > 0 ? (on * on * kTurnOnTau_s + gm * gm * tau_gm) / v : tau_gm;
  };
  EskfNoise n;
  n.vrw_mps_per_sqrt_s = p.vrw_mps_per_sqrt_s;
  n.arw_rad_per_sqrt_s = p.arw_rad_per_sqrt_s;
  n.accel_bias_sigma_mps2 = std::hypot(p.accel_bias_mps2, p.accel_bias_instability_mps2);
  n.accel_bias_tau_s = tau(p.accel_bias_mps2, p.accel_bias_instability_mps2, p.accel_bias_tau_s);
  n.gyro_bias_sigma_rps = std::hypot(p.gyro_bias_rps, p.gyro_bias_instability_rps);
  n.gyro_bias_tau_s = tau(p.gyro_bias_rps, p.gyro_bias_instability_rps, p.gyro_bias_tau_s);
  return n;
}

void eskf_predict(const NavState& x, const Eigen::Vector3d& f_B, const Eigen::Vector3d& w_B, double dt,
                  const EskfNoise& noise, ErrorCov& P) {
  using namespace err;
  const EarthTerms e = earth_terms(x.lat_rad, x.height_m, x.v_N_mps);
  const Eigen::Matrix3d C = x.q_N_B.toRotationMatrix();
  const Eigen::Vector3d f_N = C * f_B;
  const Eigen::Vector3d w_in = e.w_ie_N_rps + e.w_en_N_rps;
  const double rm = e.R_M_m + x.height_m, re = e.R_E_m + x.height_m;
  const double sl = std::sin(x.lat_rad), cl = std::cos(x.lat_rad);

  ErrorCov F = ErrorCov::Zero();
  F.block<3, 3>(kPos, kVel).setIdentity();
  F.block<3, 3>(kVel, kAtt) = -skew(f_N);
  F.block<3, 3>(kVel, kAccBias) = -C;
  F.block<3, 3>(kVel, kVel) = -skew(2.0 * e.w_ie_N_rps + e.w_en_N_rps);
  F(kVel + 2, kPos + 2) = 2.0 * e.g_N_mps2.z() / std::sqrt(rm * re);  /// Groves eq. 14.70 (vertical)
  F.block<3, 3>(kAtt, kAtt) = -skew(w_in);
  /// −δω_en from δv (Groves eq. 14.69 form) and −δω_ie from δlat.
  F(kAtt + 0, kVel + 1) = -1.0 / re;
  F(kAtt + 1, kVel + 0) = 1.0 / rm;
  F(kAtt + 2, kVel + 1) = sl / (cl * re);
  F(kAtt + 0, kPos + 0) = geo::kEarthRate * sl / rm;
  F(kAtt + 2, kPos + 0) = geo::kEarthRate * cl / rm;
  F.block<3, 3>(kAtt, kGyroBias) = -C;
  F.block<3, 3>(kAtt, kGyroScale) = -C * w_B.asDiagonal();
  F.block<3, 3>(kAccBias, kAccBias) = -Eigen::Matrix3d::Identity() / noise.accel_bias_tau_s;
  F.block<3, 3>(kGyroBias, kGyroBias) = -Eigen::Matrix3d::Identity() / noise.gyro_bias_tau_s;

  const ErrorCov Phi = ErrorCov::Identity() + F * dt;
  P = (Phi * P * Phi.transpose()).eval();
  /// Q = G Q_c Gᵀ dt; the white noises are isotropic, so C Σ Cᵀ = σ² I.
  const double qv = noise.vrw_mps_per_sqrt_s * noise.vrw_mps_per_sqrt_s * dt;
  const double qa = noise.arw_rad_per_sqrt_s * noise.arw_rad_per_sqrt_s * dt;
  const double qba = 2.0 * noise.accel_bias_sigma_mps2 * noise.accel_bias_sigma_mps2 / noise.accel_bias_tau_s * dt;
  const double qbg = 2.0 * noise.gyro_bias_sigma_rps * noise.gyro_bias_sigma_rps / noise.gyro_bias_tau_s * dt;
  for (int i = 0; i < 3; ++i) {
    P(kVel + i, kVel + i) += qv;
    P(kAtt + i, kAtt + i) += qa;
    P(kAccBias + i, kAccBias + i) += qba;
    P(kGyroBias + i, kGyroBias + i) += qbg;
  }
  P = 0.5 * (P + P.transpose()).eval();
}

void eskf_inject(NavState& x, const ErrorVector& dx) {
  using namespace err;
  double rm, re;
  wgs84_radii(x.lat_rad, rm, re);
  const double lat0 = x.lat_rad;
  x.lat_rad += dx(kPos + 0) / (rm + x.height_m);
  x.lon_rad = wrap_pi(x.lon_rad + dx(kPos + 1) / ((re + x.height_m) * std::cos(lat0)));
  x.height_m -= dx(kPos + 2);
  x.v_N_mps += dx.segment<3>(kVel);
  x.q_N_B = (quat_exp(dx.segment<3>(kAtt)) * x.q_N_B).normalized();
  x.b_a_mps2 += dx.segment<3>(kAccBias);
  x.b_g_rps += dx.segment<3>(kGyroBias);
  x.gyro_scale_factor += dx.segment<3>(kGyroScale);
}

template <int M>
UpdateResult eskf_update(NavState& x, ErrorCov& P, const Eigen::Matrix<double, M, 1>& y,
                         const Eigen::Matrix<double, M, kErrorStates>& H, const Eigen::Matrix<double, M, M>& R,
                         double gate) {
  using MatMM = Eigen::Matrix<double, M, M>;
  const Eigen::Matrix<double, kErrorStates, M> PHt = P * H.transpose();
  const MatMM S = H * PHt + R;
  const Eigen::LDLT<MatMM> ldlt(S);
  UpdateResult r;
  r.nis = y.dot(ldlt.solve(y));
  if (!(r.nis <= gate)) return r;
  const Eigen::Matrix<double, kErrorStates, M> K = ldlt.solve(PHt.transpose()).transpose();
  const ErrorCov IKH = ErrorCov::Identity() - K * H;
  P = (IKH * P * IKH.transpose() + K * R * K.transpose()).eval();  /// Joseph form
  P = 0.5 * (P + P.transpose()).eval();
  eskf_inject(x, K * y);
  r.accepted = true;
  return r;
}

template UpdateResult eskf_update<1>(NavState&, ErrorCov&, const Eigen::Matrix<double, 1, 1>&,
                                     const Eigen::Matrix<double, 1, kErrorStates>&, const Eigen::Matrix<double, 1, 1>&,
                                     double);
template UpdateResult eskf_update<2>(NavState&, ErrorCov&, const Eigen::Matrix<double, 2, 1>&,
                                     const Eigen::Matrix<double, 2, kErrorStates>&, const Eigen::Matrix<double, 2, 2>&,
                                     double);
template UpdateResult eskf_update<3>(NavState&, ErrorCov&, const Eigen::Matrix<double, 3, 1>&,
                                     const Eigen::Matrix<double, 3, kErrorStates>&, const Eigen::Matrix<double, 3, 3>&,
                                     double);

void velocity_B_model(const NavState& x, const Eigen::Vector3d& v_B_meas, double std_mps, Eigen::Vector3d& y,
                      Eigen::Matrix<double, 3, kErrorStates>& H, Eigen::Matrix3d& R) {
  const Eigen::Matrix3d Ct = x.q_N_B.toRotationMatrix().transpose();
  y = v_B_meas - Ct * x.v_N_mps;
  H.setZero();
  H.block<3, 3>(0, err::kVel) = Ct;
  H.block<3, 3>(0, err::kAtt) = Ct * skew(x.v_N_mps);
  R = Eigen::Matrix3d::Identity() * std_mps * std_mps;
}

void depth_model(const NavState& x, double depth_meas_m, double std_m, Eigen::Matrix<double, 1, 1>& y,
                 Eigen::Matrix<double, 1, kErrorStates>& H, Eigen::Matrix<double, 1, 1>& R) {
  y(0) = depth_meas_m - x.depth_m();
  H.setZero();
  H(0, err::kPos + 2) = 1.0;
  R(0, 0) = std_m * std_m;
}

void heading_model(const NavState& x, double heading_meas_rad, double std_rad, Eigen::Matrix<double, 1, 1>& y,
                   Eigen::Matrix<double, 1, kErrorStates>& H, Eigen::Matrix<double, 1, 1>& R) {
  const Eigen::Matrix3d C = x.q_N_B.toRotationMatrix();
  const double heading = std::atan2(C(1, 0), C(0, 0));
  y(0) = wrap_pi(heading_meas_rad - heading);
  /// dψ/dδθ of ψ = atan2(C10, C00) with δC = [δθ×] C.
  const double d = C(0, 0) * C(0, 0) + C(1, 0) * C(1, 0);
  H.setZero();
  H(0, err::kAtt + 0) = -C(0, 0) * C(2, 0) / d;
  H(0, err::kAtt + 1) = -C(1, 0) * C(2, 0) / d;
  H(0, err::kAtt + 2) = 1.0;
  R(0, 0) = std_rad * std_rad;
}

void horizontal_position_model(const NavState& x, double lat_rad, double lon_rad, const Eigen::Matrix2d& cov_NE_m2,
                               double ahead_s, Eigen::Vector2d& y, Eigen::Matrix<double, 2, kErrorStates>& H,
                               Eigen::Matrix2d& R) {
  double rm, re;
  wgs84_radii(x.lat_rad, rm, re);
  y(0) = (lat_rad - x.lat_rad) * (rm + x.height_m) - x.v_N_mps.x() * ahead_s;
  y(1) = wrap_pi(lon_rad - x.lon_rad) * (re + x.height_m) * std::cos(x.lat_rad) - x.v_N_mps.y() * ahead_s;
  H.setZero();
  H(0, err::kPos + 0) = 1.0;
  H(1, err::kPos + 1) = 1.0;
  H(0, err::kVel + 0) = ahead_s;
  H(1, err::kVel + 1) = ahead_s;
  R = cov_NE_m2;
}

double chi2_2dof_quantile(double p) { return -2.0 * std::log(1.0 - p); }

}  // namespace terrlab::ins
