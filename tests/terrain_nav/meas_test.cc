/// Meas fusion: eq. (1) for both geometries, eq. (7)-(9) covariance, attitude and depth errors,
/// radii conversion; batch translation along the navigation displacement.
#include <cmath>

#include <gtest/gtest.h>

#include "common/core/random_stream.h"
#include "common/core/rotations.h"
#include "common/core/wgs84.h"
#include "terrain_nav/batch_processor.h"
#include "terrain_nav/meas.h"

namespace terrlab::nav {
namespace {

Nav level_nav(double heading = 0.0) {
  Nav n;
  n.stamp_ns = 1000;
  n.lat_rad = deg_to_rad(45.0);
  n.lon_rad = deg_to_rad(5.0);
  n.depth_m = 50.0;
  n.attitude = {0.0, 0.0, heading};
  return n;
}

BatBeam beam(double r, double az, double ze) {
  BatBeam b;
  b.triple = Eigen::Vector3d(r, az, ze);
  return b;
}

TEST(MeasFusion, NadirBeamWithLeverArmEq1) {
  SensorModel s;
  s.p_B_S_m = Eigen::Vector3d(1.0, 0.5, 0.2);
  Bat bat;
  bat.beams = {beam(20.0, 0.0, 0.0)};
  const Meas m = fuse_meas(level_nav(), bat, s);
  ASSERT_EQ(m.beams.size(), 1U);
  EXPECT_NEAR((m.beams[0].d_N_m - Eigen::Vector3d(1.0, 0.5, 20.2)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(m.bottom_depth_m(0), 70.2, 1e-12);
}

TEST(MeasFusion, RangeBeamRotatesWithAttitudeAndMisalignment) {
  SensorModel s;
  s.R_B_S = rot_y(deg_to_rad(3.0));
  Nav nav = level_nav(deg_to_rad(30.0));
  nav.attitude.roll = deg_to_rad(5.0);
  nav.attitude.pitch = deg_to_rad(-2.0);
  Bat bat;
  bat.beams = {beam(30.0, deg_to_rad(45.0), deg_to_rad(30.0))};
  const Meas m = fuse_meas(nav, bat, s);
  const Eigen::Vector3d b_S(std::cos(deg_to_rad(45.0)) * std::sin(deg_to_rad(30.0)),
                            std::sin(deg_to_rad(45.0)) * std::sin(deg_to_rad(30.0)), std::cos(deg_to_rad(30.0)));
  const Eigen::Vector3d expect = R_N_B_from_euler(nav.attitude) * (s.R_B_S * (30.0 * b_S));  // eq. (1)
  EXPECT_NEAR((m.beams[0].d_N_m - expect).norm(), 0.0, 1e-9);
}

TEST(MeasFusion, VectorBmIgnoresRollPitchExceptForLeverArm) {
  SensorModel s;
  s.p_B_S_m = Eigen::Vector3d(0.0, 0.0, 1.0);
  Nav nav = level_nav(deg_to_rad(90.0));
  nav.attitude.roll = deg_to_rad(10.0);
  Bat bat;
  bat.geometry = BeamGeometry::kVectorBM;
  BatBeam b;
  b.triple = Eigen::Vector3d(5.0, 2.0, 40.0);  // along, across, relative depth
  bat.beams = {b};
  const Meas m = fuse_meas(nav, bat, s);
  const Eigen::Vector3d lever = R_N_B_from_euler(nav.attitude) * s.p_B_S_m;
  // heading 90 deg: along -> east, across -> south
  EXPECT_NEAR((m.beams[0].d_N_m - (lever + Eigen::Vector3d(-2.0, 5.0, 40.0))).norm(), 0.0, 1e-9);
}

TEST(MeasFusion, Eq9CovarianceMatchesMonteCarlo) {
  SensorModel s;
  s.beam_width_rad = deg_to_rad(3.0);
  s.range_std_pct = 1.0;
  s.angle_std_pct = 20.0;
  const double r = 40, a = deg_to_rad(60), z = deg_to_rad(40);
  Eigen::Vector3d d;
  Eigen::Matrix3d C;
  range_beam_in_body(beam(r, a, z), s, d, C);
  RandomStream rng(3, "test/meas/mc");
  const double sr = 0.01 * r, sa = 0.2 * s.beam_width_rad;
  Eigen::Matrix3d mc = Eigen::Matrix3d::Zero();
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double rr = r + rng.normal(0, sr), aa = a + rng.normal(0, sa), zz = z + rng.normal(0, sa);
    const Eigen::Vector3d f = rr * Eigen::Vector3d(std::cos(aa) * std::sin(zz), std::sin(aa) * std::sin(zz), std::cos(zz));
    mc += (f - d) * (f - d).transpose();
  }
  mc /= n;
  EXPECT_LT((mc - C).norm() / C.norm(), 0.03) << "eq (9):\n" << C << "\nMC:\n" << mc;
}

TEST(MeasFusion, AttitudeAndDepthErrorsAddToTheBeamVariance) {
  SensorModel s;
  s.beam_width_rad = deg_to_rad(2.0);
  Bat bat;
  bat.beams = {beam(50.0, deg_to_rad(90.0), deg_to_rad(45.0))};
  Nav nav = level_nav();
  const Meas m0 = fuse_meas(nav, bat, s);
  nav.roll_std_rad = deg_to_rad(0.5);
  nav.depth_std_m = 0.3;
  const Meas m1 = fuse_meas(nav, bat, s);
  // A starboard beam at 45 deg: roll moves the footprint up/down by ~ r sin(45) * droll.
  const double dz = 50.0 * std::sin(deg_to_rad(45.0)) * deg_to_rad(0.5);
  EXPECT_NEAR(m1.beams[0].cov_N_m2(2, 2) - m0.beams[0].cov_N_m2(2, 2), dz * dz, 0.02 * dz * dz);
  EXPECT_NEAR(m1.beams[0].var_depth_m2 - m1.beams[0].cov_N_m2(2, 2), 0.09, 1e-12);
}

TEST(MeasFusion, InvalidAndNonFiniteBeamsAreCountedNotUsed) {
  SensorModel s;
  Bat bat;
  BatBeam bad = beam(10, 0, 0);
  bad.valid = false;
  bat.beams = {beam(10, 0, 0), bad, beam(std::nan(""), 0, 0), beam(-1, 0, 0)};
  const Meas m = fuse_meas(level_nav(), bat, s);
  EXPECT_EQ(m.beams.size(), 1U);
  EXPECT_EQ(m.invalid_beams, 3U);
}

TEST(MeasFusion, FootprintToLatLonUsesTheRadiiOfCurvature) {
  Meas m;
  m.lat_rad = deg_to_rad(45.0);
  m.lon_rad = 0.0;
  m.depth_m = 0.0;
  MeasBeam b;
  b.d_N_m = Eigen::Vector3d(1000.0, 1000.0, 0.0);
  m.beams = {b};
  double lat = 0, lon = 0;
  beam_lat_lon(m, 0, lat, lon);
  EXPECT_NEAR(lat - m.lat_rad, 1000.0 / 6367381.816, 1e-12);
  EXPECT_NEAR(lon, 1000.0 / (6388838.290 * std::cos(m.lat_rad)), 1e-12);
}

TEST(BatchProcessor, OlderPingsAreTranslatedAlongTheDisplacement) {
  BatchProcessor batch(3);
  const geo::GeoPoint o{deg_to_rad(45.0), deg_to_rad(5.0)};
  std::optional<Meas> out;
  for (int k = 0; k < 3; ++k) {
    Meas m;
    m.stamp_ns = k;
    const geo::GeoPoint p = geo::offset(o, 10.0 * k, 5.0 * k, -52.0);  // at the newest ping's height
    m.lat_rad = p.lat_rad;
    m.lon_rad = p.lon_rad;
    m.depth_m = 50.0 + k;
    m.pings = 1;
    MeasBeam b;
    b.d_N_m = Eigen::Vector3d(0.0, 0.0, 30.0);  // nadir, bottom at 80 + k
    m.beams = {b};
    out = batch.add(m);
    if (k < 2) {
      EXPECT_FALSE(out.has_value());
    }
  }
  ASSERT_TRUE(out.has_value());
  ASSERT_EQ(out->beams.size(), 3U);
  EXPECT_EQ(out->pings, 3);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(out->beams[static_cast<std::size_t>(k)].d_N_m.x(), 10.0 * (k - 2), 1e-4);
    EXPECT_NEAR(out->beams[static_cast<std::size_t>(k)].d_N_m.y(), 5.0 * (k - 2), 1e-4);
    EXPECT_NEAR(out->bottom_depth_m(static_cast<std::size_t>(k)), 80.0 + k, 1e-9);
  }
  EXPECT_EQ(batch.pending(), 0);
}

}  // namespace
}  // namespace terrlab::nav
