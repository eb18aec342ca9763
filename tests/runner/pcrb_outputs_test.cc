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
