#pragma once

#include <cstdint>

#include <embree3/rtcore.h>

#include "common/terrain/triangle_mesh.h"

namespace terrlab::terrain {

/// Attaches `mesh` to `scene` as one triangle geometry on its own buffers (shared, not copied: the
/// mesh must outlive the scene); the caller commits the scene. Header-only, so that only the users of
/// Embree (the ray tracer, its benchmark and tests) link it, not terrlab_terrain.
inline void attach_triangle_mesh(RTCDevice device, RTCScene scene, const TriangleMesh& mesh) {
  RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  rtcSetSharedGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, mesh.vertices_ned.data(), 0,
                             3 * sizeof(float), mesh.vertex_count());
  rtcSetSharedGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, mesh.triangles.data(), 0,
                             3 * sizeof(std::uint32_t), mesh.triangle_count());
  rtcCommitGeometry(geom);
  rtcAttachGeometry(scene, geom);
  rtcReleaseGeometry(geom);
}

}  // namespace terrlab::terrain
