#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "common/terrain/grid.h"

namespace terrlab::terrain {

/// An indexed triangle mesh of a terrain, ready for Embree (RTC_GEOMETRY_TYPE_TRIANGLE with shared
/// RTC_FORMAT_FLOAT3 vertex and RTC_FORMAT_UINT3 index buffers).
///
/// Vertices are (north, east, down) in metres in the grid's LocalFrame (x north, y east, z down,
/// origin at the frame origin on the datum), three floats each, followed by one padding float
/// because Embree reads vertex buffers with 16-byte loads. Each grid cell with four valid corners
/// gives two triangles split along the (row, col)-(row+1, col+1) diagonal, the same split as
/// btHeightfieldTerrainShape with flipQuadEdges (BulletHeightfield::flip_quad_edges), so the ray
/// tracer and the physics see one surface; a cell with three valid corners gives the triangle among
/// them; holes give none.
struct TriangleMesh {
  std::vector<float> vertices_ned;       ///< 3 per vertex + 1 padding float
  std::vector<std::uint32_t> triangles;  ///< 3 vertex indices per triangle

  std::size_t vertex_count() const { return vertices_ned.empty() ? 0 : (vertices_ned.size() - 1) / 3; }
  std::size_t triangle_count() const { return triangles.size() / 3; }
  /// Bytes held by the two buffers (what Embree shares, before its BVH).
  std::size_t bytes() const {
    return vertices_ned.size() * sizeof(float) + triangles.size() * sizeof(std::uint32_t);
  }
};

/// The triangles of one grid cell as corner numbers 0: (r, c), 1: (r, c+1), 2: (r+1, c), 3: (r+1, c+1),
/// given which corners have data: two split along 0-3 for four corners, the one of three, none
/// for fewer. The mesh and the ray tracer's double-precision refinement both cut cells this way.
struct CellTriangles {
  std::array<std::array<std::uint8_t, 3>, 2> corners{};
  int count = 0;
};
constexpr CellTriangles cell_triangles(bool has00, bool has01, bool has10, bool has11) {
  if (has00 && has01 && has10 && has11) return {{{{0, 1, 3}, {0, 3, 2}}}, 2};
  if (has00 && has01 && has11) return {{{{0, 1, 3}}}, 1};
  if (has00 && has11 && has10) return {{{{0, 3, 2}}}, 1};
  if (has00 && has01 && has10) return {{{{0, 1, 2}}}, 1};
  if (has01 && has11 && has10) return {{{{1, 3, 2}}}, 1};
  return {};
}

/// Build the mesh of a grid. Throws std::invalid_argument if it would need more than 2^32 vertices.
TriangleMesh build_triangle_mesh(const Grid& grid);

}  // namespace terrlab::terrain
