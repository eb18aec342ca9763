// Mosaics of layers in different CRSs and resolutions (raster_layers.h): a 10 m UTM survey over a
// 40 m regional grid in another CRS; finer data wins, the overlap is measured, a biased layer is an
// error; and the scenario keys that pick the native grid (terrain.dtm.grid).
#include "common/terrain/raster_layers.h"

#include <cmath>
#include <functional>
#include <memory>
#include <string>

#include <gdal_priv.h>
#include <gtest/gtest.h>
#include <ogr_spatialref.h>

#include "common/config/config.h"
#include "common/terrain/bilinear_map.h"
#include "common/terrain/native_grid.h"
#include "common/terrain/raster_georef.h"
#include "common/terrain/terrain_config.h"
#include "common/terrain/terrain_error.h"
#include "tests/terrain/temp_dir.h"

namespace terrlab::terrain {
namespace {

using testing::TempDir;

/// A north-up GeoTIFF in EPSG:`epsg` centred on WGS84 (lat0, lon0), cols x rows cells of `cell`
/// CRS units, elevation -depth(lat_deg, lon_deg) (so the same seabed in any CRS).
std::string write_around(const std::string& path, int epsg, double lat0, double lon0, int cols, int rows,
                         double cell, const std::function<double(double, double)>& depth) {
  GDALAllRegister();
  OGRSpatialReference srs, geo;
  srs.importFromEPSG(epsg);
  srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  geo.SetWellKnownGeogCS("WGS84");
  geo.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  std::unique_ptr<OGRCoordinateTransformation> to(OGRCreateCoordinateTransformation(&geo, &srs));
  std::unique_ptr<OGRCoordinateTransformation> back(OGRCreateCoordinateTransformation(&srs, &geo));
  double xc = lon0, yc = lat0;
  if (!to->Transform(1, &xc, &yc)) return {};
  GDALDriver* gtiff = GetGDALDriverManager()->GetDriverByName("GTiff");
  std::unique_ptr<GDALDataset> ds(gtiff->Create(path.c_str(), cols, rows, 1, GDT_Float32, nullptr));
  if (!ds) return {};
  double gt[6] = {xc - 0.5 * cols * cell, cell, 0.0, yc + 0.5 * rows * cell, 0.0, -cell};
  ds->SetGeoTransform(gt);
  ds->SetSpatialRef(&srs);
  std::vector<float> v(static_cast<std::size_t>(cols) * static_cast<std::size_t>(rows));
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      double x = gt[0] + (c + 0.5) * cell, y = gt[3] - (r + 0.5) * cell;
      if (!back->Transform(1, &x, &y)) return {};
      v[static_cast<std::size_t>(r) * static_cast<std::size_t>(cols) + static_cast<std::size_t>(c)] =
          static_cast<float>(-depth(y, x));
    }
  }
  if (ds->GetRasterBand(1)->RasterIO(GF_Write, 0, 0, cols, rows, v.data(), cols, rows, GDT_Float32, 0, 0,
                                     nullptr) != CE_None) {
    return {};
  }
  return path;
}

constexpr double kLat = 42.05, kLon = 3.22;  // off the Medes Islands
/// A smooth seabed in geodetic terms: 40-60 m, features ~300 m.
double seabed(double lat_deg, double lon_deg) {
  const double n = (lat_deg - kLat) * 111000.0, e = (lon_deg - kLon) * 82600.0;
  return 50.0 + 8.0 * std::sin(n / 300.0) * std::cos(e / 250.0);
}

class Layers : public ::testing::Test {
 protected:
  void SetUp() override {
    fine_ = write_around(dir_.file("fine_utm.tif"), 32631, kLat, kLon, 61, 61, 10.0, seabed);
    // ETRS89 / LAEA Europe, 40 m cells, 2.4 km: another CRS and resolution around the survey.
    coarse_ = write_around(dir_.file("regional_laea.tif"), 3035, kLat, kLon, 60, 60, 40.0, seabed);
    biased_ = write_around(dir_.file("regional_biased.tif"), 3035, kLat, kLon, 60, 60, 40.0,
                           [](double la, double lo) { return seabed(la, lo) + 20.0; });
    ASSERT_FALSE(fine_.empty());
    ASSERT_FALSE(coarse_.empty());
    ASSERT_FALSE(biased_.empty());
  }
  TempDir dir_{"layers"};
  std::string fine_, coarse_, biased_;
};

TEST_F(Layers, FinerDataWinsAndTheCoarseFillsAround) {
  LayerReport report;
  const std::vector<Raster> layers = read_raster_layers({coarse_, fine_}, {}, {}, &report);
  ASSERT_EQ(layers.size(), 2U);
  EXPECT_EQ(layers[0].source, fine_);  // finest first, whatever the order given
  EXPECT_NEAR(report.layers[0].cell_m, 10.0, 0.1);
  EXPECT_NEAR(report.layers[1].cell_m, 40.0, 0.5);
  const Grid g = layers_to_grid(layers, {}, {}, &report);
  EXPECT_NEAR(g.geometry().dnorth_m, 10.0, 0.05);  // the finest layer's spacing
  EXPECT_GT(g.geometry().north_max_m() - g.geometry().north0_m, 2000.0);  // the regional extent
  EXPECT_EQ(g.nodata_count(), 0U);
  EXPECT_GT(report.layers[0].nodes_used, 3000U);
  EXPECT_GT(report.layers[1].nodes_used, 30000U);
  EXPECT_GT(report.overlap_nodes, 3000U);
  EXPECT_LT(std::abs(report.mean_difference_m), 0.1);
  // Each node is the finer layer's own bilinear value where it has data, the coarse one's elsewhere.
  const RasterGeoref fine_ref(layers[0]), coarse_ref(layers[1]);
  std::size_t from_fine = 0, from_coarse = 0;
  for (int r = 0; r < g.rows(); r += 3) {
    for (int c = 0; c < g.cols(); c += 3) {
      const GeoPoint p = g.frame().to_geodetic(g.node_position(r, c));
      CellCoord cf, cc;
      ASSERT_TRUE(fine_ref.geodetic_to_cell(p, cf));
      const double vf = sample_raster_bilinear(layers[0], cf);
      if (!std::isnan(vf)) {
        EXPECT_NEAR(g.depth_m(r, c), vf, 1e-3) << r << ", " << c;
        ++from_fine;
        continue;
      }
      ASSERT_TRUE(coarse_ref.geodetic_to_cell(p, cc));
      EXPECT_NEAR(g.depth_m(r, c), sample_raster_bilinear(layers[1], cc), 1e-3) << r << ", " << c;
      ++from_coarse;
    }
  }
  EXPECT_GT(from_fine, 300U);
  EXPECT_GT(from_coarse, 3000U);
}

TEST_F(Layers, TheOrderOfTheFilesDoesNotMatter) {
  const Grid a = layers_to_grid(read_raster_layers({coarse_, fine_}));
  const Grid b = layers_to_grid(read_raster_layers({fine_, coarse_}));
  EXPECT_EQ(a.depth_data(), b.depth_data());
}

TEST_F(Layers, ABiasedLayerIsASignOrDatumError) {
  try {
    (void)layers_to_grid(read_raster_layers({fine_, biased_}));
    ADD_FAILURE() << "expected a TerrainError";
  } catch (const TerrainError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("regional_biased.tif is on average 20"), std::string::npos) << m;
    EXPECT_NE(m.find("sign convention or vertical datum"), std::string::npos) << m;
  }
}

TEST_F(Layers, OneLayerIsExactlyRasterToGrid) {
  const std::vector<Raster> one = read_raster_layers({fine_});
  ASSERT_EQ(one.size(), 1U);
  EXPECT_EQ(layers_to_grid(one).depth_data(), raster_to_grid(one.front()).depth_data());
}

TEST_F(Layers, SameCrsOtherResolutionIsALayerNotAnError) {
  const std::string fine50 = write_around(dir_.file("utm50.tif"), 32631, kLat, kLon, 40, 40, 50.0, seabed);
  LayerReport report;
  const std::vector<Raster> layers = read_raster_layers({fine50, fine_}, {}, {}, &report);
  ASSERT_EQ(layers.size(), 2U);
  EXPECT_EQ(layers[0].source, fine_);
  EXPECT_EQ(layers_to_grid(layers).nodata_count(), 0U);
}

TEST(LayersRealData, MontereyTilesStayOneLayer) {
  std::vector<std::string> paths;
  for (const char* t : testing::kMontereyTiles) {
    const std::string p = testing::shared_data(t);
    if (p.empty()) GTEST_SKIP() << "Monterey tiles not found under " TERRLAB_SHARED_DATA_DIR;
    paths.push_back(p);
  }
  LayerReport report;
  const std::vector<Raster> layers = read_raster_layers(paths, {}, {}, &report);
  ASSERT_EQ(layers.size(), 1U);
  EXPECT_EQ(report.layers[0].tiles, 4U);
  EXPECT_GT(report.layers[0].mosaic.overlap_cells, 0U);
  EXPECT_EQ(layers_to_grid(layers).depth_data(), raster_to_grid(read_rasters(paths)).depth_data());
}

TerrainConfig parse(const std::string& yaml) {
  auto doc = config::Document::from_string(yaml, "layers.yaml");
  auto root = doc.root();
  TerrainConfig c = read_terrain_config(root.section("terrain"));
  root.finish();
  return c;
}

std::string config_error(const std::string& yaml) {
  try {
    (void)parse(yaml);
  } catch (const config::Error& e) {
    return e.what();
  }
  return "";
}

TEST_F(Layers, ScenarioTruthAndDtmFromLayers) {
  const TerrainConfig c = parse("terrain:\n  truth: {source: file, path: [" + coarse_ + ", " + fine_ +
                                "]}\n  dtm: {from: file, path: [" + coarse_ + ", " + fine_ + "], node_std_m: 0.3}\n");
  const auto truth = build_truth(c, 1);
  EXPECT_GT(truth->geometry().north_max_m() - truth->geometry().north0_m, 2000.0);
  const auto dtm = build_dtm(c, *truth, 1);
  std::string how;
  const auto map = build_dtm_map(c, dtm, &how);
  // Two layers: the UTM survey in its own grid over the resampled regional grid.
  EXPECT_NE(how.find("layered map: the native grid of " + fine_), std::string::npos) << how;
  EXPECT_NE(how.find("over the native grid of " + coarse_), std::string::npos) << how;  // LAEA is projected too
  const auto* layered = dynamic_cast<const LayeredMap*>(map.get());
  ASSERT_NE(layered, nullptr);
  ASSERT_EQ(layered->layers().size(), 2U);
  // Finer data wins: inside the survey the answer is the survey's native map's, outside the regional one's.
  const Raster fine = read_raster(fine_);
  const FileMap fine_alone = make_file_map(fine, dtm->frame(), Interpolation::kBilinear, {}, 0.3);
  const FileMap coarse_alone = make_file_map(read_raster(coarse_), dtm->frame(), Interpolation::kBilinear, {}, 0.3);
  int inside = 0, outside = 0;
  for (double n = -1000.0; n <= 1000.0; n += 37.0) {
    for (double e = -1000.0; e <= 1000.0; e += 41.0) {
      const MapSample s = map->query(NorthEast{n, e});
      const MapSample f = fine_alone.map->query(NorthEast{n, e});
      const MapSample g = coarse_alone.map->query(NorthEast{n, e});
      ASSERT_EQ(s.ok(), f.ok() || g.ok());
      if (f.ok()) {
        EXPECT_DOUBLE_EQ(s.depth_m, f.depth_m);
        ++inside;
      } else if (g.ok()) {
        EXPECT_DOUBLE_EQ(s.depth_m, g.depth_m);
        ++outside;
      }
    }
  }
  EXPECT_GT(inside, 50);
  EXPECT_GT(outside, 1000);
  // The lattice query agrees with point queries across the seam.
  const OffsetGrid og{-400.0, -400.0, 5.0, 5.0, 161, 161};
  MapSamples lat;
  map->query_offsets(NorthEast{0.0, 0.0}, og, MapFields::kAll, lat);
  for (int a = 0; a < og.n_north; a += 7) {
    for (int b = 0; b < og.n_east; b += 7) {
      const std::size_t i = static_cast<std::size_t>(a) * static_cast<std::size_t>(og.n_east) + static_cast<std::size_t>(b);
      const MapSample q = map->query(NorthEast{og.north0_m + a * og.dnorth_m, og.east0_m + b * og.deast_m});
      ASSERT_EQ(lat.status[i], q.status);
      if (q.ok()) {
        EXPECT_DOUBLE_EQ(lat.depth_m[i], q.depth_m);
      }
    }
  }
}

TEST_F(Layers, ScenarioDtmOfAProjectedSurveyIsNative) {
  const std::string head = "terrain:\n  truth: {source: file, path: " + fine_ + "}\n";
  const TerrainConfig c = parse(head + "  dtm: {from: file, path: " + fine_ + ", node_std_m: 0.3}\n");
  EXPECT_NE(validate_terrain(c), nullptr);  // the loader builds the native map's transform too
  const auto truth = build_truth(c, 1);
  const auto dtm = build_dtm(c, *truth, 1);
  std::string how;
  const auto map = build_dtm_map(c, dtm, &how);
  EXPECT_NE(how.find("native grid of " + fine_), std::string::npos) << how;
  const auto* native = dynamic_cast<const NativeGridMap<BilinearMap>*>(map.get());
  ASSERT_NE(native, nullptr);
  EXPECT_EQ(native->frame().origin().lat_rad, dtm->frame().origin().lat_rad);  // the truth's frame
  EXPECT_EQ(native->frame().origin().lon_rad, dtm->frame().origin().lon_rad);
  const MapSample s = map->query(NorthEast{0.0, 0.0});
  ASSERT_TRUE(s.ok());
  EXPECT_NEAR(s.std_m, 0.3, 0.3 * 0.5);
  // grid: resampled keeps the local grid; spacing_m resamples too.
  const TerrainConfig r = parse(head + "  dtm: {from: file, path: " + fine_ + ", grid: resampled}\n");
  EXPECT_NE(dynamic_cast<const BilinearMap*>(build_dtm_map(r, build_dtm(r, *truth, 1)).get()), nullptr);
  const TerrainConfig sp = parse(head + "  dtm: {from: file, path: " + fine_ + ", spacing_m: 20}\n");
  EXPECT_NE(dynamic_cast<const BilinearMap*>(build_dtm_map(sp, build_dtm(sp, *truth, 1)).get()), nullptr);
}

TEST_F(Layers, ScenarioGridKeyErrorsNameTheKey) {
  const std::string head = "terrain:\n  truth: {source: file, path: " + fine_ + "}\n";
  const std::string both = config_error(head + "  dtm: {from: file, path: " + fine_ + ", grid: native, spacing_m: 5}\n");
  EXPECT_NE(both.find("key 'terrain.dtm.grid'"), std::string::npos) << both;
  EXPECT_NE(both.find("remove spacing_m, or set grid: resampled"), std::string::npos) << both;
  const std::string truth = config_error(head + "  dtm: {from: truth, grid: native}\n");
  EXPECT_NE(truth.find("key 'terrain.dtm.grid'"), std::string::npos) << truth;
  EXPECT_NE(truth.find("only with from: file"), std::string::npos) << truth;
  const std::string bad = config_error(head + "  dtm: {from: file, path: " + fine_ + ", grid: utm}\n");
  EXPECT_NE(bad.find("key 'terrain.dtm.grid'"), std::string::npos) << bad;
}

}  // namespace
}  // namespace terrlab::terrain
