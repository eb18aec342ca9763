#pragma once

#include <array>
#include <optional>
#include <vector>

#include "common/terrain/grid.h"

namespace terrlab::terrain {

/// A height array for btHeightfieldTerrainShape (double precision build, PHY_DOUBLE), from the same
/// grid as the triangle mesh, for a Bullet world in the N/E/D frame (x north, y east, z down):
///
///   btHeightfieldTerrainShape shape(h.width, h.length, h.heights.data(), h.min_height,
///                                   h.max_height, /*upAxis=*/2, h.flip_quad_edges);
///   shape.setLocalScaling(btVector3(h.scale_x, h.scale_y, 1.0));
///   body at btVector3(h.centre_ned[0], h.centre_ned[1], h.centre_ned[2]), no rotation.
///
/// Bullet centres the shape on its AABB (the middle of the x/y extent and (min+max)/2 in z), so the
/// body must sit at centre_ned for the nodes to land at their grid positions.
/// "Height" is the z coordinate, i.e. depth positive down. heights[j * width + i] is the node at
/// north index i (grid row) and east index j (grid column).
struct BulletHeightfield {
  std::vector<double> heights;
  int width = 0;   ///< nodes along x (north) = grid rows
  int length = 0;  ///< nodes along y (east) = grid cols
  double min_height = 0.0;
  double max_height = 0.0;
  double scale_x = 1.0;  ///< node spacing along north
  double scale_y = 1.0;  ///< node spacing along east
  std::array<double, 3> centre_ned{};
  /// Bullet splits quads along (x+1, y)-(x, y+1) unless flipQuadEdges; true gives the
  /// (row, col)-(row+1, col+1) split of TriangleMesh.
  bool flip_quad_edges = true;
};

/// Build the height array. Bullet heightfields cannot have holes: nodes without data get
/// hole_fill_depth_m, and without it a grid with holes is an error (std::invalid_argument naming
/// the number of holes), never an invented seabed.
BulletHeightfield build_bullet_heightfield(const Grid& grid, std::optional<double> hole_fill_depth_m = std::nullopt);

}  // namespace terrlab::terrain
