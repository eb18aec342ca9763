/// The vehicle as a whole over a true terrain: start refused outside the terrain or below the seabed,
/// lawnmower and waypoint following (cross-track statistics), steering on the belief, terrain following,
/// current, seabed contact, specific force, determinism.
#include "vehicle_sim/vehicle_simulator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "common/terrain/nodata_fill.h"
#include "tests/vehicle_sim/test_vehicle.h"
#include "vehicle_sim/land_crossing.h"

namespace terrlab::vehicle {
namespace {

using testing::flat_seabed;
using testing::remus;
using testing::rough_seabed;

VehicleConfig base_config() {
  VehicleConfig c;
  c.start.north_m = 0;
  c.start.east_m = 0;
  c.start.depth_m = 20;
  c.start.where = "test.yaml:1";
  c.guidance.steer_on = SteerOn::kTruth;
  c.guidance.depth_m = 20;
  return c;
}

TEST(VehicleSimulator, StartOutsideTheTerrainIsRefused) {
  VehicleConfig c = base_config();
  c.start.north_m = 5000;
  try {
    VehicleSimulator sim(c, remus(), flat_seabed(), 1);
    FAIL() << "accepted";
  } catch (const config::Error& e) {
    EXPECT_NE(std::string(e.what()).find("test.yaml:1: key 'vehicle.start': start position (north 5000.0 m, east 0.0 m "
                                         "from the terrain centre) is outside the terrain (north -1000.0..1000.0 m"),
              std::string::npos)
        << e.what();
  }
  c.start.north_m.reset();
  c.start.lat_deg = 10.0;
  c.start.lon_deg = 10.0;
  EXPECT_THROW(VehicleSimulator(c, remus(), flat_seabed(), 1), config::Error);
}

TEST(VehicleSimulator, StartBelowTheSeabedIsRefused) {
  VehicleConfig c = base_config();
  c.start.depth_m = 150;
  try {
    VehicleSimulator sim(c, remus(), flat_seabed(100), 1);
    FAIL() << "accepted";
  } catch (const config::Error& e) {
    EXPECT_NE(std::string(e.what()).find("key 'vehicle.start': start depth 150.0 m is at or below the seabed (100.0 m"),
              std::string::npos)
        << e.what();
  }
  c.start.depth_m = 99.95;  // the hull would be in the seabed
  EXPECT_THROW(VehicleSimulator(c, remus(), flat_seabed(100), 1), config::Error);
  c.start.depth_m = 99.0;
  EXPECT_NO_THROW(VehicleSimulator(c, remus(), flat_seabed(100), 1));
}

TEST(VehicleSimulator, InitialTruthIsTheStart) {
  VehicleConfig c = base_config();
  c.start.north_m = 100;
  c.start.east_m = -50;
  c.start.heading_deg = 30;
  VehicleSimulator sim(c, remus(), flat_seabed(100), 1);
  const TruthSample& t = sim.truth();
  EXPECT_EQ(t.stamp.count(), 0);
  EXPECT_NEAR(sim.p_N_m().x(), 100, 1e-9);
  EXPECT_NEAR(sim.p_N_m().y(), -50, 1e-9);
  EXPECT_NEAR(sim.p_N_m().z(), 20, 1e-9);
  EXPECT_EQ(t.depth_m, sim.p_N_m().z()) << "the truth's depth is CO's in the terrain frame";
  EXPECT_NEAR(t.attitude.heading, deg_to_rad(30), 1e-12);
  EXPECT_NEAR(t.v_B_mps.x(), 1.5, 1e-12);
  EXPECT_TRUE(t.altitude_valid);
  EXPECT_NEAR(t.altitude_m, 80, 1e-6);
  EXPECT_NEAR(t.f_B_mps2.z(), -9.81, 1e-12);
  EXPECT_FALSE(t.seabed_contact);
  EXPECT_EQ(sim.step().stamp.count(), 10'000'000);
}

TEST(VehicleSimulator, LawnmowerTrackFollowsThePattern) {
  VehicleConfig c = base_config();
  c.start.north_m = -250;
  c.start.east_m = -150;
  c.guidance.lawnmower = LawnmowerPattern{{-200, -100}, 0, 300, 50, 4, true};
  VehicleSimulator sim(c, remus(), flat_seabed(100), 1);
  int steps = 0;
  while (!sim.path_finished() && steps < 150000) {
    sim.step();
    ++steps;
  }
  ASSERT_TRUE(sim.path_finished());
  const auto ct = *sim.cross_track();
  std::cout << "lawnmower 4 x 300 m, 50 m apart: " << steps * 0.01 << " s, cross-track rms " << ct.rms_m << " m, mean "
            << ct.mean_m << " m, p95 " << ct.p95_m << " m, max " << ct.max_m << " m over " << ct.samples << " samples\n";
  EXPECT_LT(ct.rms_m, 3.0);
  EXPECT_LT(ct.p95_m, 6.0);
  EXPECT_LT(ct.max_m, 15.0);
  EXPECT_EQ(sim.contact_onsets(), 0);
}

TEST(VehicleSimulator, CrossCurrentIsRejectedByIntegralLos) {
  for (const double kappa : {0.0, 0.2}) {
    VehicleConfig c = base_config();
    c.current.north_mps = 0.3;  // across an eastbound line
    c.guidance.waypoints = {{0, 800}};
    c.guidance.integral_gain = kappa;
    c.start.heading_deg = 90;
    VehicleSimulator sim(c, remus(), flat_seabed(100), 1);
    for (int i = 0; i < 40000; ++i) sim.step();
    std::cout << "0.3 m/s cross current, integral gain " << kappa << ": cross-track " << sim.p_N_m().x() << " m\n";
    if (kappa > 0) EXPECT_LT(std::abs(sim.p_N_m().x()), 0.5);
    else EXPECT_GT(std::abs(sim.p_N_m().x()), 1.0);  // plain LOS keeps an offset in a current
  }
}

TEST(VehicleSimulator, SteersOnTheBeliefSoNavigationErrorMovesTheTrueTrack) {
  VehicleConfig c = base_config();
  c.guidance.steer_on = SteerOn::kNav;
  c.guidance.waypoints = {{0, 900}};
  c.start.heading_deg = 90;
  auto grid = flat_seabed(100);
  VehicleSimulator sim(c, remus(), grid, 1);
  const auto& frame = grid->frame();
  for (int k = 0; k < 600; ++k) {  // 60 s in macro steps of 0.1 s, nav 10 m north of the truth
    const TruthSample t = sim.truth();
    const auto geo = frame.to_geodetic({sim.p_N_m().x() + 10.0, sim.p_N_m().y()});
    NavSample nav;
    nav.stamp = t.stamp;
    nav.lat_rad = geo.lat_rad;
    nav.lon_rad = geo.lon_rad;
    nav.depth_m = sim.p_N_m().z() - 2.0;  // believes 2 m shallower
    nav.attitude = t.attitude;
    nav.v_N_mps = t.v_N_mps;
    sim.add_nav(nav);
    for (int i = 0; i < 10; ++i) sim.step();
  }
  EXPECT_TRUE(sim.has_nav());
  std::cout << "nav 10 m north, 2 m shallow: true track north " << sim.p_N_m().x() << " m, depth "
            << sim.p_N_m().z() << " m\n";
  EXPECT_NEAR(sim.p_N_m().x(), -10.0, 1.0);
  EXPECT_NEAR(sim.p_N_m().z(), 22.0, 0.5);
}

TEST(VehicleSimulator, TerrainFollowingHoldsTheAltitude) {
  VehicleConfig c = base_config();
  c.guidance.depth_m.reset();
  c.guidance.altitude_m = 10;
  c.start.depth_m = 40;
  c.guidance.waypoints = {{0, 900}};
  c.start.heading_deg = 90;
  VehicleSimulator sim(c, remus(), rough_seabed(60), 1);
  double sum2 = 0, min_alt = 1e9;
  int n = 0;
  for (int i = 0; i < 50000; ++i) {
    const TruthSample& t = sim.step();
    ASSERT_TRUE(t.altitude_valid);
    if (i > 10000) {
      sum2 += std::pow(t.altitude_m - 10.0, 2);
      min_alt = std::min(min_alt, t.altitude_m);
      ++n;
    }
  }
  const double rms = std::sqrt(sum2 / n);
  std::cout << "terrain following at 10 m over +-10 m fractal relief: altitude error rms " << rms << " m, min altitude "
            << min_alt << " m\n";
  EXPECT_LT(rms, 1.5);
  EXPECT_GT(min_alt, 5.0);
  EXPECT_EQ(sim.contact_onsets(), 0);
}

TEST(VehicleSimulator, SeabedContactIsReportedAndTheHullStaysOnTheTerrain) {
  // Deep run into a seamount: the hull hits its flank.
  terrain::SyntheticSeabedSpec spec;
  spec.size_north_m = 1000;
  spec.size_east_m = 1000;
  spec.spacing_m = 5;
  spec.base_depth_m = 100;
  spec.fractal.amplitude_m = 0;
  spec.seamounts = {{0, 200, 60, 60}};
  auto grid = std::make_shared<terrain::Grid>(terrain::make_synthetic_seabed(spec, {0.6422, -2.1262}, 1));
  VehicleConfig c = base_config();
  c.start.depth_m = 80;
  c.guidance.depth_m = 80;
  c.guidance.waypoints = {{0, 450}};
  c.start.heading_deg = 90;
  VehicleSimulator sim(c, remus(), grid, 1);
  SeabedSurface surface(grid);
  bool contact = false;
  double worst = -1e9;
  for (int i = 0; i < 20000; ++i) {
    const TruthSample& t = sim.step();
    contact = contact || t.seabed_contact;
    worst = std::max(worst, sim.p_N_m().z() + 0.0955 - *surface.depth_m(sim.p_N_m().x(), sim.p_N_m().y()));
  }
  std::cout << "seamount run: " << sim.contact_onsets() << " contact onsets, deepest penetration of the hull "
            << worst << " m, east " << sim.p_N_m().y() << " m\n";
  EXPECT_TRUE(contact);
  EXPECT_GE(sim.contact_onsets(), 1);
  EXPECT_LT(worst, 0.05);  // no tunnelling: at most the contact solver's slop
}

TEST(VehicleSimulator, SteeredIntoAnIslandTheHullRecordsContactAndThePathIsFlagged) {
  // A survey's island (nodata) made land by terrain.truth.nodata: land (2 m above the datum).
  auto grid = std::make_shared<terrain::Grid>(*flat_seabed(30.0, 1000.0));
  for (int r = 0; r < grid->rows(); ++r) {
    for (int c = 0; c < grid->cols(); ++c) {
      const terrain::NorthEast p = grid->node_position(r, c);
      if (std::hypot(p.north_m, p.east_m - 300.0) < 80.0) grid->set_depth_m(r, c, terrain::Grid::kNoData);
    }
  }
  ASSERT_GT(terrain::fill_nodata_constant(*grid, -2.0F), 100U);
  VehicleConfig c = base_config();
  c.start.depth_m = 10;
  c.guidance.depth_m = 10;
  c.guidance.waypoints = {{0, 450}};
  c.start.heading_deg = 90;
  VehicleSimulator sim(c, remus(), grid, 1);
  std::vector<Waypoint> planned{{0, 0}};  // the start, then the path
  planned.insert(planned.end(), sim.path().begin(), sim.path().end());
  const std::vector<LandCrossing> crossings = find_land_crossings(planned, *grid);
  ASSERT_EQ(crossings.size(), 1U);
  EXPECT_NEAR(crossings[0].at.east_m, 220.0, 6.0);
  EXPECT_NEAR(crossings[0].depth_m, -2.0, 1e-6);
  SeabedSurface surface(grid);
  double worst = -1e9, closest = 1e9;
  for (int i = 0; i < 20000; ++i) {
    (void)sim.step();
    worst = std::max(worst, sim.p_N_m().z() + 0.0955 - *surface.depth_m(sim.p_N_m().x(), sim.p_N_m().y()));
    closest = std::min(closest, std::hypot(sim.p_N_m().x(), sim.p_N_m().y() - 300.0));
  }
  std::cout << "island run: " << sim.contact_onsets() << " contact onsets, closest to the island centre " << closest
            << " m (coast at 80 m), deepest penetration of the hull " << worst << " m\n";
  EXPECT_GE(sim.contact_onsets(), 1);
  EXPECT_GT(closest, 70.0);  // stopped by the coast (a 10 m cell wide wall), not through it
  EXPECT_LT(worst, 0.05);
  // A path clear of the island is not flagged.
  EXPECT_TRUE(find_land_crossings({{-300, 0}, {-300, 450}}, *grid).empty());
}

TEST(VehicleSimulator, SameSeedSameTruthDifferentSeedDifferentNoise) {
  auto run = [](std::uint64_t seed) {
    VehicleConfig c = base_config();
    c.guidance.depth_m.reset();
    c.guidance.altitude_m = 15;
    c.guidance.altimeter_noise_std_m = 0.3;
    c.start.depth_m = 40;
    c.guidance.waypoints = {{300, 300}};
    VehicleSimulator sim(c, remus(), rough_seabed(60), seed);
    std::vector<double> out;
    for (int i = 0; i < 3000; ++i) {
      const TruthSample& t = sim.step();
      out.insert(out.end(), {sim.p_N_m().x(), sim.p_N_m().y(), sim.p_N_m().z(), t.attitude.roll, t.f_B_mps2.x(), t.altitude_m});
    }
    return out;
  };
  const auto a = run(5), b = run(5), c = run(6);
  EXPECT_TRUE(a == b);
  EXPECT_FALSE(a == c);
}

TEST(VehicleSimulator, SpecificForceIsAccelerationMinusGravityInBody) {
  VehicleConfig c = base_config();
  c.guidance.waypoints = {{200, 200}, {0, 400}};
  VehicleSimulator sim(c, remus(), flat_seabed(100), 1);
  for (int i = 0; i < 3000; ++i) {
    const Eigen::Vector3d v0 = sim.truth().v_N_mps;
    const TruthSample& t = sim.step();
    const Eigen::Matrix3d R = R_N_B_from_euler(t.attitude);
    const Eigen::Vector3d a_N = (t.v_N_mps - v0) / 0.01;
    ASSERT_LT((R * t.f_B_mps2 - (a_N - Eigen::Vector3d(0, 0, 9.81))).norm(), 1e-9) << i;
  }
}

}  // namespace
}  // namespace terrlab::vehicle
