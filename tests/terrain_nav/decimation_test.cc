/// Decimation (paper §III.C): the time and space filters, the combined wild-point filter, and the
/// effect that motivates them: beams sharing DTM cells (a coarse DTM with large node errors and a
/// fast ping rate) make the PMF overconfident; decimation lowers the NEES.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "common/core/random_stream.h"
#include "terrain_nav/decimation.h"
#include "terrain_nav/pcrb.h"
#include "terrain_nav/ping_intake.h"
#include "terrain_nav/terrain_navigator.h"
#include "tests/terrain_nav/nav_sim.h"

namespace terrlab::nav {
namespace {

Meas ping_at(std::int64_t stamp_ns, std::vector<Eigen::Vector2d> offsets) {
  Meas m;
  m.stamp_ns = stamp_ns;
  for (const auto& o : offsets) {
    MeasBeam b;
    b.d_N_m = Eigen::Vector3d(o.x(), o.y(), 30.0);
    b.var_depth_m2 = 0.1;
    b.stamp_ns = stamp_ns;
    m.beams.push_back(b);
  }
  return m;
}

TEST(Decimator, TimeDecimationDropsPingsCloserThanTheInterval) {
  Decimator d({1.0, 0.0, 30.0});
  int used = 0;
  for (int k = 0; k < 20; ++k) used += d.accept_ping(k * 250'000'000LL);  // 4 Hz for 5 s
  EXPECT_EQ(used, 5);
  EXPECT_EQ(d.dropped_pings(), 15U);
}

TEST(Decimator, SpatialDecimationWithinAndBetweenPingsWithMemory) {
  Decimator d({0.0, 10.0, 5.0});
  Meas a = ping_at(0, {{0, 0}, {3, 0}, {0, 12}});  // second beam within 10 m of the first
  d.thin(a, {0, 0});
  EXPECT_EQ(a.beams.size(), 2U);
  Meas b = ping_at(1'000'000'000, {{0, 1}, {20, 0}});  // first near a kept footprint
  d.thin(b, {0, 0});
  EXPECT_EQ(b.beams.size(), 1U);
  Meas c = ping_at(7'000'000'000, {{0, 1}});  // memory (5 s) expired
  d.thin(c, {0, 0});
  EXPECT_EQ(c.beams.size(), 1U);
  EXPECT_EQ(d.dropped_beams(), 2U);
}

TEST(Decimator, PriorityKeepsTheMostInformativeBeam) {
  Decimator d({0.0, 10.0, 5.0});
  Meas a = ping_at(0, {{0, 0}, {3, 0}});
  const std::vector<double> priority{0.1, 5.0};
  d.thin(a, {0, 0}, &priority);
  ASSERT_EQ(a.beams.size(), 1U);
  EXPECT_DOUBLE_EQ(a.beams[0].d_N_m.x(), 3.0);
}

TEST(WildPointFilter, RejectsAWildBeamAndKeepsTheRest) {
  const test::World w = test::make_world(test::Seabed::kRough, 9);
  const test::SensorSim s = test::multibeam(32);
  test::RunSpec spec;
  spec.pings = 1;
  spec.nav_error_NE_m.setZero();
  test::Sample smp = test::simulate_run(w, s, spec, 5).front();
  smp.bat.beams[10].triple.x() *= 0.7;  // a false early detection
  Meas m = fuse_meas(smp.nav, smp.bat, s.model);
  Estimate est;  // converged at the truth
  est.cov_NE_m2 = Eigen::Matrix2d::Identity() * 1.0;
  const std::size_t n0 = m.beams.size();
  EXPECT_EQ(filter_wild_points_and_decimate(m, *w.dtm_map, est, {true, 4.0}, nullptr), 1U);
  EXPECT_EQ(m.beams.size(), n0 - 1);
  // Unconverged (100 m sigma) on sloping terrain the gate widens: nothing is called wild.
  Meas m2 = fuse_meas(smp.nav, smp.bat, s.model);
  est.cov_NE_m2 = Eigen::Matrix2d::Identity() * 1e4;
  EXPECT_EQ(filter_wild_points_and_decimate(m2, *w.dtm_map, est, {true, 4.0}, nullptr), 0U);
}

// ---- Per-sensor decimation (issue 15) ----

/// A DVL at 2 Hz (stamps k/2 s) and a 64-beam multibeam at 1 Hz stamped 0.5 s after the DVL's, along one
/// straight run, merged in stamp order: with time decimation shared by the sensors, every multibeam ping
/// of a 2 s interval falls behind a DVL ping and is dropped.
struct TwoSensorRun {
  std::vector<test::Sample> pings;  ///< bat.sensor "dvl" or "mbes"
  test::SensorSim dvl = test::dvl(), mbes = test::multibeam(64);
  const SensorModel& model(const test::Sample& s) const { return s.bat.sensor == "dvl" ? dvl.model : mbes.model; }
};

TwoSensorRun two_sensor_run(const test::World& w, int seconds, double speed_mps = 1.5) {
  TwoSensorRun r;
  test::RunSpec spec;
  spec.speed_mps = speed_mps;
  spec.nav_error_NE_m = Eigen::Vector2d(8.0, -6.0);
  spec.rate_hz = 2.0;
  spec.pings = 2 * seconds;
  std::vector<test::Sample> dvl = test::simulate_run(w, r.dvl, spec, 11);
  spec.rate_hz = 1.0;
  spec.pings = seconds;
  spec.start_NE_m += Eigen::Vector2d(std::cos(spec.heading_rad), std::sin(spec.heading_rad)) * spec.speed_mps * 0.5;
  std::vector<test::Sample> mbes = test::simulate_run(w, r.mbes, spec, 12);
  for (auto& x : dvl) x.bat.sensor = "dvl";
  for (auto& x : mbes) {
    x.bat.sensor = "mbes";
    x.nav.stamp_ns += 500'000'000;
    x.bat.stamp_ns += 500'000'000;
  }
  r.pings = dvl;
  r.pings.insert(r.pings.end(), mbes.begin(), mbes.end());
  std::stable_sort(r.pings.begin(), r.pings.end(),
                   [](const test::Sample& a, const test::Sample& b) { return a.bat.stamp_ns < b.bat.stamp_ns; });
  return r;
}

EstimatorConfig two_sensor_config() {
  EstimatorConfig c;
  c.name = "pmf";
  c.sensors = {"dvl", "mbes"};
  c.prior_std_m = 10;
  c.half_width_m = 40;
  c.cells = 81;
  c.decimation = {2.0, 20.0, 30.0};
  return c;
}

TEST(SensorDecimators, EachSensorHasItsOwnTimeDecimation) {
  EstimatorConfig c = two_sensor_config();
  c.sensor_decimation["mbes"] = {5.0, 20.0, 30.0};
  SensorDecimators d(c);
  EXPECT_EQ(d.size(), 2);
  const int dvl = d.slot("dvl"), mbes = d.slot("mbes");
  EXPECT_EQ(d.name(dvl), "dvl");
  EXPECT_TRUE(d.at(dvl).accept_ping(0));
  EXPECT_TRUE(d.at(mbes).accept_ping(500'000'000));    // a DVL ping 0.5 s before does not block it
  EXPECT_FALSE(d.at(dvl).accept_ping(1'000'000'000));  // 2 s for the DVL
  EXPECT_TRUE(d.at(dvl).accept_ping(2'000'000'000));
  EXPECT_FALSE(d.at(mbes).accept_ping(3'000'000'000));  // 5 s for the multibeam (its override)
  EXPECT_TRUE(d.at(mbes).accept_ping(5'500'000'000));
  EXPECT_EQ(d.dropped_pings(), 2U);
  // A sensor not in `sensors:` gets the flat decimation when it first pings.
  const int other = d.slot("sss");
  EXPECT_EQ(other, 2);
  EXPECT_DOUBLE_EQ(d.at(other).config().min_interval_s, 2.0);
}

TEST(SensorDecimators, ADvlPingNoLongerBlocksAMultibeamPing) {
  const test::World w = test::make_world(test::Seabed::kRough, 3);
  const TwoSensorRun run = two_sensor_run(w, 40);
  PingIntake intake(two_sensor_config());
  std::map<std::string, int> batches;
  for (const test::Sample& smp : run.pings) {
    bool first = false;
    std::optional<Meas> meas;
    if (intake.add(smp.nav, smp.bat, run.model(smp), first, meas) == PingIntake::Outcome::kBatch) {
      ++batches[smp.bat.sensor];
      for (const MeasBeam& b : meas->beams) EXPECT_EQ(b.sensor_slot, smp.bat.sensor == "dvl" ? 0 : 1);
    }
  }
  // 2 s each: 20 DVL pings of 80 and 20 multibeam pings of 40 (a shared decimator: 20 and 0).
  EXPECT_EQ(batches["dvl"], 20);
  EXPECT_EQ(batches["mbes"], 20);
}

TEST(SensorDecimators, EachSensorHasItsOwnFootprintMemoryAndWildPointLevel) {
  const test::World w = test::make_world(test::Seabed::kRough, 4);
  EstimatorConfig c = two_sensor_config();
  c.decimation = {0.0, 10.0, 30.0};
  c.sensor_decimation["mbes"] = {0.0, 10.0, 2.0};  // the multibeam forgets after 2 s
  SensorDecimators d(c);
  const terrain::GeoPoint g = w.dtm_map->frame().to_geodetic({0.0, 0.0});
  auto ping = [&](std::int64_t t, int slot, double rel_depth_m) {
    Meas m = ping_at(t, {{0, 0}, {0, 30}, {30, 0}, {30, 30}});
    m.lat_rad = g.lat_rad;
    m.lon_rad = g.lon_rad;
    m.depth_m = 0.0;
    for (std::size_t b = 0; b < m.beams.size(); ++b) {
      m.beams[b].sensor_slot = slot;
      const terrain::MapSample s = w.dtm_map->query(terrain::NorthEast{m.beams[b].d_N_m.x(), m.beams[b].d_N_m.y()});
      m.beams[b].d_N_m.z() = s.depth_m + rel_depth_m;  // on the DTM, plus a sensor's own offset
    }
    return m;
  };
  Estimate est;
  est.cov_NE_m2 = Eigen::Matrix2d::Identity() * 0.01;
  // Both sensors at the same footprints: each keeps its own (one Decimator for both: 4 of 8).
  Meas a = ping(0, 0, 0.0);
  Meas b = ping(0, 1, 0.0);
  a.beams.insert(a.beams.end(), b.beams.begin(), b.beams.end());
  EXPECT_EQ(filter_wild_points_and_decimate(a, *w.dtm_map, est, {false, 4.0}, d), 0U);
  EXPECT_EQ(a.beams.size(), 8U);
  Decimator shared({0.0, 10.0, 30.0});
  Meas a2 = ping(0, 0, 0.0);
  a2.beams.insert(a2.beams.end(), b.beams.begin(), b.beams.end());
  filter_wild_points_and_decimate(a2, *w.dtm_map, est, {false, 4.0}, &shared);
  EXPECT_EQ(a2.beams.size(), 4U);
  // 5 s later: the DVL still remembers its footprints (30 s), the multibeam (2 s) has forgotten.
  Meas dvl = ping(5'000'000'000, 0, 0.0), mb = ping(5'000'000'000, 1, 0.0);
  filter_wild_points_and_decimate(dvl, *w.dtm_map, est, {false, 4.0}, d);
  filter_wild_points_and_decimate(mb, *w.dtm_map, est, {false, 4.0}, d);
  EXPECT_EQ(dvl.beams.size(), 0U);
  EXPECT_EQ(mb.beams.size(), 4U);
  EXPECT_EQ(d.at(0).dropped_beams(), 4U);
  EXPECT_EQ(d.at(1).dropped_beams(), 0U);
  // Wild points per sensor: a DVL 3 m deeper than the DTM throughout (a sensor offset) and a multibeam
  // on it. Against one level (the median of all 8) one sensor's beams are all wild; each against its own
  // level, none is.
  Meas w1 = ping(100'000'000'000, 0, 3.0), w2 = ping(100'000'000'000, 1, 0.0);
  w1.beams.insert(w1.beams.end(), w2.beams.begin(), w2.beams.end());
  Meas w3 = w1;
  EstimatorConfig nc = two_sensor_config();
  nc.decimation = {};
  SensorDecimators no_thinning(nc);
  EXPECT_EQ(filter_wild_points_and_decimate(w1, *w.dtm_map, est, {true, 4.0}, no_thinning), 0U);
  EXPECT_EQ(w1.beams.size(), 8U);
  EXPECT_EQ(filter_wild_points_and_decimate(w3, *w.dtm_map, est, {true, 4.0}, nullptr), 4U);
}

TEST(SensorDecimators, BeamsUsedArePerSensorAndAddUpToTheUpdates) {
  const test::World w = test::make_world(test::Seabed::kRough, 5);
  const TwoSensorRun run = two_sensor_run(w, 60);
  EstimatorConfig c = two_sensor_config();
  c.decimation = {2.0, 0.0, 30.0};                  // the DVL: time only
  c.sensor_decimation["mbes"] = {2.0, 10.0, 30.0};  // the multibeam: time and space
  TerrainNavigator nav(c, w.dtm_map);
  std::size_t beams = 0, updates = 0;
  for (const test::Sample& smp : run.pings) {
    if (auto f = nav.process(smp.nav, smp.bat, run.model(smp)); f && f->updated) {
      beams += f->estimate.beams_used;
      ++updates;
    }
  }
  const auto used = nav.beams_used_by_sensor();
  ASSERT_EQ(used.size(), 2U);
  EXPECT_EQ(used[0].first, "dvl");
  EXPECT_EQ(used[1].first, "mbes");
  EXPECT_EQ(used[0].second, 30U * 4U);  // every DVL ping of 2 s, 4 beams each
  EXPECT_GT(used[1].second, 0U);
  EXPECT_EQ(used[0].second + used[1].second, beams);
  EXPECT_GT(updates, 30U);  // and the multibeam pings that kept a footprint 10 m from the others
  std::printf("beams used over %zu updates: dvl %zu, mbes %zu\n", updates, used[0].second, used[1].second);
}

TEST(SensorDecimators, ThePcrbTakesTheSameUpdatesAsTheNavigator) {
  const test::World w = test::make_world(test::Seabed::kRough, 6);
  const TwoSensorRun run = two_sensor_run(w, 40);
  auto count = [&](double mbes_spacing_m, std::size_t& updates, std::size_t& epochs) {
    EstimatorConfig c = two_sensor_config();
    c.decimation = {2.0, 0.0, 30.0};
    c.sensor_decimation["mbes"] = {3.0, mbes_spacing_m, 30.0};
    TerrainNavigator nav(c, w.dtm_map);
    PcrbTracker pcrb(c, w.dtm_map);
    updates = epochs = 0;
    for (const test::Sample& smp : run.pings) {
      const terrain::NorthEast nav_p = w.dtm_map->frame().to_local({smp.nav.lat_rad, smp.nav.lon_rad});
      const terrain::NorthEast truth{nav_p.north_m + smp.true_delta_NE_m.x(), nav_p.east_m + smp.true_delta_NE_m.y()};
      if (auto f = nav.process(smp.nav, smp.bat, run.model(smp)); f && f->updated) ++updates;
      if (pcrb.process(smp.nav, smp.bat, run.model(smp), truth)) ++epochs;
    }
  };
  std::size_t updates = 0, epochs = 0;
  // Time decimation per sensor: DVL every 2 s (20), multibeam every 3 s (14 pings at 0.5, 3.5, ..., 39.5).
  count(0.0, updates, epochs);
  EXPECT_EQ(updates, 34U);
  EXPECT_EQ(epochs, 34U);
  // With the multibeam thinned to 10 m some of its pings keep no footprint. The bound orders the greedy
  // choice by the slopes at the true footprints, the navigator at its estimate's (pcrb.h): a ping or so
  // may differ.
  count(10.0, updates, epochs);
  EXPECT_LT(updates, 34U);
  EXPECT_GT(updates, 20U);
  EXPECT_LE(std::max(updates, epochs) - std::min(updates, epochs), 2U);
}

// ---- Batches by distance (issue 15) ----

TEST(BatchProcessor, BatchesByDistanceRun) {
  const test::World w = test::make_world(test::Seabed::kRough, 7);
  const test::SensorSim s = test::multibeam(8);
  test::RunSpec spec;
  spec.speed_mps = 1.0;
  spec.pings = 40;
  const std::vector<test::Sample> samples = test::simulate_run(w, s, spec, 3);
  auto sizes = [&](int pings, double distance_m, bool jump) {
    BatchProcessor batch(pings, distance_m);
    std::vector<int> out;
    for (std::size_t k = 0; k < samples.size(); ++k) {
      if (jump && k == 5) batch.navigation_jump(50.0, -30.0);  // an INS fix: not distance run
      test::Sample smp = samples[k];
      if (jump && k >= 5) {
        const terrain::NorthEast p = w.dtm_map->frame().to_local({smp.nav.lat_rad, smp.nav.lon_rad});
        const terrain::GeoPoint g = w.dtm_map->frame().to_geodetic({p.north_m + 50.0, p.east_m - 30.0});
        smp.nav.lat_rad = g.lat_rad;
        smp.nav.lon_rad = g.lon_rad;
      }
      if (auto m = batch.add(fuse_meas(smp.nav, smp.bat, s.model))) out.push_back(m->pings);
    }
    return out;
  };
  // 1 m between pings: 10.5 m are run at the 12th ping of a batch (11 m).
  EXPECT_EQ(sizes(1, 10.5, false), (std::vector<int>{12, 12, 12}));
  EXPECT_EQ(sizes(1, 10.5, true), (std::vector<int>{12, 12, 12}));
  // Both must hold: at least 15 pings and 10.5 m.
  EXPECT_EQ(sizes(15, 10.5, false), (std::vector<int>{15, 15}));
  EXPECT_EQ(sizes(4, 0.0, false).size(), 10U);
}

double mean_nees(bool decimate, int seeds, MeasurementModel model = MeasurementModel::kSensor) {
  double sum = 0;
  for (int seed = 0; seed < seeds; ++seed) {
    // A coarse DTM (20 m) with large node errors (1 m): the DVL beams of many pings share cells.
    const test::World w = test::make_world(test::Seabed::kRough, 100 + seed, 20.0, 1.0, 0.0);
    const test::SensorSim s = test::dvl();
    test::RunSpec spec;
    spec.pings = 240;
    spec.rate_hz = 4.0;
    spec.speed_mps = 1.5;
    RandomStream rng(seed, "test/decimation/nav_error");
    spec.nav_error_NE_m = Eigen::Vector2d(rng.normal(0, 20), rng.normal(0, 20));
    EstimatorConfig c;
    c.name = "pmf";
    c.prior_std_m = 20;
    c.half_width_m = 80;
    c.cells = 81;
    if (decimate) c.decimation = {0.0, 20.0, 60.0};
    c.measurement_model = model;
    TerrainNavigator nav(c, w.dtm_map);
    std::optional<Fix> f;
    for (const test::Sample& smp : test::simulate_run(w, s, spec, 50 + seed)) {
      if (auto x = nav.process(smp.nav, smp.bat, s.model)) f = x;
    }
    sum += test::nees(f->estimate.delta_NE_m, f->estimate.cov_NE_m2, spec.nav_error_NE_m);
  }
  return sum / seeds;
}

TEST(Decimation, LowersTheNeesOfCorrelatedBeams) {
  // The axis model treats every beam as independent: only decimation guards against the shared DTM
  // errors (measured: NEES 285 without, 5.8 with). The sensor model counts the DTM nodes beams share
  // (beam_model.h), so decimation becomes an optimisation (measured: 31.8 without, 4.3 with).
  const double axis_without = mean_nees(false, 6, MeasurementModel::kAxis), axis_with = mean_nees(true, 6, MeasurementModel::kAxis);
  const double without = mean_nees(false, 6), with = mean_nees(true, 6);
  std::printf("mean NEES over 6 seeds (2 = consistent): axis model %.2f without decimation, %.2f with; sensor model "
              "%.2f without, %.2f with\n", axis_without, axis_with, without, with);
  EXPECT_LT(axis_with, 0.1 * axis_without);
  EXPECT_LT(with, without);
  EXPECT_LT(without, 0.2 * axis_without) << "shared DTM nodes counted";
  EXPECT_LT(with, 8.0);
}

}  // namespace
}  // namespace terrlab::nav
