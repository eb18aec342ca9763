// Interpolation of the truth trajectory at exact ping stamps.
#include "sensor_sim/truth_track.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "common/core/rotations.h"

namespace terrlab::sensor {
namespace {

TruthSample sample(std::int64_t ms, double lat, double depth, double heading) {
  TruthSample s;
  s.stamp = SimTime(ms * 1000000);
  s.lat_rad = lat;
  s.lon_rad = -2.1;
  s.depth_m = depth;
  s.attitude.heading = heading;
  return s;
}

TEST(TruthTrack, InterpolatesBetweenSamplesAndReturnsExactOnes) {
  TruthTrack track;
  EXPECT_FALSE(track.latest());
  EXPECT_FALSE(track.at(SimTime(0)));
  track.add(sample(0, 0.6, 10.0, 0.0));
  track.add(sample(10, 0.6 + 1e-6, 12.0, 0.2));
  track.add(sample(10, 9.0, 99.0, 0.0));  // not later than the newest: ignored
  ASSERT_EQ(track.size(), 2U);
  EXPECT_EQ(*track.latest(), SimTime(10000000));
  const auto mid = track.at(SimTime(2500000));
  ASSERT_TRUE(mid);
  EXPECT_NEAR(mid->depth_m, 10.5, 1e-12);
  EXPECT_NEAR(mid->lat_rad, 0.6 + 0.25e-6, 1e-15);
  EXPECT_NEAR(euler_from_R_N_B(mid->q_N_B.toRotationMatrix()).heading, 0.05, 1e-12);
  const auto end = track.at(SimTime(10000000));
  ASSERT_TRUE(end);
  EXPECT_EQ(end->depth_m, 12.0);
  EXPECT_FALSE(track.at(SimTime(10000001)));
}

TEST(TruthTrack, HeadingAcrossPiTakesTheShortWay) {
  TruthTrack track;
  track.add(sample(0, 0.6, 10.0, std::numbers::pi - 0.1));
  track.add(sample(100, 0.6, 10.0, -std::numbers::pi + 0.1));
  const auto mid = track.at(SimTime(50000000));
  ASSERT_TRUE(mid);
  EXPECT_NEAR(std::abs(euler_from_R_N_B(mid->q_N_B.toRotationMatrix()).heading), std::numbers::pi, 1e-9);
}

TEST(TruthTrack, ForgetsWhatIsNoLongerNeeded) {
  TruthTrack track;
  for (int i = 0; i < 10; ++i) track.add(sample(10 * i, 0.6, 10.0 + i, 0.0));
  track.forget_before(SimTime(55000000));
  EXPECT_EQ(track.size(), 5U);  // 50, 60, 70, 80, 90 ms
  EXPECT_TRUE(track.at(SimTime(55000000)));
  EXPECT_FALSE(track.at(SimTime(45000000)));
}

}  // namespace
}  // namespace terrlab::sensor
