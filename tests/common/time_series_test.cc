/// The one interpolator between timed samples: where a time falls, the value there, and what a pose is made of.
#include "common/core/time_series.h"

#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <numbers>
#include <vector>

#include "common/core/truth_sample.h"

namespace terrlab {
namespace {

constexpr double kPi = std::numbers::pi;

struct Sample {
  SimTime stamp;
  double value;
};
SimTime stamp_of(const Sample& s) { return s.stamp; }
SimTime ms(int v) { return std::chrono::milliseconds(v); }

const std::vector<Sample> kSeries = {{ms(0), 1.0}, {ms(100), 3.0}, {ms(400), -3.0}};

TEST(TimeSeries, BracketsATimeBetweenAndOnSamples) {
  const auto b = bracket(kSeries, ms(250), stamp_of);
  ASSERT_TRUE(b);
  EXPECT_EQ(b->before, 1U);
  EXPECT_EQ(b->after, 2U);
  EXPECT_DOUBLE_EQ(b->fraction, 0.5);
  const auto first = bracket(kSeries, ms(0), stamp_of);
  ASSERT_TRUE(first);
  EXPECT_EQ(first->before, 0U);
  EXPECT_EQ(first->fraction, 0.0);
  const auto on = bracket(kSeries, ms(100), stamp_of);
  ASSERT_TRUE(on);
  EXPECT_EQ(on->before, 1U) << "a sample at t is the one before";
  EXPECT_EQ(on->after, 2U);
  EXPECT_EQ(on->fraction, 0.0);
  const auto last = bracket(kSeries, ms(400), stamp_of);
  ASSERT_TRUE(last);
  EXPECT_EQ(last->before, 2U);
  EXPECT_EQ(last->after, 2U);
  EXPECT_EQ(last->fraction, 0.0);
}

TEST(TimeSeries, OnASampleTheIntervalItEndsWhenAsked) {
  const auto on = bracket(kSeries, ms(100), stamp_of, OnSample::kEndsInterval);
  ASSERT_TRUE(on);
  EXPECT_EQ(on->before, 0U);
  EXPECT_EQ(on->after, 1U);
  EXPECT_EQ(on->fraction, 1.0);
  const auto last = bracket(kSeries, ms(400), stamp_of, OnSample::kEndsInterval);
  ASSERT_TRUE(last);
  EXPECT_EQ(last->before, 1U);
  EXPECT_EQ(last->after, 2U);
  EXPECT_EQ(last->fraction, 1.0);
  const auto first = bracket(kSeries, ms(0), stamp_of, OnSample::kEndsInterval);
  ASSERT_TRUE(first);
  EXPECT_EQ(first->before, 0U) << "the first sample still starts an interval";
  EXPECT_EQ(first->after, 1U);
  EXPECT_EQ(first->fraction, 0.0);
  const auto between = bracket(kSeries, ms(250), stamp_of, OnSample::kEndsInterval);
  ASSERT_TRUE(between);
  EXPECT_EQ(between->before, 1U);
  EXPECT_DOUBLE_EQ(between->fraction, 0.5);
  const std::vector<Sample> one = {{ms(5), 2.0}};
  const auto single = bracket(one, ms(5), stamp_of, OnSample::kEndsInterval);
  ASSERT_TRUE(single);
  EXPECT_EQ(single->after, 0U);
  EXPECT_FALSE(bracket(kSeries, ms(401), stamp_of, OnSample::kEndsInterval));
}

TEST(TimeSeries, NothingOutsideTheSeries) {
  EXPECT_FALSE(bracket(kSeries, ms(-1), stamp_of));
  EXPECT_FALSE(bracket(kSeries, ms(400) + SimTime(1), stamp_of));
  EXPECT_FALSE(bracket(std::vector<Sample>{}, ms(0), stamp_of));
  const std::deque<Sample> one = {{ms(5), 2.0}};
  ASSERT_TRUE(bracket(one, ms(5), stamp_of));
  EXPECT_FALSE(bracket(one, ms(6), stamp_of));
}

TEST(TimeSeries, ValueAtInterpolatesAndGivesSamplesBackExactly) {
  auto linear = [](const Sample& a, const Sample& b, double u, SimTime) { return lerp(a.value, b.value, u); };
  EXPECT_DOUBLE_EQ(*value_at(kSeries, ms(50), stamp_of, linear), 2.0);
  EXPECT_DOUBLE_EQ(*value_at(kSeries, ms(300), stamp_of, linear), -1.0);
  for (const Sample& s : kSeries) EXPECT_EQ(*value_at(kSeries, s.stamp, stamp_of, linear), s.value);
  EXPECT_FALSE(value_at(kSeries, ms(401), stamp_of, linear));
}

TEST(TimeSeries, LongitudesAndAnglesGoTheShortWayAcrossPi) {
  EXPECT_NEAR(lerp_longitude(kPi - 0.01, -kPi + 0.01, 0.5), kPi, 1e-12) << "not wrapped";
  EXPECT_NEAR(lerp_longitude(kPi - 0.01, -kPi + 0.01, 0.75), kPi + 0.005, 1e-12);
  EXPECT_NEAR(lerp_angle(kPi - 0.01, -kPi + 0.01, 0.75), -kPi + 0.005, 1e-12) << "wrapped";
  EXPECT_NEAR(lerp_angle(0.2, 0.4, 0.5), 0.3, 1e-15);
  const Euler e = lerp_euler({0.1, -0.2, 3.1}, {0.3, 0.0, -3.1}, 0.5);
  EXPECT_NEAR(e.roll, 0.2, 1e-15);
  EXPECT_NEAR(e.pitch, -0.1, 1e-15);
  EXPECT_NEAR(std::abs(e.heading), kPi, 1e-12);
}

TEST(TimeSeries, SlerpOfAttitudesEndsOnThemAndTurnsAcrossPi) {
  const Euler a{0.1, 0.2, 3.0}, b{-0.1, 0.1, -3.0};
  EXPECT_TRUE(Eigen::Quaterniond(slerp_attitude(a, b, 0.0)).isApprox(Eigen::Quaterniond(R_N_B_from_euler(a)), 1e-14));
  EXPECT_NEAR(slerp_attitude(a, b, 1.0).angularDistance(Eigen::Quaterniond(R_N_B_from_euler(b))), 0.0, 1e-12);
  const Euler mid = euler_from_R_N_B(slerp_attitude({0, 0, 3.0}, {0, 0, -3.0}, 0.5).toRotationMatrix());
  EXPECT_NEAR(std::abs(mid.heading), kPi, 1e-12) << "through pi, not through 0";
}

TEST(TruthPose, ExactOnSamplesLinearBetweenNothingOutside) {
  std::vector<TruthSample> truth(2);
  truth[0].stamp = ms(0);
  truth[0].lat_rad = 0.6;
  truth[0].lon_rad = -2.1;
  truth[0].depth_m = 40.0;
  truth[0].attitude = {0.0, 0.0, 1.0};
  truth[1] = truth[0];
  truth[1].stamp = ms(200);
  truth[1].lat_rad = 0.6000002;
  truth[1].depth_m = 42.0;
  truth[1].attitude.heading = 1.2;
  const auto on = truth_pose_at(truth, ms(0));
  ASSERT_TRUE(on);
  EXPECT_EQ(on->lat_rad, truth[0].lat_rad);
  EXPECT_EQ(on->depth_m, truth[0].depth_m);
  const auto end = truth_pose_at(truth, ms(200));
  ASSERT_TRUE(end);
  EXPECT_EQ(end->lat_rad, truth[1].lat_rad);
  EXPECT_EQ(end->stamp, ms(200));
  const auto mid = truth_pose_at(truth, ms(50));
  ASSERT_TRUE(mid);
  EXPECT_EQ(mid->stamp, ms(50));
  EXPECT_DOUBLE_EQ(mid->depth_m, 40.5);
  EXPECT_NEAR(mid->lat_rad, 0.60000005, 1e-15);
  EXPECT_NEAR(euler_from_R_N_B(mid->q_N_B.toRotationMatrix()).heading, 1.05, 1e-12);
  EXPECT_FALSE(truth_pose_at(truth, ms(201)));
}

}  // namespace
}  // namespace terrlab
