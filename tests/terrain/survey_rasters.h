#pragma once
/// Synthetic real-looking surveys written as GeoTIFFs by GDAL, for the nodata tests: a coastal survey
/// with islands stored as nodata, a multibeam swath footprint with most of its bounding raster empty,
/// and a coarse regional background in another CRS. Values are elevations (GeoTIFF convention):
/// depth = -value; nodata -9999.
#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <gdal_priv.h>
#include <ogr_spatialref.h>

namespace terrlab::terrain::testing {

enum class SurveyShape {
  kIslands,  ///< two round islands (radius 60 m and 40 m) as nodata; the seabed shoals toward them
  kSwath,    ///< a 120 m wide diagonal swath of data, everything else nodata (over 50 %)
  kFull,     ///< no holes
};

/// The seabed every survey samples: 30-50 m deep, smooth, rising to 1 m at the islands' edges.
inline double survey_depth_m(double x_m, double y_m) {
  const double base = 40.0 + 6.0 * std::sin(x_m / 90.0) * std::cos(y_m / 70.0) + 0.01 * (x_m - y_m);
  const double r1 = std::hypot(x_m - 150.0, y_m - 100.0) - 60.0;
  const double r2 = std::hypot(x_m + 180.0, y_m + 120.0) - 40.0;
  const double shoal = std::min(1.0, std::max(0.0, std::min(r1, r2) / 150.0));
  return 1.0 + (base - 1.0) * shoal;
}

inline bool survey_has_data(SurveyShape shape, double x_m, double y_m) {
  switch (shape) {
    case SurveyShape::kIslands:
      return std::hypot(x_m - 150.0, y_m - 100.0) > 60.0 && std::hypot(x_m + 180.0, y_m + 120.0) > 40.0;
    case SurveyShape::kSwath:
      return std::abs(x_m - y_m) / std::sqrt(2.0) < 60.0;
    case SurveyShape::kFull:
      return true;
  }
  return true;
}

/// Writes a GeoTIFF in UTM 31N (EPSG:32631) centred at easting 517000, northing 4657000 (near the
/// Medes Islands), `cells` x `cells` of `spacing_m`, north-up, with depth(x, y) where has_data(x, y)
/// (x east, y north, metres from the centre). Returns "" if GDAL could not write it.
inline std::string write_utm_raster(const std::string& path, int cells, double spacing_m,
                                    const std::function<double(double, double)>& depth_m,
                                    const std::function<bool(double, double)>& has_data) {
  GDALAllRegister();
  GDALDriver* gtiff = GetGDALDriverManager()->GetDriverByName("GTiff");
  std::unique_ptr<GDALDataset> ds(gtiff->Create(path.c_str(), cells, cells, 1, GDT_Float32, nullptr));
  if (!ds) return {};
  const double half = 0.5 * cells * spacing_m;
  double gt[6] = {517000.0 - half, spacing_m, 0.0, 4657000.0 + half, 0.0, -spacing_m};
  ds->SetGeoTransform(gt);
  OGRSpatialReference srs;
  srs.importFromEPSG(32631);
  ds->SetSpatialRef(&srs);
  std::vector<float> v(static_cast<std::size_t>(cells) * static_cast<std::size_t>(cells));
  for (int r = 0; r < cells; ++r) {
    for (int c = 0; c < cells; ++c) {
      const double x = -half + (c + 0.5) * spacing_m;
      const double y = half - (r + 0.5) * spacing_m;
      v[static_cast<std::size_t>(r * cells + c)] = has_data(x, y) ? static_cast<float>(-depth_m(x, y)) : -9999.0F;
    }
  }
  GDALRasterBand* band = ds->GetRasterBand(1);
  band->SetNoDataValue(-9999.0);
  if (band->RasterIO(GF_Write, 0, 0, cells, cells, v.data(), cells, cells, GDT_Float32, 0, 0, nullptr) != CE_None) {
    return {};
  }
  return path;
}

/// The shapes above over survey_depth_m.
inline std::string write_utm_survey(const std::string& path, SurveyShape shape, int cells = 81,
                                    double spacing_m = 10.0) {
  return write_utm_raster(path, cells, spacing_m, survey_depth_m,
                          [shape](double x, double y) { return survey_has_data(shape, x, y); });
}

/// A coarse background over (and beyond) the same area in WGS84 geographic (EPSG:4326), about 40 m
/// cells, no holes: the same seabed, offset by `offset_m` deeper (so a test sees where it was used).
inline std::string write_geographic_background(const std::string& path, double offset_m = 0.0) {
  GDALAllRegister();
  // Centre of the UTM surveys: 517000 E, 4657000 N in zone 31N.
  OGRSpatialReference utm, geo;
  utm.importFromEPSG(32631);
  geo.importFromEPSG(4326);
  geo.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  utm.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  std::unique_ptr<OGRCoordinateTransformation> to_geo(OGRCreateCoordinateTransformation(&utm, &geo));
  std::unique_ptr<OGRCoordinateTransformation> to_utm(OGRCreateCoordinateTransformation(&geo, &utm));
  double lon0 = 517000.0, lat0 = 4657000.0;
  if (!to_geo || !to_utm || !to_geo->Transform(1, &lon0, &lat0)) return {};
  const int cells = 40;
  const double dlat = 40.0 / 111000.0;
  const double dlon = 40.0 / (111000.0 * std::cos(lat0 * M_PI / 180.0));
  GDALDriver* gtiff = GetGDALDriverManager()->GetDriverByName("GTiff");
  std::unique_ptr<GDALDataset> ds(gtiff->Create(path.c_str(), cells, cells, 1, GDT_Float32, nullptr));
  if (!ds) return {};
  double gt[6] = {lon0 - 0.5 * cells * dlon, dlon, 0.0, lat0 + 0.5 * cells * dlat, 0.0, -dlat};
  ds->SetGeoTransform(gt);
  ds->SetSpatialRef(&geo);
  std::vector<float> v(static_cast<std::size_t>(cells) * static_cast<std::size_t>(cells));
  for (int r = 0; r < cells; ++r) {
    for (int c = 0; c < cells; ++c) {
      double x = gt[0] + (c + 0.5) * dlon, y = gt[3] - (r + 0.5) * dlat;
      if (!to_utm->Transform(1, &x, &y)) return {};
      v[static_cast<std::size_t>(r * cells + c)] =
          static_cast<float>(-(survey_depth_m(x - 517000.0, y - 4657000.0) + offset_m));
    }
  }
  if (ds->GetRasterBand(1)->RasterIO(GF_Write, 0, 0, cells, cells, v.data(), cells, cells, GDT_Float32, 0, 0,
                                     nullptr) != CE_None) {
    return {};
  }
  return path;
}

}  // namespace terrlab::terrain::testing
