/// Decimation (paper §III.C): the time and space filters, the combined wild-point filter, and the
/// effect that motivates them: beams sharing DTM cells (a coarse DTM with large node errors and a
/// fast ping rate) make the PMF overconfident; decimation lowers the NEES.
#include <cmath>

#include <gtest/gtest.h>

#include "common/core/random_stream.h"
#include "terrain_nav/decimation.h"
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

double mean_nees(bool decimate, int seeds) {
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
  const double without = mean_nees(false, 6), with = mean_nees(true, 6);
  std::printf("mean NEES over 6 seeds: %.2f without decimation, %.2f with (2 = consistent)\n", without, with);
  EXPECT_LT(with, without);
  EXPECT_LT(with, 0.1 * without);
  EXPECT_LT(with, 8.0);
}

}  // namespace
}  // namespace terrlab::nav
