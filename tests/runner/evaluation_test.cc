/// Errors against truth: interpolation at the estimate's stamp, NEES, percentiles, convergence time.
#include "scenarios/runner/evaluation.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/core/wgs84.h"

namespace terrlab::eval {
namespace {

const geo::LatLon kOrigin{0.64, -2.13};  // errors use the radii at the truth depth (height = -50 m)

/// Truth moving north at 1 m/s, one sample a second for 100 s.
std::vector<TruthSample> straight_north() {
  std::vector<TruthSample> t;
  for (int i = 0; i <= 100; ++i) {
    const auto p = geo::offset(kOrigin, static_cast<double>(i), 0.0, -50.0);
    t.push_back(TruthSample{int64_t{i} * 1000000000, p.lat, p.lon, 50.0});
  }
  return t;
}

EstimateSample estimate_at(double t_s, double north_m, double east_m, double var_m2) {
  const auto p = geo::offset(kOrigin, north_m, east_m, -50.0);
  EstimateSample e;
  e.t_ns = static_cast<int64_t>(std::llround(t_s * 1e9));
  e.lat_rad = p.lat;
  e.lon_rad = p.lon;
  e.depth_m = 51.0;
  e.cov_NE_m2 = Eigen::Matrix2d::Identity() * var_m2;
  return e;
}

TEST(Evaluation, TruthIsInterpolatedAtTheEstimatesStamp) {
  const auto truth = straight_north();
  // At t = 10.5 s the truth is 10.5 m north; an estimate there has no error.
  const auto errors = errors_against_truth(truth, {estimate_at(10.5, 10.5, 0.0, 4.0)});
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NEAR(errors[0].north_m, 0.0, 1e-6);
  EXPECT_NEAR(errors[0].east_m, 0.0, 1e-6);
  EXPECT_NEAR(errors[0].down_m, 1.0, 1e-12);
  EXPECT_FALSE(truth_at(truth, -1).has_value());
  EXPECT_FALSE(truth_at(truth, 101'000'000'000).has_value());
}

TEST(Evaluation, ErrorsAndNeesOfKnownOffsets) {
  const auto truth = straight_north();
  // 3 m east, 4 m north of the truth with variance 25 m^2 a component: error 5 m, NEES (9+16)/25 = 1.
  const auto errors = errors_against_truth(truth, {estimate_at(20.0, 24.0, 3.0, 25.0)});
  ASSERT_EQ(errors.size(), 1u);
  // (to 0.1 mm: the estimate was placed with the radii at the origin, the error uses those at the truth)
  EXPECT_NEAR(errors[0].north_m, 4.0, 1e-4);
  EXPECT_NEAR(errors[0].east_m, 3.0, 1e-4);
  EXPECT_NEAR(errors[0].horizontal_m, 5.0, 1e-4);
  EXPECT_NEAR(errors[0].nees, 1.0, 1e-4);
  EXPECT_NEAR(errors[0].sigma_horizontal_m, std::sqrt(50.0), 1e-12);
  EXPECT_NEAR(errors[0].sigma_major_m, 5.0, 1e-12);
}

TEST(Evaluation, MajorAxisOfACorrelatedCovariance) {
  const auto truth = straight_north();
  auto e = estimate_at(20.0, 20.0, 0.0, 0.0);
  e.cov_NE_m2 << 5.0, 4.0, 4.0, 5.0;  // eigenvalues 9 and 1
  const auto errors = errors_against_truth(truth, {e});
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NEAR(errors[0].sigma_major_m, 3.0, 1e-12);
}

TEST(Evaluation, OverconfidentFixesAndRmsAfterConvergence) {
  std::vector<ErrorSample> errors;
  // 30 m off claiming 3 m (overconfident), 30 m off claiming 10 m (honest), then 2 m errors from t = 2 s.
  errors.push_back({0, 0, 0, 0, 30.0, 0, 1, 3.0});
  errors.push_back({1'000'000'000, 0, 0, 0, 30.0, 0, 1, 10.0});
  errors.push_back({2'000'000'000, 0, 0, 0, 2.0, 0, 1, 1.0});
  errors.push_back({3'000'000'000, 0, 0, 0, 4.0, 0, 1, 1.0});
  const auto m = summarize(errors, 20.0);
  EXPECT_EQ(m.overconfident_fixes, 1u);
  ASSERT_TRUE(m.convergence_time_s.has_value());
  EXPECT_NEAR(*m.convergence_time_s, 2.0, 1e-12);
  EXPECT_NEAR(m.rms_after_convergence_m, std::sqrt((4.0 + 16.0) / 2.0), 1e-12);
}

TEST(Evaluation, SummaryStatistics) {
  std::vector<ErrorSample> errors;
  // Errors 100, 90, ..., 10, then 5 five times: converged at t = 9 s (first error below 20 m... from 10 m on).
  for (int i = 0; i < 10; ++i) errors.push_back({int64_t{i} * 1'000'000'000, 0, 0, 0, 100.0 - 10.0 * i, 1, 1.0});
  for (int i = 10; i < 15; ++i) errors.push_back({int64_t{i} * 1'000'000'000, 0, 0, 0, 5.0, 1, 20.0});
  const auto m = summarize(errors, 15.0);
  EXPECT_EQ(m.fixes, 15u);
  EXPECT_NEAR(m.final_horizontal_error_m, 5.0, 1e-12);
  ASSERT_TRUE(m.convergence_time_s.has_value());
  EXPECT_NEAR(*m.convergence_time_s, 9.0, 1e-12);  // error 10 m at t = 9 s and below 15 m ever after
  double sq = 0;
  for (const auto& e : errors) sq += e.horizontal_m * e.horizontal_m;
  EXPECT_NEAR(m.rms_horizontal_error_m, std::sqrt(sq / 15.0), 1e-9);
  EXPECT_NEAR(m.cep50_m, 30.0, 1e-9);  // sorted: 5 x5, 10, 20, 30, ... -> the 8th of 15 is 30
  EXPECT_NEAR(m.nees_mean, (10 * 1.0 + 5 * 20.0) / 15.0, 1e-12);
  EXPECT_NEAR(m.nees_within_95_pct, 100.0 * 10.0 / 15.0, 1e-9);  // NEES 20 is above 7.38
}

TEST(Evaluation, NeverConvergedAndNoFixes) {
  std::vector<ErrorSample> errors = {{0, 0, 0, 0, 50.0, 1, 1}, {1, 0, 0, 0, 5.0, 1, 1}, {2, 0, 0, 0, 60.0, 1, 1}};
  EXPECT_FALSE(summarize(errors, 20.0).convergence_time_s.has_value());
  EXPECT_TRUE(std::isnan(summarize(errors, 20.0).rms_after_convergence_m));
  const auto empty = summarize({}, 20.0);
  EXPECT_EQ(empty.fixes, 0u);
  EXPECT_TRUE(std::isnan(empty.rms_horizontal_error_m));
}

TEST(Evaluation, Chi2BoundsAreTheTwoSidedNinetyFivePercentInterval) {
  // For 2 DOF the CDF is 1 - exp(-x/2).
  EXPECT_NEAR(1.0 - std::exp(-kNees2Low / 2.0), 0.025, 1e-12);
  EXPECT_NEAR(1.0 - std::exp(-kNees2High / 2.0), 0.975, 1e-12);
}

}  // namespace
}  // namespace terrlab::eval
