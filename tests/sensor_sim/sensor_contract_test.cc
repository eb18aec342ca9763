// The sensor contract (STYLE.md §4): one parameterised suite over every sensor type and output geometry.
#include <cmath>
#include <memory>
#include <string>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "common/core/rotations.h"
#include "sensor_sim/sensor_simulator.h"
#include "tests/sensor_sim/test_terrains.h"

namespace terrlab::sensor {
namespace {

/// Contract over every sensor type, output geometry and detection: on a flat seabed without noise,
/// every beam's footprint (eq. (1) for range_b, the BM vector for vector_bm) lies on the seabed
/// (closest detection of a sharp beam) and its covariance is symmetric positive semi-definite.
struct ContractCase {
  SensorType type;
  OutputGeometry geometry;
};

class SensorContract : public ::testing::TestWithParam<ContractCase> {};

TEST_P(SensorContract, FootprintsLieOnAFlatSeabedAndCovariancesArePsd) {
  auto tracer = std::make_shared<const TerrainTracer>(testing::flat_terrain(100.0));
  SensorConfig c;
  c.name = std::string("contract");
  c.type = GetParam().type;
  c.geometry = GetParam().geometry;
  c.beam_width_rad = default_beam_width_rad(c.type);
  c.beam_count = c.type == SensorType::kMultibeam ? 48 : c.type == SensorType::kDvl ? 4 : 1;
  c.p_B_S_m = Eigen::Vector3d(0.4, 0.1, 0.25);
  c.rpy_B_S_rad = Eigen::Vector3d(0.01, -0.02, 0.03);
  SensorSimulator sim(c, tracer, 5);
  VehiclePose pose;
  pose.p_N_B_m = Eigen::Vector3d(3, -4, 45.0);
  pose.R_N_B = R_N_B_from_euler(0.05, -0.03, 2.0);
  const SimPing p = sim.ping(SimTime(0), pose);
  ASSERT_EQ(p.beams.size(), static_cast<std::size_t>(c.beam_count));
  const Eigen::Vector3d o_N = pose.p_N_B_m + pose.R_N_B * c.p_B_S_m;
  for (const SimBeam& b : p.beams) {
    ASSERT_TRUE(b.valid);
    if (c.geometry == OutputGeometry::kRangeB) {
      const Eigen::Vector3d foot = o_N + pose.R_N_B * (b.triple[0] * unit_vector({b.triple[1], b.triple[2]}));
      EXPECT_NEAR(foot.z(), 100.0, 0.05 * b.triple[0]);  // generic default noise: 0.2 % and 5 % of the width
    } else {
      EXPECT_NEAR(o_N.z() + b.triple[2], 100.0, 0.05 * std::hypot(b.triple[0], b.triple[1], b.triple[2]));
    }
    EXPECT_NEAR((b.cov_m2 - b.cov_m2.transpose()).norm(), 0.0, 1e-12);
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(b.cov_m2);
    EXPECT_GE(eig.eigenvalues().minCoeff(), -1e-12);
    EXPECT_GT(eig.eigenvalues().maxCoeff(), 0.0);
  }
}

INSTANTIATE_TEST_SUITE_P(
    AllSensors, SensorContract,
    ::testing::Values(ContractCase{SensorType::kAltimeter, OutputGeometry::kRangeB},
                      ContractCase{SensorType::kSingleBeam, OutputGeometry::kVectorBm},
                      ContractCase{SensorType::kDvl, OutputGeometry::kRangeB},
                      ContractCase{SensorType::kDvl, OutputGeometry::kVectorBm},
                      ContractCase{SensorType::kMultibeam, OutputGeometry::kRangeB},
                      ContractCase{SensorType::kMultibeam, OutputGeometry::kVectorBm}),
    [](const ::testing::TestParamInfo<ContractCase>& param_info) {
      return std::string(to_string(param_info.param.type)) + "_" + to_string(param_info.param.geometry);
    });

}  // namespace
}  // namespace terrlab::sensor
