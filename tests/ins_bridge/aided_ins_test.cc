/// The aided INS: ESKF consistency (NEES over a 50-run Monte Carlo), TRN fixes (covariance and error
/// reduced, delayed fixes fused at their stamps, the NIS gate), DVL bottom lock, determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include <Eigen/Cholesky>

#include "common/core/rotations.h"
#include "common/core/wgs84.h"
#include "ins_bridge/aided_ins.h"
#include "ins_bridge/so3.h"
#include "tests/ins_bridge/trajectory.h"

namespace terrlab::ins {
namespace {

/// The true error δx = truth − estimate, in the filter's convention (eskf.h).
ErrorVector true_error(const AidedIns& ins, const TruthSample& t) {
  const NavState& x = ins.state();
  ErrorVector dx;
  double rm, re;
  wgs84_radii(x.lat_rad, rm, re);
  dx(0) = (t.lat_rad - x.lat_rad) * (rm + x.height_m);
  dx(1) = wrap_pi(t.lon_rad - x.lon_rad) * (re + x.height_m) * std::cos(x.lat_rad);
  dx(2) = t.depth_m - x.depth_m();
  dx.segment<3>(3) = t.v_N_mps - x.v_N_mps;
  const Eigen::Quaterniond q(R_N_B_from_euler(t.attitude.roll, t.attitude.pitch, t.attitude.heading));
  dx.segment<3>(6) = quat_log(q * x.q_N_B.conjugate());
  dx.segment<3>(9) = ins.imu().accel_bias_mps2() - x.b_a_mps2;
  dx.segment<3>(12) = ins.imu().gyro_bias_rps() - x.b_g_rps;
  dx.segment<3>(15) = ins.imu().gyro_scale_factor() - x.gyro_scale_factor;
  return dx;
}

/// NEES of the first 15 states (position, velocity, attitude, biases; the scale factors are zero and
/// known exactly in this test) = δxᵀ P⁻¹ δx of the marginal, computed on the correlation matrix (the
/// states span 13 orders of magnitude).
constexpr int kNeesStates = 15;
double nees(const ErrorVector& dx_all, const ErrorCov& P_all) {
  using Vec = Eigen::Matrix<double, kNeesStates, 1>;
  using Mat = Eigen::Matrix<double, kNeesStates, kNeesStates>;
  const Vec dx = dx_all.head<kNeesStates>();
  const Mat P = P_all.topLeftCorner<kNeesStates, kNeesStates>();
  const Vec d = P.diagonal().cwiseSqrt();
  const Vec z = dx.cwiseQuotient(d);
  const Mat Pn = P.cwiseQuotient(d * d.transpose());
  return z.dot(Eigen::LDLT<Mat>(Pn).solve(z));
}

/// χ² quantile by Wilson-Hilferty (accurate to 1e-3 relative for k of several hundred).
double chi2_quantile(double z, double k) {
  const double a = 2.0 / (9.0 * k);
  return k * std::pow(1.0 - a + z * std::sqrt(a), 3);
}

/// Options whose simulated IMU is exactly what the filter models (no turn-on bias, no scale factor).
AidedInsOptions consistent_options() {
  AidedInsOptions o;
  o.imu = imu_grade("tactical");
  o.imu.gyro_bias_rps = 0;
  o.imu.accel_bias_mps2 = 0;
  o.imu.gyro_scale_factor = 0;
  o.imu.accel_scale_factor = 0;
  o.imu.gyro_bias_instability_rps = rps_from_deg_per_h(1.0);
  o.imu.accel_bias_instability_mps2 = mps2_from_mg(1.0);
  o.imu.gyro_bias_tau_s = o.imu.accel_bias_tau_s = 100.0;
  o.imu_rate_hz = 50;
  o.dvl.scale_factor = 0;
  o.dvl.noise_std_mps = 0.01;
  o.heading.enabled = true;
  o.heading.noise_std_rad = deg_to_rad(0.5);
  o.gnss.enabled = false;
  o.initial.horizontal_std_m = 2.0;
  o.initial.heading_std_rad = deg_to_rad(1.0);
  return o;
}

TEST(AidedIns, NeesOverFiftyRunsIsInsideItsNinetyFivePercentInterval) {
  const int runs = 50;
  const auto truth = testing::make_trajectory(testing::s_turn, deg_to_rad(36.8), deg_to_rad(-121.9), 50.0, 60.0, 50.0, 2);
  const std::vector<double> eval_s = {10.0, 20.0, 30.0, 40.0, 50.0, 60.0};
  std::vector<double> sum(eval_s.size(), 0.0);
  for (int r = 0; r < runs; ++r) {
    AidedIns ins(consistent_options(), 1000 + static_cast<std::uint64_t>(r));
    std::size_t e = 0;
    for (const auto& t : truth) {
      ins.add_truth(t);
      if (e < eval_s.size() && std::abs(to_seconds(t.stamp) - eval_s[e]) < 1e-9) {
        sum[e] += nees(true_error(ins, t), ins.covariance());
        ++e;
      }
    }
  }
  const double k = runs * kNeesStates;
  const double lo = chi2_quantile(-1.959964, k) / runs, hi = chi2_quantile(1.959964, k) / runs;
  std::cout << "mean NEES over " << runs << " runs (15 states), 95% interval [" << lo << ", " << hi << "]:";
  for (std::size_t i = 0; i < eval_s.size(); ++i) std::cout << " t=" << eval_s[i] << "s " << sum[i] / runs;
  std::cout << "\n";
  int inside = 0;
  for (double s : sum) inside += (s / runs >= lo && s / runs <= hi) ? 1 : 0;
  EXPECT_GE(inside, static_cast<int>(eval_s.size()) - 1) << "NEES outside its 95% interval at more than one time";
  EXPECT_GE(sum.back() / runs, lo);
  EXPECT_LE(sum.back() / runs, hi);
}

double horizontal_error(const NavState& x, const TruthSample& t) {
  const auto d = geo::displacement({x.lat_rad, x.lon_rad}, {t.lat_rad, t.lon_rad}, -t.depth_m);
  return std::hypot(d.north_m, d.east_m);
}

PositionFixSample fix_at(const TruthSample& t, double north_m, double east_m, double std_m) {
  PositionFixSample f;
  f.t = t.stamp;
  f.estimator = "pmf";
  const auto p = geo::offset({t.lat_rad, t.lon_rad}, north_m, east_m, -t.depth_m);
  f.lat_rad = p.lat_rad;
  f.lon_rad = p.lon_rad;
  f.depth_m = t.depth_m;
  f.cov_NED_m2 = Eigen::Matrix3d::Identity() * std_m * std_m;
  return f;
}

AidedInsOptions trn_options() {
  AidedInsOptions o;
  o.imu = imu_grade("tactical");
  o.imu_rate_hz = 50;
  o.initial.horizontal_std_m = 30.0;
  return o;
}

TEST(AidedIns, DelayedTrnFixReducesHorizontalCovarianceAndError) {
  const auto truth = testing::make_trajectory(testing::s_turn, deg_to_rad(36.8), deg_to_rad(-121.9), 50.0, 60.0, 50.0, 2);
  AidedIns ins(trn_options(), 7);
  std::size_t k = 0;
  for (; to_seconds(truth[k].stamp) < 40.0; ++k) ins.add_truth(truth[k]);
  const std::size_t i_fix = k - 50;  // the fix is for one second ago
  const double err_before = horizontal_error(ins.state(), truth[k - 1]);
  const double trace_before = ins.covariance().topLeftCorner<2, 2>().trace();
  ASSERT_GT(err_before, 10.0) << "precondition: a large initial error (seed 7)";
  const auto outcome = ins.add_fix(fix_at(truth[i_fix], 1.0, -0.5, 3.0));
  EXPECT_EQ(outcome, FixOutcome::kAccepted) << "NIS " << ins.last_nis();
  const double err_after = horizontal_error(ins.state(), truth[k - 1]);
  const double trace_after = ins.covariance().topLeftCorner<2, 2>().trace();
  std::cout << "TRN fix: horizontal error " << err_before << " -> " << err_after << " m, trace(P_NE) "
            << trace_before << " -> " << trace_after << " m^2\n";
  EXPECT_LT(err_after, 0.3 * err_before);
  EXPECT_LT(trace_after, 0.1 * trace_before);
  EXPECT_EQ(ins.fixes_accepted(), 1u);
  EXPECT_EQ(ins.fixes_rejected(), 0u);
  ASSERT_TRUE(ins.nav_at(truth[k - 1].stamp));
  EXPECT_EQ(ins.nav_at(truth[k - 1].stamp)->fixes_accepted, 1u);
}

TEST(AidedIns, LateFixGivesTheSameStateAsAnOnTimeFix) {
  const auto truth = testing::make_trajectory(testing::s_turn, deg_to_rad(36.8), deg_to_rad(-121.9), 50.0, 30.0, 50.0, 2);
  AidedIns on_time(trn_options(), 3), late(trn_options(), 3);
  // A fix between two epochs (stamp 12.345 s), given to one INS when it gets there and to the other 5 s later.
  PositionFixSample f = fix_at(truth[617], 0.0, 0.0, 2.0);
  f.t = from_seconds(12.345);
  std::size_t k = 0;
  for (; k < truth.size(); ++k) {
    on_time.add_truth(truth[k]);
    late.add_truth(truth[k]);
    if (truth[k].stamp == from_seconds(12.34)) {
      EXPECT_EQ(on_time.add_fix(f), FixOutcome::kPending);  // not yet at 12.345: fused at the next epoch
    }
    if (truth[k].stamp == from_seconds(17.34)) {
      EXPECT_EQ(late.add_fix(f), FixOutcome::kAccepted);
    }
  }
  EXPECT_EQ(on_time.fixes_accepted(), 1u);
  const NavState& a = on_time.state();
  const NavState& b = late.state();
  EXPECT_NEAR(a.lat_rad, b.lat_rad, 1e-14);
  EXPECT_NEAR(a.lon_rad, b.lon_rad, 1e-14);
  EXPECT_NEAR(a.height_m, b.height_m, 1e-9);
  EXPECT_LT((on_time.covariance() - late.covariance()).norm(), 1e-12);
}

TEST(AidedIns, FixFarOutsideTheGateIsRejectedAndCounted) {
  const auto truth = testing::make_trajectory(testing::s_turn, deg_to_rad(36.8), deg_to_rad(-121.9), 50.0, 20.0, 50.0, 2);
  AidedIns ins(trn_options(), 5);
  for (const auto& t : truth) ins.add_truth(t);
  const NavState before = ins.state();
  const ErrorCov P_before = ins.covariance();
  EXPECT_EQ(ins.add_fix(fix_at(truth[900], 800.0, -600.0, 3.0)), FixOutcome::kRejectedGate);
  std::cout << "far fix NIS " << ins.last_nis() << " (gate " << chi2_2dof_quantile(0.999) << ")\n";
  EXPECT_GT(ins.last_nis(), chi2_2dof_quantile(0.999));
  EXPECT_EQ(ins.fixes_rejected(), 1u);
  EXPECT_EQ(ins.fixes_accepted(), 0u);
  EXPECT_EQ(ins.state().lat_rad, before.lat_rad);
  EXPECT_EQ(ins.covariance(), P_before);
  // Too old, and invalid, fixes are rejected too.
  PositionFixSample old = fix_at(truth[0], 0, 0, 3.0);
  EXPECT_EQ(ins.add_fix(old), FixOutcome::kAccepted);  // 20 s < history_s
  // Each outcome counted by its reason, the accepted fix's NIS kept for the mean.
  EXPECT_EQ(ins.fix_counts().rejected_gate, 1u);
  EXPECT_EQ(ins.fix_counts().accepted, 1u);
  EXPECT_EQ(ins.fix_counts().nis_sum_accepted, ins.last_nis());
  AidedInsOptions short_history = trn_options();
  short_history.history_s = 1.0;
  AidedIns ins2(short_history, 5);
  for (const auto& t : truth) ins2.add_truth(t);
  EXPECT_EQ(ins2.add_fix(old), FixOutcome::kRejectedTooOld);
  PositionFixSample nan = fix_at(truth[990], 0, 0, 3.0);
  nan.cov_NED_m2(0, 0) = std::nan("");
  EXPECT_EQ(ins2.add_fix(nan), FixOutcome::kRejectedInvalid);
  EXPECT_EQ(ins2.fixes_rejected(), 2u);
  EXPECT_EQ(ins2.fix_counts().rejected_late, 1u);
  EXPECT_EQ(ins2.fix_counts().rejected_invalid, 1u);
  EXPECT_EQ(ins2.fix_counts().rejected_gate, 0u);
  EXPECT_EQ(ins2.fix_counts().accepted, 0u);
}

TEST(AidedIns, DvlLosesBottomLockAboveItsRange) {
  AidedInsOptions o = trn_options();
  o.dvl.max_range_m = 100.0;
  auto truth = testing::make_trajectory(testing::s_turn, deg_to_rad(36.8), deg_to_rad(-121.9), 50.0, 20.0, 50.0, 2, 150.0);
  for (std::size_t i = 0; i < truth.size() / 2; ++i) truth[i].altitude_m = 50.0;
  AidedIns ins(o, 1);
  for (const auto& t : truth) ins.add_truth(t);
  // 5 Hz over 20 s: 101 pings; those from 10.0 s to 20.0 s (51) out of range.
  EXPECT_EQ(ins.sensors().dvl_lock_lost(), 51u);
}

TEST(AidedIns, SameSeedSameOutputDifferentSeedDifferentOutput) {
  const auto truth = testing::make_trajectory(testing::s_turn, deg_to_rad(36.8), deg_to_rad(-121.9), 50.0, 10.0, 50.0, 2);
  AidedIns a(trn_options(), 11), b(trn_options(), 11), c(trn_options(), 12);
  for (const auto& t : truth) {
    a.add_truth(t);
    b.add_truth(t);
    c.add_truth(t);
  }
  EXPECT_EQ(a.state().lat_rad, b.state().lat_rad);
  EXPECT_EQ(a.covariance(), b.covariance());
  EXPECT_NE(a.state().lat_rad, c.state().lat_rad);
}

TEST(AidedIns, OutputStandardDeviationsComeFromTheCovariance) {
  const auto truth = testing::make_trajectory(testing::s_turn, deg_to_rad(36.8), deg_to_rad(-121.9), 50.0, 5.0, 50.0, 2);
  AidedIns ins(trn_options(), 2);
  for (const auto& t : truth) ins.add_truth(t);
  const NavOutput o = ins.latest();
  const ErrorCov& P = ins.covariance();
  EXPECT_DOUBLE_EQ(o.north_std_m, std::sqrt(P(0, 0)));
  EXPECT_DOUBLE_EQ(o.cov_NE_m2(0, 1), P(0, 1));
  EXPECT_GT(o.heading_std_rad, 0.0);
  EXPECT_LT(o.heading_std_rad, deg_to_rad(1.0));
  EXPECT_GT(o.roll_std_rad, 0.0);
  EXPECT_NEAR(o.depth_m, truth.back().depth_m, 1.0);
}

TEST(AidedIns, OneStepPredictionMatchesTheLaterSolution) {
  const auto truth = testing::make_trajectory(testing::turns_and_dives, deg_to_rad(36.8), deg_to_rad(-121.9), 50.0,
                                              30.0, 100.0, 2);
  AidedInsOptions o = trn_options();
  o.imu_rate_hz = 100;
  AidedIns ins(o, 4);
  std::size_t k = 0;
  for (; to_seconds(truth[k].stamp) < 20.0 - 1e-9; ++k) ins.add_truth(truth[k]);
  ins.add_truth(truth[k]);  // at 20.0 s
  EXPECT_FALSE(ins.predict(truth[k - 1].stamp));  // before the latest epoch
  const auto predicted = *ins.predict(from_seconds(20.1));
  for (++k; to_seconds(truth[k].stamp) < 20.1 - 1e-9; ++k) ins.add_truth(truth[k]);
  ins.add_truth(truth[k]);
  const auto actual = *ins.nav_at(from_seconds(20.1));
  const auto d = geo::displacement({actual.lat_rad, actual.lon_rad}, {predicted.lat_rad, predicted.lon_rad});
  std::cout << "0.1 s prediction vs solution: " << std::hypot(d.north_m, d.east_m) * 1000 << " mm, heading "
            << rad_to_deg(wrap_pi(predicted.heading_rad - actual.heading_rad)) << " deg\n";
  EXPECT_LT(std::hypot(d.north_m, d.east_m), 0.005);
  EXPECT_NEAR(predicted.depth_m, actual.depth_m, 0.005);
  EXPECT_LT(std::abs(wrap_pi(predicted.heading_rad - actual.heading_rad)), deg_to_rad(0.1));
  EXPECT_GE(predicted.north_std_m, ins.nav_at(from_seconds(20.0))->north_std_m);
}

TEST(AidedIns, GnssAtTheSurfaceOnly) {
  // 60 s at the surface (GNSS 1 Hz, 3 m), then the same S-turn at 50 m: no GNSS below max_depth_m.
  auto motion = [](double t) {
    testing::Motion m = testing::s_turn(t);
    m.pitch_rad = t < 60.0 ? 0.0 : (t < 80.0 ? -deg_to_rad(20.0) : 0.0);
    return m;
  };
  const auto truth = testing::make_trajectory(motion, deg_to_rad(36.8), deg_to_rad(-121.9), 0.0, 120.0, 50.0, 2);
  AidedInsOptions o = trn_options();  // 30 m initial horizontal sigma
  AidedIns ins(o, 8);
  double std_at_60 = 0;
  for (const auto& t : truth) {
    ins.add_truth(t);
    if (t.stamp == from_seconds(60.0)) std_at_60 = ins.latest().north_std_m;
  }
  EXPECT_LT(std_at_60, 2.5);  // GNSS pulled 30 m down to about its own 3 m / sqrt(n)
  EXPECT_GT(truth.back().depth_m, 5.0);
  EXPECT_LT(horizontal_error(ins.state(), truth.back()), 8.0);
}

}  // namespace
}  // namespace terrlab::ins
