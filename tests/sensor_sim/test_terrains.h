#pragma once

#include <functional>
#include <memory>

#include "common/terrain/grid.h"

namespace terrlab::sensor::testing {

/// A (2n+1) x (2n+1) grid centred on the frame origin (36.8 N, -121.8 E) with depth f(north, east).
inline std::shared_ptr<const terrain::Grid> make_terrain(int half_nodes, double spacing_m,
                                                         const std::function<double(double, double)>& depth) {
  terrain::GridGeometry g;
  g.north0_m = -half_nodes * spacing_m;
  g.east0_m = -half_nodes * spacing_m;
  g.dnorth_m = spacing_m;
  g.deast_m = spacing_m;
  g.rows = 2 * half_nodes + 1;
  g.cols = 2 * half_nodes + 1;
  auto grid = std::make_shared<terrain::Grid>(terrain::LocalFrame(terrain::GeoPoint{0.6422811, -2.1258846}), g);
  for (int r = 0; r < g.rows; ++r) {
    for (int c = 0; c < g.cols; ++c) {
      const terrain::NorthEast p = grid->node_position(r, c);
      grid->set_depth_m(r, c, static_cast<float>(depth(p.north_m, p.east_m)));
    }
  }
  return grid;
}

inline std::shared_ptr<const terrain::Grid> flat_terrain(double depth_m, int half_nodes = 50, double spacing_m = 10.0) {
  return make_terrain(half_nodes, spacing_m, [depth_m](double, double) { return depth_m; });
}

}  // namespace terrlab::sensor::testing
