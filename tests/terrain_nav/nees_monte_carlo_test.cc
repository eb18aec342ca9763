/// Consistency over a Monte Carlo of 20 seeds (DTM noise, navigation error drawn from the prior,
/// sensor noise all vary with the seed): each estimator's NEES at the end of a DVL run over rough
/// terrain is reported; the PMF and the PF with decimation must be inside the 95% band of the mean
/// of 20 chi2(2) draws, chi2(40)/20 in [1.22, 2.97].
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "common/core/random_stream.h"
#include "terrain_nav/terrain_navigator.h"
#include "tests/terrain_nav/nav_sim.h"

namespace terrlab::nav {
namespace {

constexpr int kSeeds = 40;
constexpr double kBandLow = 57.153 / kSeeds, kBandHigh = 106.629 / kSeeds;  // chi2(80) 2.5% / 97.5%

EstimatorConfig small(const std::string& name, Algorithm a) {
  EstimatorConfig c;
  c.name = name;
  c.algorithm = a;
  c.prior_std_m = 25.0;
  c.half_width_m = 90.0;
  c.cells = 73;  // 2.5 m
  c.adaptive_cells = 41;
  c.depth_cells = 9;
  c.depth_half_width_m = 2.0;
  c.prior_depth_std_m = 0.5;
  // 5000 particles: the 25 m prior must leave enough of them inside the 2-3 m posterior of the first
  // informative updates. With 2000 (one a 3.4 m square of the prior) the PF's NEES on the three
  // relief realisations was 2.24 / 3.06 / 1.38 against the PMF's 1.69 / 2.30 / 1.26 (sample
  // impoverishment: few distinct survivors understate the spread); with 5000 it is 2.00 / 2.30 / 1.27.
  // Without extra_std_m (beam model, 40 seeds) 5000 gave 2.91 / 2.55 / 2.63 against the PMF's 2.36 /
  // 2.31 / 2.39; with 10000, the scenarios' default, 2.61 / 2.45 / 2.45 (all in the upper half of the band).
  c.particles = 10000;
  // No extra_std_m: the representation error of the 10 m DTM of a rough 5 m truth is the beam model's
  // (beam_model.h; it was a hand-set 0.2 m here).
  c.decimation = {0.0, 10.0, 60.0};  // one footprint per DTM cell
  return c;
}

struct Result {
  double mean_nees = 0, rms_error_m = 0;
};

Result monte_carlo(const EstimatorConfig& cfg, int batch = 1) {
  Result r;
  for (int seed = 0; seed < kSeeds; ++seed) {
    const test::World w = test::make_world(test::Seabed::kRough, 1000 + seed);
    const test::SensorSim s = test::dvl();
    const test::RunSpec spec = test::monte_carlo_run(seed, cfg.prior_std_m);
    EstimatorConfig c = cfg;
    c.seed = static_cast<std::uint64_t>(seed);
    c.batch_pings = batch;
    TerrainNavigator nav(c, w.dtm_map);
    std::optional<Fix> f;
    for (const test::Sample& smp : test::simulate_run(w, s, spec, 500 + seed)) {
      if (auto x = nav.process(smp.nav, smp.bat, s.model)) f = x;
    }
    r.mean_nees += test::nees(f->estimate.delta_NE_m, f->estimate.cov_NE_m2, spec.nav_error_NE_m) / kSeeds;
    r.rms_error_m += (f->estimate.delta_NE_m - spec.nav_error_NE_m).squaredNorm() / kSeeds;
  }
  r.rms_error_m = std::sqrt(r.rms_error_m);
  std::printf("[ NEES ] %-16s mean %.2f (95%% band [%.2f, %.2f]), rms error %.2f m\n", cfg.name.c_str(), r.mean_nees,
              kBandLow, kBandHigh, r.rms_error_m);
  return r;
}

TEST(NeesMonteCarlo, PmfWithDecimationIsConsistent) {
  const Result r = monte_carlo(small("pmf2d", Algorithm::kPmf2d));
  EXPECT_GT(r.mean_nees, kBandLow);
  EXPECT_LT(r.mean_nees, kBandHigh);
}

TEST(NeesMonteCarlo, PfWithDecimationIsConsistent) {
  const Result r = monte_carlo(small("pf2d", Algorithm::kPf2d));
  EXPECT_GT(r.mean_nees, kBandLow);
  EXPECT_LT(r.mean_nees, kBandHigh);
}

TEST(NeesMonteCarlo, EveryOtherEstimatorIsReported) {
  for (Algorithm a : {Algorithm::kPmf2dAdaptive, Algorithm::kPmf3d, Algorithm::kPf3d}) {
    const Result r = monte_carlo(small(to_string(a), a));
    EXPECT_TRUE(std::isfinite(r.mean_nees));
  }
  EstimatorConfig t = small("tercom", Algorithm::kTercom);
  t.decimation = {};
  const Result r = monte_carlo(t, 20);
  EXPECT_TRUE(std::isfinite(r.mean_nees));
  EstimatorConfig u = small("pmf2d_undecimated", Algorithm::kPmf2d);
  u.decimation = {};
  const Result ru = monte_carlo(u);
  EXPECT_TRUE(std::isfinite(ru.mean_nees));
}

}  // namespace
}  // namespace terrlab::nav
