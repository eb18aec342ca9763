// Footprints from published beams (eq. (1)) and residual statistics.
#include "sensor_sim/beam_footprint.h"

#include <cmath>

#include <gtest/gtest.h>

#include "common/core/rotations.h"
#include "tests/sensor_sim/test_terrains.h"

namespace terrlab::sensor {
namespace {

TEST(BeamFootprint, RangeBAndVectorBmPingsLandOnTheSeabedTheyHit) {
  const double gamma = deg_to_rad(10.0);
  auto tracer = std::make_shared<const TerrainTracer>(
      testing::make_terrain(50, 4.0, [gamma](double n, double e) { return 100.0 + std::tan(gamma) * n - 0.05 * e; }));
  for (OutputGeometry g : {OutputGeometry::kRangeB, OutputGeometry::kVectorBm}) {
    SensorConfig c;
    c.name = std::string("mbes");
    c.type = SensorType::kMultibeam;
    c.beam_count = 33;
    c.geometry = g;
    c.p_B_S_m = Eigen::Vector3d(0.5, 0.1, 0.2);
    c.rpy_B_S_rad = Eigen::Vector3d(0.01, 0.02, -0.03);
    c.error.range_std_pct = 0.0;
    c.error.angle_std_pct = 0.0;
    SensorSimulator sim(c, tracer, 1);
    VehiclePose pose;
    pose.p_N_B_m = Eigen::Vector3d(5, -3, 50.0);
    pose.R_N_B = R_N_B_from_euler(0.04, -0.05, 1.2);
    for (const SimBeam& b : sim.ping(SimTime(0), pose).beams) {
      ASSERT_TRUE(b.valid);
      const Eigen::Vector3d f = footprint_N(g, b.triple, pose, c.p_B_S_m);
      EXPECT_NEAR(f.z(), 100.0 + std::tan(gamma) * f.x() - 0.05 * f.y(), 1e-4);
    }
  }
}

TEST(ResidualStats, MeanStdPercentiles) {
  const ResidualStats s = residual_stats({4.0, 1.0, 3.0, 2.0, 5.0});
  EXPECT_EQ(s.count, 5U);
  EXPECT_DOUBLE_EQ(s.mean_m, 3.0);
  EXPECT_DOUBLE_EQ(s.std_m, std::sqrt(2.5));
  EXPECT_DOUBLE_EQ(s.p50_m, 3.0);
  EXPECT_DOUBLE_EQ(s.p05_m, 1.2);
  EXPECT_DOUBLE_EQ(s.p95_m, 4.8);
  EXPECT_TRUE(std::isnan(residual_stats({}).mean_m));
}

}  // namespace
}  // namespace terrlab::sensor
