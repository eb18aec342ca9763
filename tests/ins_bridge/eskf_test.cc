/// The ESKF's linearised error model against the nonlinear mechanisation: a small error in each of the
/// 18 states, propagated by the strapdown (nonlinear) and by the filter's covariance prediction with
/// P0 = δx0 δx0ᵀ and no noise (linear, sqrt(diag P) = |Φ δx0|), must agree over 10 minutes of turns
/// and dives -- which checks every term of F (Schuler, Earth rate, transport rate, vertical channel).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "common/core/rotations.h"
#include "ins_bridge/eskf.h"
#include "ins_bridge/imu_simulator.h"
#include "ins_bridge/so3.h"
#include "tests/ins_bridge/trajectory.h"

namespace terrlab::ins {
namespace {

ErrorVector difference(const NavState& truth, const NavState& est, const Eigen::Vector3d& b_a_true,
                       const Eigen::Vector3d& b_g_true, const Eigen::Vector3d& s_g_true) {
  ErrorVector dx;
  double rm, re;
  wgs84_radii(est.lat_rad, rm, re);
  dx(0) = (truth.lat_rad - est.lat_rad) * (rm + est.height_m);
  dx(1) = wrap_pi(truth.lon_rad - est.lon_rad) * (re + est.height_m) * std::cos(est.lat_rad);
  dx(2) = est.height_m - truth.height_m;
  dx.segment<3>(3) = truth.v_N_mps - est.v_N_mps;
  dx.segment<3>(6) = quat_log(truth.q_N_B * est.q_N_B.conjugate());
  dx.segment<3>(9) = b_a_true - est.b_a_mps2;
  dx.segment<3>(12) = b_g_true - est.b_g_rps;
  dx.segment<3>(15) = s_g_true - est.gyro_scale_factor;
  return dx;
}

struct Case {
  int state;
  double size;
};

class LinearisedErrorModel : public ::testing::TestWithParam<Case> {};

TEST_P(LinearisedErrorModel, MatchesTheNonlinearMechanisation) {
  const Case c = GetParam();
  const auto truth = testing::make_trajectory(testing::turns_and_dives, deg_to_rad(60.0), deg_to_rad(5.0), 50.0,
                                              600.0, 20.0, 2);
  ErrorVector dx0 = ErrorVector::Zero();
  dx0(c.state) = c.size;
  NavState est = nav_state_from_truth(truth.front());
  eskf_inject(est, -dx0);
  // Bias errors: the true IMU has the bias, the estimate assumes none (est.b = truth.b − δb = 0 here).
  const Eigen::Vector3d b_a_true = dx0.segment<3>(9), b_g_true = dx0.segment<3>(12), s_g_true = dx0.segment<3>(15);
  est.b_a_mps2.setZero();
  est.b_g_rps.setZero();
  est.gyro_scale_factor.setZero();
  ErrorCov P = dx0 * dx0.transpose();
  EskfNoise noise;
  noise.accel_bias_tau_s = noise.gyro_bias_tau_s = 1e12;
  for (std::size_t k = 1; k < truth.size(); ++k) {
    ImuIncrement inc = ideal_increment(truth[k - 1], truth[k]);
    inc.dtheta_B_rad = inc.dtheta_B_rad.cwiseProduct(Eigen::Vector3d::Ones() + s_g_true) + b_g_true * inc.dt_s;
    inc.dv_B_mps += b_a_true * inc.dt_s;
    const Eigen::Vector3d dth = est.corrected_dtheta(inc.dtheta_B_rad, inc.dt_s);
    const Eigen::Vector3d dv = est.corrected_dv(inc.dv_B_mps, inc.dt_s);
    eskf_predict(est, dv / inc.dt_s, dth / inc.dt_s, inc.dt_s, noise, P);
    strapdown_step(est, dth, dv, inc.dt_s);
  }
  const ErrorVector nl = difference(nav_state_from_truth(truth.back()), est, b_a_true, b_g_true, s_g_true);
  const ErrorVector lin = P.diagonal().cwiseSqrt();
  const double scale = std::max(nl.segment<3>(0).norm(), 1e-3);
  std::cout << "state " << c.state << ": position error nonlinear " << nl.segment<3>(0).transpose() << " m, linear |.| "
            << lin.segment<3>(0).transpose() << "; attitude " << nl.segment<3>(6).transpose() << " / "
            << lin.segment<3>(6).transpose() << "\n";
  for (int i = 0; i < 9; ++i) {
    const double tol = i < 3 ? 0.03 * scale + 0.02 : (i < 6 ? 0.03 * nl.segment<3>(3).norm() + 1e-4
                                                           : 0.03 * nl.segment<3>(6).norm() + 1e-7);
    EXPECT_NEAR(std::abs(nl(i)), lin(i), tol) << "component " << i << " after a unit error in state " << c.state;
  }
}

INSTANTIATE_TEST_SUITE_P(EveryState, LinearisedErrorModel,
                         ::testing::Values(Case{0, 5.0}, Case{1, 5.0}, Case{3, 0.05}, Case{4, 0.05}, Case{6, 1e-3},
                                           Case{7, 1e-3}, Case{8, 3e-3}, Case{9, 1e-3}, Case{10, 1e-3},
                                           Case{12, 5e-6}, Case{13, 5e-6}, Case{14, 5e-6}, Case{15, 3e-4},
                                           Case{16, 3e-4}, Case{17, 3e-4}));

}  // namespace
}  // namespace terrlab::ins
