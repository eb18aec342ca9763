#pragma once

#include <cstddef>
#include <string>

#include "common/terrain/raster.h"

namespace terrlab::terrain {

/// What `terrlab map info` reports about a (mosaicked) raster.
struct RasterInfo {
  int width = 0;
  int height = 0;
  double spacing_x_m = 0.0;  ///< ground distance between column neighbours at the centre
  double spacing_y_m = 0.0;  ///< ground distance between row neighbours at the centre
  double lat_min_deg = 0.0;  ///< geodetic bounds of the outer cell edges (WGS84)
  double lat_max_deg = 0.0;
  double lon_min_deg = 0.0;
  double lon_max_deg = 0.0;
  double depth_min_m = 0.0;  ///< over valid cells, positive down
  double depth_max_m = 0.0;
  std::size_t nodata_count = 0;
  std::size_t valid_count = 0;
  bool north_up = true;  ///< row 0 is the north edge
};

/// Describe a raster; throws TerrainError if it cannot be placed on WGS84.
RasterInfo describe_raster(const Raster& raster);

}  // namespace terrlab::terrain
