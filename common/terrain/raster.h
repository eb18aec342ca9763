#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace terrlab::terrain {

/// How the file's values relate to depth.
enum class ZConvention {
  kAuto,       ///< decide from the file (driver, metadata); see gdal_raster.h
  kElevation,  ///< values are heights, positive up (GDAL/GMT DEM convention): depth = -value
  kDepth,      ///< values are depths, positive down: depth = value
};

const char* to_string(ZConvention z);

/// A raster's coordinate reference system, as GDAL reports it.
struct Crs {
  std::string wkt;        ///< WKT2 (never empty for a loaded raster)
  std::string name;       ///< e.g. "WGS 84 / Pseudo-Mercator"
  std::string authority;  ///< e.g. "EPSG:3857", empty if none
};

/// A raster as stored in its file, in its own CRS, converted to depth positive down.
///
/// Cells are kept in the file's row and column order; the GDAL geotransform says where they are:
/// the centre of cell (col, row) is at x = gt[0] + (col + 0.5) gt[1] + (row + 0.5) gt[2],
/// y = gt[3] + (col + 0.5) gt[4] + (row + 0.5) gt[5] in the CRS. No data is NaN.
struct Raster {
  std::string source;  ///< the file name, or the list of mosaicked files
  std::string driver;  ///< GDAL driver short name ("GTiff", "AAIGrid", "BAG", ...)
  int width = 0;       ///< columns
  int height = 0;      ///< rows
  std::array<double, 6> geotransform{0.0, 1.0, 0.0, 0.0, 0.0, 1.0};
  Crs crs;            ///< the CRS of the geotransform
  std::vector<float> depth_m;  ///< width*height, row-major in file order, positive down, NaN = no data
  std::vector<float> std_m;    ///< optional per-cell std (e.g. BAG uncertainty), empty if none
  ZConvention z_convention = ZConvention::kElevation;  ///< what the file's values were
  std::string z_convention_reason;  ///< why (which metadata decided it)

  std::size_t index(int col, int row) const {
    return static_cast<std::size_t>(row) * static_cast<std::size_t>(width) + static_cast<std::size_t>(col);
  }
  float depth_at(int col, int row) const { return depth_m[index(col, row)]; }
  std::size_t nodata_count() const;
  /// Row 0 is the north edge when the geotransform's y step is negative (north-up file).
  bool north_up() const { return geotransform[5] < 0.0; }
};

}  // namespace terrlab::terrain
