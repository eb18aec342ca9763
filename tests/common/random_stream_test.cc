#include "common/core/random_stream.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

namespace terrlab {
namespace {

TEST(RandomStreamTest, HashAndMixAreTheDocumentedFunctions) {
  // FNV-1a 64 reference vectors (Fowler, Noll, Vo) and SplitMix64's first output from state 0.
  EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(fnv1a64("foobar"), 0x85944171f73967e8ULL);
  EXPECT_EQ(splitmix64(0), 0xe220a8397b1dcdafULL);
  static_assert(fnv1a64("a") == 0xaf63dc4c8601ec8cULL);  // usable at compile time
  // Computed independently (Python) from the formula in random_stream.h.
  EXPECT_EQ(fnv1a64("sensor_sim/dvl/noise"), 0x695870978cfcdc5bULL);
  EXPECT_EQ(stream_seed(42, "sensor_sim/dvl/noise"), 0x17ebddf8b1a4d085ULL);
}

TEST(RandomStreamTest, EngineIsTheStandardMt19937_64) {
  std::mt19937_64 e;  // default seed 5489: the standard's 10000th output
  e.discard(9999);
  EXPECT_EQ(e(), 9981545732273789042ULL);
}

TEST(RandomStreamTest, PinnedReferenceOutputs) {
  // If this fails, every recorded run changes: the hash, mix, engine or conversions were altered.
  RandomStream s(42, "sensor_sim/dvl/noise");
  EXPECT_EQ(s.stream_seed(), 0x17ebddf8b1a4d085ULL);
  EXPECT_EQ(s.next_u64(), 0xd5ae5b8485e60b57ULL);
  EXPECT_EQ(s.next_u64(), 0xb1fd24ab9b5890bfULL);
  EXPECT_EQ(s.next_u64(), 0x8414763213bd076fULL);
  EXPECT_EQ(s.next_u64(), 0x80a9e5800c65d36cULL);
  RandomStream t(42, "sensor_sim/dvl/noise");
  EXPECT_EQ(t.uniform01(), static_cast<double>(0xd5ae5b8485e60b57ULL >> 11) * 0x1.0p-53);
  RandomStream u(42, "sensor_sim/dvl/noise");
  // std::log may differ by an ulp between libm builds, hence NEAR rather than EQ.
  EXPECT_NEAR(u.normal(), 0.87219735728058034, 1e-14);
  EXPECT_NEAR(u.normal(), 0.50886535073423611, 1e-14);
  EXPECT_NEAR(u.normal(), 3.6575409017747909, 1e-14);
  EXPECT_NEAR(u.normal(), 0.59495081764192503, 1e-14);
  EXPECT_NEAR(u.uniform01(), 0.93413723089121514, 1e-16);
}

TEST(RandomStreamTest, SameKeySameSequenceDifferentKeyDifferent) {
  RandomStream a(7, "ins/gyro"), b(7, "ins/gyro"), c(7, "ins/accel"), d(8, "ins/gyro");
  int same_c = 0, same_d = 0;
  for (int i = 0; i < 1000; ++i) {
    const std::uint64_t x = a.next_u64();
    ASSERT_EQ(x, b.next_u64());
    same_c += x == c.next_u64();
    same_d += x == d.next_u64();
  }
  EXPECT_EQ(same_c, 0);
  EXPECT_EQ(same_d, 0);
  EXPECT_NE(RandomStream(0, "").stream_seed(), RandomStream(0, "x").stream_seed());
  EXPECT_NE(RandomStream(1, "x").stream_seed(), RandomStream(2, "x").stream_seed());
  // A copy continues the same sequence independently, including the cached normal.
  RandomStream e(3, "copy");
  e.normal();
  RandomStream f = e;
  EXPECT_EQ(e.normal(), f.normal());
  EXPECT_EQ(e.next_u64(), f.next_u64());
}

TEST(RandomStreamTest, DeriveIsIndependentOfParentState) {
  RandomStream parent(42, "sensor_sim");
  const RandomStream child = parent.derive("dvl");
  EXPECT_EQ(child.name(), "sensor_sim/dvl");
  EXPECT_EQ(child.seed(), 42u);
  EXPECT_EQ(child.stream_seed(), stream_seed(42, "sensor_sim/dvl"));
  for (int i = 0; i < 10; ++i) parent.normal();
  RandomStream child2 = parent.derive("dvl");
  RandomStream child1 = child;
  for (int i = 0; i < 100; ++i) ASSERT_EQ(child1.next_u64(), child2.next_u64());
  EXPECT_NE(parent.derive("dvl").stream_seed(), parent.derive("mbes").stream_seed());
}

TEST(RandomStreamTest, NormalMeanAndVariance) {
  RandomStream s(12345, "test/normal_moments");
  const int n = 100000;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    const double x = s.normal(2.0, 3.0);
    sum += x;
    sum2 += x * x;
  }
  const double mean = sum / n;
  const double var = (sum2 - n * mean * mean) / (n - 1);
  // 5-sigma bounds: sd(mean) = σ/√n, sd(var) ≈ σ² √(2/n).
  EXPECT_NEAR(mean, 2.0, 5 * 3.0 / std::sqrt(n));
  EXPECT_NEAR(var, 9.0, 5 * 9.0 * std::sqrt(2.0 / n));
  EXPECT_EQ(s.normal(1.5, 0.0), 1.5);
}

TEST(RandomStreamTest, NormalHistogramPassesChiSquare) {
  RandomStream s(2024, "test/normal_chi2");
  // 16 bins of width 0.5 over [-4, 4) plus two tails: 18 bins, 17 degrees of freedom.
  const int n = 100000;
  std::vector<int> counts(18, 0);
  for (int i = 0; i < n; ++i) {
    const double x = s.normal();
    int bin = x < -4.0 ? 0 : x >= 4.0 ? 17 : 1 + static_cast<int>(std::floor((x + 4.0) / 0.5));
    bin = std::clamp(bin, 0, 17);
    ++counts[bin];
  }
  auto cdf = [](double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); };
  double chi2 = 0;
  int used = 0;
  double tail_obs = 0, tail_exp = 0;  // pool bins with small expected counts
  for (int b = 0; b < 18; ++b) {
    const double lo = b == 0 ? -HUGE_VAL : -4.0 + 0.5 * (b - 1);
    const double hi = b == 17 ? HUGE_VAL : -4.0 + 0.5 * b;
    const double expected = n * (cdf(hi) - cdf(lo));
    if (expected < 20) {
      tail_obs += counts[b];
      tail_exp += expected;
      continue;
    }
    chi2 += (counts[b] - expected) * (counts[b] - expected) / expected;
    ++used;
  }
  chi2 += (tail_obs - tail_exp) * (tail_obs - tail_exp) / tail_exp;
  ++used;
  // 99.9 % quantile of χ² with used − 1 dof (≤ 17): 40.8 for 17; use the Wilson–Hilferty bound.
  const double k = used - 1;
  const double z = 3.090;  // 99.9 %
  const double q = k * std::pow(1 - 2 / (9 * k) + z * std::sqrt(2 / (9 * k)), 3);
  EXPECT_LT(chi2, q) << "bins " << used;
}

TEST(RandomStreamTest, UniformIntIsUnbiasedAndInRange) {
  RandomStream s(5, "test/uniform_int");
  std::vector<int> counts(7, 0);
  const int n = 70000;
  for (int i = 0; i < n; ++i) {
    const std::int64_t x = s.uniform_int(-3, 3);
    ASSERT_GE(x, -3);
    ASSERT_LE(x, 3);
    ++counts[x + 3];
  }
  double chi2 = 0;
  for (int c : counts) chi2 += (c - 10000.0) * (c - 10000.0) / 10000.0;
  EXPECT_LT(chi2, 22.46);  // 99.9 % quantile, 6 dof
  EXPECT_EQ(s.uniform_int(4, 4), 4);
  (void)s.uniform_int(INT64_MIN, INT64_MAX);  // full range, no overflow
  EXPECT_THROW(s.uniform_int(2, 1), std::invalid_argument);
}

TEST(RandomStreamTest, UniformAndBernoulli) {
  RandomStream s(9, "test/uniform");
  double sum = 0;
  int hits = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double u = s.uniform(-2.0, 6.0);
    ASSERT_GE(u, -2.0);
    ASSERT_LT(u, 6.0);
    sum += u;
    hits += s.bernoulli(0.3);
  }
  EXPECT_NEAR(sum / n, 2.0, 5 * 8.0 / std::sqrt(12.0 * n));
  EXPECT_NEAR(static_cast<double>(hits) / n, 0.3, 5 * std::sqrt(0.3 * 0.7 / n));
  EXPECT_FALSE(s.bernoulli(0.0));
  EXPECT_TRUE(s.bernoulli(1.0));
  EXPECT_THROW(s.bernoulli(1.5), std::invalid_argument);
  EXPECT_THROW(s.uniform(1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(s.normal(0.0, -1.0), std::invalid_argument);
  EXPECT_GE(s.uniform01(), 0.0);
  EXPECT_LT(static_cast<double>(UINT64_MAX >> 11) * 0x1.0p-53, 1.0);  // never reaches 1
}

TEST(RandomStreamTest, EngineAccessDrivesTheSameSequence) {
  RandomStream a(1, "e"), b(1, "e");
  std::vector<int> v{1, 2, 3, 4, 5, 6, 7, 8};
  std::vector<int> w = v;
  std::shuffle(v.begin(), v.end(), a.engine());
  std::shuffle(w.begin(), w.end(), b.engine());
  EXPECT_EQ(v, w);
  EXPECT_EQ(a.next_u64(), b.next_u64());
}

}  // namespace
}  // namespace terrlab
