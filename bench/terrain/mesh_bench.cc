// Mesh build time and memory for a 4 km x 4 km terrain at 2 m (2001 x 2001 nodes, 8 M triangles).
#include <benchmark/benchmark.h>

#include <embree3/rtcore.h>

#include <atomic>
#include <memory>

#include "common/terrain/bullet_heightfield.h"
#include "common/terrain/embree_mesh.h"
#include "common/terrain/synthetic_seabed.h"
#include "common/terrain/triangle_mesh.h"

namespace terrlab::terrain {
namespace {

const Grid& terrain_4km_2m() {
  static const Grid grid = [] {
    SyntheticSeabedSpec s;
    s.size_north_m = s.size_east_m = 4000.0;
    s.spacing_m = 2.0;
    s.base_depth_m = 300.0;
    s.fractal = {30.0, 0.55, 1500.0};
    return make_synthetic_seabed(s, GeoPoint{0.64, -2.12}, 1);
  }();
  return grid;
}

void BM_TriangleMeshBuild(benchmark::State& state) {
  const Grid& g = terrain_4km_2m();
  std::size_t bytes = 0;
  std::size_t triangles = 0;
  for (auto _ : state) {
    const TriangleMesh m = build_triangle_mesh(g);
    bytes = m.bytes();
    triangles = m.triangle_count();
    benchmark::DoNotOptimize(m.triangles.data());
  }
  state.counters["triangles"] = static_cast<double>(triangles);
  state.counters["mesh_bytes_per_triangle"] = static_cast<double>(bytes) / static_cast<double>(triangles);
}
BENCHMARK(BM_TriangleMeshBuild)->Unit(benchmark::kMillisecond)->Iterations(3);

std::atomic<long long> g_embree_bytes{0};
std::atomic<long long> g_embree_peak{0};
bool memory_monitor(void*, ssize_t bytes, bool) {
  const long long now = g_embree_bytes += bytes;
  long long peak = g_embree_peak.load();
  while (now > peak && !g_embree_peak.compare_exchange_weak(peak, now)) {
  }
  return true;
}

/// Embree BVH build (one thread, RTC_SCENE_FLAG_ROBUST) on the shared mesh buffers.
void BM_EmbreeBvhBuildOneThread(benchmark::State& state) {
  const TriangleMesh m = build_triangle_mesh(terrain_4km_2m());
  RTCDevice device = rtcNewDevice("threads=1");
  rtcSetDeviceMemoryMonitorFunction(device, memory_monitor, nullptr);
  long long bvh_bytes = 0;
  long long peak_bytes = 0;
  for (auto _ : state) {
    g_embree_bytes = 0;
    g_embree_peak = 0;
    RTCScene scene = rtcNewScene(device);
    rtcSetSceneFlags(scene, RTC_SCENE_FLAG_ROBUST);
    attach_triangle_mesh(device, scene, m);
    rtcCommitScene(scene);
    bvh_bytes = g_embree_bytes;
    peak_bytes = g_embree_peak;
    rtcReleaseScene(scene);
  }
  rtcReleaseDevice(device);
  const double tris = static_cast<double>(m.triangle_count());
  state.counters["embree_bytes_per_triangle"] = static_cast<double>(bvh_bytes) / tris;
  state.counters["embree_peak_MB"] = static_cast<double>(peak_bytes) / 1e6;
  state.counters["mesh_plus_bvh_bytes_per_triangle"] = (static_cast<double>(bvh_bytes) + m.bytes()) / tris;
}
BENCHMARK(BM_EmbreeBvhBuildOneThread)->Unit(benchmark::kMillisecond)->Iterations(2);

void BM_BulletHeightfieldBuild(benchmark::State& state) {
  const Grid& g = terrain_4km_2m();
  std::size_t bytes = 0;
  for (auto _ : state) {
    const BulletHeightfield h = build_bullet_heightfield(g);
    bytes = h.heights.size() * sizeof(double);
    benchmark::DoNotOptimize(h.heights.data());
  }
  state.counters["bytes_per_triangle"] =
      static_cast<double>(bytes) / (2.0 * (g.rows() - 1) * static_cast<double>(g.cols() - 1));
}
BENCHMARK(BM_BulletHeightfieldBuild)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace terrlab::terrain
