// Native grids (native_grid.h): a DTM in a projected CRS answers, in the local N/E frame, the file's
// own value at every node and the bilinear of its four nodes between them; gradients are local
// north/east derivatives (checked by finite differences in the local frame, with grid convergence
// of a few degrees in UTM and tens of degrees in polar stereographic); the transform agrees with
// PROJ; the real projected surveys of ../shared/data (Medes UTM 31N, NAVO BAG UTM 2N).
#include "common/terrain/native_grid.h"

#include <cmath>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <gdal_priv.h>
#include <gtest/gtest.h>
#include <ogr_spatialref.h>

#include "common/terrain/bilinear_map.h"
#include "common/terrain/gdal_raster.h"
#include "common/terrain/raster_georef.h"
#include "common/terrain/raster_to_grid.h"
#include "common/terrain/terrain_error.h"
#include "tests/terrain/temp_dir.h"

namespace terrlab::terrain {
namespace {

using testing::TempDir;

/// A north-up GeoTIFF in EPSG:`epsg` whose north-west corner is (x_west, y_north), cols x rows cells of
/// dx x dy CRS units, elevation -f(x, y) at each cell centre (so depth = f), nodata -9999 where
/// has_data is false.
std::string write_projected(const std::string& path, int epsg, double x_west, double y_north, int cols, int rows,
                            double dx, double dy, const std::function<double(double, double)>& f,
                            const std::function<bool(double, double)>& has_data = nullptr) {
  GDALAllRegister();
  GDALDriver* gtiff = GetGDALDriverManager()->GetDriverByName("GTiff");
  std::unique_ptr<GDALDataset> ds(gtiff->Create(path.c_str(), cols, rows, 1, GDT_Float32, nullptr));
  if (!ds) return {};
  double gt[6] = {x_west, dx, 0.0, y_north, 0.0, -dy};
  ds->SetGeoTransform(gt);
  OGRSpatialReference srs;
  srs.importFromEPSG(epsg);
  ds->SetSpatialRef(&srs);
  std::vector<float> v(static_cast<std::size_t>(cols) * static_cast<std::size_t>(rows));
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const double x = x_west + (c + 0.5) * dx, y = y_north - (r + 0.5) * dy;
      v[static_cast<std::size_t>(r) * static_cast<std::size_t>(cols) + static_cast<std::size_t>(c)] =
          (has_data && !has_data(x, y)) ? -9999.0F : static_cast<float>(-f(x, y));
    }
  }
  GDALRasterBand* band = ds->GetRasterBand(1);
  band->SetNoDataValue(-9999.0);
  if (band->RasterIO(GF_Write, 0, 0, cols, rows, v.data(), cols, rows, GDT_Float32, 0, 0, nullptr) != CE_None) {
    return {};
  }
  return path;
}

/// CRS -> WGS84 through PROJ (the reference the tests compare with).
class ToWgs84 {
 public:
  explicit ToWgs84(const std::string& wkt) {
    native_.importFromWkt(wkt.c_str());
    native_.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    wgs84_.SetWellKnownGeogCS("WGS84");
    wgs84_.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    to_.reset(OGRCreateCoordinateTransformation(&native_, &wgs84_));
    from_.reset(OGRCreateCoordinateTransformation(&wgs84_, &native_));
  }
  GeoPoint geo(double x, double y) const {
    EXPECT_TRUE(to_->Transform(1, &x, &y));
    return {deg_to_rad(y), deg_to_rad(x)};
  }
  void xy(const GeoPoint& p, double& x, double& y) const {
    x = rad_to_deg(p.lon_rad);
    y = rad_to_deg(p.lat_rad);
    EXPECT_TRUE(from_->Transform(1, &x, &y));
  }

 private:
  OGRSpatialReference native_, wgs84_;
  std::unique_ptr<OGRCoordinateTransformation> to_, from_;
};

/// A seabed with curvature (so resampling onto another lattice is visibly off) and slopes up to ~0.3.
double wavy(double x, double y) { return 60.0 + 8.0 * std::sin(x / 60.0) * std::cos(y / 45.0) + 0.02 * (x - y); }

struct Survey {
  Raster raster;
  LocalFrame frame;
  FileMap file_map;
};

Survey open_survey(const std::string& path, Interpolation interp = Interpolation::kBilinear) {
  Survey s;
  s.raster = read_raster(path);
  s.frame = LocalFrame(raster_centre(s.raster));
  s.file_map = make_file_map(s.raster, s.frame, interp, {}, 0.5);
  return s;
}

/// Whether file node (col, row) is a corner of a cell whose four nodes all have data (a bilinear
/// answer needs one; an isolated sounding or a one-cell sliver has none).
bool in_a_complete_cell(const Raster& r, int col, int row) {
  for (int dc = -1; dc <= 0; ++dc) {
    for (int dr = -1; dr <= 0; ++dr) {
      const int c0 = col + dc, r0 = row + dr;
      if (c0 < 0 || r0 < 0 || c0 + 1 >= r.width || r0 + 1 >= r.height) continue;
      if (!std::isnan(r.depth_at(c0, r0)) && !std::isnan(r.depth_at(c0 + 1, r0)) &&
          !std::isnan(r.depth_at(c0, r0 + 1)) && !std::isnan(r.depth_at(c0 + 1, r0 + 1))) {
        return true;
      }
    }
  }
  return false;
}

/// Every node's file value (depth) against the map queried at the node's local position (node
/// position: cell centre in the CRS -> WGS84 (PROJ) -> local N/E); the max absolute difference.
/// Every `step`-th row and column; `with_data` counts the nodes with data that are corners of a
/// complete cell, `answered` those of them that answered; nodes with data outside any complete
/// cell must answer kNoData (`isolated` counts them), never a value.
double max_node_error(const Survey& s, int step, std::size_t& answered, std::size_t& with_data,
                      std::size_t* isolated = nullptr) {
  const ToWgs84 proj(s.raster.crs.wkt);
  const auto& gt = s.raster.geotransform;
  double worst = 0.0;
  answered = with_data = 0;
  if (isolated != nullptr) *isolated = 0;
  for (int row = 0; row < s.raster.height; row += step) {
    for (int col = 0; col < s.raster.width; col += step) {
      const float v = s.raster.depth_at(col, row);
      if (std::isnan(v)) continue;
      const double x = gt[0] + (col + 0.5) * gt[1], y = gt[3] + (row + 0.5) * gt[5];
      const MapSample q = s.file_map.map->query(s.frame.to_local(proj.geo(x, y)), MapFields::kDepth);
      if (!in_a_complete_cell(s.raster, col, row)) {
        EXPECT_EQ(q.status, MapStatus::kNoData) << "node col " << col << ", row " << row;
        if (isolated != nullptr) ++*isolated;
        continue;
      }
      ++with_data;
      if (!q.ok()) continue;
      ++answered;
      worst = std::max(worst, std::abs(q.depth_m - v));
    }
  }
  return worst;
}

class NativeUtm : public ::testing::Test {
 protected:
  void SetUp() override {
    // UTM 31N about 180 km east of its central meridian (3 deg E): grid convergence ~1.6 deg, scale
    // factor 1.0004; 2 km x 1.6 km at 10 m.
    path_ = write_projected(dir_.file("utm.tif"), 32631, 679000.0, 4658000.0, 201, 161, 10.0, 10.0,
                            [](double x, double y) { return wavy(x - 680000.0, y - 4657000.0); });
    ASSERT_FALSE(path_.empty());
    survey_ = open_survey(path_);
    ASSERT_TRUE(survey_.file_map.native) << survey_.file_map.why_resampled;
  }
  TempDir dir_{"native_utm"};
  std::string path_;
  Survey survey_;
};

TEST_F(NativeUtm, EveryNodeAnswersTheFileValueWithinOneMillimetre) {
  std::size_t answered = 0, with_data = 0;
  const double worst = max_node_error(survey_, 1, answered, with_data);
  EXPECT_EQ(answered, with_data);  // the outer nodes too
  EXPECT_EQ(with_data, 201U * 161U);
  EXPECT_LT(worst, 1e-3);
  // The resampled local grid of the same file is centimetres off at the nodes: the test can tell.
  const ResamplingError resampled = resampling_error(survey_.raster);
  EXPECT_GT(resampled.max_abs_m, 1e-2);
  EXPECT_GT(resampled.max_abs_m, 50.0 * worst);
  std::cout << "native max node error " << worst * 1e3 << " mm; resampled " << resampled.max_abs_m * 1e3
            << " mm max, " << resampled.rms_m * 1e3 << " mm RMS over " << resampled.points << " nodes; transform degree "
            << survey_.file_map.native_report.transform_degree << ", "
            << survey_.file_map.native_report.transform_max_error_m * 1e3 << " mm vs PROJ\n";
}

TEST_F(NativeUtm, BetweenNodesTheBilinearOfTheFourNodes) {
  const ToWgs84 proj(survey_.raster.crs.wkt);
  const auto& gt = survey_.raster.geotransform;
  const Raster& r = survey_.raster;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> frac(0.0, 1.0);
  double worst = 0.0;
  for (int k = 0; k < 2000; ++k) {
    const int col = static_cast<int>(frac(rng) * (r.width - 1));
    const int row = static_cast<int>(frac(rng) * (r.height - 1));
    // Midpoints of cells and of edges, and random points, between file nodes (col, row) .. (col+1, row+1).
    const double s = k % 3 == 0 ? 0.5 : (k % 3 == 1 ? frac(rng) : 0.5), t = k % 3 == 2 ? 0.0 : frac(rng);
    const double x = gt[0] + (col + 0.5 + s) * gt[1], y = gt[3] + (row + 0.5 + t) * gt[5];
    const double expected = (1 - s) * (1 - t) * r.depth_at(col, row) + s * (1 - t) * r.depth_at(col + 1, row) +
                            (1 - s) * t * r.depth_at(col, row + 1) + s * t * r.depth_at(col + 1, row + 1);
    const MapSample q = survey_.file_map.map->query(survey_.frame.to_local(proj.geo(x, y)), MapFields::kDepth);
    ASSERT_TRUE(q.ok());
    worst = std::max(worst, std::abs(q.depth_m - expected));
  }
  EXPECT_LT(worst, 1e-3);
}

/// Central differences of the map in the local frame against its gradient, at random points away
/// from cell edges (the bilinear patch is smooth inside a cell).
void expect_gradient_matches_finite_differences(const Survey& s, const NativeGridMap<BilinearMap>& m) {
  const NorthEastBounds cov = m.coverage();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> un(cov.north_min_m, cov.north_max_m), ue(cov.east_min_m, cov.east_max_m);
  const GridGeometry& g = m.native_grid().geometry();
  const double h = 1e-3;
  int checked = 0;
  double worst = 0.0, largest = 0.0;
  for (int k = 0; k < 3000 && checked < 1000; ++k) {
    const NorthEast p{un(rng), ue(rng)};
    double x = 0.0, y = 0.0;
    m.transform().to_xy(p, x, y);
    const double fi = (y - g.north0_m) / g.dnorth_m, fj = (x - g.east0_m) / g.deast_m;
    const double ti = fi - std::floor(fi), tj = fj - std::floor(fj);
    if (ti < 0.01 || ti > 0.99 || tj < 0.01 || tj > 0.99) continue;  // +-h would cross a cell edge
    const MapSample c = s.file_map.map->query(p);
    const MapSample n1 = s.file_map.map->query(NorthEast{p.north_m + h, p.east_m}, MapFields::kDepth);
    const MapSample n0 = s.file_map.map->query(NorthEast{p.north_m - h, p.east_m}, MapFields::kDepth);
    const MapSample e1 = s.file_map.map->query(NorthEast{p.north_m, p.east_m + h}, MapFields::kDepth);
    const MapSample e0 = s.file_map.map->query(NorthEast{p.north_m, p.east_m - h}, MapFields::kDepth);
    if (!c.ok() || !n1.ok() || !n0.ok() || !e1.ok() || !e0.ok()) continue;
    const double fd_n = (n1.depth_m - n0.depth_m) / (2 * h), fd_e = (e1.depth_m - e0.depth_m) / (2 * h);
    worst = std::max({worst, std::abs(fd_n - c.ddepth_dnorth), std::abs(fd_e - c.ddepth_deast)});
    largest = std::max({largest, std::abs(c.ddepth_dnorth), std::abs(c.ddepth_deast)});
    ++checked;
  }
  EXPECT_EQ(checked, 1000);
  EXPECT_GT(largest, 0.1);
  EXPECT_LT(worst, 2e-6);  // float node values, h = 1 mm
}

TEST_F(NativeUtm, GradientIsTheLocalNorthEastDerivative) {
  const auto* m = dynamic_cast<const NativeGridMap<BilinearMap>*>(survey_.file_map.map.get());
  ASSERT_NE(m, nullptr);
  expect_gradient_matches_finite_differences(survey_, *m);
}

TEST_F(NativeUtm, QueryOffsetsAndBatchGiveTheSameAnswersAsQuery) {
  const OffsetGrid og{-300.0, -250.0, 2.5, 3.0, 97, 83};
  const NorthEast centre{40.0, -60.0};
  MapSamples lattice, batch;
  survey_.file_map.map->query_offsets(centre, og, MapFields::kAll, lattice);
  std::vector<NorthEast> pts;
  for (int a = 0; a < og.n_north; ++a) {
    for (int b = 0; b < og.n_east; ++b) {
      pts.push_back({centre.north_m + og.north0_m + a * og.dnorth_m, centre.east_m + og.east0_m + b * og.deast_m});
    }
  }
  survey_.file_map.map->query_batch(pts, MapFields::kAll, batch);
  ASSERT_EQ(lattice.size(), pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const MapSample q = survey_.file_map.map->query(pts[i]);
    ASSERT_EQ(lattice.status[i], q.status);
    ASSERT_EQ(batch.status[i], q.status);
    if (!q.ok()) continue;
    EXPECT_DOUBLE_EQ(lattice.depth_m[i], q.depth_m);
    EXPECT_DOUBLE_EQ(lattice.std_m[i], q.std_m);
    EXPECT_DOUBLE_EQ(lattice.ddepth_dnorth[i], q.ddepth_dnorth);
    EXPECT_DOUBLE_EQ(lattice.ddepth_deast[i], q.ddepth_deast);
    EXPECT_DOUBLE_EQ(batch.depth_m[i], q.depth_m);
  }
}

TEST_F(NativeUtm, OutsideTheRasterIsOutsideNotAGuess) {
  const NorthEastBounds cov = survey_.file_map.map->coverage();
  EXPECT_EQ(survey_.file_map.map->query(NorthEast{cov.north_max_m + 50.0, 0.0}).status, MapStatus::kOutside);
  EXPECT_EQ(survey_.file_map.map->query(NorthEast{0.0, cov.east_min_m - 50.0}).status, MapStatus::kOutside);
  EXPECT_EQ(survey_.file_map.map->query(NorthEast{1e5, 1e5}).status, MapStatus::kOutside);
  EXPECT_TRUE(survey_.file_map.map->query(NorthEast{0.0, 0.0}).ok());
}

TEST_F(NativeUtm, TransformAgreesWithProjAtRandomPoints) {
  const auto* m = dynamic_cast<const NativeGridMap<BilinearMap>*>(survey_.file_map.map.get());
  ASSERT_NE(m, nullptr);
  const ToWgs84 proj(survey_.raster.crs.wkt);
  const NorthEastBounds reg = m->transform().region();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> un(reg.north_min_m, reg.north_max_m), ue(reg.east_min_m, reg.east_max_m);
  double worst = 0.0;
  for (int k = 0; k < 5000; ++k) {
    const NorthEast p{un(rng), ue(rng)};
    double x = 0.0, y = 0.0, xr = 0.0, yr = 0.0;
    m->transform().to_xy(p, x, y);
    proj.xy(survey_.frame.to_geodetic(p), xr, yr);
    worst = std::max(worst, std::hypot(x - xr, y - yr));
  }
  EXPECT_LT(worst, 1e-4);
  EXPECT_LE(m->transform().max_error_m(), LocalToProjected::kDefaultToleranceM);
  // The Jacobian is a rotation by the grid convergence times the scale factor (conformal UTM): at
  // 180 km east of the central meridian, scale about 1.0004 and a rotation of about 1.6 deg.
  std::array<double, 4> j{};
  m->transform().jacobian({0.0, 0.0}, j);
  const double scale = std::sqrt(std::abs(j[0] * j[3] - j[1] * j[2]));
  EXPECT_NEAR(scale, 0.9996 * (1.0 + 180.0 * 180.0 / (2.0 * 6381.0 * 6381.0)), 2e-5);
  EXPECT_NEAR(j[1], j[2], 1e-6);   // conformal: dx/de = dy/dn ...
  EXPECT_NEAR(j[0], -j[3], 1e-6);  // ... and dx/dn = -dy/de
  const double convergence_deg = rad_to_deg(std::atan2(j[3], j[2]));
  EXPECT_GT(std::abs(convergence_deg), 1.0);
}

TEST(NativeGrid, PolarStereographicWithLargeConvergence) {
  // NSIDC polar stereographic north (EPSG:3413, central meridian 45 W) near 75 N, 10 W: the grid's
  // axes are rotated by ~35 deg against local north/east.
  const TempDir dir("native_polar");
  OGRSpatialReference geo, ps;
  geo.SetWellKnownGeogCS("WGS84");
  geo.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  ps.importFromEPSG(3413);
  ps.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  std::unique_ptr<OGRCoordinateTransformation> ct(OGRCreateCoordinateTransformation(&geo, &ps));
  double x = -10.0, y = 75.0;
  ASSERT_TRUE(ct->Transform(1, &x, &y));
  const std::string path = write_projected(dir.file("ps.tif"), 3413, x - 600.0, y + 500.0, 121, 101, 10.0, 10.0,
                                           [&](double px, double py) { return wavy(px - x, py - y); });
  ASSERT_FALSE(path.empty());
  const Survey s = open_survey(path);
  ASSERT_TRUE(s.file_map.native) << s.file_map.why_resampled;
  std::size_t answered = 0, with_data = 0;
  EXPECT_LT(max_node_error(s, 1, answered, with_data), 1e-3);
  EXPECT_EQ(answered, with_data);
  const auto* m = dynamic_cast<const NativeGridMap<BilinearMap>*>(s.file_map.map.get());
  ASSERT_NE(m, nullptr);
  std::array<double, 4> j{};
  m->transform().jacobian({0.0, 0.0}, j);
  EXPECT_GT(std::abs(rad_to_deg(std::atan2(j[0], j[1]))), 20.0);  // x is far from east
  expect_gradient_matches_finite_differences(s, *m);
}

TEST(NativeGrid, HolesAreNoDataAndOtherInterpolationsRunOnTheFileLattice) {
  const TempDir dir("native_holes");
  const std::string path =
      write_projected(dir.file("holes.tif"), 32631, 516000.0, 4658000.0, 81, 81, 10.0, 10.0,
                      [](double px, double py) { return wavy(px, py); },
                      [](double px, double py) { return std::hypot(px - 516400.0, py - 4657600.0) > 60.0; });
  const Survey s = open_survey(path);
  ASSERT_TRUE(s.file_map.native);
  const ToWgs84 proj(s.raster.crs.wkt);
  EXPECT_EQ(s.file_map.map->query(s.frame.to_local(proj.geo(516400.0, 4657600.0))).status, MapStatus::kNoData);
  // Nearest and bicubic on the file lattice answer the file's value at a node too.
  for (Interpolation interp : {Interpolation::kNearest, Interpolation::kBicubic}) {
    const Survey t = open_survey(path, interp);
    ASSERT_TRUE(t.file_map.native);
    std::size_t answered = 0, with_data = 0;
    EXPECT_LT(max_node_error(t, 3, answered, with_data), 1e-3) << to_string(interp);
    EXPECT_GT(answered, with_data * 9 / 10);
  }
}

TEST(NativeGrid, GeographicAndWebMercatorRastersStayResampled) {
  const TempDir dir("native_refuse");
  const std::string merc = write_projected(dir.file("merc.tif"), 3857, -13560000.0, 4410000.0, 20, 20, 10.0, 10.0,
                                           [](double, double) { return 50.0; });
  const Raster m = read_raster(merc);
  EXPECT_NE(native_grid_refusal(m).find("Web Mercator"), std::string::npos) << native_grid_refusal(m);
  const std::string geo = write_projected(dir.file("geo.tif"), 4326, 3.0, 42.1, 20, 20, 1e-4, 1e-4,
                                          [](double, double) { return 50.0; });
  const Raster g = read_raster(geo);
  EXPECT_NE(native_grid_refusal(g).find("geographic"), std::string::npos) << native_grid_refusal(g);
  const FileMap f = make_file_map(g, LocalFrame(raster_centre(g)), Interpolation::kBilinear, {}, 0.0);
  EXPECT_FALSE(f.native);
  EXPECT_TRUE(f.map->query(NorthEast{0.0, 0.0}).ok());
  try {
    (void)native_grid(m, LocalFrame(), 0.0);
    ADD_FAILURE() << "expected a TerrainError";
  } catch (const TerrainError& e) {
    EXPECT_NE(std::string(e.what()).find("merc.tif: cannot be used in its own grid: Web Mercator"), std::string::npos)
        << e.what();
  }
}

TEST(NativeGrid, BackgroundFillsTheRasterHolesWithItsStd) {
  const TempDir dir("native_bg");
  const std::string survey =
      write_projected(dir.file("s.tif"), 32631, 516000.0, 4658000.0, 41, 41, 10.0, 10.0,
                      [](double px, double py) { return wavy(px, py); },
                      [](double px, double) { return px < 516200.0; });
  const std::string regional = write_projected(dir.file("r.tif"), 32631, 515000.0, 4659000.0, 30, 30, 100.0, 100.0,
                                               [](double, double) { return 70.0; });
  Raster r = read_raster(survey);
  const std::size_t holes = r.nodata_count();
  ASSERT_GT(holes, 0U);
  EXPECT_EQ(fill_raster_from_background(r, read_raster(regional), 2.0F, 0.5F), holes);
  EXPECT_EQ(r.nodata_count(), 0U);
  const Grid g = native_grid(r, LocalFrame(raster_centre(r)), 0.5);
  EXPECT_FLOAT_EQ(g.node_std_m(0, 40), 2.0F);  // east: filled
  EXPECT_FLOAT_EQ(g.depth_m(0, 40), 70.0F);
  EXPECT_FLOAT_EQ(g.node_std_m(0, 0), 0.5F);   // west: surveyed
}

TEST(NativeGrid, ARegionTooLargeForOnePolynomialIsAnErrorSayingSo) {
  OGRSpatialReference utm;
  utm.importFromEPSG(32631);
  char* wkt = nullptr;
  const char* options[] = {"FORMAT=WKT2_2018", nullptr};
  utm.exportToWkt(&wkt, options);
  const std::string crs = wkt;
  CPLFree(wkt);
  const LocalFrame frame(GeoPoint{deg_to_rad(42.0), deg_to_rad(3.0)});
  // 4 km: fits (degree 2 or 3); 3000 km: no degree up to 10 reaches 0.05 mm.
  const LocalToProjected small(frame, crs, {-2000.0, 2000.0, -2000.0, 2000.0}, "small");
  EXPECT_LE(small.degree(), 3);
  EXPECT_LE(small.max_error_m(), LocalToProjected::kDefaultToleranceM);
  try {
    const LocalToProjected huge(frame, crs, {-1.5e6, 1.5e6, -1.5e6, 1.5e6}, "huge.tif");
    ADD_FAILURE() << "expected a TerrainError, got degree " << huge.degree() << ", " << huge.max_error_m() << " m";
  } catch (const TerrainError& e) {
    EXPECT_NE(std::string(e.what()).find("huge.tif: no polynomial up to degree 10"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("too large for one native grid"), std::string::npos) << e.what();
  }
}

TEST(NativeGridRealData, MedesUtm31nEveryNode) {
  const std::string path = testing::shared_data("medes/medes_bathy_10m_utm31n.asc");
  if (path.empty()) GTEST_SKIP() << "medes survey not found under " TERRLAB_SHARED_DATA_DIR;
  const Survey s = open_survey(path);
  ASSERT_TRUE(s.file_map.native) << s.file_map.why_resampled;
  std::size_t answered = 0, with_data = 0, isolated = 0;
  const double worst = max_node_error(s, 1, answered, with_data, &isolated);
  EXPECT_EQ(answered, with_data);
  EXPECT_GT(with_data, 40000U);
  EXPECT_LT(isolated, 100U);  // 30 soundings next to the islands belong to no complete cell
  EXPECT_LT(worst, 1e-3);
  const ResamplingError resampled = resampling_error(s.raster);
  std::cout << "Medes: native max node error " << worst * 1e3 << " mm over " << with_data
            << " nodes; resampled local grid " << resampled.max_abs_m * 1e3 << " mm max, " << resampled.rms_m * 1e3
            << " mm RMS\n";
  EXPECT_GT(resampled.max_abs_m, worst);
}

TEST(NativeGridRealData, NavoBagUtm2nEverySeventhNode) {
  const std::string path = testing::shared_data("navo_bag/JD211_public_Release_1-4_UTM.bag");
  if (path.empty()) GTEST_SKIP() << "NAVO BAG not found under " TERRLAB_SHARED_DATA_DIR;
  const Survey s = open_survey(path);
  ASSERT_TRUE(s.file_map.native) << s.file_map.why_resampled;
  std::size_t answered = 0, with_data = 0;
  const double worst = max_node_error(s, 7, answered, with_data);
  EXPECT_EQ(answered, with_data);
  EXPECT_GT(with_data, 20000U);
  EXPECT_LT(worst, 1e-3);
  std::cout << "NAVO BAG: native max node error " << worst * 1e3 << " mm over " << with_data << " nodes\n";
}

}  // namespace
}  // namespace terrlab::terrain
