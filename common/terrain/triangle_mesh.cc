#include "common/terrain/triangle_mesh.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace terrlab::terrain {

TriangleMesh build_triangle_mesh(const Grid& grid) {
  const int rows = grid.rows();
  const int cols = grid.cols();
  if (grid.geometry().node_count() >= std::numeric_limits<std::uint32_t>::max()) {
    throw std::invalid_argument("triangle mesh: grid of " + std::to_string(grid.geometry().node_count()) +
                                " nodes exceeds 32-bit vertex indices");
  }
  constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> vertex_of(grid.geometry().node_count(), kNone);
  TriangleMesh mesh;
  const std::size_t valid = grid.geometry().node_count() - grid.nodata_count();
  mesh.vertices_ned.reserve(3 * valid + 1);
  std::uint32_t next = 0;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const float d = grid.depth_m(r, c);
      if (std::isnan(d)) {
        continue;
      }
      const NorthEast p = grid.node_position(r, c);
      mesh.vertices_ned.push_back(static_cast<float>(p.north_m));
      mesh.vertices_ned.push_back(static_cast<float>(p.east_m));
      mesh.vertices_ned.push_back(d);
      vertex_of[grid.index(r, c)] = next++;
    }
  }
  mesh.vertices_ned.push_back(0.0F);  // padding for Embree's 16-byte loads
  mesh.triangles.reserve(6 * static_cast<std::size_t>(rows - 1) * static_cast<std::size_t>(cols - 1));
  auto add = [&mesh](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    mesh.triangles.push_back(a);
    mesh.triangles.push_back(b);
    mesh.triangles.push_back(c);
  };
  for (int r = 0; r + 1 < rows; ++r) {
    for (int c = 0; c + 1 < cols; ++c) {
      const std::array<std::uint32_t, 4> v = {vertex_of[grid.index(r, c)], vertex_of[grid.index(r, c + 1)],
                                              vertex_of[grid.index(r + 1, c)], vertex_of[grid.index(r + 1, c + 1)]};
      // Split along 00-11 (Bullet's default): triangles (00, 01, 11) and (00, 11, 10).
      const CellTriangles cell = cell_triangles(v[0] != kNone, v[1] != kNone, v[2] != kNone, v[3] != kNone);
      for (int k = 0; k < cell.count; ++k) {
        const auto& t = cell.corners[static_cast<std::size_t>(k)];
        add(v[t[0]], v[t[1]], v[t[2]]);
      }
    }
  }
  return mesh;
}

}  // namespace terrlab::terrain
