#pragma once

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

/// Build the mesh of a grid. Throws std::invalid_argument if it would need more than 2^32 vertices.
TriangleMesh build_triangle_mesh(const Grid& grid);

}  // namespace terrlab::terrain
