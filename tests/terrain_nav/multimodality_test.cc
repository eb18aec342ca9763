// Multimodality of a belief (multimodality.h): a Gaussian is one mode, a mixture is not.
#include "terrain_nav/multimodality.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/core/random_stream.h"

namespace terrlab::nav {
namespace {

std::vector<float> mixture(int n, double w2, double sep_cells, double sigma_cells) {
  std::vector<float> d(static_cast<std::size_t>(n * n));
  const double c = n / 2.0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double a = std::exp(-0.5 * (std::pow(i - c, 2) + std::pow(j - c + sep_cells / 2, 2)) / (sigma_cells * sigma_cells));
      const double b = std::exp(-0.5 * (std::pow(i - c, 2) + std::pow(j - c - sep_cells / 2, 2)) / (sigma_cells * sigma_cells));
      d[static_cast<std::size_t>(i * n + j)] = static_cast<float>((1 - w2) * a + w2 * b);
    }
  }
  return d;
}

TEST(Multimodality, GaussianIsOneMode) {
  EXPECT_LT(mass_outside_main_mode(mixture(101, 0.0, 0.0, 8.0), 101, 101), 1e-6);
  // Two overlapping halves of one blob are still one mode.
  EXPECT_LT(mass_outside_main_mode(mixture(101, 0.5, 6.0, 8.0), 101, 101), 1e-6);
}

TEST(Multimodality, SeparatedPeaksGiveTheSecondPeaksShare) {
  for (double w2 : {0.1, 0.3, 0.5}) {
    const double out = mass_outside_main_mode(mixture(121, w2, 60.0, 4.0), 121, 121);
    EXPECT_NEAR(out, std::min(w2, 1 - w2), 0.02) << "second peak share " << w2;
  }
}

TEST(Multimodality, ParticlesAreBinnedFirst) {
  RandomStream rng(3, "test/multimodality");
  Snapshot s;
  s.is_grid = false;
  for (int k = 0; k < 20000; ++k) {
    const bool second = k % 5 == 0;  // 20 %
    s.north_m.push_back(static_cast<float>(rng.normal(second ? 80.0 : 0.0, 3.0)));
    s.east_m.push_back(static_cast<float>(rng.normal(0.0, 3.0)));
    s.weight.push_back(1.0f / 20000);
  }
  EXPECT_NEAR(mass_outside_main_mode(s), 0.2, 0.02);
  Snapshot one;
  one.is_grid = false;
  for (int k = 0; k < 20000; ++k) {
    one.north_m.push_back(static_cast<float>(rng.normal(0.0, 3.0)));
    one.east_m.push_back(static_cast<float>(rng.normal(0.0, 5.0)));
    one.weight.push_back(1.0f / 20000);
  }
  EXPECT_LT(mass_outside_main_mode(one), 0.01);
}

}  // namespace
}  // namespace terrlab::nav
