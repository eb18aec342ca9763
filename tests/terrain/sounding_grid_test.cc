#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "common/terrain/sounding_grid.h"
#include "common/terrain/terrain_error.h"
#include "tests/terrain/temp_dir.h"
#include "tests/terrain/test_grids.h"

namespace terrlab::terrain {
namespace {

const LocalFrame kFrame(GeoPoint{deg_to_rad(42.05), deg_to_rad(3.22)});

TEST(SoundingGrid, DenseSoundingsOfAPlaneGiveThePlane) {
  std::mt19937_64 rng(3);
  std::vector<Sounding> s;
  for (int k = 0; k < 20000; ++k) {
    const NorthEast p{-500 + 1000 * testing::uniform01(rng), -500 + 1000 * testing::uniform01(rng)};
    s.push_back({kFrame.to_geodetic(p), 100.0 + 0.02 * p.north_m - 0.01 * p.east_m});
  }
  SoundingGridSpec spec;
  spec.spacing_m = 20.0;
  spec.node_std_m = 0.4;
  spec.bounds = NorthEastBounds{-400, 400, -400, 400};
  const Grid g = grid_soundings(s, kFrame, spec);
  EXPECT_EQ(g.rows(), 41);
  EXPECT_EQ(g.nodata_count(), 0U);
  EXPECT_FLOAT_EQ(g.uniform_node_std_m(), 0.4F);
  for (int r = 0; r < g.rows(); r += 5) {
    for (int c = 0; c < g.cols(); c += 5) {
      const NorthEast p = g.node_position(r, c);
      EXPECT_NEAR(g.depth_m(r, c), 100.0 + 0.02 * p.north_m - 0.01 * p.east_m, 0.15);
    }
  }
}

// GDALGridCreate does the gridding (issue 19): every node is the inverse-distance mean of the soundings
// within the radius, or no data with fewer than min_soundings, as the hand-written gridding computed it.
TEST(SoundingGrid, EveryNodeIsTheInverseDistanceMeanWithinTheRadius) {
  std::mt19937_64 rng(7);
  std::vector<Sounding> s;
  std::vector<NorthEast> at;
  for (int k = 0; k < 600; ++k) {
    const NorthEast p{-200 + 400 * testing::uniform01(rng), -200 + 400 * testing::uniform01(rng)};
    s.push_back({kFrame.to_geodetic(p), 50.0 + 20.0 * testing::uniform01(rng)});
    at.push_back(kFrame.to_local(s.back().position));
  }
  SoundingGridSpec spec;
  spec.spacing_m = 20.0;
  spec.search_radius_m = 25.0;
  spec.min_soundings = 3;
  spec.idw_power = 1.5;
  spec.bounds = NorthEastBounds{-200, 200, -200, 200};
  const Grid g = grid_soundings(s, kFrame, spec);
  int empty = 0;
  for (int r = 0; r < g.rows(); ++r) {
    for (int c = 0; c < g.cols(); ++c) {
      const NorthEast p = g.node_position(r, c);
      double wsum = 0, dsum = 0;
      int n = 0;
      for (std::size_t i = 0; i < s.size(); ++i) {
        const double d = std::hypot(at[i].north_m - p.north_m, at[i].east_m - p.east_m);
        if (d > spec.search_radius_m) continue;
        const double w = std::pow(d, -spec.idw_power);
        wsum += w;
        dsum += w * s[i].depth_m;
        ++n;
      }
      if (n < spec.min_soundings) {
        EXPECT_TRUE(std::isnan(g.depth_m(r, c))) << r << "," << c;
        ++empty;
      } else {
        EXPECT_NEAR(g.depth_m(r, c), dsum / wsum, 2e-5) << r << "," << c;
      }
    }
  }
  EXPECT_GT(empty, 0) << "some nodes have too few soundings";
  EXPECT_LT(empty, g.rows() * g.cols() / 4);
}

TEST(SoundingGrid, NodesFarFromSoundingsStayNoData) {
  std::vector<Sounding> s{{kFrame.to_geodetic({0, 0}), 50.0}, {kFrame.to_geodetic({200, 200}), 60.0}};
  SoundingGridSpec spec;
  spec.spacing_m = 10.0;
  const Grid g = grid_soundings(s, kFrame, spec);
  EXPECT_EQ(g.rows(), 21);
  EXPECT_FLOAT_EQ(g.depth_m(0, 0), 50.0F);
  EXPECT_FLOAT_EQ(g.depth_m(20, 20), 60.0F);
  EXPECT_TRUE(std::isnan(g.depth_m(10, 10)));
}

// Regression (tests/fuzz/dtm_fuzzer, timeout): soundings 119 degrees of latitude apart asked for a grid of
// 10^11 nodes and spent minutes filling it; now one error naming the extent.
TEST(SoundingGrid, RefusesAnAbsurdGridByName) {
  const std::vector<Sounding> s = {{{deg_to_rad(59.5), deg_to_rad(9.501)}, 121.5},
                                   {{deg_to_rad(-59.5005), deg_to_rad(10.5)}, 119.0},
                                   {{deg_to_rad(59.5005), deg_to_rad(10.501)}, 118.2}};
  SoundingGridSpec spec;
  spec.spacing_m = 50.0;
  try {
    (void)grid_soundings(s, LocalFrame(s.front().position), spec);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("more than 1e+08 nodes; use a larger spacing_m"), std::string::npos) << e.what();
  }
  // The same soundings on a coarse enough grid are fine.
  spec.spacing_m = 20000.0;
  EXPECT_NO_THROW((void)grid_soundings(s, LocalFrame(s.front().position), spec));
}

TEST(SoundingGrid, ReadsXyzTextAndNamesBadLines) {
  const testing::TempDir dir("xyz");
  const std::string ok = dir.write("ok.xyz", "# lon lat elevation\n3.22 42.05 -20.5\n3.2201,42.0501,-21\n\n");
  const auto s = read_xyz_soundings(ok, ZConvention::kElevation);
  ASSERT_EQ(s.size(), 2U);
  EXPECT_DOUBLE_EQ(s[0].depth_m, 20.5);
  EXPECT_NEAR(rad_to_deg(s[1].position.lat_rad), 42.0501, 1e-12);
  const std::string bad = dir.write("bad.xyz", "3.22 42.05 -20.5\n3.22 oops -1\n");
  try {
    read_xyz_soundings(bad, ZConvention::kElevation);
    FAIL();
  } catch (const TerrainError& e) {
    EXPECT_NE(std::string(e.what()).find(bad + ":2:"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_xyz_soundings(ok, ZConvention::kAuto), TerrainError);
  EXPECT_THROW(read_xyz_soundings(dir.file("missing.xyz"), ZConvention::kDepth), TerrainError);
  EXPECT_THROW(grid_soundings({}, kFrame, {}), std::invalid_argument);
}

}  // namespace
}  // namespace terrlab::terrain
