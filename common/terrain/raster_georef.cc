#include "common/terrain/raster_georef.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include <GeographicLib/Geodesic.hpp>
#include <cpl_string.h>
#include <gdal.h>
#include <ogr_spatialref.h>

#include "common/terrain/gdal_session.h"
#include "common/terrain/terrain_error.h"

namespace terrlab::terrain {

namespace {
struct TransformDeleter {
  void operator()(OGRCoordinateTransformation* ct) const { OGRCoordinateTransformation::DestroyCT(ct); }
};
using TransformPtr = std::unique_ptr<OGRCoordinateTransformation, TransformDeleter>;

const char* kind_of(const OGRSpatialReference& crs) {
  if (crs.IsProjected()) return "projected";
  if (crs.IsGeocentric()) return "geocentric";
  if (crs.IsGeographic()) return "geographic";
  return "other";
}

/// A CRS whose EPSG code names a CRS of another kind in PROJ's database is refused: PROJ 9.1 crashes building
/// a transformation from one (a fuzzed GeoTIFF's geographic CRS labelled EPSG:4344, CHTRF95's geocentric one).
void check_authority(const OGRSpatialReference& crs, const std::string& source) {
  const char* authority = crs.GetAuthorityName(nullptr);
  const char* code = crs.GetAuthorityCode(nullptr);
  if (!authority || !code || !EQUAL(authority, "EPSG")) return;
  OGRSpatialReference registered;
  if (registered.importFromEPSG(std::atoi(code)) != OGRERR_NONE) return;  // unknown code: the definition stands
  if (std::string(kind_of(registered)) != kind_of(crs)) {
    throw TerrainError(source + ": its CRS '" + (crs.GetName() ? crs.GetName() : "") + "' is " + kind_of(crs) +
                       " but claims EPSG:" + code + ", a " + kind_of(registered) + " CRS: the file's CRS is inconsistent");
  }
}
}  // namespace

struct RasterGeoref::Impl {
  std::array<double, 6> gt{};
  std::array<double, 6> inv_gt{};
  OGRSpatialReference native;
  OGRSpatialReference wgs84;
  TransformPtr to_wgs84;
  TransformPtr from_wgs84;
};

RasterGeoref::RasterGeoref(const Raster& raster) : impl_(std::make_unique<Impl>()) {
  GdalSession session;
  impl_->gt = raster.geotransform;
  if (GDALInvGeoTransform(impl_->gt.data(), impl_->inv_gt.data()) == 0) {
    throw TerrainError(raster.source + ": geotransform cannot be inverted");
  }
  if (impl_->native.importFromWkt(raster.crs.wkt.c_str()) != OGRERR_NONE) {
    throw TerrainError(raster.source + ": cannot parse its CRS: " + gdal_last_error());
  }
  check_authority(impl_->native, raster.source);
  impl_->native.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  impl_->wgs84.SetWellKnownGeogCS("WGS84");
  impl_->wgs84.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);  // lon, lat
  impl_->to_wgs84.reset(OGRCreateCoordinateTransformation(&impl_->native, &impl_->wgs84));
  impl_->from_wgs84.reset(OGRCreateCoordinateTransformation(&impl_->wgs84, &impl_->native));
  if (!impl_->to_wgs84 || !impl_->from_wgs84) {
    throw TerrainError(raster.source + ": no transform between its CRS '" + raster.crs.name +
                       "' and WGS84: " + gdal_last_error());
  }
}

RasterGeoref::~RasterGeoref() = default;

GeoPoint RasterGeoref::cell_to_geodetic(const CellCoord& c) const {
  const auto& gt = impl_->gt;
  double x = gt[0] + (c.col + 0.5) * gt[1] + (c.row + 0.5) * gt[2];
  double y = gt[3] + (c.col + 0.5) * gt[4] + (c.row + 0.5) * gt[5];
  GdalSession session;
  if (!impl_->to_wgs84->Transform(1, &x, &y)) {
    throw TerrainError("cannot transform cell (" + std::to_string(c.col) + ", " + std::to_string(c.row) +
                       ") to WGS84: " + gdal_last_error());
  }
  return {deg_to_rad(y), deg_to_rad(x)};
}

bool RasterGeoref::geodetic_to_cell(const GeoPoint& p, CellCoord& out) const {
  CellCoord c;
  geodetic_to_cell(std::span<const GeoPoint>(&p, 1), std::span<CellCoord>(&c, 1));
  out = c;
  return !std::isnan(c.col);
}

void RasterGeoref::geodetic_to_cell(std::span<const GeoPoint> points, std::span<CellCoord> out) const {
  const std::size_t n = points.size();
  std::vector<double> x(n);
  std::vector<double> y(n);
  std::vector<int> ok(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = rad_to_deg(points[i].lon_rad);
    y[i] = rad_to_deg(points[i].lat_rad);
  }
  GdalSession session;
  impl_->from_wgs84->Transform(n, x.data(), y.data(), nullptr, ok.data());
  const auto& ig = impl_->inv_gt;
  for (std::size_t i = 0; i < n; ++i) {
    if (ok[i] == 0 || !std::isfinite(x[i]) || !std::isfinite(y[i])) {
      out[i] = {std::nan(""), std::nan("")};
      continue;
    }
    out[i].col = ig[0] + x[i] * ig[1] + y[i] * ig[2] - 0.5;
    out[i].row = ig[3] + x[i] * ig[4] + y[i] * ig[5] - 0.5;
  }
}

std::pair<double, double> RasterGeoref::ground_spacing_m(const CellCoord& c) const {
  const GeoPoint p = cell_to_geodetic(c);
  const GeoPoint px = cell_to_geodetic({c.col + 1.0, c.row});
  const GeoPoint py = cell_to_geodetic({c.col, c.row + 1.0});
  const auto& geod = GeographicLib::Geodesic::WGS84();
  double sx = 0.0;
  double sy = 0.0;
  geod.Inverse(rad_to_deg(p.lat_rad), rad_to_deg(p.lon_rad), rad_to_deg(px.lat_rad), rad_to_deg(px.lon_rad), sx);
  geod.Inverse(rad_to_deg(p.lat_rad), rad_to_deg(p.lon_rad), rad_to_deg(py.lat_rad), rad_to_deg(py.lon_rad), sy);
  return {sx, sy};
}

double sample_raster_bilinear(const Raster& raster, const CellCoord& c, bool use_std) {
  const std::vector<float>& values = use_std ? raster.std_m : raster.depth_m;
  constexpr double kEdge = 1e-9;  // tolerate round-off at the outer cell centres
  if (!(c.col >= -kEdge && c.row >= -kEdge && c.col <= raster.width - 1 + kEdge &&
        c.row <= raster.height - 1 + kEdge) ||
      values.empty()) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  const double col = std::clamp(c.col, 0.0, static_cast<double>(raster.width - 1));
  const double row = std::clamp(c.row, 0.0, static_cast<double>(raster.height - 1));
  const int c0 = std::min(static_cast<int>(col), raster.width - 2);
  const int r0 = std::min(static_cast<int>(row), raster.height - 2);
  const double s = col - c0;
  const double t = row - r0;
  const double w[4] = {(1 - s) * (1 - t), s * (1 - t), (1 - s) * t, s * t};
  const int dc[4] = {0, 1, 0, 1};
  const int dr[4] = {0, 0, 1, 1};
  double sum = 0.0;
  for (int k = 0; k < 4; ++k) {
    if (w[k] == 0.0) {
      continue;
    }
    const float v = values[raster.index(c0 + dc[k], r0 + dr[k])];
    if (std::isnan(v)) {
      return std::numeric_limits<double>::quiet_NaN();
    }
    sum += w[k] * v;
  }
  return sum;
}

}  // namespace terrlab::terrain
