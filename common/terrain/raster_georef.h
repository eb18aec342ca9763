#pragma once

#include <memory>
#include <span>

#include "common/terrain/local_frame.h"
#include "common/terrain/raster.h"

namespace terrlab::terrain {

/// Fractional cell coordinates in a Raster: integer values are cell centres.
struct CellCoord {
  double col = 0.0;
  double row = 0.0;
};

/// Places a Raster on the Earth: cell coordinates <-> WGS84 latitude/longitude through the
/// raster's CRS and geotransform (GDAL/PROJ transforms, exact per point).
/// Not thread-safe (PROJ transform objects); one per thread.
class RasterGeoref {
 public:
  /// Throws TerrainError if the CRS cannot be transformed to WGS84.
  explicit RasterGeoref(const Raster& raster);
  ~RasterGeoref();
  RasterGeoref(const RasterGeoref&) = delete;
  RasterGeoref& operator=(const RasterGeoref&) = delete;

  GeoPoint cell_to_geodetic(const CellCoord& c) const;
  /// Returns false if the transform fails (point outside the CRS's domain).
  bool geodetic_to_cell(const GeoPoint& p, CellCoord& out) const;
  /// Batched geodetic_to_cell; failed points get NaN coordinates.
  void geodetic_to_cell(std::span<const GeoPoint> points, std::span<CellCoord> out) const;

  /// Ground distance in metres between the centres of neighbouring cells at cell c, along the
  /// column (x) and row (y) directions (geodesic on WGS84).
  std::pair<double, double> ground_spacing_m(const CellCoord& c) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Bilinear interpolation of a raster's depth (or std if use_std) at fractional cell coordinates.
/// Nodes with zero weight are ignored, so a query exactly on a valid node next to a hole is valid.
/// Returns NaN outside the cell-centre extent or if a node with non-zero weight has no data.
double sample_raster_bilinear(const Raster& raster, const CellCoord& c, bool use_std = false);

}  // namespace terrlab::terrain
