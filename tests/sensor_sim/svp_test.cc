// Ray bending through a layered sound-velocity profile: against the analytic circular ray of a
// constant-gradient profile, a homogeneous profile, layer boundaries, and a multibeam over a flat seabed
// whose vector_bm footprint comes from the bent ray.
#include "sensor_sim/sound_velocity_profile.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "common/core/rotations.h"
#include "sensor_sim/sensor_simulator.h"
#include "tests/sensor_sim/test_terrains.h"

namespace terrlab::sensor {
namespace {

/// c(z) = c0 + g z: rays are circles of radius R = 1 / (p g) about (x0 + R cos b0, z0 - R sin b0).
struct Circle {
  double c0, g, z0, beta0;
  double p() const { return std::sin(beta0) / (c0 + g * z0); }
  double R() const { return 1.0 / (p() * g); }
  double xc() const { return R() * std::cos(beta0); }
  double zc() const { return z0 - R() * std::sin(beta0); }
  /// Horizontal distance at depth z (the descending branch).
  double x_at(double z) const { return xc() - std::sqrt(R() * R() - (z - zc()) * (z - zc())); }
  /// Travel time to depth z by Simpson integration of ds / c along the arc (ds = R d beta).
  double t_at(double z) const {
    const double b1 = beta0;
    const double b2 = std::asin((z - zc()) / R());
    const int n = 2000;
    const double h = (b2 - b1) / n;
    auto f = [&](double b) { return R() / (c0 + g * (zc() + R() * std::sin(b))); };
    double s = f(b1) + f(b2);
    for (int i = 1; i < n; ++i) s += (i % 2 ? 4.0 : 2.0) * f(b1 + i * h);
    return s * h / 3.0;
  }
};

TEST(SoundVelocityProfile, ConstantGradientRaysAreCircles) {
  const double c0 = 1480.0;
  const double g = 0.06;
  const SoundVelocityProfile svp({0.0, 2000.0}, {c0, c0 + g * 2000.0});
  for (double beta_deg : {5.0, 30.0, 55.0, 70.0}) {
    const Circle circle{c0, g, 20.0, deg_to_rad(beta_deg)};
    for (double z : {25.0, 120.0, 600.0}) {
      const auto p = svp.at_depth(circle.z0, circle.beta0, z);
      ASSERT_TRUE(p) << beta_deg;
      EXPECT_NEAR(p->x_m, circle.x_at(z), 1e-9 * std::max(1.0, p->x_m)) << beta_deg << " " << z;
      EXPECT_NEAR(std::hypot(p->x_m - circle.xc(), z - circle.zc()), circle.R(), 1e-9 * circle.R());
      EXPECT_NEAR(p->t_s, circle.t_at(z), 1e-10) << beta_deg << " " << z;
      const auto q = svp.at_time(circle.z0, circle.beta0, p->t_s);
      ASSERT_TRUE(q);
      EXPECT_NEAR(q->z_m, z, 1e-6);
      EXPECT_NEAR(q->x_m, p->x_m, 1e-6);
    }
    const auto path = svp.path(circle.z0, circle.beta0, 300.0, 1e-3);
    ASSERT_GE(path.size(), 2U);
    for (std::size_t i = 0; i < path.size(); ++i) {
      const RayPoint& pt = path[i];
      EXPECT_NEAR(std::hypot(pt.x_m - circle.xc(), pt.z_m - circle.zc()), circle.R(), 1e-9 * circle.R());
      if (i == 0) continue;
      // The chord's midpoint is within the sagitta bound of the arc.
      const double mx = 0.5 * (pt.x_m + path[i - 1].x_m);
      const double mz = 0.5 * (pt.z_m + path[i - 1].z_m);
      EXPECT_LE(circle.R() - std::hypot(mx - circle.xc(), mz - circle.zc()), 1e-3 + 1e-9 * circle.R());
    }
  }
}

TEST(SoundVelocityProfile, HomogeneousIsStraightAndLayersChain) {
  const SoundVelocityProfile uniform(1500.0);
  const auto p = uniform.at_depth(10.0, deg_to_rad(40.0), 110.0);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->x_m, 100.0 * std::tan(deg_to_rad(40.0)), 1e-9);
  EXPECT_NEAR(p->t_s, 100.0 / std::cos(deg_to_rad(40.0)) / 1500.0, 1e-12);
  // Three layers: the path through them equals the path chained layer by layer (Snell's law at the
  // boundaries), and the speed above the first / below the last point is constant.
  const SoundVelocityProfile layered({10.0, 50.0, 200.0}, {1500.0, 1480.0, 1490.0});
  EXPECT_EQ(layered.speed(0.0), 1500.0);
  EXPECT_EQ(layered.speed(500.0), 1490.0);
  EXPECT_NEAR(layered.speed(30.0), 1490.0, 1e-12);
  const double beta0 = deg_to_rad(50.0);
  const auto a = layered.at_depth(0.0, beta0, 50.0);
  const double beta50 = std::asin(std::sin(beta0) / 1500.0 * 1480.0);
  const auto b = layered.at_depth(50.0, beta50, 300.0);
  const auto whole = layered.at_depth(0.0, beta0, 300.0);
  ASSERT_TRUE(a && b && whole);
  EXPECT_NEAR(whole->x_m, a->x_m + b->x_m, 1e-9);
  EXPECT_NEAR(whole->t_s, a->t_s + b->t_s, 1e-12);
}

TEST(SoundVelocityProfile, TurningRayDoesNotReachBelow) {
  // Speed increases strongly: a shallow ray turns.
  const SoundVelocityProfile svp({0.0, 100.0}, {1480.0, 1560.0});
  EXPECT_FALSE(svp.at_depth(0.0, deg_to_rad(80.0), 100.0));
  EXPECT_TRUE(svp.at_depth(0.0, deg_to_rad(30.0), 100.0));
}

TEST(SoundVelocityProfile, MultibeamVectorBmFromTheBentRayOverAFlatSeabed) {
  const double c0 = 1480.0;
  const double g = 0.05;
  auto tracer = std::make_shared<const TerrainTracer>(testing::flat_terrain(120.0, 60, 5.0));
  SensorConfig c;
  c.name = "mbes";
  c.type = SensorType::kMultibeam;
  c.beam_count = 21;
  c.swath_rad = deg_to_rad(120.0);
  c.beam_width_rad = deg_to_rad(1.5);
  c.geometry = OutputGeometry::kVectorBm;
  c.error.range_std_pct = 0.0;
  c.error.angle_std_pct = 0.0;
  c.svp.depth_m = {0.0, 1000.0};
  c.svp.speed_mps = {c0, c0 + g * 1000.0};
  c.max_range_m = 500.0;
  SensorConfig range_b = c;
  range_b.geometry = OutputGeometry::kRangeB;
  SensorSimulator sim(c, tracer, 1);
  SensorSimulator sim_r(range_b, tracer, 1);
  VehiclePose pose;
  pose.p_N_B_m = Eigen::Vector3d(0, 0, 20.0);
  const SimPing p = sim.ping(SimTime(0), pose);
  const SimPing pr = sim_r.ping(SimTime(0), pose);
  const auto across = multibeam_across_angles_rad(21, c.swath_rad, BeamSpacing::kEquiangular);
  double max_bending_m = 0.0;
  for (std::size_t i = 0; i < p.beams.size(); ++i) {
    ASSERT_TRUE(p.beams[i].valid) << i;
    const Circle circle{c0, g, 20.0, std::abs(across[i])};
    const double x = std::abs(across[i]) < 1e-12 ? 0.0 : circle.x_at(120.0);
    EXPECT_NEAR(p.beams[i].triple[2], 100.0, 1e-6);
    EXPECT_NEAR(std::abs(p.beams[i].triple[1]), x, 1e-6 * std::max(1.0, x)) << i;
    EXPECT_NEAR(p.beams[i].triple[0], 0.0, 1e-9);
    EXPECT_EQ(p.beams[i].triple[1] > 0.0, across[i] > 0.0);
    // range_b: apparent range, c at the transducer times the one-way time.
    const double t = std::abs(across[i]) < 1e-12 ? std::log((c0 + g * 120.0) / (c0 + g * 20.0)) / g : circle.t_at(120.0);
    EXPECT_NEAR(pr.beams[i].triple[0], (c0 + g * 20.0) * t, 1e-6 * pr.beams[i].triple[0]) << i;
    // A straight ray from the same launch angle would land elsewhere.
    max_bending_m = std::max(max_bending_m, std::abs(100.0 * std::tan(std::abs(across[i])) - x));
  }
  EXPECT_GT(max_bending_m, 1.0);
}

}  // namespace
}  // namespace terrlab::sensor
