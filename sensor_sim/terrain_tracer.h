#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "common/terrain/grid.h"
#include "common/terrain/triangle_mesh.h"

struct RTCDeviceTy;
struct RTCSceneTy;

namespace terrlab::sensor {

/// A straight ray (or one chord of a bent ray) in the terrain's N/E/D frame: x north, y east, z depth.
struct TraceRay {
  Eigen::Vector3d origin_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction_N = Eigen::Vector3d::UnitZ();  ///< unit
  double t_max = std::numeric_limits<double>::infinity();  ///< metres along the ray
};

/// Where a ray met the terrain: distance along the ray (inf when it did not within t_max) and the
/// unit normal of the triangle hit, turned against the ray.
struct TraceHit {
  double t = std::numeric_limits<double>::infinity();
  Eigen::Vector3d normal_N = Eigen::Vector3d::Zero();
  bool hit() const { return t < std::numeric_limits<double>::infinity(); }
};

/// Rays against the true terrain: the grid's triangle mesh (terrain::build_triangle_mesh) in an Embree
/// BVH built with RTC_SCENE_FLAG_ROBUST (rays in grid-line planes leak without it, TOOLCHAIN.md).
/// Embree finds the hit in single precision with 16-ray packets (rtcIntersect16); the distance and
/// normal are then recomputed in double from the grid's own node positions, among all triangles of the
/// cells around the float hit (the shortest, ties to the lowest cell), so a flat seabed gives ranges
/// exact to ~1e-12 relative and the result does not depend on which of two triangles sharing an edge
/// Embree's kernel (SSE, AVX2, AVX-512: chosen per CPU) reported. trace() is const and thread-safe.
/// Not copyable.
class TerrainTracer {
 public:
  /// Builds the mesh and the BVH (seconds for millions of triangles). Throws std::runtime_error when
  /// Embree fails.
  explicit TerrainTracer(std::shared_ptr<const terrain::Grid> truth);
  ~TerrainTracer();
  TerrainTracer(const TerrainTracer&) = delete;
  TerrainTracer& operator=(const TerrainTracer&) = delete;

  /// hits[i] for rays[i] (same size). Rays may start anywhere (above, below or beside the terrain).
  void trace(std::span<const TraceRay> rays, std::span<TraceHit> hits) const;

  const terrain::Grid& grid() const { return *grid_; }
  std::size_t triangle_count() const { return mesh_.triangle_count(); }

 private:
  Eigen::Vector3d vertex(std::uint32_t v) const;
  Eigen::Vector3d node(int row, int col) const;
  /// The exact hit among the grid triangles around Embree's float hit (see trace()).
  bool refine_on_grid(const TraceRay& ray, double t_embree, TraceHit& hit) const;
  void refine(const TraceRay& ray, std::uint32_t prim, float t_embree, TraceHit& hit) const;

  std::shared_ptr<const terrain::Grid> grid_;
  terrain::TriangleMesh mesh_;
  std::vector<std::uint32_t> node_of_vertex_;  ///< grid index of each mesh vertex
  bool dense_ = false;                         ///< no holes: vertex index == grid index
  RTCDeviceTy* device_ = nullptr;
  RTCSceneTy* scene_ = nullptr;
};

}  // namespace terrlab::sensor
