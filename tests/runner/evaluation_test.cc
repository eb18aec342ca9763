/// Errors against truth: interpolation at the estimate's stamp, NEES, percentiles, convergence time.
#include "scenarios/runner/evaluation.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/core/wgs84.h"

namespace terrlab::eval {
namespace {

const geo::GeoPoint kOrigin{0.64, -2.13};  // errors use the radii at the truth depth (height = -50 m)

/// Truth moving north at 1 m/s, one sample a second for 100 s.
std::vector<TruthSample> straight_north() {
  std::vector<TruthSample> t;
  for (int i = 0; i <= 100; ++i) {
    const auto p = geo::offset(kOrigin, static_cast<double>(i), 0.0, -50.0);
    TruthSample s;
    s.stamp = SimTime(int64_t{i} * 1000000000);
    s.lat_rad = p.lat_rad;
    s.lon_rad = p.lon_rad;
    s.depth_m = 50.0;
    t.push_back(s);
  }
  return t;
}

EstimateSample estimate_at(double t_s, double north_m, double east_m, double var_m2) {
  const auto p = geo::offset(kOrigin, north_m, east_m, -50.0);
  EstimateSample e;
  e.t_ns = static_cast<int64_t>(std::llround(t_s * 1e9));
  e.lat_rad = p.lat_rad;
  e.lon_rad = p.lon_rad;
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

TEST(Evaluation, SummaryStatistics) {
  std::vector<ErrorSample> errors;
  // Errors 100, 90, ..., 10, then 5 five times.
  for (int i = 0; i < 10; ++i) errors.push_back({int64_t{i} * 1'000'000'000, 0, 0, 0, 100.0 - 10.0 * i, 1, 1.0});
  for (int i = 10; i < 15; ++i) errors.push_back({int64_t{i} * 1'000'000'000, 0, 0, 0, 5.0, 1, 20.0});
  const auto m = summarize(errors, EvaluationConfig{0.0});
  EXPECT_EQ(m.fixes, 15u);
  EXPECT_NEAR(m.final_horizontal_error_m, 5.0, 1e-12);
  double sq = 0;
  for (const auto& e : errors) sq += e.horizontal_m * e.horizontal_m;
  EXPECT_NEAR(m.rms_horizontal_error_m, std::sqrt(sq / 15.0), 1e-9);
  EXPECT_NEAR(m.rms_after_burn_in_m, std::sqrt(sq / 15.0), 1e-9);  // burn-in 0: every epoch
  EXPECT_NEAR(m.cep50_m, 30.0, 1e-9);  // sorted: 5 x5, 10, 20, 30, ... -> the 8th of 15 is 30
  EXPECT_NEAR(m.nees_mean, (10 * 1.0 + 5 * 20.0) / 15.0, 1e-12);
  EXPECT_NEAR(m.nees_within_95_pct, 100.0 * 10.0 / 15.0, 1e-9);  // NEES 20 is above 7.38
}

/// An error sample at t seconds: horizontal error h (north), claimed 1-sigma major axis sigma, NEES.
ErrorSample at(double t_s, double h, double sigma, double nees) {
  ErrorSample e;
  e.t_ns = static_cast<int64_t>(std::llround(t_s * 1e9));
  e.north_m = h;
  e.horizontal_m = h;
  e.sigma_horizontal_m = sigma * std::sqrt(2.0);
  e.sigma_major_m = sigma;
  e.nees = nees;
  return e;
}

EvaluationConfig config(double burn_in_s) {
  EvaluationConfig c;
  c.burn_in_s = burn_in_s;
  return c;
}

TEST(Evaluation, RmsAfterBurnInIsEveryEpochFromTheBurnInOnNotCapped) {
  // TERCOM's old trick: a wild error that once dropped under 20 m. After a 10 s burn-in the RMS takes
  // every epoch, large ones included.
  std::vector<ErrorSample> errors;
  for (int i = 0; i < 30; ++i) errors.push_back(at(i, i % 2 == 0 ? 300.0 : 1.0, 1.0, 1.0));
  const auto m = summarize(errors, config(10.0));
  EXPECT_EQ(m.epochs_after_burn_in, 20u);
  EXPECT_NEAR(m.rms_after_burn_in_m, std::sqrt((10 * 300.0 * 300.0 + 10 * 1.0) / 20.0), 1e-9);
  EXPECT_NEAR(m.mean_north_error_m, (10 * 300.0 + 10 * 1.0) / 20.0, 1e-9);
}

TEST(Evaluation, ConsistencySharesAfterBurnIn) {
  std::vector<ErrorSample> errors;
  // Before burn-in (ignored): NEES 100. After: 10 epochs at 1.0 (inside), 5 at 0.01 (below), 3 at 10
  // (above, under 13.8), 2 at 20 (above and over 13.8), one singular covariance.
  for (int i = 0; i < 5; ++i) errors.push_back(at(i, 1, 1, 100.0));
  double t = 5;
  for (int i = 0; i < 10; ++i) errors.push_back(at(t++, 1, 1, 1.0));
  for (int i = 0; i < 5; ++i) errors.push_back(at(t++, 1, 1, 0.01));
  for (int i = 0; i < 3; ++i) errors.push_back(at(t++, 1, 1, 10.0));
  for (int i = 0; i < 2; ++i) errors.push_back(at(t++, 1, 1, 20.0));
  errors.push_back(at(t++, 1, 1, std::nan("")));
  const auto m = summarize(errors, config(5.0));
  EXPECT_EQ(m.epochs_after_burn_in, 21u);
  EXPECT_EQ(m.singular_covariance_epochs, 1u);
  EXPECT_NEAR(m.nees_within_95_pct, 100.0 * 10 / 20, 1e-9);
  EXPECT_NEAR(m.nees_below_band_pct, 100.0 * 5 / 20, 1e-9);
  EXPECT_NEAR(m.nees_above_band_pct, 100.0 * 5 / 20, 1e-9);
  EXPECT_NEAR(m.nees_over_999_pct, 100.0 * 2 / 20, 1e-9);
  EXPECT_NEAR(m.nees_mean, (10 * 1.0 + 5 * 0.01 + 3 * 10.0 + 2 * 20.0) / 20.0, 1e-12);
}

TEST(Evaluation, ConvergenceNeedsTheClaimAndTheTruthToHoldForTheWholeWindow) {
  EvaluationConfig c = config(0);
  c.converged_sigma_m = 10;
  c.converged_hold_s = 60;
  std::vector<ErrorSample> errors;
  // 0-99 s: wide claim (not converged). 100-129 s: small claim and honest, then at 130 s an
  // overconfident epoch (NEES 50) breaks the window. From 131 s on: converged for good.
  for (int i = 0; i < 100; ++i) errors.push_back(at(i, 30, 40, 1.0));
  for (int i = 100; i < 130; ++i) errors.push_back(at(i, 2, 3, 1.0));
  errors.push_back(at(130, 20, 3, 50.0));
  for (int i = 131; i < 300; ++i) errors.push_back(at(i, 2, 3, 1.0));
  const auto m = summarize(errors, c);
  ASSERT_TRUE(m.convergence_time_s.has_value());
  EXPECT_NEAR(*m.convergence_time_s, 131.0, 1e-12);

  // Small and wrong all along (an overconfident false fix): never converged.
  std::vector<ErrorSample> liar;
  for (int i = 0; i < 300; ++i) liar.push_back(at(i, 40, 1, 1600.0));
  EXPECT_FALSE(summarize(liar, c).convergence_time_s.has_value());
  // Honest but never claiming under 10 m: never converged either.
  std::vector<ErrorSample> wide;
  for (int i = 0; i < 300; ++i) wide.push_back(at(i, 15, 12, 1.5));
  EXPECT_FALSE(summarize(wide, c).convergence_time_s.has_value());
  // A window shorter than the hold at the end of the run is not convergence.
  std::vector<ErrorSample> late;
  for (int i = 0; i < 250; ++i) late.push_back(at(i, 30, 40, 1.0));
  for (int i = 250; i < 300; ++i) late.push_back(at(i, 1, 2, 1.0));
  EXPECT_FALSE(summarize(late, c).convergence_time_s.has_value());
}

TEST(Evaluation, DivergenceEventsAreSustainedFalseClaims) {
  EvaluationConfig c = config(0);
  std::vector<ErrorSample> errors;
  double t = 0;
  auto add = [&](int n, double sigma, double nees) {
    for (int i = 0; i < n; ++i) errors.push_back(at(t++, std::sqrt(nees) * sigma, sigma, nees));
  };
  add(20, 2, 1);     // converged and honest
  add(15, 2, 36);    // 6 sigma off for 15 s while claiming 2 m: one event
  add(5, 2, 1);
  add(5, 2, 36);     // 5 s only: not an event
  add(5, 2, 1);
  add(12, 30, 36);   // 6 sigma off but claiming 30 m: not a false claim of convergence
  add(30, 2, 49);    // 30 s: one event, counted once
  const auto m = summarize(errors, c);
  EXPECT_EQ(m.divergence_events, 2u);
}

TEST(Evaluation, NoFixes) {
  const auto empty = summarize({});
  EXPECT_EQ(empty.fixes, 0u);
  EXPECT_TRUE(std::isnan(empty.rms_horizontal_error_m));
  EXPECT_TRUE(std::isnan(empty.rms_after_burn_in_m));
  EXPECT_TRUE(std::isnan(empty.nees_over_999_pct));
  EXPECT_FALSE(empty.convergence_time_s.has_value());
  // A run shorter than the burn-in has nothing after it.
  const auto short_run = summarize({at(1, 2, 1, 1)}, config(300));
  EXPECT_EQ(short_run.epochs_after_burn_in, 0u);
  EXPECT_TRUE(std::isnan(short_run.rms_after_burn_in_m));
  EXPECT_NEAR(short_run.rms_horizontal_error_m, 2.0, 1e-12);
}

TEST(Evaluation, Chi2BoundsAreTheTwoSidedNinetyFivePercentInterval) {
  // For 2 DOF the CDF is 1 - exp(-x/2).
  EXPECT_NEAR(1.0 - std::exp(-kNees2Low / 2.0), 0.025, 1e-12);
  EXPECT_NEAR(1.0 - std::exp(-kNees2High / 2.0), 0.975, 1e-12);
  EXPECT_NEAR(1.0 - std::exp(-kNees2P999 / 2.0), 0.999, 1e-12);
}

}  // namespace
}  // namespace terrlab::eval
