// The triangle mesh (through Embree) and the Bullet heightfield describe the same surface.
#include <gtest/gtest.h>

#include <embree3/rtcore.h>

#include <btBulletCollisionCommon.h>
#include <BulletCollision/CollisionShapes/btHeightfieldTerrainShape.h>

#include <cmath>
#include <limits>
#include <memory>
#include <random>

#include "common/terrain/bullet_heightfield.h"
#include "common/terrain/embree_mesh.h"
#include "common/terrain/triangle_mesh.h"
#include "tests/terrain/test_grids.h"

namespace terrlab::terrain {
namespace {

using testing::make_grid;
using testing::smooth_surface;
using testing::uniform01;

/// Depth of the piecewise-linear surface split along (r, c)-(r+1, c+1), the reference for both.
double split_surface_depth(const Grid& g, double n, double e) {
  const double fi = (n - g.geometry().north0_m) / g.geometry().dnorth_m;
  const double fj = (e - g.geometry().east0_m) / g.geometry().deast_m;
  const int i = std::min(static_cast<int>(fi), g.rows() - 2);
  const int j = std::min(static_cast<int>(fj), g.cols() - 2);
  const double s = fi - i;
  const double t = fj - j;
  const double h00 = g.depth_m(i, j), h01 = g.depth_m(i, j + 1), h10 = g.depth_m(i + 1, j), h11 = g.depth_m(i + 1, j + 1);
  // Triangle (00, 01, 11) where t >= s, else (00, 11, 10).
  return t >= s ? h00 + t * (h01 - h00) + s * (h11 - h01) : h00 + s * (h10 - h00) + t * (h11 - h10);
}

class EmbreeScene {
 public:
  explicit EmbreeScene(const TriangleMesh& mesh) {
    device_ = rtcNewDevice(nullptr);
    scene_ = rtcNewScene(device_);
    rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);
    attach_triangle_mesh(device_, scene_, mesh);
    rtcCommitScene(scene_);
  }
  ~EmbreeScene() {
    rtcReleaseScene(scene_);
    rtcReleaseDevice(device_);
  }
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  /// Depth hit by a ray straight down (+z) from 1000 m above the datum; NaN if none.
  double down(double n, double e) const {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRayHit rh{};
    rh.ray.org_x = static_cast<float>(n);
    rh.ray.org_y = static_cast<float>(e);
    rh.ray.org_z = -1000.0F;
    rh.ray.dir_x = 0.0F;
    rh.ray.dir_y = 0.0F;
    rh.ray.dir_z = 1.0F;
    rh.ray.tnear = 0.0F;
    rh.ray.tfar = std::numeric_limits<float>::infinity();
    rh.ray.mask = 0xFFFFFFFFU;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene_, &ctx, &rh);
    return rh.hit.geomID == RTC_INVALID_GEOMETRY_ID ? std::nan("") : -1000.0 + rh.ray.tfar;
  }

 private:
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
};

TEST(TriangleMesh, CountsAndLayout) {
  auto g = make_grid(4, 5, 2.0, 3.0, smooth_surface, 10.0, 20.0);
  const TriangleMesh m = build_triangle_mesh(*g);
  EXPECT_EQ(m.vertex_count(), 20U);
  EXPECT_EQ(m.triangle_count(), 2U * 3U * 4U);
  EXPECT_EQ(m.vertices_ned.size(), 61U);  // + padding
  EXPECT_FLOAT_EQ(m.vertices_ned[0], 10.0F);
  EXPECT_FLOAT_EQ(m.vertices_ned[1], 20.0F);
  EXPECT_FLOAT_EQ(m.vertices_ned[2], g->depth_m(0, 0));
  // A hole removes the triangles that use it (6 around an interior node on this split).
  g->set_depth_m(1, 2, Grid::kNoData);
  const TriangleMesh h = build_triangle_mesh(*g);
  EXPECT_EQ(h.vertex_count(), 19U);
  // The 6 triangles touching the hole go; the 2 cells that lost both keep the triangle of their other
  // three corners.
  EXPECT_EQ(h.triangle_count(), 24U - 6U + 2U);
}

TEST(TriangleMesh, EmbreeRaysDownHitTheGridSurface) {
  auto g = make_grid(60, 70, 4.0, 5.0, smooth_surface);
  const TriangleMesh mesh = build_triangle_mesh(*g);
  const EmbreeScene scene(mesh);
  std::mt19937_64 rng(5);
  for (int k = 0; k < 300; ++k) {
    const double n = g->geometry().north0_m + (0.5 + uniform01(rng) * (g->rows() - 2)) * 4.0;
    const double e = g->geometry().east0_m + (0.5 + uniform01(rng) * (g->cols() - 2)) * 5.0;
    EXPECT_NEAR(scene.down(n, e), split_surface_depth(*g, n, e), 2e-3);
  }
  // Straight down on nodes and grid lines (the case that needs RTC_SCENE_FLAG_ROBUST).
  for (int r = 1; r < g->rows() - 1; r += 7) {
    for (int c = 1; c < g->cols() - 1; c += 5) {
      const NorthEast p = g->node_position(r, c);
      EXPECT_NEAR(scene.down(p.north_m, p.east_m), g->depth_m(r, c), 2e-3);
    }
  }
}

TEST(BulletHeightfield, RaysDownHitTheSameSurfaceAsTheMesh) {
  auto g = make_grid(50, 40, 4.0, 5.0, smooth_surface, -123.0, 77.0);
  const BulletHeightfield h = build_bullet_heightfield(*g);
  EXPECT_EQ(h.width, 50);
  EXPECT_EQ(h.length, 40);
  btHeightfieldTerrainShape shape(h.width, h.length, h.heights.data(), h.min_height, h.max_height, 2, h.flip_quad_edges);
  shape.setLocalScaling(btVector3(h.scale_x, h.scale_y, 1.0));
  btCollisionObject body;
  body.setCollisionShape(&shape);
  btTransform tf;
  tf.setIdentity();
  tf.setOrigin(btVector3(h.centre_ned[0], h.centre_ned[1], h.centre_ned[2]));
  body.setWorldTransform(tf);
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher(&config);
  btDbvtBroadphase broadphase;
  btCollisionWorld world(&dispatcher, &broadphase, &config);
  world.addCollisionObject(&body);
  world.updateAabbs();
  auto down = [&](double n, double e) {
    const btVector3 from(n, e, -1000.0);
    const btVector3 to(n, e, 1000.0);
    btCollisionWorld::ClosestRayResultCallback cb(from, to);
    world.rayTest(from, to, cb);
    return cb.hasHit() ? cb.m_hitPointWorld.z() : std::nan("");
  };
  std::mt19937_64 rng(6);
  for (int k = 0; k < 300; ++k) {
    const double n = g->geometry().north0_m + (0.5 + uniform01(rng) * (g->rows() - 2)) * 4.0;
    const double e = g->geometry().east0_m + (0.5 + uniform01(rng) * (g->cols() - 2)) * 5.0;
    EXPECT_NEAR(down(n, e), split_surface_depth(*g, n, e), 1e-6) << n << "," << e;
  }
  for (int r = 2; r < g->rows() - 2; r += 9) {
    for (int c = 2; c < g->cols() - 2; c += 7) {
      const NorthEast p = g->node_position(r, c);
      EXPECT_NEAR(down(p.north_m + 1e-3, p.east_m + 1e-3), g->depth_m(r, c), 1e-2);
    }
  }
  world.removeCollisionObject(&body);
}

TEST(BulletHeightfield, HolesNeedAnExplicitFill) {
  auto g = make_grid(5, 5, 1.0, 1.0, smooth_surface);
  g->set_depth_m(2, 2, Grid::kNoData);
  try {
    build_bullet_heightfield(*g);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("1 nodes without data"), std::string::npos) << e.what();
  }
  const BulletHeightfield h = build_bullet_heightfield(*g, 500.0);
  EXPECT_DOUBLE_EQ(h.heights[2 * 5 + 2], 500.0);
  EXPECT_DOUBLE_EQ(h.max_height, 500.0);
}

}  // namespace
}  // namespace terrlab::terrain
