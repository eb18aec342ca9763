#include "sensor_sim/terrain_tracer.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>
#include <embree3/rtcore.h>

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
  device_ = rtcNewDevice(nullptr);
  if (device_ == nullptr) throw std::runtime_error("sensor_sim: Embree device creation failed");
  scene_ = rtcNewScene(device_);
  rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);
  if (mesh_.triangle_count() > 0) {
    RTCGeometry geom = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
    rtcSetSharedGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, mesh_.vertices_ned.data(), 0,
                               3 * sizeof(float), mesh_.vertex_count());
    rtcSetSharedGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, mesh_.triangles.data(), 0,
                               3 * sizeof(std::uint32_t), mesh_.triangle_count());
    rtcCommitGeometry(geom);
    rtcAttachGeometry(scene_, geom);
    rtcReleaseGeometry(geom);
  }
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

void TerrainTracer::refine(const TraceRay& ray, std::uint32_t prim, float t_embree, TraceHit& hit) const {
  const std::uint32_t* tri = &mesh_.triangles[3 * static_cast<std::size_t>(prim)];
  const Eigen::Vector3d v0 = vertex(tri[0]);
  Eigen::Vector3d n = (vertex(tri[1]) - v0).cross(vertex(tri[2]) - v0);
  n.normalize();
  const double dn = n.dot(ray.direction_N);
  double t = static_cast<double>(t_embree);
  // The plane intersection in double; keep Embree's distance for grazing rays.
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
