/// The referee's PCRB figures (scenarios/runner/pcrb_outputs.h): each fix after the burn-in is paired with
/// the bound at its stamp (or the last before it), and both RMS values run over those same fixes.
#include "scenarios/runner/pcrb_outputs.h"

#include <cmath>

#include <gtest/gtest.h>

namespace terrlab::runner {
namespace {

constexpr std::int64_t kS = 1'000'000'000;

nav::PcrbEpoch epoch(std::int64_t t_ns, double var_m2) {
  nav::PcrbEpoch e;
  e.stamp_ns = t_ns;
  e.bound_NE_m2 = Eigen::Matrix2d::Identity() * var_m2;
  return e;
}

eval::ErrorSample error(std::int64_t t_ns, double horizontal_m) {
  eval::ErrorSample e;
  e.t_ns = t_ns;
  e.horizontal_m = horizontal_m;
  return e;
}

TEST(PcrbSummary, RmsOverTheFixesAfterBurnInAgainstTheBoundAtTheirStamps) {
  const std::vector<nav::PcrbEpoch> epochs{epoch(0, 100.0), epoch(10 * kS, 8.0), epoch(20 * kS, 2.0)};
  // Fixes at 5 s (before the burn-in), 10 s (bound 2 x 8), 15 s (the bound of 10 s), 20 s (2 x 2).
  const std::vector<eval::ErrorSample> errors{error(5 * kS, 50.0), error(10 * kS, 6.0), error(15 * kS, 2.0),
                                              error(20 * kS, 4.0)};
  const PcrbSummary s = summarize_pcrb(epochs, errors, 10.0);
  EXPECT_EQ(s.fixes, 3U);
  ASSERT_TRUE(s.pcrb_rms_m && s.rms_m && s.efficiency);
  EXPECT_NEAR(*s.pcrb_rms_m, std::sqrt((16.0 + 16.0 + 4.0) / 3.0), 1e-12);
  EXPECT_NEAR(*s.rms_m, std::sqrt((36.0 + 4.0 + 16.0) / 3.0), 1e-12);
  EXPECT_NEAR(*s.efficiency, *s.rms_m / *s.pcrb_rms_m, 1e-12);
}

TEST(PcrbSummary, NothingAfterTheBurnInIsNull) {
  const PcrbSummary s = summarize_pcrb({epoch(0, 1.0)}, {error(kS, 1.0)}, 300.0);
  EXPECT_EQ(s.fixes, 0U);
  EXPECT_FALSE(s.pcrb_rms_m);
  EXPECT_FALSE(s.efficiency);
}

TEST(PcrbSummary, FixesBeforeTheFirstBoundAreLeftOut) {
  const PcrbSummary s = summarize_pcrb({epoch(10 * kS, 1.0)}, {error(5 * kS, 9.0), error(10 * kS, 1.0)}, 0.0);
  EXPECT_EQ(s.fixes, 1U);
  ASSERT_TRUE(s.efficiency);
  EXPECT_NEAR(*s.efficiency, 1.0 / std::sqrt(2.0), 1e-12);
}

}  // namespace
}  // namespace terrlab::runner

namespace terrlab::runner {
namespace {

// measurement_at_truth sums the updates' NIS over their degrees of freedom, gives the chi-square band of
// that sum, the mean residual per beam and the slope bins; an estimator without dof has nulls.
TEST(MeasurementAtTruth, SumsTheUpdatesAndBinsTheBeams) {
  nav::PcrbEpoch a = epoch(kS, 1.0), b = epoch(2 * kS, 1.0);
  a.beams = 3;
  a.nis_at_truth = 6.0;
  a.nis_dof = 3.0;
  a.residual_sum_m = 0.3;
  a.z2_sum = {1.0, 2.0, 0.0};
  a.z2_beams = {1, 2, 0};
  b.beams = 1;
  b.nis_at_truth = 2.0;
  b.nis_dof = 1.0;
  b.residual_sum_m = -0.1;
  b.z2_sum = {0.0, 0.0, 5.0};
  b.z2_beams = {0, 0, 1};
  const auto j = measurement_at_truth({a, b});
  EXPECT_EQ(j["updates"].get<int>(), 2);
  EXPECT_EQ(j["beams"].get<int>(), 4);
  EXPECT_DOUBLE_EQ(j["nis_per_dof"].get<double>(), 2.0);
  // chi-square(4): 0.484 and 11.14 at 2.5 % and 97.5 %, over 4.
  EXPECT_NEAR(j["nis_per_dof_band_95"][0].get<double>(), 0.4844 / 4, 1e-3);
  EXPECT_NEAR(j["nis_per_dof_band_95"][1].get<double>(), 11.143 / 4, 1e-3);
  EXPECT_DOUBLE_EQ(j["mean_residual_m"].get<double>(), 0.05);
  EXPECT_DOUBLE_EQ(j["z2_by_slope"]["under_0.1"]["z2_mean"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(j["z2_by_slope"]["0.1_to_0.3"]["z2_mean"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(j["z2_by_slope"]["over_0.3"]["z2_mean"].get<double>(), 5.0);
  EXPECT_EQ(j["z2_by_slope"]["over_0.3"]["beams"].get<int>(), 1);
  const auto none = measurement_at_truth({});
  EXPECT_TRUE(none["nis_per_dof"].is_null());
  EXPECT_TRUE(none["z2_by_slope"]["under_0.1"]["z2_mean"].is_null());
}

}  // namespace
}  // namespace terrlab::runner
