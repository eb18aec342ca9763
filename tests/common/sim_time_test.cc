#include "common/core/sim_time.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

namespace terrlab {
namespace {

using std::chrono::nanoseconds;

TEST(SimTimeTest, ConvertsBothWays) {
  EXPECT_EQ(to_seconds(nanoseconds(1'500'000'000)), 1.5);
  EXPECT_EQ(to_seconds(nanoseconds(-250'000'000)), -0.25);
  EXPECT_EQ(from_seconds(0.1).count(), 100'000'000);
  EXPECT_EQ(from_seconds(900.0).count(), 900'000'000'000);
  EXPECT_EQ(from_seconds(-0.1).count(), -100'000'000);
  EXPECT_EQ(from_seconds(1e-9).count(), 1);
  EXPECT_EQ(from_seconds(0.4e-9).count(), 0);
  EXPECT_EQ(from_seconds(0.6e-9).count(), 1);
  EXPECT_EQ(from_seconds(-0.6e-9).count(), -1);
  for (long long k = 0; k < 10000; ++k) {  // 100 Hz stamps come back exactly
    const nanoseconds t(k * 10'000'000);
    ASSERT_EQ(from_seconds(to_seconds(t)), t);
  }
}

TEST(SimTimeTest, RoundsTheExactProduct) {
  // 2.5e-9 is slightly above 2.5 ns in binary; 0.5e-9·3 likewise near halves: the fma correction
  // rounds the exact value, not the rounded product.
  const double s = 2.5e-9;
  const long double exact = static_cast<long double>(s) * 1e9L;
  EXPECT_EQ(from_seconds(s).count(), static_cast<long long>(std::llround(exact)));
}

TEST(SimTimeTest, RejectsNonFiniteAndOverflow) {
  EXPECT_THROW(from_seconds(std::nan("")), std::invalid_argument);
  EXPECT_THROW(from_seconds(HUGE_VAL), std::invalid_argument);
  EXPECT_THROW(from_seconds(-HUGE_VAL), std::invalid_argument);
  EXPECT_THROW(from_seconds(9.3e9), std::invalid_argument);   // > 292 years
  EXPECT_THROW(from_seconds(-9.3e9), std::invalid_argument);
  EXPECT_NO_THROW(from_seconds(9.2e9));
  EXPECT_EQ(from_seconds(-9223372036.854775808).count(), std::numeric_limits<long long>::min());
}

TEST(SimTimeTest, Formats) {
  EXPECT_EQ(format_seconds(nanoseconds(1'500'000'000)), "1.500000000");
  EXPECT_EQ(format_seconds(nanoseconds(1'234'567'891), 3), "1.235");
  EXPECT_EQ(format_seconds(nanoseconds(-1), 3), "-0.000");
  EXPECT_EQ(format_seconds(nanoseconds(-2'500'000'000), 0), "-3");
  EXPECT_EQ(format_seconds(nanoseconds(0)), "0.000000000");
  EXPECT_EQ(format_seconds(nanoseconds(std::numeric_limits<long long>::min())),
            "-9223372036.854775808");
  EXPECT_EQ(format_clock(nanoseconds(900'000'000'000)), "0:15:00.000");
  EXPECT_EQ(format_clock(nanoseconds(3'723'004'600'000)), "1:02:03.005");
  EXPECT_EQ(format_clock(nanoseconds(-1'000'000'000)), "-0:00:01.000");
}

}  // namespace
}  // namespace terrlab
