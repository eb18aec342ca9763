/// The ziggurat's draws are standard normal (moments, tails beyond the layers, Kolmogorov-Smirnov
/// against the normal CDF) and repeat exactly for the same stream.
#include "terrain_nav/ziggurat_normal.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace terrlab::nav {
namespace {

std::vector<double> draws(std::uint64_t seed, std::size_t n) {
  RandomStream rng(seed, "test/ziggurat");
  std::vector<double> x(n);
  for (double& v : x) v = ZigguratNormal::draw(rng);
  return x;
}

double normal_cdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

TEST(ZigguratNormal, IsStandardNormal) {
  const std::size_t n = 400000;
  std::vector<double> x = draws(11, n);
  double m = 0, m2 = 0, m4 = 0;
  for (double v : x) {
    m += v;
    m2 += v * v;
    m4 += v * v * v * v;
  }
  m /= n;
  m2 /= n;
  m4 /= n;
  const double sn = std::sqrt(static_cast<double>(n));
  EXPECT_NEAR(m, 0.0, 4.0 / sn);
  EXPECT_NEAR(m2, 1.0, 4.0 * std::sqrt(2.0) / sn);
  EXPECT_NEAR(m4, 3.0, 4.0 * std::sqrt(96.0) / sn);
  // Tail probabilities, including beyond the base layer's edge 3.4426 (the tail algorithm).
  for (double t : {1.0, 2.0, 3.0, 3.4426, 4.0}) {
    const double p = 2.0 * normal_cdf(-t);
    const double got = static_cast<double>(std::count_if(x.begin(), x.end(), [t](double v) { return std::abs(v) > t; })) / n;
    EXPECT_NEAR(got, p, 5.0 * std::sqrt(p * (1 - p) / n) + 2.0 / n) << "P(|x| > " << t << ")";
  }
  std::sort(x.begin(), x.end());
  double d = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double F = normal_cdf(x[i]);
    d = std::max({d, std::abs(F - static_cast<double>(i) / n), std::abs(F - static_cast<double>(i + 1) / n)});
  }
  EXPECT_LT(d, 1.63 / sn) << "Kolmogorov-Smirnov distance (1% level)";
}

TEST(ZigguratNormal, RepeatsForTheSameStreamAndDiffersAcrossSeeds) {
  EXPECT_EQ(draws(3, 1000), draws(3, 1000));
  EXPECT_NE(draws(3, 1000), draws(4, 1000));
}

}  // namespace
}  // namespace terrlab::nav
