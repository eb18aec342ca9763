// The beam model (terrain_nav/beam_model.h) against the sensor it models and against analytic cases:
// the cone bias of sensor_sim's own closest and centre-of-gravity detections over tilted planes, the
// bilinear representation error of a paraboloid, the footprint variance through the slope, and the
// common level integrated out exactly (Woodbury against a dense Gaussian).
#include "terrain_nav/beam_model.h"

#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <random>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "common/core/rotations.h"
#include "common/terrain/bilinear_map.h"
#include "common/terrain/grid.h"
#include "sensor_sim/sensor_simulator.h"
#include "terrain_nav/pmf_likelihood.h"
#include "tests/sensor_sim/test_terrains.h"
#include "tests/terrain_nav/nav_sim.h"

namespace terrlab::nav {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

using sensor::testing::make_terrain;

struct Plane {
  double gn, ge;
  double depth(double n, double e) const { return 100.0 + gn * n + ge * e; }
};

/// A noise-free sensor_sim ping over `plane` from a tilted vehicle at 80 m depth, fused into a Meas
/// with the true attitude (what the filter would compute with a perfect navigation).
Meas ping_over(const Plane& plane, sensor::SensorConfig c, std::shared_ptr<const terrain::Grid>& grid_out) {
  grid_out = make_terrain(60, 2.0, [&](double n, double e) { return plane.depth(n, e); });
  auto tracer = std::make_shared<const sensor::TerrainTracer>(grid_out);
  c.error.range_std_pct = 0.0;
  c.error.angle_std_pct = 0.0;
  sensor::SensorSimulator sim(c, tracer, 1);
  const Euler att{3 * kDeg, -2 * kDeg, 40 * kDeg};
  sensor::VehiclePose pose;
  pose.p_N_B_m = Eigen::Vector3d(0, 0, 80.0);
  pose.R_N_B = R_N_B_from_euler(att);
  const sensor::SimPing p = sim.ping(SimTime(0), pose);
  Bat bat;
  bat.sensor = c.name;
  for (const sensor::SimBeam& b : p.beams) {
    BatBeam bb;
    bb.triple = Eigen::Vector3d(b.triple[0], b.triple[1], b.triple[2]);
    bb.valid = b.valid;
    bat.beams.push_back(bb);
  }
  Nav nav;
  const terrain::GeoPoint g0 = grid_out->frame().to_geodetic({0, 0});
  nav.lat_rad = g0.lat_rad;
  nav.lon_rad = g0.lon_rad;
  nav.depth_m = 80.0;
  nav.attitude = att;
  SensorModel s;
  s.R_B_S = R_N_B_from_euler(c.rpy_B_S_rad.x(), c.rpy_B_S_rad.y(), c.rpy_B_S_rad.z());
  s.p_B_S_m = c.p_B_S_m;
  s.beam_width_rad = c.beam_width_rad;
  s.rays_per_beam = c.rays_per_beam;
  s.detection = c.detection == sensor::Detection::kClosest ? ConeDetection::kClosest : ConeDetection::kCentreOfGravity;
  return fuse_meas(nav, bat, s);
}

/// A noise-free sensor with a sampled cone (the generic error model's stds are zeroed in ping_over).
sensor::SensorConfig cone_sensor(const char* name, sensor::SensorType type, int beams, double width_deg, int rays,
                                 sensor::Detection d) {
  sensor::SensorConfig c;
  c.name = name;
  c.type = type;
  c.beam_count = beams;
  c.dvl_beam_angle_rad = 25 * kDeg;
  c.swath_rad = 120 * kDeg;
  c.beam_width_rad = width_deg * kDeg;
  c.rays_per_beam = rays;
  c.detection = d;
  return c;
}

sensor::SensorConfig dvl(sensor::Detection d) { return cone_sensor("dvl", sensor::SensorType::kDvl, 4, 4.0, 4, d); }

sensor::SensorConfig multibeam(int rays) {
  return cone_sensor("mbes", sensor::SensorType::kMultibeam, 32, 1.5, rays, sensor::Detection::kClosest);
}

/// A one-ping Meas with the vehicle at `p` (the grid's frame) and `beams`.
Meas meas_at(const terrain::LocalFrame& frame, const terrain::NorthEast& p, std::vector<MeasBeam> beams) {
  Meas m;
  const terrain::GeoPoint g0 = frame.to_geodetic(p);
  m.lat_rad = g0.lat_rad;
  m.lon_rad = g0.lon_rad;
  m.pings = 1;
  m.beams = std::move(beams);
  return m;
}

/// One beam with its footprint `d_N_m` from the vehicle.
MeasBeam beam_at(const Eigen::Vector3d& d_N_m) {
  MeasBeam b;
  b.d_N_m = d_N_m;
  return b;
}

/// Measured minus DTM depth at each beam's footprint (the navigation is the truth here).
std::vector<double> residuals(const Meas& m, const terrain::Map& map) {
  std::vector<double> r;
  const terrain::NorthEast c = map.frame().to_local({m.lat_rad, m.lon_rad});
  for (std::size_t b = 0; b < m.beams.size(); ++b) {
    const terrain::MapSample s = map.query(terrain::NorthEast{c.north_m + m.beams[b].d_N_m.x(), c.east_m + m.beams[b].d_N_m.y()});
    r.push_back(m.bottom_depth_m(b) - s.depth_m);
  }
  return r;
}

void expect_cone_bias_removed(const Plane& plane, const sensor::SensorConfig& c, double min_bias_m) {
  std::shared_ptr<const terrain::Grid> grid;
  Meas m = ping_over(plane, c, grid);
  ASSERT_EQ(m.beams.size(), static_cast<std::size_t>(c.beam_count));
  const terrain::BilinearMap map(grid);
  const std::vector<double> before = residuals(m, map);
  BeamModel model;
  std::vector<BeamModelTerms> terms;
  model.apply(m, map, Estimate{}, &terms);
  const std::vector<double> after = residuals(m, map);
  double largest = 0;
  for (std::size_t b = 0; b < before.size(); ++b) {
    largest = std::max(largest, std::abs(before[b]));
    // The grid stores float depths (~1e-5 m at 100 m) and the rays hit its triangles.
    EXPECT_NEAR(after[b], 0.0, 2e-3) << c.name << " beam " << b << " bias " << terms[b].cone_bias_m << " before " << before[b];
    EXPECT_NEAR(terms[b].cone_bias_m, before[b], 2e-3) << c.name << " beam " << b;
  }
  EXPECT_GT(largest, min_bias_m) << "the case must have a bias to remove";
  std::printf("[ CONE ] %s, plane (%.2f, %.2f): largest raw residual %.3f m\n", c.name.c_str(), plane.gn, plane.ge, largest);
}

TEST(BeamModel, ClosestReturnBiasOfTheSimulatedDvlIsRemovedOverPlanes) {
  for (const Plane p : {Plane{0, 0}, Plane{0.2, 0}, Plane{0.1, -0.3}, Plane{-0.45, 0.26}}) {
    expect_cone_bias_removed(p, dvl(sensor::Detection::kClosest), 0.05);
  }
}

TEST(BeamModel, CentreOfGravityBiasOfTheSimulatedDvlIsRemovedOverPlanes) {
  for (const Plane p : {Plane{0.2, 0}, Plane{-0.45, 0.26}}) expect_cone_bias_removed(p, dvl(sensor::Detection::kCentreOfGravity), 1e-3);
}

TEST(BeamModel, ClosestReturnBiasAcrossAMultibeamSwathIsRemoved) {
  for (const int rays : {4, 16}) {
    for (const Plane p : {Plane{0, 0}, Plane{0.1, -0.3}}) expect_cone_bias_removed(p, multibeam(rays), 0.1);
  }
}

TEST(BeamModel, AxisDetectionOrASharpBeamHasNoBias) {
  MeasBeam b;
  b.range_m = 30;
  b.beam_width_rad = 4 * kDeg;
  b.rays_per_beam = 4;
  b.R_N_beam = R_N_B_from_euler(0.3, 0.0, 0.0);
  BeamModel model;
  b.detection = ConeDetection::kAxis;
  EXPECT_EQ(model.cone_bias_m(b, {0.3, 0.1}), 0.0);
  b.detection = ConeDetection::kClosest;
  b.rays_per_beam = 1;
  EXPECT_EQ(model.cone_bias_m(b, {0.3, 0.1}), 0.0);
  b.rays_per_beam = 4;
  EXPECT_LT(model.cone_bias_m(b, {0.3, 0.1}), -1e-3);
}

TEST(BeamModel, RepresentationVarianceIsTheBilinearErrorOfAParaboloid) {
  // f = a n^2 + b e^2 + c n e: the bilinear interpolant of its 10 m nodes misses it by the formula
  // exactly (the n e term is interpolated exactly).
  const double a = 0.004, bq = -0.0025, cq = 0.003, d = 10.0;
  auto grid = make_terrain(40, d, [&](double n, double e) { return 200.0 + a * n * n + bq * e * e + cq * n * e; });
  const terrain::BilinearMap map(grid);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-150.0, 150.0);
  double ms = 0;
  const int n = 40000;
  for (int i = 0; i < n; ++i) {
    const double pn = u(rng), pe = u(rng);
    const double e = map.query(terrain::NorthEast{pn, pe}).depth_m - (200.0 + a * pn * pn + bq * pe * pe + cq * pn * pe);
    ms += e * e;
  }
  ms /= n;
  const double formula = BeamModel::representation_var_m2(2 * a, 2 * bq, d, d);
  EXPECT_NEAR(ms, formula, 0.03 * formula);
  // And the model finds it from the DTM's own second differences (no node noise here).
  Meas m = meas_at(grid->frame(), {13.0, -27.0}, {beam_at({0, 0, 50})});
  m.depth_m = 150;
  BeamModel model;
  std::vector<BeamModelTerms> terms;
  model.apply(m, map, Estimate{}, &terms);
  EXPECT_NEAR(terms[0].representation_var_m2, formula, 1e-3 * formula);
}

TEST(BeamModel, NodeNoiseIsNotMistakenForCurvature) {
  // A plane with 0.5 m node noise: the squared second differences are noise (6 sigma^2 / d^4 on
  // average); the debiased representation variance stays well below the noise's own 0.25 m^2.
  auto grid = std::make_shared<terrain::Grid>(*make_terrain(60, 10.0, [](double n, double e) { return 100.0 + 0.1 * n - 0.05 * e; }));
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, 0.5);
  for (int r = 0; r < grid->geometry().rows; ++r) {
    for (int c = 0; c < grid->geometry().cols; ++c) grid->set_depth_m(r, c, static_cast<float>(grid->depth_m(r, c) + noise(rng)));
  }
  grid->set_uniform_node_std_m(0.5F);
  const terrain::BilinearMap map(grid);
  BeamModel model;
  double mean_rep = 0;
  const int n = 400;
  std::uniform_real_distribution<double> u(-400.0, 400.0);
  for (int i = 0; i < n; ++i) {
    const double pn = u(rng), pe = u(rng);
    Meas m = meas_at(grid->frame(), {pn, pe}, {beam_at({0, 0, 20})});
    std::vector<BeamModelTerms> terms;
    model.apply(m, map, Estimate{}, &terms);
    mean_rep += terms[0].representation_var_m2 / n;
  }
  // Measured: 0.017 m^2, 7 % of the node variance (what survives the noise's sampling error).
  EXPECT_LT(mean_rep, 0.1 * 0.25);
}

/// The mean square of the 10 m DTM's error against its 5 m fractal truth, and the model's mean
/// representation variance, at the same random points.
std::pair<double, double> fractal_representation(double node_std_m) {
  const test::World w = test::make_world(test::Seabed::kRough, 11, 10.0, node_std_m);
  const test::World clean = test::make_world(test::Seabed::kRough, 11, 10.0, 0.0);
  BeamModel model;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1200.0, 1200.0);
  double actual = 0, modelled = 0;
  const int n = 3000;
  for (int i = 0; i < n; ++i) {
    const terrain::NorthEast p{u(rng), u(rng)};
    const double e = clean.dtm_map->query(p).depth_m - w.truth_map->query(p).depth_m;
    actual += e * e / n;
    Meas m = meas_at(w.dtm->frame(), p, {MeasBeam{}});
    std::vector<BeamModelTerms> terms;
    model.apply(m, *w.dtm_map, Estimate{}, &terms);
    modelled += terms[0].representation_var_m2 / n;
  }
  return {actual, modelled};
}

TEST(BeamModel, RepresentationOfAFractalSeabedIsSeenThroughTheDtmsCurvature) {
  // The DTM's curvature sees most of the 10 m DTM's error against its 5 m fractal truth, not the relief
  // finer than its cells (measured: 0.0047 m^2 of 0.0057 without node noise, 0.0030 with 0.3 m).
  for (const double node_std : {0.0, 0.3}) {
    const auto [actual, modelled] = fractal_representation(node_std);
    EXPECT_GT(modelled, 0.25 * actual) << "node std " << node_std;
    EXPECT_LT(modelled, 1.2 * actual) << "node std " << node_std;
    std::printf("[ REPR ] node std %.1f m: actual %.4f m^2, modelled %.4f m^2\n", node_std, actual, modelled);
  }
}

TEST(BeamModel, FootprintVarianceGoesThroughTheSlope) {
  auto grid = make_terrain(40, 10.0, [](double n, double e) { return 100.0 + 0.3 * n - 0.2 * e; });
  const terrain::BilinearMap map(grid);
  MeasBeam beam = beam_at({5, 5, 50});
  beam.cov_N_m2 << 1.0, 0.2, 0.3,  //
      0.2, 0.5, -0.1,              //
      0.3, -0.1, 0.04;
  Meas m = meas_at(grid->frame(), {0, 0}, {beam});
  BeamModel model;
  std::vector<BeamModelTerms> terms;
  model.apply(m, map, Estimate{}, &terms);
  const Eigen::Vector3d u(-0.3, 0.2, 1.0);
  EXPECT_NEAR(terms[0].footprint_var_m2, u.dot(beam.cov_N_m2 * u), 1e-6);
  // C_zz - 2 g^T C_hz + g^T C_hh g, written out.
  const double g_n = 0.3, g_e = -0.2;
  const double expanded = 0.04 - 2 * (g_n * 0.3 + g_e * -0.1) + (g_n * g_n * 1.0 + 2 * g_n * g_e * 0.2 + g_e * g_e * 0.5);
  EXPECT_NEAR(terms[0].footprint_var_m2, expanded, 1e-6);
  EXPECT_NEAR(m.beams[0].var_depth_m2, expanded, 1e-6);
}

TEST(BeamModel, VehicleDepthErrorBecomesACommonLevel) {
  auto grid = make_terrain(40, 10.0, [](double, double) { return 100.0; });
  const terrain::BilinearMap map(grid);
  Meas m = meas_at(grid->frame(), {0, 0}, {});
  for (int i = 0; i < 4; ++i) {
    MeasBeam beam = beam_at({10.0 * i, 0, 20});
    beam.cov_N_m2(2, 2) = 0.01;
    beam.vehicle_depth_var_m2 = 0.04;
    m.beams.push_back(beam);
  }
  BeamModel model;
  model.apply(m, map, Estimate{});
  EXPECT_NEAR(m.common_var_m2, 0.04, 1e-12);
  for (const MeasBeam& b : m.beams) EXPECT_NEAR(b.var_depth_m2, 0.01, 1e-12);
  // A batch of pings does not share one level.
  m.pings = 2;
  model.apply(m, map, Estimate{});
  EXPECT_EQ(m.common_var_m2, 0.0);
}

TEST(BeamModel, CommonLevelIsIntegratedOutExactly) {
  // Two hypotheses (cells) with residuals e_k and per-beam variances: the stats' log-likelihood
  // difference equals the dense Gaussian's with R = D + c 1 1^T.
  const Eigen::Vector4d var(0.3, 0.2, 0.5, 0.25);
  const double c = 0.7;
  const Eigen::Vector4d e0(0.4, -0.2, 0.9, 0.1), e1(1.5, 1.1, 0.2, 1.3);
  CellStats st;
  st.n_north = 1;
  st.n_east = 2;
  st.beams = 4;
  st.common_var_m2 = c;
  for (auto* v : {&st.s0, &st.s1, &st.s2, &st.n, &st.logdet}) v->assign(2, 0.0F);
  for (int k = 0; k < 2; ++k) {
    const Eigen::Vector4d& e = k == 0 ? e0 : e1;
    for (int b = 0; b < 4; ++b) {
      st.s0[static_cast<std::size_t>(k)] += static_cast<float>(1 / var(b));
      st.s1[static_cast<std::size_t>(k)] += static_cast<float>(e(b) / var(b));
      st.s2[static_cast<std::size_t>(k)] += static_cast<float>(e(b) * e(b) / var(b));
      st.n[static_cast<std::size_t>(k)] += 1;
      st.logdet[static_cast<std::size_t>(k)] += static_cast<float>(std::log(var(b)));
    }
  }
  std::vector<double> ll;
  gaussian_loglik(st, ProfileMode::kAbsolute, 0.0, ll);
  const Eigen::Matrix4d R = Eigen::Matrix4d(var.asDiagonal()) + c * Eigen::Matrix4d::Ones();
  auto dense = [&](const Eigen::Vector4d& e) { return -0.5 * (e.dot(R.ldlt().solve(e)) + std::log(R.determinant())); };
  EXPECT_NEAR(ll[1] - ll[0], dense(e1) - dense(e0), 1e-5);
  EXPECT_NEAR(ll[0], dense(e0), 1e-5);
  // Without the common level the hypotheses would differ by far more (a shared offset of ~1 m).
  st.common_var_m2 = 0.0;
  gaussian_loglik(st, ProfileMode::kAbsolute, 0.0, ll);
  EXPECT_GT(std::abs((ll[1] - ll[0]) - (dense(e1) - dense(e0))), 1.0);
}

}  // namespace
}  // namespace terrlab::nav
