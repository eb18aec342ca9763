// Contract tests run over every Map plug-in (typed suite).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "common/terrain/bicubic_map.h"
#include "common/terrain/bilinear_map.h"
#include "common/terrain/make_map.h"
#include "common/terrain/nearest_map.h"
#include "tests/terrain/test_grids.h"

namespace terrlab::terrain {
namespace {

using testing::make_grid;
using testing::smooth_surface;
using testing::uniform01;

template <class M>
struct PluginTraits;
template <>
struct PluginTraits<NearestMap> {
  static constexpr bool kExactOnPlanes = false;  // piecewise constant
  static constexpr bool kGradientIsDerivative = false;  // node slope by central differences
};
template <>
struct PluginTraits<BilinearMap> {
  static constexpr bool kExactOnPlanes = true;
  static constexpr bool kGradientIsDerivative = true;
};
template <>
struct PluginTraits<BicubicMap> {
  static constexpr bool kExactOnPlanes = true;
  static constexpr bool kGradientIsDerivative = true;
};

template <class M>
class MapContractTest : public ::testing::Test {
 protected:
  using Traits = PluginTraits<M>;
  static std::unique_ptr<M> map_of(std::shared_ptr<const Grid> g, MapErrorModel model = {}) {
    return std::make_unique<M>(std::move(g), model);
  }
};

using Plugins = ::testing::Types<NearestMap, BilinearMap, BicubicMap>;
TYPED_TEST_SUITE(MapContractTest, Plugins);

TYPED_TEST(MapContractTest, ExactAtNodes) {
  std::mt19937_64 rng(1);
  auto grid = make_grid(12, 15, 5.0, 7.0, [&](double, double) { return 50.0 + 100.0 * uniform01(rng); });
  std::vector<float> stds(grid->depth_data().size());
  for (auto& s : stds) s = static_cast<float>(0.1 + uniform01(rng));
  grid->set_node_std_m(stds);
  const auto map = this->map_of(grid, {0.3, 0.0});
  for (int r = 0; r < grid->rows(); ++r) {
    for (int c = 0; c < grid->cols(); ++c) {
      const MapSample s = map->query(grid->node_position(r, c));
      ASSERT_TRUE(s.ok()) << "node " << r << "," << c;
      EXPECT_NEAR(s.depth_m, grid->depth_m(r, c), 1e-9 * grid->depth_m(r, c)) << "node " << r << "," << c;
      EXPECT_NEAR(s.std_m, grid->node_std_m(r, c), 1e-9) << "node " << r << "," << c;
    }
  }
}

TYPED_TEST(MapContractTest, PlanesExactWhereTheInterpolationIsLinearExact) {
  // Node values exactly representable in float, so the plane is exact in storage.
  const double gn = 0.25;
  const double ge = -0.5;
  auto grid = make_grid(10, 9, 2.0, 4.0, [&](double n, double e) { return 100.0 + gn * n + ge * e; }, -8.0, -16.0);
  const auto map = this->map_of(grid);
  std::mt19937_64 rng(2);
  const NorthEastBounds b = map->coverage();
  for (int k = 0; k < 500; ++k) {
    const NorthEast p{b.north_min_m + uniform01(rng) * (b.north_max_m - b.north_min_m),
                      b.east_min_m + uniform01(rng) * (b.east_max_m - b.east_min_m)};
    const MapSample s = map->query(p);
    ASSERT_TRUE(s.ok());
    if constexpr (TestFixture::Traits::kExactOnPlanes) {
      EXPECT_NEAR(s.depth_m, 100.0 + gn * p.north_m + ge * p.east_m, 1e-9);
      EXPECT_NEAR(s.ddepth_dnorth, gn, 1e-9);
      EXPECT_NEAR(s.ddepth_deast, ge, 1e-9);
    } else {
      // Nearest: the nearest node's depth; the node slope of a plane is the plane's slope.
      const double nn = std::round((p.north_m + 8.0) / 2.0) * 2.0 - 8.0;
      const double ne = std::round((p.east_m + 16.0) / 4.0) * 4.0 - 16.0;
      EXPECT_NEAR(s.depth_m, 100.0 + gn * nn + ge * ne, 1e-9);
      EXPECT_NEAR(s.ddepth_dnorth, gn, 1e-9);
      EXPECT_NEAR(s.ddepth_deast, ge, 1e-9);
    }
  }
}

TYPED_TEST(MapContractTest, GradientAgreesWithFiniteDifferences) {
  auto grid = make_grid(40, 50, 5.0, 4.0, smooth_surface);
  const auto map = this->map_of(grid);
  std::mt19937_64 rng(3);
  const GridGeometry& g = grid->geometry();
  for (int k = 0; k < 300; ++k) {
    // Interior cells; inside a cell (away from its edges) for the piecewise surfaces.
    const int r = 2 + static_cast<int>(uniform01(rng) * (g.rows - 5));
    const int c = 2 + static_cast<int>(uniform01(rng) * (g.cols - 5));
    if constexpr (TestFixture::Traits::kGradientIsDerivative) {
      const NorthEast p{g.north0_m + (r + 0.1 + 0.8 * uniform01(rng)) * g.dnorth_m,
                        g.east0_m + (c + 0.1 + 0.8 * uniform01(rng)) * g.deast_m};
      const double h = 1e-3;
      const MapSample s = map->query(p);
      const double fd_n = (map->query(NorthEast{p.north_m + h, p.east_m}).depth_m -
                           map->query(NorthEast{p.north_m - h, p.east_m}).depth_m) / (2 * h);
      const double fd_e = (map->query(NorthEast{p.north_m, p.east_m + h}).depth_m -
                           map->query(NorthEast{p.north_m, p.east_m - h}).depth_m) / (2 * h);
      ASSERT_TRUE(s.ok());
      EXPECT_NEAR(s.ddepth_dnorth, fd_n, 1e-6 + 1e-5 * std::abs(fd_n));
      EXPECT_NEAR(s.ddepth_deast, fd_e, 1e-6 + 1e-5 * std::abs(fd_e));
    } else {
      // Nearest: at a node, the slope is the central difference over one node spacing.
      const NorthEast p = grid->node_position(r, c);
      const MapSample s = map->query(p);
      const double fd_n = (map->query(NorthEast{p.north_m + g.dnorth_m, p.east_m}).depth_m -
                           map->query(NorthEast{p.north_m - g.dnorth_m, p.east_m}).depth_m) / (2 * g.dnorth_m);
      const double fd_e = (map->query(NorthEast{p.north_m, p.east_m + g.deast_m}).depth_m -
                           map->query(NorthEast{p.north_m, p.east_m - g.deast_m}).depth_m) / (2 * g.deast_m);
      ASSERT_TRUE(s.ok());
      EXPECT_NEAR(s.ddepth_dnorth, fd_n, 1e-9);
      EXPECT_NEAR(s.ddepth_deast, fd_e, 1e-9);
    }
  }
}

/// Unit-variance node noise with correlation rho^|dr| rho^|dc| (separable AR(1) along rows and columns).
void correlated_unit_noise(std::mt19937_64& rng, int rows, int cols, double rho, std::vector<double>& z) {
  z.resize(static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols));
  const double k = std::sqrt(1.0 - rho * rho);
  auto gauss = [&rng] {
    const double u1 = 1.0 - uniform01(rng);
    const double u2 = uniform01(rng);
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  };
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const double w = gauss();
      const std::size_t i = static_cast<std::size_t>(r * cols + c);
      z[i] = c == 0 ? w : rho * z[i - 1] + k * w;
    }
  }
  for (int r = 1; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const std::size_t i = static_cast<std::size_t>(r * cols + c);
      z[i] = rho * z[i - static_cast<std::size_t>(cols)] + k * z[i];
    }
  }
}

TYPED_TEST(MapContractTest, VarianceMatchesMonteCarloOfNodeNoise) {
  constexpr int kRows = 8;
  constexpr int kCols = 8;
  for (const bool per_node : {false, true}) {
    for (const double rho : {0.0, 0.6}) {
      std::mt19937_64 rng(per_node ? 11 : 12);
      auto noise_grid = make_grid(kRows, kCols, 3.0, 5.0, [](double, double) { return 0.0; }, 0.0, 0.0);
      std::vector<float> stds(noise_grid->depth_data().size(), 0.5F);
      if (per_node) {
        for (auto& s : stds) s = static_cast<float>(0.2 + 0.6 * uniform01(rng));
        noise_grid->set_node_std_m(stds);
      } else {
        noise_grid->set_uniform_node_std_m(0.5F);
      }
      const auto map = this->map_of(noise_grid, {rho, 0.0});
      // Points inside the interior cells and one near an edge (bicubic extrapolation there).
      const std::vector<NorthEast> points{{9.7, 17.2}, {10.5, 12.5}, {12.0, 20.0}, {1.2, 33.9}, {20.6, 1.1}};
      std::vector<double> sum_sq(points.size(), 0.0);
      std::vector<double> z;
      constexpr int kTrials = 30000;
      for (int trial = 0; trial < kTrials; ++trial) {
        correlated_unit_noise(rng, kRows, kCols, rho, z);
        for (std::size_t i = 0; i < z.size(); ++i) {
          noise_grid->depth_data()[i] = static_cast<float>(z[i] * stds[i]);
        }
        for (std::size_t k = 0; k < points.size(); ++k) {
          const double d = map->query(points[k], MapFields::kDepth).depth_m;
          sum_sq[k] += d * d;
        }
      }
      for (std::size_t k = 0; k < points.size(); ++k) {
        const double mc_var = sum_sq[k] / kTrials;
        const double model_std = map->query(points[k], MapFields::kStd).std_m;
        const double model_var = model_std * model_std;
        EXPECT_NEAR(mc_var, model_var, 0.04 * model_var)
            << "point " << k << " rho " << rho << " per_node " << per_node << " mc std " << std::sqrt(mc_var)
            << " model std " << model_std;
      }
    }
  }
}

TYPED_TEST(MapContractTest, InterpolationStdAddsInQuadrature) {
  auto grid = make_grid(6, 6, 2.0, 2.0, smooth_surface);
  grid->set_uniform_node_std_m(0.3F);
  const auto plain = this->map_of(grid, {0.2, 0.0});
  const auto with_interp = this->map_of(grid, {0.2, 0.4});
  const NorthEast p{-35.3, -55.1};
  const double a = plain->query(p).std_m;
  const double b = with_interp->query(p).std_m;
  EXPECT_NEAR(b * b, a * a + 0.16, 1e-12);
}

void expect_same(const MapSample& a, const MapSample& b, double tol, const std::string& where) {
  EXPECT_EQ(a.status, b.status) << where;
  auto same = [&](double x, double y, const char* what) {
    if (std::isnan(x) || std::isnan(y)) {
      EXPECT_TRUE(std::isnan(x) && std::isnan(y)) << where << " " << what << ": " << x << " vs " << y;
    } else if (tol == 0.0) {
      EXPECT_EQ(x, y) << where << " " << what;
    } else {
      EXPECT_NEAR(x, y, tol * (1.0 + std::abs(y))) << where << " " << what;
    }
  };
  same(a.depth_m, b.depth_m, "depth");
  same(a.std_m, b.std_m, "std");
  same(a.ddepth_dnorth, b.ddepth_dnorth, "ddepth_dnorth");
  same(a.ddepth_deast, b.ddepth_deast, "ddepth_deast");
}

TYPED_TEST(MapContractTest, BatchedEqualsSingle) {
  for (const bool per_node : {false, true}) {
    auto grid = make_grid(30, 40, 5.0, 4.0, smooth_surface);
    grid->set_depth_m(10, 12, Grid::kNoData);
    grid->set_depth_m(20, 30, Grid::kNoData);
    std::mt19937_64 rng(4);
    if (per_node) {
      std::vector<float> stds(grid->depth_data().size());
      for (auto& s : stds) s = static_cast<float>(0.1 + uniform01(rng));
      grid->set_node_std_m(stds);
    } else {
      grid->set_uniform_node_std_m(0.7F);
    }
    const auto map = this->map_of(grid, {0.4, 0.1});
    const NorthEastBounds b = map->coverage();
    // Scattered points, some outside.
    std::vector<NorthEast> points;
    for (int k = 0; k < 2000; ++k) {
      points.push_back({b.north_min_m - 20 + uniform01(rng) * (b.north_max_m - b.north_min_m + 40),
                        b.east_min_m - 20 + uniform01(rng) * (b.east_max_m - b.east_min_m + 40)});
    }
    MapSamples batch;
    map->query_batch(points, MapFields::kAll, batch);
    ASSERT_EQ(batch.size(), points.size());
    for (std::size_t k = 0; k < points.size(); ++k) {
      expect_same(batch.sample(k), map->query(points[k]), 0.0, "batch point " + std::to_string(k));
    }
    // A PMF-like lattice around a centre that crosses the edge and both holes.
    const NorthEast centre{60.0, 50.0};
    OffsetGrid og{-90.0, -80.0, 1.7, 2.3, 101, 91};
    MapSamples lattice;
    map->query_offsets(centre, og, MapFields::kAll, lattice);
    ASSERT_EQ(lattice.size(), og.size());
    std::size_t counts[3] = {0, 0, 0};
    for (int a = 0; a < og.n_north; ++a) {
      for (int c = 0; c < og.n_east; ++c) {
        const std::size_t i = static_cast<std::size_t>(a * og.n_east + c);
        const NorthEast p{centre.north_m + og.north0_m + a * og.dnorth_m, centre.east_m + og.east0_m + c * og.deast_m};
        ++counts[static_cast<int>(lattice.status[i])];
        expect_same(lattice.sample(i), map->query(p), 1e-9, "lattice " + std::to_string(a) + "," + std::to_string(c));
      }
    }
    EXPECT_GT(counts[0], 0U);
    EXPECT_GT(counts[1], 0U);
    EXPECT_GT(counts[2], 0U);
  }
}

TYPED_TEST(MapContractTest, FieldsNotRequestedAreLeftOut) {
  auto grid = make_grid(10, 10, 1.0, 1.0, smooth_surface);
  const auto map = this->map_of(grid);
  MapSamples out;
  map->query_offsets({-35.0, -55.0}, OffsetGrid{0, 0, 0.5, 0.5, 4, 4}, MapFields::kDepth, out);
  EXPECT_EQ(out.depth_m.size(), 16U);
  EXPECT_TRUE(out.std_m.empty());
  EXPECT_TRUE(out.ddepth_dnorth.empty());
  const MapSample s = map->query(NorthEast{-35.0, -55.0}, MapFields::kDepth);
  EXPECT_TRUE(s.ok());
  EXPECT_TRUE(std::isnan(s.std_m));
  EXPECT_TRUE(std::isnan(s.ddepth_deast));
}

TYPED_TEST(MapContractTest, NoDataIsExplicit) {
  auto grid = make_grid(10, 10, 2.0, 2.0, smooth_surface, 0.0, 0.0);
  grid->set_depth_m(4, 4, Grid::kNoData);
  const auto map = this->map_of(grid);
  // In the hole (at the missing node) and in the cells around it.
  for (const NorthEast p : {NorthEast{8.0, 8.0}, NorthEast{7.1, 8.9}, NorthEast{8.9, 7.2}}) {
    const MapSample s = map->query(p);
    EXPECT_EQ(s.status, MapStatus::kNoData) << p.north_m << "," << p.east_m;
    EXPECT_TRUE(std::isnan(s.depth_m));
    EXPECT_TRUE(std::isnan(s.std_m));
    EXPECT_TRUE(std::isnan(s.ddepth_dnorth));
  }
  // Outside the coverage, by a little and by a lot, and via lat/lon.
  for (const NorthEast p : {NorthEast{-0.01, 5.0}, NorthEast{5.0, 18.01}, NorthEast{1e6, -1e6}}) {
    const MapSample s = map->query(p);
    EXPECT_EQ(s.status, MapStatus::kOutside);
    EXPECT_TRUE(std::isnan(s.depth_m));
  }
  const GeoPoint far = grid->frame().to_geodetic({5000.0, 5000.0});
  EXPECT_EQ(map->query(far).status, MapStatus::kOutside);
  // The coverage edges themselves answer.
  EXPECT_TRUE(map->query(NorthEast{0.0, 0.0}).ok());
  EXPECT_TRUE(map->query(NorthEast{18.0, 18.0}).ok());
}

TYPED_TEST(MapContractTest, GeodeticQueryMatchesLocalQuery) {
  auto grid = make_grid(20, 20, 5.0, 5.0, smooth_surface);
  const auto map = this->map_of(grid);
  const NorthEast p{3.3, -7.7};
  const GeoPoint g = grid->frame().to_geodetic(p);
  expect_same(map->query(g), map->query(p), 1e-9, "geodetic");
}

TEST(BilinearMap, StdIsEquationSixWithUniformNodes) {
  auto grid = make_grid(5, 5, 10.0, 10.0, smooth_surface, 0.0, 0.0);
  grid->set_uniform_node_std_m(0.5F);
  const double rho = 0.35;
  BilinearMap map(grid, {rho, 0.0});
  const double s = 0.3;
  const double t = 0.8;
  const MapSample out = map.query(NorthEast{10.0 + 10.0 * s, 20.0 + 10.0 * t});
  auto f = [rho](double x) { return (1 - x) * (1 - x) + 2 * x * (1 - x) * rho + x * x; };
  EXPECT_NEAR(out.std_m * out.std_m, 0.25 * f(s) * f(t), 1e-12);
}

TEST(MakeMap, ParsesNamesAndRejectsUnknown) {
  auto grid = make_grid(5, 5, 1.0, 1.0, smooth_surface);
  EXPECT_EQ(make_map(grid, parse_interpolation("nearest"))->name(), "nearest");
  EXPECT_EQ(make_map(grid, parse_interpolation("bilinear"))->name(), "bilinear");
  EXPECT_EQ(make_map(grid, parse_interpolation("bicubic"))->name(), "bicubic");
  try {
    parse_interpolation("cubic");
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'cubic'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(BilinearMap(grid, {1.5, 0.0}), std::invalid_argument);
  EXPECT_THROW(BilinearMap(nullptr), std::invalid_argument);
}

}  // namespace
}  // namespace terrlab::terrain
