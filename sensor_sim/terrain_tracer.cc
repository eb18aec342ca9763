#include "sensor_sim/terrain_tracer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>
#include <embree3/rtcore.h>

#include "common/terrain/embree_mesh.h"

namespace terrlab::sensor {

namespace {
constexpr int kPacket = 16;
}

TerrainTracer::TerrainTracer(std::shared_ptr<const terrain::Grid> truth)
    : grid_(std::move(truth)), mesh_(terrain::build_triangle_mesh(*grid_)) {
  // The mesh numbers the valid nodes in row-major order; keep the inverse to recompute in double.
  node_of_vertex_.reserve(mesh_.vertex_count());
  for (int r = 0; r < grid_->rows(); ++r) {
    for (int c = 0; c < grid_->cols(); ++c) {
      if (!std::isnan(grid_->depth_m(r, c))) node_of_vertex_.push_back(static_cast<std::uint32_t>(grid_->index(r, c)));
    }
  }
  dense_ = node_of_vertex_.size() == grid_->geometry().node_count();
  device_ = rtcNewDevice(nullptr);
  if (device_ == nullptr) throw std::runtime_error("sensor_sim: Embree device creation failed");
  scene_ = rtcNewScene(device_);
  rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);
  if (mesh_.triangle_count() > 0) terrain::attach_triangle_mesh(device_, scene_, mesh_);
  rtcCommitScene(scene_);
  if (rtcGetDeviceError(device_) != RTC_ERROR_NONE) {
    throw std::runtime_error("sensor_sim: Embree BVH build failed (error " + std::to_string(rtcGetDeviceError(device_)) + ")");
  }
}

TerrainTracer::~TerrainTracer() {
  if (scene_ != nullptr) rtcReleaseScene(scene_);
  if (device_ != nullptr) rtcReleaseDevice(device_);
}

Eigen::Vector3d TerrainTracer::vertex(std::uint32_t v) const {
  const std::uint32_t node = node_of_vertex_[v];
  const int row = static_cast<int>(node / static_cast<std::uint32_t>(grid_->cols()));
  const int col = static_cast<int>(node % static_cast<std::uint32_t>(grid_->cols()));
  const terrain::NorthEast p = grid_->node_position(row, col);
  return {p.north_m, p.east_m, static_cast<double>(grid_->depth_m(row, col))};
}

namespace {

/// Moller-Trumbore in double: distance along the ray to triangle (a, b, c), or nothing when the ray
/// misses it by more than `tol` in barycentric terms.
std::optional<double> intersect(const TraceRay& ray, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                const Eigen::Vector3d& c, double tol) {
  const Eigen::Vector3d e1 = b - a;
  const Eigen::Vector3d e2 = c - a;
  const Eigen::Vector3d q = ray.direction_N.cross(e2);
  const double det = e1.dot(q);
  if (std::abs(det) < 1e-15) return std::nullopt;
  const Eigen::Vector3d s = ray.origin_N - a;
  const double u = s.dot(q) / det;
  const Eigen::Vector3d r = s.cross(e1);
  const double v = ray.direction_N.dot(r) / det;
  if (u < -tol || v < -tol || u + v > 1.0 + tol) return std::nullopt;
  return e2.dot(r) / det;
}

}  // namespace

Eigen::Vector3d TerrainTracer::node(int row, int col) const {
  const terrain::NorthEast p = grid_->node_position(row, col);
  // Without holes, vertex i is node i: read the depth from the vertex buffer Embree has just touched.
  const float depth = dense_ ? mesh_.vertices_ned[3 * grid_->index(row, col) + 2] : grid_->depth_m(row, col);
  return {p.north_m, p.east_m, static_cast<double>(depth)};
}

bool TerrainTracer::refine_on_grid(const TraceRay& ray, double t_embree, TraceHit& hit) const {
  // The cell under Embree's hit, and its neighbours when the hit is near the cell's border: every
  // triangle that may hold the hit point is tried, and the choice among them (shortest distance, then
  // the lowest cell and triangle) does not depend on which one Embree reported.
  const terrain::GridGeometry& g = grid_->geometry();
  const Eigen::Vector3d p = ray.origin_N + t_embree * ray.direction_N;
  const double fr = (p.x() - g.north0_m) / g.dnorth_m;
  const double fc = (p.y() - g.east0_m) / g.deast_m;
  const int r0 = std::clamp(static_cast<int>(std::floor(fr)), 0, g.rows - 2);
  const int c0 = std::clamp(static_cast<int>(std::floor(fc)), 0, g.cols - 2);
  const double u = fr - r0;
  const double v = fc - c0;
  constexpr double kBorder = 1e-3;
  const int reach = std::min({u, 1.0 - u, v, 1.0 - v}) < kBorder ? 1 : 0;
  // Well inside one triangle of a full cell (the common case): that triangle alone. Triangle
  // (00, 01, 11) holds v >= u (v: east fraction, u: north fraction), (00, 11, 10) holds u >= v.
  if (reach == 0 && std::abs(u - v) > kBorder) {
    const Eigen::Vector3d n00 = node(r0, c0);
    const Eigen::Vector3d n11 = node(r0 + 1, c0 + 1);
    const Eigen::Vector3d other = v > u ? node(r0, c0 + 1) : node(r0 + 1, c0);
    if (!std::isnan(n00.z()) && !std::isnan(n11.z()) && !std::isnan(other.z())) {
      // The hit is inside this triangle by kBorder: its plane is enough.
      Eigen::Vector3d n = v > u ? (other - n00).cross(n11 - n00) : (n11 - n00).cross(other - n00);
      const double dn = n.dot(ray.direction_N);
      if (std::abs(dn) > 1e-12 * n.norm()) {
        const double t = n.dot(n00 - ray.origin_N) / dn;
        if (t >= 0.0) {
          n.normalize();
          hit.t = t;
          hit.normal_N = dn > 0.0 ? Eigen::Vector3d(-n) : n;
          return true;
        }
      }
    }
  }
  constexpr double kTol = 1e-9;
  bool found = false;
  double best_t = 0.0;
  Eigen::Vector3d best_n;
  for (int r = std::max(0, r0 - reach); r <= std::min(g.rows - 2, r0 + reach); ++r) {
    for (int c = std::max(0, c0 - reach); c <= std::min(g.cols - 2, c0 + reach); ++c) {
      const std::array<Eigen::Vector3d, 4> n = {node(r, c), node(r, c + 1), node(r + 1, c), node(r + 1, c + 1)};
      // The same triangles as terrain::build_triangle_mesh (split along 00-11, partial cells).
      const terrain::CellTriangles cell = terrain::cell_triangles(!std::isnan(n[0].z()), !std::isnan(n[1].z()),
                                                                  !std::isnan(n[2].z()), !std::isnan(n[3].z()));
      for (int k = 0; k < cell.count; ++k) {
        const auto& t = cell.corners[static_cast<std::size_t>(k)];
        const Eigen::Vector3d &p0 = n[t[0]], &p1 = n[t[1]], &p2 = n[t[2]];
        const auto d = intersect(ray, p0, p1, p2, kTol);
        if (!d || *d < 0.0 || (found && *d >= best_t)) continue;
        found = true;
        best_t = *d;
        best_n = (p1 - p0).cross(p2 - p0).normalized();
      }
    }
  }
  if (!found) return false;
  hit.t = best_t;
  hit.normal_N = best_n.dot(ray.direction_N) > 0.0 ? Eigen::Vector3d(-best_n) : best_n;
  return true;
}

void TerrainTracer::refine(const TraceRay& ray, std::uint32_t prim, float t_embree, TraceHit& hit) const {
  if (refine_on_grid(ray, static_cast<double>(t_embree), hit)) return;
  // Fallback (not expected): the plane of the triangle Embree reported.
  const std::uint32_t* tri = &mesh_.triangles[3 * static_cast<std::size_t>(prim)];
  const Eigen::Vector3d v0 = vertex(tri[0]);
  Eigen::Vector3d n = (vertex(tri[1]) - v0).cross(vertex(tri[2]) - v0);
  n.normalize();
  const double dn = n.dot(ray.direction_N);
  double t = static_cast<double>(t_embree);
  if (std::abs(dn) > 1e-9) t = n.dot(v0 - ray.origin_N) / dn;
  hit.t = t;
  hit.normal_N = dn > 0.0 ? Eigen::Vector3d(-n) : n;
}

void TerrainTracer::trace(std::span<const TraceRay> rays, std::span<TraceHit> hits) const {
  if (hits.size() != rays.size()) throw std::invalid_argument("TerrainTracer::trace: hits and rays differ in size");
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  alignas(64) int valid[kPacket];
  alignas(64) RTCRayHit16 packet;
  for (std::size_t base = 0; base < rays.size(); base += kPacket) {
    const std::size_t n = std::min<std::size_t>(kPacket, rays.size() - base);
    for (std::size_t i = 0; i < static_cast<std::size_t>(kPacket); ++i) {
      if (i >= n) {
        valid[i] = 0;
        continue;
      }
      const TraceRay& r = rays[base + i];
      valid[i] = -1;
      packet.ray.org_x[i] = static_cast<float>(r.origin_N.x());
      packet.ray.org_y[i] = static_cast<float>(r.origin_N.y());
      packet.ray.org_z[i] = static_cast<float>(r.origin_N.z());
      packet.ray.dir_x[i] = static_cast<float>(r.direction_N.x());
      packet.ray.dir_y[i] = static_cast<float>(r.direction_N.y());
      packet.ray.dir_z[i] = static_cast<float>(r.direction_N.z());
      packet.ray.tnear[i] = 0.0F;
      // A little beyond t_max for the float search; the double distance decides.
      packet.ray.tfar[i] = std::isfinite(r.t_max) ? static_cast<float>(r.t_max * (1.0 + 1e-5) + 1e-4)
                                                  : std::numeric_limits<float>::infinity();
      packet.ray.time[i] = 0.0F;
      packet.ray.mask[i] = 0xFFFFFFFFU;
      packet.ray.id[i] = static_cast<unsigned>(i);
      packet.ray.flags[i] = 0;
      packet.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
      packet.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
    }
    rtcIntersect16(valid, scene_, &context, &packet);
    for (std::size_t i = 0; i < n; ++i) {
      TraceHit& h = hits[base + i];
      h = TraceHit{};
      if (packet.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID) continue;
      refine(rays[base + i], packet.hit.primID[i], packet.ray.tfar[i], h);
      if (!(h.t >= 0.0 && h.t <= rays[base + i].t_max)) h = TraceHit{};
    }
  }
}

}  // namespace terrlab::sensor
