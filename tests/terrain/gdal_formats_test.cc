// Formats and CRSs beyond the shared data: written by GDAL into a temp dir, read back by read_raster.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include "common/terrain/bilinear_map.h"
#include "common/terrain/gdal_raster.h"
#include "common/terrain/raster_to_grid.h"
#include "tests/terrain/temp_dir.h"

namespace terrlab::terrain {
namespace {

using testing::TempDir;

/// A 60 x 50 raster in EPSG:4326 around 42.05 N, 3.22 E (north-up unless south_up), value
/// v(col, row) = base + 0.5 col - 0.25 row, written with `driver`.
std::string write_geographic(const TempDir& dir, const char* driver, const char* name, double base, bool south_up,
                             const char* band_description = nullptr, const char* positive = nullptr) {
  GDALAllRegister();
  GDALDriver* mem = GetGDALDriverManager()->GetDriverByName("MEM");
  std::unique_ptr<GDALDataset> ds(mem->Create("", 60, 50, 1, GDT_Float32, nullptr));
  const double dx = 1e-4;
  const double dy = south_up ? 1e-4 : -1e-4;
  double gt[6] = {3.22, dx, 0.0, south_up ? 42.05 : 42.055, 0.0, dy};
  ds->SetGeoTransform(gt);
  OGRSpatialReference srs;
  srs.importFromEPSG(4326);
  ds->SetSpatialRef(&srs);
  std::vector<float> v(60 * 50);
  for (int r = 0; r < 50; ++r)
    for (int c = 0; c < 60; ++c) v[static_cast<std::size_t>(r * 60 + c)] = static_cast<float>(base + 0.5 * c - 0.25 * r);
  v[static_cast<std::size_t>(25 * 60 + 30)] = -32768.0F;
  GDALRasterBand* band = ds->GetRasterBand(1);
  band->SetNoDataValue(-32768.0);
  if (band_description != nullptr) band->SetDescription(band_description);
  if (positive != nullptr) band->SetMetadataItem("positive", positive);
  EXPECT_EQ(band->RasterIO(GF_Write, 0, 0, 60, 50, v.data(), 60, 50, GDT_Float32, 0, 0, nullptr), CE_None);
  GDALDriver* out = GetGDALDriverManager()->GetDriverByName(driver);
  if (out == nullptr) return {};
  const std::string path = dir.file(name);
  std::unique_ptr<GDALDataset> copy(out->CreateCopy(path.c_str(), ds.get(), FALSE, nullptr, nullptr, nullptr));
  return copy ? path : std::string();
}

TEST(GdalFormats, GeographicCrsSouthUpGeoTiffWithNodata) {
  const TempDir dir("formats_geo");
  const std::string path = write_geographic(dir, "GTiff", "geo.tif", -80.0, true);
  ASSERT_FALSE(path.empty());
  const Raster r = read_raster(path);
  EXPECT_EQ(r.crs.authority, "EPSG:4326");
  EXPECT_FALSE(r.north_up());
  EXPECT_EQ(r.nodata_count(), 1U);
  EXPECT_FLOAT_EQ(r.depth_at(10, 5), 80.0F - 5.0F + 1.25F);
  // Onto a local grid and through the Map: a node-wise plane in lon/lat is nearly a plane in N/E.
  auto grid = std::make_shared<const Grid>(raster_to_grid(r));
  EXPECT_GT(grid->rows(), 40);
  EXPECT_GT(grid->cols(), 40);
  const BilinearMap map(grid);
  // Cell (col 10, row 5) centre: lon 3.22 + 10.5e-4, lat 42.05 + 5.5e-4.
  const MapSample s = map.query(GeoPoint{deg_to_rad(42.05 + 5.5e-4), deg_to_rad(3.22 + 10.5e-4)});
  ASSERT_TRUE(s.ok());
  EXPECT_NEAR(s.depth_m, 80.0 - 5.0 + 1.25, 1e-3);
  // Depth rises by 0.5 per column eastward (elevation +0.5), i.e. d(depth)/d(east) = -0.5 / (1e-4 deg of lon).
  EXPECT_NEAR(s.ddepth_deast, -0.5 / 8.27, 0.01);
  // The missing cell makes a hole in the grid, not a made-up depth.
  const MapSample hole = map.query(GeoPoint{deg_to_rad(42.05 + 25.5e-4), deg_to_rad(3.22 + 30.5e-4)});
  EXPECT_EQ(hole.status, MapStatus::kNoData);
}

TEST(GdalFormats, BandNamedDepthIsReadAsDepth) {
  const TempDir dir("formats_depth");
  const std::string path = write_geographic(dir, "GTiff", "depth.tif", 80.0, false, "depth");
  ASSERT_FALSE(path.empty());
  const Raster r = read_raster(path);
  EXPECT_EQ(r.z_convention, ZConvention::kDepth);
  EXPECT_TRUE(r.north_up());
  EXPECT_FLOAT_EQ(r.depth_at(0, 0), 80.0F);
}

TEST(GdalFormats, NetcdfGridReadsWithItsCrs) {
  const TempDir dir("formats_nc");
  const std::string path = write_geographic(dir, "netCDF", "grid.nc", -50.0, false);
  if (path.empty()) GTEST_SKIP() << "GDAL has no netCDF driver here";
  const Raster r = read_raster(path);
  EXPECT_EQ(r.driver, "netCDF");
  EXPECT_EQ(r.width, 60);
  EXPECT_EQ(r.nodata_count(), 1U);
  // Whatever row order the driver exposes, the geotransform places the values.
  const int north_row = r.north_up() ? 0 : r.height - 1;
  EXPECT_FLOAT_EQ(r.depth_at(0, north_row), 50.0F);
}

TEST(GdalFormats, EsriAsciiWithPrj) {
  const TempDir dir("formats_asc");
  const std::string path = write_geographic(dir, "AAIGrid", "grid.asc", -30.0, false);
  ASSERT_FALSE(path.empty());
  const Raster r = read_raster(path);
  EXPECT_EQ(r.driver, "AAIGrid");
  EXPECT_FALSE(r.crs.wkt.empty());
  EXPECT_FLOAT_EQ(r.depth_at(2, 0), 29.0F);
}

}  // namespace
}  // namespace terrlab::terrain
