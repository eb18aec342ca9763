// Nominal beam axes (altimeter, DVL Janus, multibeam fans) and the sampled beam cone.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "common/core/rotations.h"
#include "common/core/beam_cone.h"
#include "sensor_sim/beam_pattern.h"

namespace terrlab::sensor {
namespace {

TEST(BeamPattern, UnitVectorAndAnglesAreInverse) {
  for (double az : {-3.0, -1.0, 0.0, 0.5, 2.0, 3.1}) {
    for (double ze : {0.1, 0.7, 1.5, 2.5}) {
      const BeamAngles a = beam_angles(unit_vector({az, ze}));
      EXPECT_NEAR(a.azimuth_rad, az, 1e-12);
      EXPECT_NEAR(a.zenith_rad, ze, 1e-12);
    }
  }
  EXPECT_EQ(beam_angles(Eigen::Vector3d::UnitZ()).zenith_rad, 0.0);
}

TEST(BeamPattern, DvlJanusBeams) {
  SensorConfig c;
  c.type = SensorType::kDvl;
  c.dvl_beam_angle_rad = deg_to_rad(30.0);
  c.dvl_rotation_rad = deg_to_rad(45.0);
  const auto beams = nominal_beams_S(c);
  ASSERT_EQ(beams.size(), 4U);
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(beams[static_cast<std::size_t>(k)].zenith_rad, deg_to_rad(30.0), 1e-15);
    EXPECT_NEAR(wrap_pi(beams[static_cast<std::size_t>(k)].azimuth_rad - deg_to_rad(45.0 + 90.0 * k)), 0.0, 1e-15);
  }
}

TEST(BeamPattern, MultibeamEquiangularAndEquidistant) {
  const auto ang = multibeam_across_angles_rad(5, deg_to_rad(120.0), BeamSpacing::kEquiangular);
  EXPECT_NEAR(ang[0], -deg_to_rad(60.0), 1e-15);
  EXPECT_NEAR(ang[1], -deg_to_rad(30.0), 1e-15);
  EXPECT_NEAR(ang[2], 0.0, 1e-15);
  EXPECT_NEAR(ang[4], deg_to_rad(60.0), 1e-15);
  const auto eq = multibeam_across_angles_rad(9, deg_to_rad(120.0), BeamSpacing::kEquidistant);
  const double step = std::tan(eq[1]) - std::tan(eq[0]);
  for (std::size_t i = 1; i < eq.size(); ++i) EXPECT_NEAR(std::tan(eq[i]) - std::tan(eq[i - 1]), step, 1e-12);
  EXPECT_NEAR(eq.back(), deg_to_rad(60.0), 1e-15);
  SensorConfig c;
  c.type = SensorType::kMultibeam;
  c.beam_count = 5;
  const auto beams = nominal_beams_S(c);
  EXPECT_NEAR(unit_vector(beams[0]).y(), -std::sin(deg_to_rad(60.0)), 1e-15);  // port
  EXPECT_NEAR(unit_vector(beams[4]).y(), std::sin(deg_to_rad(60.0)), 1e-15);   // starboard
  EXPECT_NEAR(unit_vector(beams[4]).x(), 0.0, 1e-15);
}

TEST(BeamCone, RingsAndSectorsInsideTheCone) {
  const double w = deg_to_rad(6.0);
  for (int k : {1, 2, 4, 7, 16, 32, 64}) {
    const auto cone = sample_cone(w, k);
    ASSERT_EQ(cone.size(), static_cast<std::size_t>(k)) << k;
    double sum = 0.0;
    double max_psi = 0.0;
    for (const ConeRay& r : cone) {
      sum += r.weight;
      max_psi = std::max(max_psi, r.off_axis_rad);
      EXPECT_NEAR(r.direction.norm(), 1.0, 1e-14);
      EXPECT_NEAR(std::acos(r.direction.z()), r.off_axis_rad, 1e-7);
      EXPECT_GT(r.weight, 0.0);
    }
    EXPECT_NEAR(sum, 1.0, 1e-12);
    if (k > 1) {
      EXPECT_NEAR(max_psi, w / 2.0, 1e-15) << "outer ring on the cone's edge";
    }
    EXPECT_EQ(cone[0].off_axis_rad, 0.0);
  }
  const auto cone16 = sample_cone(w, 16);
  int ring2 = 0;
  for (const ConeRay& r : cone16) ring2 += std::abs(r.off_axis_rad - w / 2.0) < 1e-12;
  EXPECT_EQ(ring2, 10);  // 1 + 5 + 10
  EXPECT_EQ(sample_cone(0.0, 16).size(), 1U);
}

TEST(BeamCone, BeamFrameIsARotationAroundTheAxis) {
  for (const Eigen::Vector3d& axis : {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0.3, -0.5, 0.8), Eigen::Vector3d(1, 0.01, 0.02)}) {
    const Eigen::Matrix3d R = beam_frame(axis);
    EXPECT_TRUE(is_rotation(R, 1e-12));
    EXPECT_NEAR((R.col(2) - axis.normalized()).norm(), 0.0, 1e-15);
  }
  EXPECT_NEAR((beam_frame(Eigen::Vector3d::UnitZ()) - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-15);
}

}  // namespace
}  // namespace terrlab::sensor
