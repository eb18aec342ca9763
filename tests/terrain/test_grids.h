#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <random>

#include "common/terrain/grid.h"

namespace terrlab::terrain::testing {

/// Uniform double in [0, 1) from raw mt19937_64 bits (portable, unlike std distributions).
inline double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

/// A grid in a frame at 36.8 N, -121.8 E, filled by f(north, east).
inline std::shared_ptr<Grid> make_grid(int rows, int cols, double dnorth_m, double deast_m,
                                       const std::function<double(double, double)>& f, double north0_m = -40.0,
                                       double east0_m = -60.0) {
  GridGeometry g;
  g.north0_m = north0_m;
  g.east0_m = east0_m;
  g.dnorth_m = dnorth_m;
  g.deast_m = deast_m;
  g.rows = rows;
  g.cols = cols;
  auto grid = std::make_shared<Grid>(LocalFrame(GeoPoint{0.6422811, -2.1258846}), g);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const NorthEast p = grid->node_position(r, c);
      grid->set_depth_m(r, c, static_cast<float>(f(p.north_m, p.east_m)));
    }
  }
  return grid;
}

/// A smooth seabed-like test surface (depth in metres, positive down).
inline double smooth_surface(double n, double e) {
  return 120.0 + 8.0 * std::sin(0.031 * n + 0.4) * std::cos(0.023 * e - 0.2) + 0.05 * n - 0.03 * e;
}

}  // namespace terrlab::terrain::testing
