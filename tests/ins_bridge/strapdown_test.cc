/// Strapdown mechanisation on WGS84: a perfect IMU reproduces the truth; a stationary IMU with a known
/// gyro bias shows the expected heading drift and the Schuler oscillation (Titterton & Weston 2004 §12.3).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

#include "common/core/rotations.h"
#include "common/core/wgs84.h"
#include "ins_bridge/imu_simulator.h"
#include "ins_bridge/so3.h"
#include "ins_bridge/strapdown.h"
#include "tests/ins_bridge/trajectory.h"

namespace terrlab::ins {
namespace {

double horizontal_error_m(const NavState& x, const TruthSample& t) {
  const auto d = geo::displacement({x.lat_rad, x.lon_rad}, {t.lat_rad, t.lon_rad}, -t.depth_m);
  return std::hypot(d.north_m, d.east_m);
}

TEST(Strapdown, RadiiMatchCommonWgs84) {
  for (double lat_deg : {0.0, 30.0, 45.0, 63.4, -70.0}) {
    double rm, re;
    wgs84_radii(deg_to_rad(lat_deg), rm, re);
    EXPECT_NEAR(rm, geo::meridian_radius(deg_to_rad(lat_deg)), 1e-6);
    EXPECT_NEAR(re, geo::prime_vertical_radius(deg_to_rad(lat_deg)), 1e-6);
  }
}

TEST(Strapdown, QuaternionExpLogRoundTrip) {
  for (const Eigen::Vector3d& phi : {Eigen::Vector3d(1e-12, -2e-12, 0), Eigen::Vector3d(0.01, -0.02, 0.03),
                                    Eigen::Vector3d(1.0, 2.0, -0.5)}) {
    EXPECT_LT((quat_log(quat_exp(phi)) - phi).norm(), 1e-14 + 1e-12 * phi.norm());
  }
}

TEST(Strapdown, StationaryPerfectImuSensesEarthRateAndGravity) {
  TruthSample a;
  a.lat_rad = deg_to_rad(45.0);
  a.attitude.heading = deg_to_rad(30.0);
  TruthSample b = a;
  b.stamp = from_seconds(0.01);
  const ImuIncrement inc = ideal_increment(a, b);
  const Eigen::Matrix3d R_N_B = R_N_B_from_euler(0, 0, a.attitude.heading);
  const Eigen::Vector3d w_B = inc.dtheta_B_rad / 0.01, f_B = inc.dv_B_mps / 0.01;
  EXPECT_LT((R_N_B * w_B - geo::earth_rate_N(a.lat_rad)).norm(), 1e-12);
  EXPECT_NEAR((R_N_B * f_B).z(), -geo::normal_gravity(a.lat_rad), 1e-9);
  EXPECT_LT(std::hypot((R_N_B * f_B).x(), (R_N_B * f_B).y()), 1e-9);
}

TEST(Strapdown, PerfectImuReproducesTruthOverTenMinutesOfTurnsAndDives) {
  const auto truth = testing::make_trajectory(testing::turns_and_dives, deg_to_rad(59.4), deg_to_rad(10.5), 40.0,
                                              600.0, 100.0, 4);
  NavState x = nav_state_from_truth(truth.front());
  double worst_m = 0, worst_depth_m = 0, worst_att = 0, worst_v = 0;
  for (std::size_t k = 1; k < truth.size(); ++k) {
    const ImuIncrement inc = ideal_increment(truth[k - 1], truth[k]);
    strapdown_step(x, inc.dtheta_B_rad, inc.dv_B_mps, inc.dt_s);
    worst_m = std::max(worst_m, horizontal_error_m(x, truth[k]));
    worst_depth_m = std::max(worst_depth_m, std::abs(x.depth_m() - truth[k].depth_m));
    const Eigen::Quaterniond q(R_N_B_from_euler(truth[k].attitude.roll, truth[k].attitude.pitch, truth[k].attitude.heading));
    worst_att = std::max(worst_att, quat_log(q * x.q_N_B.conjugate()).norm());
    worst_v = std::max(worst_v, (x.v_N_mps - truth[k].v_N_mps).norm());
  }
  const auto d = geo::displacement({truth.front().lat_rad, truth.front().lon_rad},
                                   {truth.back().lat_rad, truth.back().lon_rad});
  std::cout << "perfect IMU, 600 s, " << truth.size() << " samples, net travel " << std::hypot(d.north_m, d.east_m)
            << " m: worst horizontal " << worst_m << " m, depth " << worst_depth_m << " m, attitude " << worst_att
            << " rad, velocity " << worst_v << " m/s\n";
  EXPECT_LT(worst_m, 0.1);
  EXPECT_LT(worst_depth_m, 0.1);
  EXPECT_LT(worst_att, 1e-9);
  EXPECT_LT(worst_v, 1e-4);
}

/// A stationary INS at 45° with the vertical channel held at the truth (as a depth sensor would).
struct StationaryRun {
  std::vector<double> t_s, heading_err_rad, v_east_mps, v_north_mps, east_err_m;
};

StationaryRun run_stationary(const Eigen::Vector3d& gyro_bias_B_rps, double duration_s, double rate_hz) {
  TruthSample a;
  a.lat_rad = deg_to_rad(45.0);
  a.lon_rad = deg_to_rad(5.0);
  a.depth_m = 100.0;
  TruthSample b = a;
  b.stamp = from_seconds(1.0 / rate_hz);
  const ImuIncrement inc = ideal_increment(a, b);
  NavState x = nav_state_from_truth(a);
  StationaryRun r;
  const auto n = static_cast<long>(duration_s * rate_hz);
  for (long k = 1; k <= n; ++k) {
    strapdown_step(x, inc.dtheta_B_rad + gyro_bias_B_rps * inc.dt_s, inc.dv_B_mps, inc.dt_s);
    x.height_m = -a.depth_m;
    x.v_N_mps.z() = 0;
    if (k % static_cast<long>(rate_hz) == 0) {
      r.t_s.push_back(static_cast<double>(k) / rate_hz);
      r.heading_err_rad.push_back(wrap_pi(euler_from_R_N_B(x.q_N_B.toRotationMatrix()).heading - a.attitude.heading));
      r.v_east_mps.push_back(x.v_N_mps.y());
      r.v_north_mps.push_back(x.v_N_mps.x());
      r.east_err_m.push_back(geo::displacement({a.lat_rad, a.lon_rad}, {x.lat_rad, x.lon_rad}, -a.depth_m).east_m);
    }
  }
  return r;
}

TEST(Strapdown, StationaryDownGyroBiasGivesHeadingDriftOfBiasTimesTime) {
  const double b = 0.1 * kDegToRad / 3600.0;  // 0.1 deg/h on the down (z) gyro, heading north
  const auto r = run_stationary(Eigen::Vector3d(0, 0, b), 3600.0, 10.0);
  const double expected = b * 3600.0;
  std::cout << "heading drift after 1 h: " << rad_to_deg(r.heading_err_rad.back()) << " deg (bias x t = "
            << rad_to_deg(expected) << " deg)\n";
  EXPECT_NEAR(r.heading_err_rad.back(), expected, 0.02 * expected);
  EXPECT_NEAR(r.heading_err_rad[599], b * 600.0, 0.02 * b * 600.0);
}

TEST(Strapdown, StationaryNorthGyroBiasShowsSchulerOscillation) {
  // Single-channel theory (Titterton & Weston 2004 eq. 12.x): a north gyro bias b tilts the platform and
  // the east velocity error is −bR(1 − cos ω_s t): peak 2bR at T_s/2, back to zero at T_s = 2π√(R/g).
  const double b = 0.01 * kDegToRad / 3600.0;
  const auto r = run_stationary(Eigen::Vector3d(b, 0, 0), 6000.0, 10.0);
  const double lat = deg_to_rad(45.0);
  const double R = std::sqrt(geo::meridian_radius(lat) * geo::prime_vertical_radius(lat)) - 100.0;
  const double g = geo::normal_gravity(lat, -100.0);
  const double T_s = 2 * std::numbers::pi * std::sqrt(R / g);
  std::size_t i_peak = 0;
  for (std::size_t i = 0; i < r.t_s.size(); ++i) {
    if (std::abs(r.v_east_mps[i]) > std::abs(r.v_east_mps[i_peak])) i_peak = i;
  }
  // First return of the east velocity error to its minimum after the peak.
  std::size_t i_min = i_peak;
  for (std::size_t i = i_peak; i < r.t_s.size(); ++i) {
    if (std::abs(r.v_east_mps[i]) < std::abs(r.v_east_mps[i_min])) i_min = i;
  }
  std::cout << "Schuler: T_s theory " << T_s / 60 << " min; east velocity error peak " << r.v_east_mps[i_peak]
            << " m/s at " << r.t_s[i_peak] / 60 << " min (theory " << 2 * b * R << " at " << T_s / 120
            << "), back to " << r.v_east_mps[i_min] << " m/s at " << r.t_s[i_min] / 60 << " min\n";
  EXPECT_NEAR(T_s / 60.0, 84.4, 0.3);
  EXPECT_NEAR(r.t_s[i_peak], T_s / 2, 60.0);
  EXPECT_NEAR(std::abs(r.v_east_mps[i_peak]), 2 * b * R, 0.05 * 2 * b * R);
  EXPECT_NEAR(r.t_s[i_min], T_s, 60.0);
  EXPECT_LT(std::abs(r.v_east_mps[i_min]), 0.05 * 2 * b * R);
  // Position: −bR(t − sin(ω_s t)/ω_s), i.e. −bR·T_s after one Schuler period.
  const std::size_t i_T = static_cast<std::size_t>(std::llround(T_s)) - 1;
  EXPECT_NEAR(std::abs(r.east_err_m[i_T]), b * R * T_s, 0.05 * b * R * T_s);
}

}  // namespace
}  // namespace terrlab::ins
