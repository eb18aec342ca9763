// Raster (native CRS) -> local N/E grid, and the Map over it, on the real Monterey mosaic.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>

#include "common/terrain/bilinear_map.h"
#include "common/terrain/gdal_raster.h"
#include "common/terrain/raster_georef.h"
#include "common/terrain/raster_to_grid.h"
#include "common/terrain/terrain_error.h"
#include "tests/terrain/temp_dir.h"
#include "tests/terrain/test_grids.h"

namespace terrlab::terrain {
namespace {

using testing::kMontereyTiles;
using testing::shared_data;

Raster monterey_or_skip(bool& found) {
  std::vector<std::string> paths;
  for (const char* t : kMontereyTiles) {
    const std::string p = shared_data(t);
    if (p.empty()) {
      found = false;
      return {};
    }
    paths.push_back(p);
  }
  found = true;
  return read_rasters(paths);
}

TEST(LocalFrame, RoundTripsAndMatchesGeodesicDistances) {
  const LocalFrame frame(GeoPoint{deg_to_rad(36.8), deg_to_rad(-121.815)});
  for (const NorthEast p : {NorthEast{0, 0}, NorthEast{1000, -2000}, NorthEast{-5000, 5000}}) {
    const NorthEast back = frame.to_local(frame.to_geodetic(p));
    EXPECT_NEAR(back.north_m, p.north_m, 1e-6);
    EXPECT_NEAR(back.east_m, p.east_m, 1e-6);
  }
  // 0.001 deg of latitude at 36.8 N is about 110.96 m.
  const NorthEast n = frame.to_local(GeoPoint{deg_to_rad(36.801), deg_to_rad(-121.815)});
  EXPECT_NEAR(n.north_m, 110.96, 0.05);
  EXPECT_NEAR(n.east_m, 0.0, 1e-6);
}

TEST(RasterToGrid, MontereyGridNodesAreTheRasterBilinearAtTheirPositions) {
  bool found = false;
  const Raster m = monterey_or_skip(found);
  if (!found) GTEST_SKIP() << "Monterey tiles not found under " TERRLAB_SHARED_DATA_DIR "/monterey";
  const Grid grid = raster_to_grid(m);
  // Native ground spacing: about 10.31 m north, 8.25 m east; about 1.8 km x 2.3 km.
  EXPECT_NEAR(grid.geometry().dnorth_m, 10.31, 0.05);
  EXPECT_NEAR(grid.geometry().deast_m, 8.25, 0.05);
  EXPECT_NEAR(grid.rows() * grid.geometry().dnorth_m, 226 * 10.31, 30.0);
  EXPECT_NEAR(grid.cols() * grid.geometry().deast_m, 226 * 8.25, 30.0);
  EXPECT_EQ(grid.nodata_count(), 0U) << "the grid is inside the footprint, which has no holes";
  const RasterGeoref georef(m);
  std::mt19937_64 rng(7);
  for (int k = 0; k < 200; ++k) {
    const int r = static_cast<int>(testing::uniform01(rng) * grid.rows());
    const int c = static_cast<int>(testing::uniform01(rng) * grid.cols());
    CellCoord cell;
    ASSERT_TRUE(georef.geodetic_to_cell(grid.frame().to_geodetic(grid.node_position(r, c)), cell));
    EXPECT_NEAR(grid.depth_m(r, c), sample_raster_bilinear(m, cell), 2e-3) << r << "," << c;
  }
}

TEST(RasterToGrid, MapAtNativeCellCentresIsCloseToTheFileValues) {
  bool found = false;
  const Raster m = monterey_or_skip(found);
  if (!found) GTEST_SKIP() << "Monterey tiles not found under " TERRLAB_SHARED_DATA_DIR "/monterey";
  auto grid = std::make_shared<const Grid>(raster_to_grid(m));
  const BilinearMap map(grid);
  const RasterGeoref georef(m);
  double max_err = 0.0;
  int answered = 0;
  for (int row = 2; row < m.height - 2; row += 7) {
    for (int col = 2; col < m.width - 2; col += 7) {
      const MapSample s = map.query(georef.cell_to_geodetic({static_cast<double>(col), static_cast<double>(row)}));
      ASSERT_TRUE(s.ok()) << col << "," << row;
      max_err = std::max(max_err, std::abs(s.depth_m - m.depth_at(col, row)));
      ++answered;
    }
  }
  EXPECT_GT(answered, 900);
  // Resampling onto the local lattice smooths by about one bilinear step on canyon walls.
  EXPECT_LT(max_err, 3.0);
}

TEST(RasterToGrid, WindowGivesTheSameNodesAsTheFullGrid) {
  bool found = false;
  const Raster m = monterey_or_skip(found);
  if (!found) GTEST_SKIP() << "Monterey tiles not found under " TERRLAB_SHARED_DATA_DIR "/monterey";
  const Grid full = raster_to_grid(m);
  GridFromRasterOptions o;
  o.origin = full.frame().origin();
  o.window = NorthEastBounds{-100.0, 150.0, 200.0, 260.0};
  const Grid part = raster_to_grid(m, o);
  const GridGeometry& g = part.geometry();
  const int r0 = static_cast<int>(std::lround((g.north0_m - full.geometry().north0_m) / g.dnorth_m));
  const int c0 = static_cast<int>(std::lround((g.east0_m - full.geometry().east0_m) / g.deast_m));
  EXPECT_NEAR(full.node_position(r0, c0).north_m, g.north0_m, 1e-9);
  for (int r = 0; r < part.rows(); ++r) {
    for (int c = 0; c < part.cols(); ++c) {
      EXPECT_NEAR(part.depth_m(r, c), full.depth_m(r0 + r, c0 + c), 2e-3);
    }
  }
}

TEST(RasterToGrid, UncertaintyBandBecomesNodeStd) {
  const std::string bag = shared_data("navo_bag/JD211_public_Release_1-4_UTM.bag");
  if (bag.empty()) GTEST_SKIP() << "navo_bag/ not found under " TERRLAB_SHARED_DATA_DIR;
  const Raster r = read_raster(bag);
  GridFromRasterOptions o;
  o.window = NorthEastBounds{-100, 100, -100, 100};
  const Grid g = raster_to_grid(r, o);
  ASSERT_TRUE(g.has_node_std_per_node());
  int valid = 0;
  for (int i = 0; i < g.rows(); ++i) {
    for (int j = 0; j < g.cols(); ++j) {
      if (!std::isnan(g.depth_m(i, j))) {
        ++valid;
        EXPECT_GT(g.node_std_m(i, j), 0.0F);
        EXPECT_LT(g.node_std_m(i, j), 5.0F);
      }
    }
  }
  EXPECT_GT(valid, 100);
}

TEST(RasterToGrid, EmptyWindowIsAnError) {
  bool found = false;
  const Raster m = monterey_or_skip(found);
  if (!found) GTEST_SKIP() << "Monterey tiles not found under " TERRLAB_SHARED_DATA_DIR "/monterey";
  GridFromRasterOptions o;
  o.window = NorthEastBounds{1e5, 1e5 + 10, 0, 10};
  EXPECT_THROW(raster_to_grid(m, o), TerrainError);
}

}  // namespace
}  // namespace terrlab::terrain

namespace terrlab::terrain {
namespace {

/// A 5 x 4 GeoTIFF-like raster of 100 m depths in a geographic CRS, its top-left corner at (top_lat_deg, 5 E).
Raster geographic_raster(const std::string& source, double top_lat_deg, const std::string& wkt) {
  Raster r;
  r.source = source;
  r.driver = "GTiff";
  r.width = 5;
  r.height = 4;
  r.geotransform = {5.0, 0.001, 0.0, top_lat_deg, 0.0, -0.0005};
  r.crs.wkt = wkt;
  r.depth_m.assign(20, 100.0f);
  return r;
}

/// The TerrainError raster_to_grid(r) throws ("" when it throws none).
std::string terrain_error_of(const Raster& r) {
  try {
    (void)raster_to_grid(r);
  } catch (const TerrainError& e) {
    return e.what();
  }
  return "";
}

// Regression (tests/fuzz/dtm_fuzzer, UBSan): a GeoTIFF in WGS84 whose geotransform put it at latitude 2e161
// gave a NaN footprint, and converting it to a node count was undefined behaviour. Now one TerrainError.
TEST(RasterToGrid, GeoreferencingOffTheEarthIsATerrainError) {
  const Raster r = geographic_raster(
      "off_earth.tif", 2.249738079e+161,
      "GEOGCS[\"WGS 84\",DATUM[\"WGS_1984\",SPHEROID[\"WGS 84\",6378137,298.257223563]],PRIMEM[\"Greenwich\",0],"
      "UNIT[\"degree\",0.0174532925199433],AUTHORITY[\"EPSG\",\"4326\"]]");
  const std::string error = terrain_error_of(r);
  EXPECT_NE(error.find("off_earth.tif: "), std::string::npos) << "expected a TerrainError, got '" << error << "'";
}

// Regression (tests/fuzz/dtm_fuzzer, corpus regression-crs-code-of-another-kind.tif): a GeoTIFF whose geographic
// CRS claims EPSG:4344 (in PROJ's database CHTRF95's geocentric CRS) crashed PROJ 9.1 inside
// OGRCreateCoordinateTransformation (a null pointer in ObjectUsage::domains). Now a TerrainError naming both kinds.
TEST(RasterToGrid, CrsWhoseEpsgCodeNamesAnotherKindOfCrsIsATerrainError) {
  Raster r = geographic_raster(
      "labelled.tif", 45.0,
      "GEOGCS[\"CHTRF95 (geocentric)\",DATUM[\"Swiss_Terrestrial_Reference_System_1995\",SPHEROID[\"GRS 1980\","
      "6378137,298.257223563]],PRIMEM[\"Greenwich\",0],UNIT[\"degree\",0.0174532925199433],AXIS[\"Latitude\",NORTH],"
      "AXIS[\"Longitude\",EAST],AUTHORITY[\"EPSG\",\"4344\"]]");
  const std::string error = terrain_error_of(r);
  EXPECT_NE(error.find("labelled.tif: its CRS 'CHTRF95 (geocentric)' is geographic but claims EPSG:4344, a "
                       "geocentric CRS"),
            std::string::npos)
      << "got '" << error << "'";
  // The same CRS with its right code is accepted.
  r.crs.wkt.replace(r.crs.wkt.find("4344"), 4, "4151");
  EXPECT_EQ(terrain_error_of(r), "");
}

}  // namespace
}  // namespace terrlab::terrain
