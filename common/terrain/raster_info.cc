#include "common/terrain/raster_info.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/terrain/raster_georef.h"

namespace terrlab::terrain {

RasterInfo describe_raster(const Raster& raster) {
  const RasterGeoref georef(raster);
  RasterInfo info;
  info.width = raster.width;
  info.height = raster.height;
  std::tie(info.spacing_x_m, info.spacing_y_m) =
      georef.ground_spacing_m({0.5 * (raster.width - 1), 0.5 * (raster.height - 1)});
  info.lat_min_deg = info.lon_min_deg = std::numeric_limits<double>::infinity();
  info.lat_max_deg = info.lon_max_deg = -std::numeric_limits<double>::infinity();
  // Outer cell edges lie half a cell beyond the outer cell centres; sample them densely, since a
  // projected rectangle is not a lat/lon rectangle.
  constexpr int kSamples = 64;
  for (int k = 0; k <= kSamples; ++k) {
    const double f = static_cast<double>(k) / kSamples;
    const double col = -0.5 + f * raster.width;
    const double row = -0.5 + f * raster.height;
    for (const CellCoord& c : {CellCoord{col, -0.5}, CellCoord{col, raster.height - 0.5}, CellCoord{-0.5, row},
                               CellCoord{raster.width - 0.5, row}}) {
      const GeoPoint p = georef.cell_to_geodetic(c);
      info.lat_min_deg = std::min(info.lat_min_deg, rad_to_deg(p.lat_rad));
      info.lat_max_deg = std::max(info.lat_max_deg, rad_to_deg(p.lat_rad));
      info.lon_min_deg = std::min(info.lon_min_deg, rad_to_deg(p.lon_rad));
      info.lon_max_deg = std::max(info.lon_max_deg, rad_to_deg(p.lon_rad));
    }
  }
  info.depth_min_m = std::numeric_limits<double>::infinity();
  info.depth_max_m = -std::numeric_limits<double>::infinity();
  for (float d : raster.depth_m) {
    if (std::isnan(d)) {
      ++info.nodata_count;
    } else {
      ++info.valid_count;
      info.depth_min_m = std::min(info.depth_min_m, static_cast<double>(d));
      info.depth_max_m = std::max(info.depth_max_m, static_cast<double>(d));
    }
  }
  info.north_up = raster.north_up();
  return info;
}

}  // namespace terrlab::terrain
