/// VehicleTruth and the core's TruthSample, both ways: what vehicle_sim sends is what the others read.
#include "common/node/truth_message.h"

#include <gtest/gtest.h>

#include <cmath>

namespace terrlab::node {
namespace {

TruthSample sample() {
  TruthSample t;
  t.stamp = SimTime(123'456'789'012);
  t.lat_rad = 0.642;
  t.lon_rad = -2.126;
  t.depth_m = 48.25;
  t.attitude = Euler{0.01, -0.02, 3.1};
  t.v_B_mps = Eigen::Vector3d(1.5, 0.01, -0.02);
  t.v_N_mps = Eigen::Vector3d(-1.49, 0.07, 0.03);
  t.w_B_rps = Eigen::Vector3d(0.001, -0.002, 0.03);
  t.f_B_mps2 = Eigen::Vector3d(0.1, 0.2, -9.81);
  t.altitude_m = 19.5;
  t.altitude_valid = true;
  t.seabed_contact = true;
  return t;
}

TEST(TruthMessage, EveryFieldGoesOutAndComesBackExactly) {
  const TruthSample t = sample();
  const msg::VehicleTruth m = to_vehicle_truth(t);
  EXPECT_EQ(m.header().stamp_ns(), 123'456'789'012);
  EXPECT_EQ(m.depth_m(), 48.25);
  EXPECT_EQ(m.heading_rad(), 3.1);
  EXPECT_EQ(m.f_B_mps2().z(), -9.81);
  const TruthSample back = to_truth_sample(m);
  EXPECT_EQ(back.stamp, t.stamp);
  EXPECT_EQ(back.lat_rad, t.lat_rad);
  EXPECT_EQ(back.lon_rad, t.lon_rad);
  EXPECT_EQ(back.depth_m, t.depth_m);
  EXPECT_EQ(back.attitude.roll, t.attitude.roll);
  EXPECT_EQ(back.attitude.pitch, t.attitude.pitch);
  EXPECT_EQ(back.attitude.heading, t.attitude.heading);
  EXPECT_EQ(back.v_B_mps, t.v_B_mps);
  EXPECT_EQ(back.v_N_mps, t.v_N_mps);
  EXPECT_EQ(back.w_B_rps, t.w_B_rps);
  EXPECT_EQ(back.f_B_mps2, t.f_B_mps2);
  EXPECT_EQ(back.altitude_m, t.altitude_m);
  EXPECT_TRUE(back.altitude_valid);
  EXPECT_TRUE(back.seabed_contact);
}

TEST(TruthMessage, AnAltitudeThatIsNotValidIsZeroOnTheWireAndNaNInTheCore) {
  TruthSample t = sample();
  t.altitude_valid = false;
  t.altitude_m = std::nan("");
  const msg::VehicleTruth m = to_vehicle_truth(t);
  EXPECT_EQ(m.altitude_m(), 0.0) << "the wire needs a finite value";
  EXPECT_FALSE(m.altitude_valid());
  const TruthSample back = to_truth_sample(m);
  EXPECT_FALSE(back.altitude_valid);
  EXPECT_TRUE(std::isnan(back.altitude_m));
}

}  // namespace
}  // namespace terrlab::node
