// Analytic checks of the simulated sensors against known terrains: flat seabed (altimeter, DVL, multibeam
// across the swath), inclined plane, vertical step, wide-beam closest range on a slope, lever arm and
// misalignment, centre of gravity, no-hit beams; error statistics (chi-square, eq. (9) NEES), outliers and
// drop-outs, incidence-dependent noise, the Hare-1995 model; determinism; ping stamps.
#include "sensor_sim/sensor_simulator.h"

#include <cmath>
#include <numbers>
#include <thread>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "common/core/rotations.h"
#include "common/terrain/nodata_fill.h"
#include "tests/sensor_sim/test_terrains.h"

namespace terrlab::sensor {
namespace {

using testing::flat_terrain;
using testing::make_terrain;

/// A noise-free sensor of the type (the name is moved in: GCC 12 warns falsely, -Wrestrict, on
/// assigning a short literal to the std::string member here).
SensorConfig quiet(SensorType type, std::string name = "sensor") {
  SensorConfig c;
  c.name = std::move(name);
  c.type = type;
  c.beam_width_rad = default_beam_width_rad(type);
  c.beam_count = type == SensorType::kMultibeam ? 64 : type == SensorType::kDvl ? 4 : 1;
  c.error.range_std_pct = 0.0;
  c.error.angle_std_pct = 0.0;
  return c;
}

std::shared_ptr<const TerrainTracer> tracer_for(std::shared_ptr<const terrain::Grid> g) {
  return std::make_shared<const TerrainTracer>(std::move(g));
}

VehiclePose at(double north, double east, double depth, double roll = 0, double pitch = 0, double heading = 0) {
  VehiclePose p;
  p.p_N_B_m = Eigen::Vector3d(north, east, depth);
  p.R_N_B = R_N_B_from_euler(roll, pitch, heading);
  return p;
}

constexpr double kRel = 1e-6;

TEST(SensorSimulator, FlatSeabedAltimeterIsExact) {
  auto tracer = tracer_for(flat_terrain(100.0));
  for (double depth : {10.0, 37.3, 99.0}) {
    SensorSimulator sim(quiet(SensorType::kAltimeter), tracer, 1);
    const SimPing p = sim.ping(SimTime(0), at(3.3, -7.1, depth));
    ASSERT_EQ(p.beams.size(), 1U);
    ASSERT_TRUE(p.beams[0].valid);
    EXPECT_NEAR(p.beams[0].triple[0], 100.0 - depth, kRel * (100.0 - depth));
    EXPECT_EQ(p.beams[0].triple[2], 0.0);
  }
}

TEST(SensorSimulator, FlatSeabedDvlAtEachBeamAngle) {
  auto tracer = tracer_for(flat_terrain(100.0));
  for (double angle_deg : {20.0, 25.0, 30.0}) {
    SensorConfig c = quiet(SensorType::kDvl);
    c.dvl_beam_angle_rad = deg_to_rad(angle_deg);
    SensorSimulator sim(c, tracer, 1);
    const SimPing p = sim.ping(SimTime(0), at(0, 0, 40.0, 0, 0, 1.0));
    ASSERT_EQ(p.beams.size(), 4U);
    const double expected = 60.0 / std::cos(deg_to_rad(angle_deg));
    for (const SimBeam& b : p.beams) {
      ASSERT_TRUE(b.valid);
      EXPECT_NEAR(b.triple[0], expected, kRel * expected) << angle_deg;
      EXPECT_NEAR(b.triple[2], deg_to_rad(angle_deg), 1e-12);
    }
  }
}

TEST(SensorSimulator, FlatSeabedMultibeamAcrossTheSwath) {
  auto tracer = tracer_for(flat_terrain(100.0));
  for (BeamSpacing spacing : {BeamSpacing::kEquiangular, BeamSpacing::kEquidistant}) {
    SensorConfig c = quiet(SensorType::kMultibeam);
    c.beam_count = 101;
    c.swath_rad = deg_to_rad(140.0);
    c.spacing = spacing;
    c.max_range_m = 1000;
    SensorSimulator sim(c, tracer, 1);
    const SimPing p = sim.ping(SimTime(0), at(12, 5, 30.0));
    const auto across = multibeam_across_angles_rad(101, c.swath_rad, spacing);
    for (std::size_t i = 0; i < p.beams.size(); ++i) {
      ASSERT_TRUE(p.beams[i].valid) << i;
      const double expected = 70.0 / std::cos(across[i]);
      EXPECT_NEAR(p.beams[i].triple[0], expected, kRel * expected) << i;
    }
  }
}

TEST(SensorSimulator, InclinedPlaneDvl) {
  const double slope = std::tan(deg_to_rad(15.0));  // depth grows to the north
  auto tracer = tracer_for(make_terrain(60, 5.0, [slope](double n, double) { return 100.0 + slope * n; }));
  SensorConfig c = quiet(SensorType::kDvl);
  c.dvl_beam_angle_rad = deg_to_rad(30.0);
  c.dvl_rotation_rad = 0.0;  // beams north, east, south, west
  SensorSimulator sim(c, tracer, 1);
  const SimPing p = sim.ping(SimTime(0), at(0, 0, 50.0));
  const double th = deg_to_rad(30.0);
  const double h = 50.0;
  const double expected[4] = {h / (std::cos(th) - slope * std::sin(th)), h / std::cos(th),
                              h / (std::cos(th) + slope * std::sin(th)), h / std::cos(th)};
  for (int k = 0; k < 4; ++k) {
    ASSERT_TRUE(p.beams[static_cast<std::size_t>(k)].valid);
    EXPECT_NEAR(p.beams[static_cast<std::size_t>(k)].triple[0], expected[k], kRel * expected[k]) << k;
    EXPECT_NEAR(p.beams[static_cast<std::size_t>(k)].incidence_rad,
                std::acos(Eigen::Vector3d(-slope, 0, 1).normalized().dot(unit_vector(sim.beams_B()[static_cast<std::size_t>(k)]))),
                1e-6);  // the grid stores float depths: the plane's normal to ~1e-7
  }
}

TEST(SensorSimulator, VerticalStepSeenFromAForwardLookingBeam) {
  // 100 m south of north = -1, 80 m from north = 0: a 20 m step over one 1 m cell.
  auto tracer = tracer_for(make_terrain(40, 1.0, [](double n, double) { return n < -0.5 ? 100.0 : 80.0; }));
  SensorConfig c = quiet(SensorType::kSingleBeam);
  c.rpy_B_S_rad = Eigen::Vector3d(0, deg_to_rad(45.0), 0);  // pitched 45 deg: looking forward and down
  SensorSimulator sim(c, tracer, 1);
  const SimPing p = sim.ping(SimTime(0), at(-5.0, 0, 90.0));
  ASSERT_TRUE(p.beams[0].valid);
  // Ray z = 94 + u, face z = 100 - 20 u over north = -1 + u: u = 6/21.
  EXPECT_NEAR(p.beams[0].triple[0], (4.0 + 6.0 / 21.0) * std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(p.beams[0].triple[2], deg_to_rad(45.0), 1e-12);
  SensorSimulator nadir(quiet(SensorType::kAltimeter), tracer, 1);
  EXPECT_NEAR(nadir.ping(SimTime(0), at(-5.0, 0, 30.0)).beams[0].triple[0], 70.0, 1e-9);
  EXPECT_NEAR(nadir.ping(SimTime(0), at(5.0, 0, 30.0)).beams[0].triple[0], 50.0, 1e-9);
}

TEST(SensorSimulator, RaysTowardLandHitItTheCoastIsAWallNotAHole) {
  // An island stored as nodata 100 m north, radius 50 m; a beam 5 deg below the horizon from 5 m depth.
  auto island = [](double n, double e) { return std::hypot(n - 100.0, e) < 50.0 ? std::nan("") : 40.0; };
  auto holes = make_terrain(50, 5.0, island);  // +-250 m
  auto land = std::make_shared<terrain::Grid>(*holes);
  ASSERT_GT(terrain::fill_nodata_constant(*land, -2.0F), 100U);  // terrain.truth.nodata: land
  SensorConfig c = quiet(SensorType::kSingleBeam);
  c.max_range_m = 500;
  c.rpy_B_S_rad = Eigen::Vector3d(0, deg_to_rad(85.0), 0);
  SensorSimulator through(c, tracer_for(holes), 1);
  SensorSimulator wall(c, tracer_for(land), 1);
  const SimPing p_holes = through.ping(SimTime(0), at(0, 0, 5.0));
  const SimPing p_land = wall.ping(SimTime(0), at(0, 0, 5.0));
  // Through a hole the ray finds nothing before leaving the terrain; the land stops it at the coast
  // (the face between the 40 m node at 50 m north and the land node at 55 m: about 53.6 m north).
  EXPECT_TRUE(!p_holes.beams[0].valid || p_holes.beams[0].triple[0] > 200.0);
  ASSERT_TRUE(p_land.beams[0].valid);
  EXPECT_GT(p_land.beams[0].triple[0], 49.0);
  EXPECT_LT(p_land.beams[0].triple[0], 55.0);
}

TEST(SensorSimulator, WideBeamClosestRangeOnASlopeIsShorterByTheConeGeometry) {
  const double gamma = deg_to_rad(20.0);
  auto tracer = tracer_for(make_terrain(60, 2.0, [gamma](double n, double) { return 100.0 + std::tan(gamma) * n; }));
  SensorConfig c = quiet(SensorType::kAltimeter);
  c.beam_width_rad = deg_to_rad(10.0);
  c.rays_per_beam = 16;
  SensorSimulator wide(c, tracer, 1);
  c.rays_per_beam = 1;
  SensorSimulator sharp(c, tracer, 1);
  const VehiclePose pose = at(0, 0, 60.0);
  const double h = 40.0;
  const double r_centre = sharp.ping(SimTime(0), pose).beams[0].triple[0];
  const double r_closest = wide.ping(SimTime(0), pose).beams[0].triple[0];
  EXPECT_NEAR(r_centre, h, 1e-9);
  // The edge ray tilted 5 deg up-slope: perpendicular distance h cos(gamma) over cos(gamma - 5 deg).
  const double expected = h * std::cos(gamma) / std::cos(gamma - deg_to_rad(5.0));
  EXPECT_NEAR(r_closest, expected, kRel * expected);
  EXPECT_NEAR(r_centre - r_closest, h - expected, kRel * expected);
  EXPECT_GT(r_centre - r_closest, 0.5);
}

TEST(SensorSimulator, CentreOfGravityIsTheWeightedRangeOverTheCone) {
  auto tracer = tracer_for(flat_terrain(100.0));
  SensorConfig c = quiet(SensorType::kAltimeter);
  c.beam_width_rad = deg_to_rad(20.0);
  c.rays_per_beam = 16;
  c.detection = Detection::kCentreOfGravity;
  SensorSimulator sim(c, tracer, 1);
  double expected = 0.0;
  for (const ConeRay& r : sim.cone()) expected += r.weight * 50.0 / std::cos(r.off_axis_rad);
  const double got = sim.ping(SimTime(0), at(0, 0, 50.0)).beams[0].triple[0];
  EXPECT_NEAR(got, expected, 1e-9);
  EXPECT_GT(got, 50.0);
  c.detection = Detection::kClosest;
  EXPECT_NEAR(SensorSimulator(c, tracer, 1).ping(SimTime(0), at(0, 0, 50.0)).beams[0].triple[0], 50.0, 1e-9);
}

TEST(SensorSimulator, LeverArmAndMisalignmentMoveTheRangesAsTheGeometryPredicts) {
  auto tracer = tracer_for(flat_terrain(100.0));
  SensorConfig c = quiet(SensorType::kDvl);
  c.p_B_S_m = Eigen::Vector3d(0.6, -0.2, 0.3);
  c.rpy_B_S_rad = Eigen::Vector3d(deg_to_rad(2.0), deg_to_rad(-3.0), deg_to_rad(10.0));
  SensorSimulator sim(c, tracer, 1);
  const VehiclePose pose = at(1, 2, 40.0, deg_to_rad(5.0), deg_to_rad(8.0), deg_to_rad(70.0));
  const SimPing p = sim.ping(SimTime(0), pose);
  const Eigen::Matrix3d R_B_S = R_N_B_from_euler(c.rpy_B_S_rad.x(), c.rpy_B_S_rad.y(), c.rpy_B_S_rad.z());
  const Eigen::Vector3d o_N = pose.p_N_B_m + pose.R_N_B * c.p_B_S_m;
  const auto nominal = nominal_beams_S(c);
  for (std::size_t k = 0; k < 4; ++k) {
    const Eigen::Vector3d b_B = R_B_S * unit_vector(nominal[k]);
    const Eigen::Vector3d d_N = pose.R_N_B * b_B;
    const double expected = (100.0 - o_N.z()) / d_N.z();
    ASSERT_TRUE(p.beams[k].valid);
    EXPECT_NEAR(p.beams[k].triple[0], expected, kRel * expected);
    const BeamAngles a = beam_angles(b_B);  // range_b angles are the beam's in B
    EXPECT_NEAR(p.beams[k].triple[1], a.azimuth_rad, 1e-12);
    EXPECT_NEAR(p.beams[k].triple[2], a.zenith_rad, 1e-12);
    // eq. (1): the footprint lands on the seabed.
    const Eigen::Vector3d p_bottom = pose.p_N_B_m + pose.R_N_B * (c.p_B_S_m + p.beams[k].triple[0] * b_B);
    EXPECT_NEAR(p_bottom.z(), 100.0, 1e-9);
  }
  // Without them, different ranges.
  SensorSimulator plain(quiet(SensorType::kDvl), tracer, 1);
  EXPECT_GT(std::abs(plain.ping(SimTime(0), pose).beams[0].triple[0] - p.beams[0].triple[0]), 0.5);
}

TEST(SensorSimulator, VectorBmIsTheFootprintInTheCompensatedFrame) {
  auto tracer = tracer_for(flat_terrain(100.0));
  SensorConfig c = quiet(SensorType::kMultibeam);
  c.geometry = OutputGeometry::kVectorBm;
  c.p_B_S_m = Eigen::Vector3d(0.3, 0, 0.2);
  SensorSimulator sim(c, tracer, 1);
  const VehiclePose pose = at(0, 0, 40.0, deg_to_rad(4.0), deg_to_rad(-2.0), deg_to_rad(130.0));
  const SimPing p = sim.ping(SimTime(0), pose);
  EXPECT_EQ(p.geometry, OutputGeometry::kVectorBm);
  const Eigen::Vector3d o_N = pose.p_N_B_m + pose.R_N_B * c.p_B_S_m;
  for (std::size_t i = 0; i < p.beams.size(); ++i) {
    ASSERT_TRUE(p.beams[i].valid);
    EXPECT_NEAR(p.beams[i].triple[2], 100.0 - o_N.z(), 1e-9);
    const Eigen::Vector3d d_N = pose.R_N_B * unit_vector(sim.beams_B()[i]);
    const Eigen::Vector3d v_N = (100.0 - o_N.z()) / d_N.z() * d_N;
    const Eigen::Vector3d v_BM = R_N_BM(deg_to_rad(130.0)).transpose() * v_N;
    EXPECT_NEAR(p.beams[i].triple[0], v_BM.x(), 1e-9);
    EXPECT_NEAR(p.beams[i].triple[1], v_BM.y(), 1e-9);
  }
}

TEST(SensorSimulator, RaysInGridLinePlanesDoNotLeak) {
  // A fan across track at heading 0 from a point on a grid line lies in that grid-line plane, and nadir
  // rays over nodes hit vertices: without RTC_SCENE_FLAG_ROBUST some of these pass between triangles.
  auto tracer = tracer_for(make_terrain(100, 2.0, [](double n, double e) { return 80.0 + 0.01 * n + 0.02 * e; }));
  SensorConfig c = quiet(SensorType::kMultibeam);
  c.beam_count = 255;
  c.max_range_m = 500;
  SensorSimulator sim(c, tracer, 1);
  int beams = 0;
  for (int i = -20; i <= 20; ++i) {
    for (int j = -5; j <= 5; ++j) {
      const SimPing p = sim.ping(SimTime(0), at(2.0 * i, 2.0 * j, 30.0));
      for (const SimBeam& b : p.beams) {
        ASSERT_TRUE(b.valid) << "leak at north " << 2.0 * i << ", east " << 2.0 * j;
        ++beams;
      }
    }
  }
  EXPECT_EQ(beams, 41 * 11 * 255);
}

TEST(SensorSimulator, NoHitBeamsAreInvalidNotDropped) {
  auto tracer = tracer_for(flat_terrain(100.0, 20, 5.0));  // +-100 m
  SensorConfig c = quiet(SensorType::kMultibeam);
  c.max_range_m = 300;
  SensorSimulator sim(c, tracer, 1);
  const SimPing outside = sim.ping(SimTime(0), at(500, 500, 50.0));
  ASSERT_EQ(outside.beams.size(), 64U);
  for (const SimBeam& b : outside.beams) EXPECT_FALSE(b.valid);
  const SimPing edge = sim.ping(SimTime(0), at(0, 80, 50.0));  // starboard beams leave the terrain
  EXPECT_TRUE(edge.beams.front().valid);
  EXPECT_FALSE(edge.beams.back().valid);
  c.max_range_m = 40;  // shorter than the altitude
  SensorSimulator short_range(c, tracer, 1);
  for (const SimBeam& b : short_range.ping(SimTime(0), at(0, 0, 50.0)).beams) EXPECT_FALSE(b.valid);
}

TEST(SensorSimulator, NoiseMatchesTheGenericModel) {
  auto tracer = tracer_for(flat_terrain(100.0));
  SensorConfig c = quiet(SensorType::kDvl);
  c.error.range_std_pct = 1.0;
  c.error.angle_std_pct = 10.0;
  SensorSimulator sim(c, tracer, 7);
  SensorSimulator exact(quiet(SensorType::kDvl), tracer, 7);
  const VehiclePose pose = at(0, 0, 40.0);
  const SimPing truth = exact.ping(SimTime(0), pose);
  double chi2 = 0.0;
  double nees = 0.0;
  int n = 0;
  for (int i = 0; i < 1000; ++i) {
    const SimPing p = sim.ping(SimTime(i), pose);
    for (std::size_t k = 0; k < 4; ++k) {
      const SimBeam& b = p.beams[k];
      const double r = truth.beams[k].triple[0];
      EXPECT_NEAR(b.std.range_m, 0.01 * r, 1e-12);
      EXPECT_NEAR(b.std.zenith_rad, 0.1 * c.beam_width_rad, 1e-15);
      const double er = (b.triple[0] - r) / b.std.range_m;
      const double ea = wrap_pi(b.triple[1] - truth.beams[k].triple[1]) / b.std.azimuth_rad;
      const double eb = (b.triple[2] - truth.beams[k].triple[2]) / b.std.zenith_rad;
      chi2 += er * er + ea * ea + eb * eb;
      // eq. (9): the footprint error against C_B.
      const Eigen::Vector3d f = b.triple[0] * unit_vector({b.triple[1], b.triple[2]});
      const Eigen::Vector3d f0 = r * unit_vector({truth.beams[k].triple[1], truth.beams[k].triple[2]});
      nees += (f - f0).dot(b.cov_m2.ldlt().solve(f - f0));
      ++n;
    }
  }
  const double dof = 3.0 * n;
  EXPECT_NEAR(chi2, dof, 4.0 * std::sqrt(2.0 * dof)) << "chi-square of the normalised errors";
  EXPECT_NEAR(nees / n, 3.0, 0.25) << "mean NEES of the footprint against eq. (9)";
}

TEST(SensorSimulator, OutliersAndDropOutsAtTheirRates) {
  auto tracer = tracer_for(flat_terrain(100.0));
  SensorConfig c = quiet(SensorType::kMultibeam);
  c.error.outlier_rate = 0.1;
  c.error.no_detection_prob = 0.05;
  SensorSimulator sim(c, tracer, 3);
  int outliers = 0;
  int dropped = 0;
  int total = 0;
  for (int i = 0; i < 100; ++i) {
    for (const SimBeam& b : sim.ping(SimTime(i), at(0, 0, 50.0)).beams) {
      ++total;
      dropped += !b.valid;
      outliers += b.outlier;
      if (b.outlier) {
        EXPECT_LE(b.triple[0], 2.0 * b.detected_range_m);
      }
    }
  }
  EXPECT_NEAR(dropped / static_cast<double>(total), 0.05, 0.015);
  EXPECT_NEAR(outliers / static_cast<double>(total), 0.1 * 0.95, 0.02);
}

TEST(SensorSimulator, IncidenceAngleDependentNoise) {
  const double gamma = deg_to_rad(30.0);
  auto tracer = tracer_for(make_terrain(40, 5.0, [gamma](double n, double) { return 150.0 + std::tan(gamma) * n; }));
  SensorConfig c = quiet(SensorType::kAltimeter);
  c.error.range_std_pct = 1.0;
  c.error.incidence_gain = 1.0;
  SensorSimulator sim(c, tracer, 1);
  const SimBeam b = sim.ping(SimTime(0), at(0, 0, 50.0)).beams[0];
  EXPECT_NEAR(b.incidence_rad, gamma, 1e-6);
  EXPECT_NEAR(b.std.range_m, 0.01 * b.detected_range_m / std::cos(gamma), 1e-6);
}

TEST(SensorSimulator, Hare1995ModelGrowsOffNadirAndSwitchesDetection) {
  ErrorConfig e;
  e.model = ErrorModelKind::kHare1995;
  e.range_std_pct = 0.0;
  const auto model = make_error_model(e);
  EXPECT_EQ(model->name(), "hare1995");
  const double w = deg_to_rad(1.5);
  const BeamStd nadir = model->beam_std({50.0, 0.0, w, 0.0});
  const BeamStd inner = model->beam_std({55.0, deg_to_rad(8.0), w, deg_to_rad(8.0)});
  const BeamStd outer = model->beam_std({100.0, deg_to_rad(60.0), w, deg_to_rad(60.0)});
  EXPECT_GT(inner.range_m, nadir.range_m);  // amplitude: footprint spread grows with incidence
  EXPECT_GT(outer.zenith_rad, 3.0 * nadir.zenith_rad);  // phase: w / cos^2 off nadir
  EXPECT_NEAR(outer.zenith_rad, e.angle_std_pct / 100.0 * w / std::pow(std::cos(deg_to_rad(60.0)), 2), 1e-12);
  const double pulse = 1500.0 * e.pulse_length_s / 2.0;
  EXPECT_NEAR(outer.range_m, std::sqrt((e.range_resolution_m * e.range_resolution_m + pulse * pulse) / 12.0), 1e-12);
  // Through a simulator: selectable per sensor.
  auto tracer = tracer_for(flat_terrain(100.0));
  SensorConfig c = quiet(SensorType::kMultibeam);
  c.error = e;
  SensorSimulator sim(c, tracer, 1);
  EXPECT_EQ(sim.error_model().name(), "hare1995");
  const SimPing p = sim.ping(SimTime(0), at(0, 0, 50.0));
  EXPECT_GT(p.beams.front().std.zenith_rad, p.beams[32].std.zenith_rad);
}

TEST(SensorSimulator, SameSeedGivesIdenticalPings) {
  auto tracer = tracer_for(make_terrain(50, 4.0, [](double n, double e) { return 90.0 + 5.0 * std::sin(n / 30.0) * std::cos(e / 40.0); }));
  SensorConfig c = quiet(SensorType::kMultibeam);
  c.rays_per_beam = 8;
  c.error.range_std_pct = 0.5;
  c.error.angle_std_pct = 5.0;
  c.error.outlier_rate = 0.01;
  c.error.no_detection_prob = 0.01;
  auto run = [&](std::uint64_t seed) {
    SensorSimulator sim(c, tracer, seed);
    std::vector<double> v;
    for (int i = 0; i < 20; ++i) {
      for (const SimBeam& b : sim.ping(SimTime(i), at(i * 1.5, 0, 40.0, 0.02, 0.01, 0.3)).beams) {
        v.insert(v.end(), b.triple.begin(), b.triple.end());
        v.push_back(b.valid);
      }
    }
    return v;
  };
  EXPECT_EQ(run(11), run(11));
  EXPECT_NE(run(11), run(12));
}

TEST(SensorSimulator, TwoThreadsSharingOneTracerGiveTheSerialPings) {
  auto tracer = tracer_for(make_terrain(60, 3.0, [](double n, double e) { return 95.0 + 6.0 * std::sin(n / 25.0) * std::cos(e / 35.0); }));
  SensorConfig c = quiet(SensorType::kMultibeam);
  c.rays_per_beam = 16;
  c.error.range_std_pct = 0.5;
  auto pings = [&](int offset) {
    SensorSimulator sim(c, tracer, 9);
    std::vector<double> v;
    for (int i = 0; i < 30; ++i) {
      for (const SimBeam& b : sim.ping(SimTime(i), at(offset + 1.3 * i, -0.7 * i, 40.0, 0.03, -0.02, 0.4)).beams) {
        v.insert(v.end(), b.triple.begin(), b.triple.end());
      }
    }
    return v;
  };
  const auto serial_a = pings(-40);
  const auto serial_b = pings(10);
  std::vector<double> a, b;
  std::thread ta([&] { a = pings(-40); });
  std::thread tb([&] { b = pings(10); });
  ta.join();
  tb.join();
  EXPECT_EQ(a, serial_a);
  EXPECT_EQ(b, serial_b);
}

TEST(SensorSimulator, PingStampsAreExactMultiplesOfThePeriod) {
  auto tracer = tracer_for(flat_terrain(100.0, 5, 10.0));
  SensorConfig c = quiet(SensorType::kAltimeter);
  c.rate_hz = 3.0;
  SensorSimulator sim(c, tracer, 1);
  EXPECT_EQ(sim.ping_time(1), SimTime(333333333));
  EXPECT_EQ(sim.ping_time(2), SimTime(666666667));
  EXPECT_EQ(sim.ping_time(3), SimTime(1000000000));
  const auto t = sim.ping_times(SimTime(-1), SimTime(1000000000));
  ASSERT_EQ(t.size(), 4U);
  EXPECT_EQ(t[0], SimTime(0));
  EXPECT_EQ(sim.ping_times(SimTime(333333333), SimTime(666666667)).size(), 1U);
  EXPECT_TRUE(sim.ping_times(SimTime(333333333), SimTime(666666666)).empty());
  // Consecutive windows give every ping once.
  std::size_t n = 0;
  for (int k = 0; k < 100; ++k) n += sim.ping_times(SimTime(k * 100000000LL - 1), SimTime((k + 1) * 100000000LL - 1)).size();
  EXPECT_EQ(n, 30U);
}

}  // namespace
}  // namespace terrlab::sensor
