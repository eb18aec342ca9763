#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>

#include "common/terrain/bilinear_map.h"
#include "common/terrain/synthetic_seabed.h"

namespace terrlab::terrain {
namespace {

const GeoPoint kOrigin{deg_to_rad(36.8), deg_to_rad(-121.8)};

SyntheticSeabedSpec rich_spec() {
  SyntheticSeabedSpec s;
  s.size_north_m = 3000;
  s.size_east_m = 2000;
  s.spacing_m = 10;
  s.base_depth_m = 300;
  s.fractal = {20.0, 0.55, 1000.0};
  s.seamounts.push_back({500, -300, 120, 200});
  s.canyons.push_back({{-1400, 0}, {-200, 600}, 60, 250});
  s.ridge_fields.push_back({{600, 1400, -900, 0}, 6, 15, 120});
  s.plains.push_back({{-1400, -900, -950, -450}, 320, 80});
  s.parallel_ridges.push_back({{-600, 0, 300, 950}, 310, 6, 150, 0.3, 60});
  return s;
}

double variance_in(const Grid& g, const NorthEastBounds& b) {
  double sum = 0, sum2 = 0;
  int n = 0;
  for (int r = 0; r < g.rows(); ++r) {
    for (int c = 0; c < g.cols(); ++c) {
      const NorthEast p = g.node_position(r, c);
      if (p.north_m >= b.north_min_m && p.north_m <= b.north_max_m && p.east_m >= b.east_min_m &&
          p.east_m <= b.east_max_m) {
        sum += g.depth_m(r, c);
        sum2 += static_cast<double>(g.depth_m(r, c)) * g.depth_m(r, c);
        ++n;
      }
    }
  }
  return sum2 / n - (sum / n) * (sum / n);
}

TEST(SyntheticSeabed, SameSeedSameBytesOtherSeedOtherTerrain) {
  const Grid a = make_synthetic_seabed(rich_spec(), kOrigin, 42);
  const Grid b = make_synthetic_seabed(rich_spec(), kOrigin, 42);
  const Grid c = make_synthetic_seabed(rich_spec(), kOrigin, 43);
  ASSERT_EQ(a.depth_data().size(), b.depth_data().size());
  EXPECT_EQ(a.depth_data(), b.depth_data());
  EXPECT_NE(a.depth_data(), c.depth_data());
  EXPECT_EQ(a.rows(), 301);
  EXPECT_EQ(a.cols(), 201);
  EXPECT_EQ(a.nodata_count(), 0U);
  // Centred on the origin.
  EXPECT_DOUBLE_EQ(a.geometry().north0_m, -1500.0);
  EXPECT_DOUBLE_EQ(a.geometry().east0_m, -1000.0);
}

TEST(SyntheticSeabed, FeaturesShowWhereTheyWereAsked) {
  const SyntheticSeabedSpec spec = rich_spec();
  auto g = std::make_shared<const Grid>(make_synthetic_seabed(spec, kOrigin, 7));
  const BilinearMap map(g);
  auto depth = [&](double n, double e) { return map.query(NorthEast{n, e}).depth_m; };
  // Seamount top is shallower than the plain around it by about its height.
  EXPECT_LT(depth(500, -300), depth(500, -900) - 80);
  // Canyon axis is deeper than its rim.
  EXPECT_GT(depth(-800, 300), depth(-800, 650) + 30);
  // The flat plain is flat and at its depth.
  EXPECT_LT(variance_in(*g, {-1350, -950, -900, -500}), 1e-6);
  EXPECT_NEAR(depth(-1200, -700), 320.0, 1e-3);
  // Parallel ridges: invariant along the ridges (perpendicular to the azimuth), periodic across.
  const double az = 0.3;
  const NorthEast p{-300, 600};
  const NorthEast along{p.north_m - 100 * std::sin(az), p.east_m + 100 * std::cos(az)};
  const NorthEast across{p.north_m + 150 * std::cos(az), p.east_m + 150 * std::sin(az)};
  // (0.3 m: bilinear interpolation error of a 150 m sinusoid sampled every 10 m.)
  EXPECT_NEAR(depth(p.north_m, p.east_m), depth(along.north_m, along.east_m), 0.3);
  EXPECT_NEAR(depth(p.north_m, p.east_m), depth(across.north_m, across.east_m), 0.3);
  const NorthEast quarter{p.north_m + 37.5 * std::cos(az), p.east_m + 37.5 * std::sin(az)};
  EXPECT_GT(std::abs(depth(p.north_m, p.east_m) - depth(quarter.north_m, quarter.east_m)), 3.0);
  // The fractal gives relief elsewhere.
  EXPECT_GT(variance_in(*g, {700, 1400, 300, 950}), 1.0);
}

TEST(SyntheticSeabed, AmplitudeAndRoughnessShapeTheRelief) {
  SyntheticSeabedSpec s;
  s.size_north_m = s.size_east_m = 2000;
  s.base_depth_m = 200;
  s.fractal = {10.0, 0.5, 800.0};
  const Grid a = make_synthetic_seabed(s, kOrigin, 1);
  s.fractal.amplitude_m = 20.0;
  const Grid b = make_synthetic_seabed(s, kOrigin, 1);
  const NorthEastBounds all{-1e4, 1e4, -1e4, 1e4};
  EXPECT_NEAR(variance_in(b, all), 4.0 * variance_in(a, all), 1e-3 * variance_in(b, all));
  auto [lo, hi] = b.depth_range_m();
  EXPECT_GT(lo, 200 - 20.5);
  EXPECT_LT(hi, 200 + 20.5);
  // Rougher: more energy at short wavelengths (mean squared node-to-node difference).
  auto roughness = [](const Grid& g) {
    double sum = 0;
    for (int r = 0; r < g.rows(); ++r)
      for (int c = 1; c < g.cols(); ++c) sum += std::pow(g.depth_m(r, c) - g.depth_m(r, c - 1), 2);
    return sum;
  };
  s.fractal.amplitude_m = 10.0;
  s.fractal.roughness = 0.75;
  const Grid rough = make_synthetic_seabed(s, kOrigin, 1);
  EXPECT_GT(roughness(rough), 2.0 * roughness(a));
}

TEST(SyntheticSeabed, BadSpecsNameTheField) {
  SyntheticSeabedSpec s;
  s.size_north_m = 12000;
  try {
    make_synthetic_seabed(s, kOrigin, 1);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("size_north_m"), std::string::npos) << e.what();
  }
  s = {};
  s.fractal.roughness = 1.0;
  EXPECT_THROW(make_synthetic_seabed(s, kOrigin, 1), std::invalid_argument);
  s = {};
  s.base_depth_m = 5;
  s.seamounts.push_back({0, 0, 50, 100});
  try {
    make_synthetic_seabed(s, kOrigin, 1);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("above the surface"), std::string::npos) << e.what();
  }
}

TEST(SyntheticSeabed, TenKilometresSquareIsSupported) {
  SyntheticSeabedSpec s;
  s.size_north_m = s.size_east_m = 10000;
  s.spacing_m = 20;
  s.base_depth_m = 500;
  const Grid g = make_synthetic_seabed(s, kOrigin, 5);
  EXPECT_EQ(g.rows(), 501);
  EXPECT_EQ(g.cols(), 501);
}

}  // namespace
}  // namespace terrlab::terrain
