// Real DTMs through GDAL: Monterey tiles (load, mosaic, values against the files), Medes (ESRI
// ASCII, UTM, land as nodata), the NAVO BAG (elevation + uncertainty).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <gdal_priv.h>

#include "common/terrain/gdal_raster.h"
#include "common/terrain/raster_georef.h"
#include "common/terrain/raster_info.h"
#include "common/terrain/terrain_error.h"
#include "tests/terrain/temp_dir.h"

namespace terrlab::terrain {
namespace {

using testing::kMontereyTiles;
using testing::shared_data;

std::vector<std::string> monterey_paths() {
  std::vector<std::string> paths;
  for (const char* t : kMontereyTiles) {
    const std::string p = shared_data(t);
    if (p.empty()) return {};
    paths.push_back(p);
  }
  return paths;
}

#define REQUIRE_MONTEREY(paths)                                                                           \
  const std::vector<std::string> paths = monterey_paths();                                                \
  if (paths.empty()) {                                                                                    \
    GTEST_SKIP() << "Monterey tiles not found under " TERRLAB_SHARED_DATA_DIR "/monterey (needs ../shared/data)"; \
  }

/// One band read straight from the file with GDAL, no conversion (the reference for the tests).
struct DirectTile {
  int width = 0;
  int height = 0;
  double gt[6] = {};
  std::vector<float> values;
};

DirectTile read_direct(const std::string& path) {
  GDALAllRegister();
  DirectTile t;
  std::unique_ptr<GDALDataset> ds(GDALDataset::Open(path.c_str(), GDAL_OF_RASTER));
  EXPECT_NE(ds, nullptr);
  if (!ds) return t;
  t.width = ds->GetRasterXSize();
  t.height = ds->GetRasterYSize();
  EXPECT_EQ(ds->GetGeoTransform(t.gt), CE_None);
  t.values.resize(static_cast<std::size_t>(t.width * t.height));
  EXPECT_EQ(ds->GetRasterBand(1)->RasterIO(GF_Read, 0, 0, t.width, t.height, t.values.data(), t.width, t.height,
                                           GDT_Float32, 0, 0, nullptr),
            CE_None);
  return t;
}

TEST(GdalRaster, MontereyTileLoadsWithSignAndRowOrderFromTheFile) {
  REQUIRE_MONTEREY(paths);
  const Raster r = read_raster(paths[0]);
  EXPECT_EQ(r.driver, "GTiff");
  EXPECT_EQ(r.width, 119);
  EXPECT_EQ(r.height, 119);
  EXPECT_EQ(r.crs.authority, "EPSG:3857");
  EXPECT_EQ(r.z_convention, ZConvention::kElevation);
  EXPECT_FALSE(r.north_up()) << "row 0 of the Monterey tiles is their south edge";
  const RasterInfo info = describe_raster(r);
  EXPECT_EQ(info.nodata_count, 0U);
  EXPECT_GT(info.depth_min_m, 10.0);
  EXPECT_LT(info.depth_max_m, 230.0);
  // Ground cell about 8.25 x 10.31 m at 36.8 N.
  EXPECT_NEAR(info.spacing_x_m, 8.25, 0.05);
  EXPECT_NEAR(info.spacing_y_m, 10.31, 0.05);
  // The file name gives the tile's lon/lat range.
  EXPECT_NEAR(info.lon_min_deg, -121.825, 2e-3);
  EXPECT_NEAR(info.lon_max_deg, -121.815, 2e-3);
  EXPECT_NEAR(info.lat_min_deg, 36.790, 2e-3);
  EXPECT_NEAR(info.lat_max_deg, 36.800, 2e-3);
}

TEST(GdalRaster, MontereyMosaicMatchesTheTileFilesReadDirectly) {
  REQUIRE_MONTEREY(paths);
  MosaicReport report;
  const Raster m = read_rasters(paths, {}, {}, &report);
  EXPECT_EQ(m.width, 119 + 108);
  EXPECT_EQ(m.height, 119 + 108);
  EXPECT_EQ(m.nodata_count(), 0U);
  EXPECT_GT(report.compared_cells, 4U * 11U * 100U);
  EXPECT_EQ(report.disagreeing_cells, 0U);
  EXPECT_LE(report.max_abs_difference_m, 1e-3);
  EXPECT_LT(report.max_misplacement_cells, 0.05);
  for (const auto& path : paths) {
    const DirectTile t = read_direct(path);
    const long long oc = std::llround((t.gt[0] - m.geotransform[0]) / m.geotransform[1]);
    const long long orow = std::llround((t.gt[3] - m.geotransform[3]) / m.geotransform[5]);
    for (const auto& [col, row] : {std::pair{0, 0}, std::pair{118, 118}, std::pair{57, 3}, std::pair{5, 111},
                                   std::pair{100, 60}}) {
      const float file_value = t.values[static_cast<std::size_t>(row * t.width + col)];
      EXPECT_FLOAT_EQ(m.depth_at(static_cast<int>(col + oc), static_cast<int>(row + orow)), -file_value)
          << path << " cell " << col << "," << row;
    }
  }
}

TEST(GdalRaster, MosaicDoesNotDependOnTileOrder) {
  REQUIRE_MONTEREY(paths);
  const Raster a = read_rasters(paths);
  const Raster b = read_rasters({paths[3], paths[1], paths[2], paths[0]});
  ASSERT_EQ(a.width, b.width);
  ASSERT_EQ(a.height, b.height);
  EXPECT_NEAR(a.geotransform[0], b.geotransform[0], 1e-4);
  EXPECT_NEAR(a.geotransform[3], b.geotransform[3], 0.3);
  double max_diff = 0.0;
  for (std::size_t i = 0; i < a.depth_m.size(); ++i) {
    max_diff = std::max(max_diff, std::abs(static_cast<double>(a.depth_m[i]) - b.depth_m[i]));
  }
  EXPECT_LE(max_diff, 1e-3);
}

TEST(GdalRaster, MosaicReportsTilesThatDisagree) {
  REQUIRE_MONTEREY(paths);
  std::vector<Raster> tiles;
  for (const auto& p : paths) tiles.push_back(read_raster(p));
  // Tile 1 (east of tile 0) overlaps it in its first 11 columns; spoil one shared cell.
  tiles[1].depth_m[tiles[1].index(3, 50)] += 2.5F;
  try {
    mosaic_rasters(tiles);
    FAIL() << "expected a disagreement error";
  } catch (const TerrainError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("disagree in 1 of"), std::string::npos) << msg;
    EXPECT_NE(msg.find(paths[0]), std::string::npos) << msg;
    EXPECT_NE(msg.find(paths[1]), std::string::npos) << msg;
  }
  MosaicOptions lenient;
  lenient.fail_on_disagreement = false;
  MosaicReport report;
  const Raster m = mosaic_rasters(tiles, lenient, &report);
  EXPECT_EQ(report.disagreeing_cells, 1U);
  EXPECT_NEAR(report.max_abs_difference_m, 2.5, 1e-4);
  EXPECT_FALSE(report.first_disagreement.empty());
  EXPECT_EQ(m.width, 227);
}

TEST(GdalRaster, MosaicRejectsAnotherCrs) {
  REQUIRE_MONTEREY(paths);
  const std::string medes = shared_data("medes/medes_bathy_10m_utm31n.asc");
  if (medes.empty()) GTEST_SKIP() << "medes/ not found under " TERRLAB_SHARED_DATA_DIR;
  try {
    read_rasters({paths[0], medes});
    FAIL() << "expected a CRS error";
  } catch (const TerrainError& e) {
    EXPECT_NE(std::string(e.what()).find("CRS"), std::string::npos) << e.what();
  }
}

TEST(GdalRaster, MedesAsciiGridIsNorthUpWithLandAsNodata) {
  const std::string medes = shared_data("medes/medes_bathy_10m_utm31n.asc");
  if (medes.empty()) GTEST_SKIP() << "medes/ not found under " TERRLAB_SHARED_DATA_DIR;
  const Raster r = read_raster(medes);
  EXPECT_EQ(r.driver, "AAIGrid");
  EXPECT_TRUE(r.north_up());
  EXPECT_EQ(r.z_convention, ZConvention::kElevation);
  EXPECT_EQ(r.width, 221);
  EXPECT_GT(r.nodata_count(), 0U);
  // First line of the file: 12 nodata cells, then -10.9341 (elevation) at column 12 of the north row.
  EXPECT_TRUE(std::isnan(r.depth_at(0, 0)));
  EXPECT_NEAR(r.depth_at(12, 0), 10.9341, 1e-4);
  const RasterInfo info = describe_raster(r);
  EXPECT_GT(info.depth_min_m, 0.0);
  EXPECT_LT(info.depth_max_m, 75.0);
  EXPECT_NEAR(info.spacing_x_m, 10.0, 0.05);  // UTM scale factor near 3.2 E ~ 0.9996
}

TEST(GdalRaster, NavoBagReadsElevationAndUncertainty) {
  const std::string bag = shared_data("navo_bag/JD211_public_Release_1-4_UTM.bag");
  if (bag.empty()) GTEST_SKIP() << "navo_bag/ not found under " TERRLAB_SHARED_DATA_DIR;
  const Raster r = read_raster(bag);
  EXPECT_EQ(r.driver, "BAG");
  EXPECT_EQ(r.z_convention, ZConvention::kElevation);
  ASSERT_FALSE(r.std_m.empty());
  const RasterInfo info = describe_raster(r);
  EXPECT_GT(info.depth_min_m, 50.0);
  EXPECT_LT(info.depth_max_m, 54.0);
  EXPECT_NEAR(info.spacing_x_m, 2.0, 0.05);
}

TEST(GdalRaster, CallerCanOverrideTheSignConvention) {
  REQUIRE_MONTEREY(paths);
  RasterReadOptions o;
  o.z_convention = ZConvention::kDepth;
  const Raster r = read_raster(paths[0], o);
  EXPECT_LT(r.depth_at(0, 0), 0.0);
  EXPECT_EQ(r.z_convention_reason, "set by the caller");
}

}  // namespace
}  // namespace terrlab::terrain
