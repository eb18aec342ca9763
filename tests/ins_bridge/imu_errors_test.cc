/// IMU error models: named grades, range checks, Gauss-Markov statistics, reproducible draws.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "common/core/rotations.h"
#include "ins_bridge/imu_errors.h"
#include "ins_bridge/imu_simulator.h"

namespace terrlab::ins {
namespace {

TEST(ImuErrors, GradesAreOrderedByQuality) {
  const auto c = imu_grade("consumer"), t = imu_grade("tactical"), n = imu_grade("navigation");
  EXPECT_GT(c.gyro_bias_rps, t.gyro_bias_rps);
  EXPECT_GT(t.gyro_bias_rps, n.gyro_bias_rps);
  EXPECT_GT(c.arw_rad_per_sqrt_s, t.arw_rad_per_sqrt_s);
  EXPECT_GT(t.accel_bias_mps2, n.accel_bias_mps2);
  EXPECT_NEAR(deg_per_h_from_rps(t.gyro_bias_rps), 1.0, 1e-12);
  EXPECT_NEAR(t.accel_bias_mps2, 9.80665e-3, 1e-12);
  for (const auto& name : imu_grade_names()) EXPECT_NO_THROW(validate(imu_grade(name)));
  const auto p = imu_grade("perfect");
  EXPECT_EQ(p.gyro_bias_rps + p.arw_rad_per_sqrt_s + p.accel_scale_factor, 0.0);
}

TEST(ImuErrors, UnknownGradeNamesTheKnownOnes) {
  try {
    imu_grade("military");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "unknown IMU grade 'military' (known: perfect, consumer, tactical, navigation)");
  }
}

TEST(ImuErrors, OutOfRangeParametersAreClearErrors) {
  auto expect_error = [](ImuErrorParams p, const std::string& text) {
    try {
      validate(p);
      FAIL() << "no error for " << text;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    }
  };
  ImuErrorParams p = imu_grade("tactical");
  p.gyro_bias_rps = -1e-6;
  expect_error(p, "IMU parameter 'gyro_bias' must be in [0, ");
  p = imu_grade("tactical");
  p.gyro_bias_tau_s = 0.0;
  expect_error(p, "IMU parameter 'gyro_bias_tau' must be in [1, 1e+07] s, got 0");
  p = imu_grade("tactical");
  p.accel_scale_factor = 0.5;
  expect_error(p, "IMU parameter 'accel_scale_factor' must be in [0, 0.1]");
  p = imu_grade("tactical");
  p.vrw_mps_per_sqrt_s = std::nan("");
  expect_error(p, "IMU parameter 'vrw'");
  EXPECT_THROW(ImuErrorModel(p, 1), std::invalid_argument);
}

TEST(ImuErrors, GaussMarkovBiasHasItsStationarySigmaAndCorrelation) {
  ImuErrorParams p;
  p.gyro_bias_instability_rps = 1e-4;
  p.gyro_bias_tau_s = 10.0;
  ImuErrorModel m(p, 42);
  const double dt = 0.1;
  const int n = 200000;
  double s2 = 0, lag = 0;
  double prev = m.gyro_bias_rps().x();
  for (int i = 0; i < n; ++i) {
    ImuIncrement inc;
    inc.dt_s = dt;
    m.corrupt(inc);
    const double b = m.gyro_bias_rps().x();
    s2 += b * b;
    lag += b * prev;
    prev = b;
  }
  const double sigma = std::sqrt(s2 / n);
  EXPECT_NEAR(sigma, 1e-4, 0.05e-4);  // 2000 correlation times: ~3 % sampling error
  EXPECT_NEAR(lag / s2, std::exp(-dt / 10.0), 0.002);
}

TEST(ImuErrors, WhiteNoiseIntegratesToTheRandomWalk) {
  ImuErrorParams p;
  p.arw_rad_per_sqrt_s = rad_per_sqrt_s_from_deg_per_sqrt_h(0.5);
  p.vrw_mps_per_sqrt_s = 0.01;
  ImuErrorModel m(p, 3);
  const double dt = 0.01;
  double sa = 0, sv = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    ImuIncrement inc;
    inc.dt_s = dt;
    m.corrupt(inc);
    sa += inc.dtheta_B_rad.squaredNorm();
    sv += inc.dv_B_mps.squaredNorm();
  }
  EXPECT_NEAR(std::sqrt(sa / (3 * n)), p.arw_rad_per_sqrt_s * std::sqrt(dt), 0.01 * p.arw_rad_per_sqrt_s * std::sqrt(dt));
  EXPECT_NEAR(std::sqrt(sv / (3 * n)), 0.01 * std::sqrt(dt), 1e-4 * std::sqrt(dt));
}

TEST(ImuErrors, ScaleFactorAndBiasEnterTheIncrements) {
  ImuErrorParams p;
  p.gyro_scale_factor = 0.01;
  p.accel_bias_mps2 = 0.1;
  ImuErrorModel m(p, 9);
  ImuIncrement inc;
  inc.dt_s = 0.01;
  inc.dtheta_B_rad = Eigen::Vector3d(0.001, 0.002, -0.003);
  inc.dv_B_mps = Eigen::Vector3d(0, 0, -0.098);
  const ImuIncrement ideal = inc;
  const Eigen::Vector3d b_a = m.accel_bias_mps2();
  m.corrupt(inc);
  EXPECT_LT((inc.dtheta_B_rad - ideal.dtheta_B_rad.cwiseProduct(Eigen::Vector3d::Ones() + m.gyro_scale_factor())).norm(), 1e-15);
  EXPECT_LT((inc.dv_B_mps - ideal.dv_B_mps - b_a * 0.01).norm(), 1e-15);
  EXPECT_GT(b_a.norm(), 0.0);
}

TEST(ImuErrors, SameSeedSameBytes) {
  auto run = [](std::uint64_t seed) {
    ImuErrorModel m(imu_grade("consumer"), seed);
    std::vector<double> out;
    for (int i = 0; i < 100; ++i) {
      ImuIncrement inc;
      inc.dt_s = 0.01;
      m.corrupt(inc);
      for (int k = 0; k < 3; ++k) {
        out.push_back(inc.dtheta_B_rad(k));
        out.push_back(inc.dv_B_mps(k));
      }
    }
    return out;
  };
  const auto a = run(5), b = run(5), c = run(6);
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
  EXPECT_NE(a, c);
}

}  // namespace
}  // namespace terrlab::ins
