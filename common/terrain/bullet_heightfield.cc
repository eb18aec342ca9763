#include "common/terrain/bullet_heightfield.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace terrlab::terrain {

BulletHeightfield build_bullet_heightfield(const Grid& grid, std::optional<double> hole_fill_depth_m) {
  const std::size_t holes = grid.nodata_count();
  if (holes > 0 && !hole_fill_depth_m) {
    throw std::invalid_argument("Bullet heightfield: the grid has " + std::to_string(holes) +
                                " nodes without data and no hole_fill_depth_m was given");
  }
  BulletHeightfield h;
  h.width = grid.rows();
  h.length = grid.cols();
  h.scale_x = grid.geometry().dnorth_m;
  h.scale_y = grid.geometry().deast_m;
  h.heights.resize(grid.geometry().node_count());
  h.min_height = std::numeric_limits<double>::infinity();
  h.max_height = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < h.width; ++i) {
    for (int j = 0; j < h.length; ++j) {
      const float d = grid.depth_m(i, j);
      const double z = std::isnan(d) ? *hole_fill_depth_m : static_cast<double>(d);
      h.heights[static_cast<std::size_t>(j) * static_cast<std::size_t>(h.width) + static_cast<std::size_t>(i)] = z;
      h.min_height = std::min(h.min_height, z);
      h.max_height = std::max(h.max_height, z);
    }
  }
  const GridGeometry& g = grid.geometry();
  h.centre_ned = {g.north0_m + 0.5 * (g.rows - 1) * g.dnorth_m, g.east0_m + 0.5 * (g.cols - 1) * g.deast_m,
                  0.5 * (h.min_height + h.max_height)};
  return h;
}

}  // namespace terrlab::terrain
