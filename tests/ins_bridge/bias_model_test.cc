/// The bias model: dead reckoning with heading, surge and depth biases and a random walk; covariance
/// growing with distance; fixes correct position and estimate the biases.
#include <gtest/gtest.h>

#include <cmath>

#include "common/core/rotations.h"
#include "common/core/wgs84.h"
#include "ins_bridge/bias_model.h"
#include "tests/ins_bridge/trajectory.h"

namespace terrlab::ins {
namespace {

testing::Motion straight_east(double) {
  testing::Motion m;
  m.speed_mps = 2.0;
  m.heading_rad = M_PI / 2;
  return m;
}

TEST(BiasModel, DeadReckonsWithTheBiasesAndNoRandomWalk) {
  BiasModelOptions o;
  o.heading_bias_rad = deg_to_rad(1.0);
  o.surge_scale = 0.01;
  o.depth_bias_m = 0.5;
  o.random_walk_m_per_sqrt_s = 0.0;
  BiasModel m(o, 1);
  const auto truth = testing::make_trajectory(straight_east, deg_to_rad(45), 0.0, 20.0, 500.0, 10.0, 1);
  for (const auto& t : truth) m.add_truth(t);
  const NavOutput nav = m.latest();
  const auto d = geo::displacement({truth.back().lat_rad, truth.back().lon_rad}, {nav.lat_rad, nav.lon_rad}, -20.0);
  // 1000 m east with +1° heading bias (towards south for an eastward course) and +1 % speed.
  EXPECT_NEAR(d.east_m, 1010.0 * std::cos(deg_to_rad(1.0)) - 1000.0, 0.05);
  EXPECT_NEAR(d.north_m, -1010.0 * std::sin(deg_to_rad(1.0)), 0.05);
  EXPECT_NEAR(nav.depth_m, 20.5, 1e-9);
  EXPECT_NEAR(nav.heading_rad, M_PI / 2 + deg_to_rad(1.0), 1e-12);
  // Covariance: cross-track grows as σψ·distance, along-track as σs·distance.
  const double D = 1000.0;
  EXPECT_NEAR(nav.cov_NE_m2(0, 0), 1.0 + std::pow(o.heading_std_rad * D, 2), 0.01 * std::pow(o.heading_std_rad * D, 2));
  EXPECT_NEAR(nav.cov_NE_m2(1, 1), 1.0 + std::pow(o.surge_scale_std * D, 2), 0.01 * std::pow(o.surge_scale_std * D, 2));
}

TEST(BiasModel, RandomWalkGrowsTheCovarianceWithTime) {
  BiasModelOptions o;
  o.random_walk_m_per_sqrt_s = 0.1;
  o.heading_std_rad = 0;
  o.surge_scale_std = 0;
  o.initial_std_m = 0;
  BiasModel m(o, 2);
  testing::Motion still;
  const auto truth = testing::make_trajectory([&](double) { return still; }, 0.1, 0.2, 10.0, 100.0, 10.0, 1);
  for (const auto& t : truth) m.add_truth(t);
  EXPECT_NEAR(m.latest().cov_NE_m2(0, 0), 0.01 * 100.0, 1e-9);
}

TEST(BiasModel, FixesCorrectPositionAndEstimateTheHeadingBias) {
  BiasModelOptions o;
  o.heading_bias_rad = deg_to_rad(2.0);
  o.random_walk_m_per_sqrt_s = 0.0;
  o.heading_std_rad = deg_to_rad(3.0);
  BiasModel m(o, 3);
  const auto truth = testing::make_trajectory(straight_east, deg_to_rad(45), 0.0, 20.0, 1000.0, 10.0, 1);
  double err_before_first = 0;
  for (std::size_t k = 0; k < truth.size(); ++k) {
    m.add_truth(truth[k]);
    if (k > 0 && k % 1000 == 0) {  // a perfect-ish fix every 100 s, 0.5 s late
      const auto& tf = truth[k - 5];
      if (k == 1000) {
        const auto nav = *m.nav_at(tf.stamp);
        const auto d = geo::displacement({tf.lat_rad, tf.lon_rad}, {nav.lat_rad, nav.lon_rad});
        err_before_first = std::hypot(d.north_m, d.east_m);
      }
      PositionFixSample f;
      f.t = tf.stamp;
      f.lat_rad = tf.lat_rad;
      f.lon_rad = tf.lon_rad;
      f.cov_NED_m2 = Eigen::Matrix3d::Identity();
      EXPECT_EQ(m.add_fix(f), FixOutcome::kAccepted);
    }
  }
  const NavOutput nav = m.latest();
  const auto d = geo::displacement({truth.back().lat_rad, truth.back().lon_rad}, {nav.lat_rad, nav.lon_rad});
  EXPECT_GT(err_before_first, 5.0);
  EXPECT_LT(std::hypot(d.north_m, d.east_m), 2.0);
  EXPECT_NEAR(nav.heading_rad, M_PI / 2, deg_to_rad(0.1));  // the heading bias is estimated away
  EXPECT_EQ(m.fixes_accepted(), 10u);
  PositionFixSample far;
  far.t = truth.back().stamp;
  const auto p = geo::offset({truth.back().lat_rad, truth.back().lon_rad}, 500.0, 0.0);
  far.lat_rad = p.lat_rad;
  far.lon_rad = p.lon_rad;
  far.cov_NED_m2 = Eigen::Matrix3d::Identity();
  EXPECT_EQ(m.add_fix(far), FixOutcome::kRejectedGate);
  EXPECT_EQ(m.fixes_rejected(), 1u);
}

}  // namespace
}  // namespace terrlab::ins
