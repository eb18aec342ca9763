/// TERCOM: the two covariance variants agree with the PMF's covariance where their assumptions
/// hold (uniform prior over the window, uncorrelated Gaussian beams, no drift, a large batch).
#include <cmath>

#include <gtest/gtest.h>

#include "terrain_nav/pmf_2d.h"
#include "terrain_nav/tercom.h"
#include "terrain_nav/terrain_navigator.h"
#include "tests/terrain_nav/nav_sim.h"

namespace terrlab::nav {
namespace {

TEST(Tercom, CovarianceVariantsAgreeWithThePmf) {
  // Smooth-ish terrain sampled finely, a large batch: the ML is unimodal and close to Gaussian.
  const test::World w = test::make_world(test::Seabed::kRough, 5, 5.0, 0.3, 0.0);
  const test::SensorSim s = test::multibeam(32);
  test::RunSpec spec;
  spec.pings = 6;
  spec.nav_error_NE_m = Eigen::Vector2d(3.0, -2.0);
  const std::vector<test::Sample> samples = test::simulate_run(w, s, spec, 3);
  BatchProcessor batch(6);
  std::optional<Meas> meas;
  for (const test::Sample& smp : samples) meas = batch.add(fuse_meas(smp.nav, smp.bat, s.model));
  ASSERT_TRUE(meas.has_value());

  EstimatorConfig c;
  c.name = "t";
  c.prior_std_m = 5.0;
  c.half_width_m = 15.0;
  c.cells = 121;  // 0.25 m cells
  c.map_lookup = MapLookup::kExact;
  auto covariance = [&](Algorithm a, TercomCovariance tc) {
    EstimatorConfig k = c;
    k.algorithm = a;
    k.tercom_covariance = tc;
    std::unique_ptr<Estimator> e = make_estimator(k);
    e->reset(Prior{Eigen::Vector2d::Zero(), Eigen::Matrix2d::Identity() * 25.0, 1.0});
    if (a == Algorithm::kPmf2d) {
      auto& pmf = dynamic_cast<Pmf2d&>(*e);
      const_cast<PointMassGrid&>(pmf.grid()).set_uniform();
    }
    EXPECT_TRUE(e->update(*meas, *w.dtm_map).applied);
    return e->estimate();
  };
  const Estimate pmf = covariance(Algorithm::kPmf2d, TercomCovariance::kPdf);
  const Estimate pdf = covariance(Algorithm::kTercom, TercomCovariance::kPdf);
  const Estimate ml = covariance(Algorithm::kTercom, TercomCovariance::kMlTheory);
  std::printf("PMF sigma %.3f/%.3f  TERCOM-PDF %.3f/%.3f  TERCOM-ML %.3f/%.3f m (north/east)\n", std::sqrt(pmf.cov_NE_m2(0, 0)),
              std::sqrt(pmf.cov_NE_m2(1, 1)), std::sqrt(pdf.cov_NE_m2(0, 0)), std::sqrt(pdf.cov_NE_m2(1, 1)),
              std::sqrt(ml.cov_NE_m2(0, 0)), std::sqrt(ml.cov_NE_m2(1, 1)));
  for (int i = 0; i < 2; ++i) {
    const double sp = std::sqrt(pmf.cov_NE_m2(i, i));
    EXPECT_NEAR(std::sqrt(pdf.cov_NE_m2(i, i)), sp, 0.25 * sp + 0.05);
    // The ML theory counts the DTM node-noise gradients as information: optimistic (0.48x in
    // sigma east here), so only bounded.
    EXPECT_GT(std::sqrt(ml.cov_NE_m2(i, i)), 0.4 * sp);
    EXPECT_LT(std::sqrt(ml.cov_NE_m2(i, i)), 1.2 * sp);
  }
  EXPECT_LT((pdf.delta_NE_m - spec.nav_error_NE_m).norm(), 1.0);
}

TEST(Tercom, MadAndMsdFindTheSameMinimumOnCleanData) {
  const test::World w = test::make_world(test::Seabed::kRough, 6);
  const test::SensorSim s = test::multibeam(32);
  test::RunSpec spec;
  spec.pings = 5;
  for (TercomMetric m : {TercomMetric::kMad, TercomMetric::kMsd}) {
    EstimatorConfig c;
    c.name = "t";
    c.algorithm = Algorithm::kTercom;
    c.tercom_metric = m;
    c.half_width_m = 320;
    c.cells = 161;
    c.batch_pings = 5;
    TerrainNavigator nav(c, w.dtm_map);
    std::optional<Fix> f;
    for (const test::Sample& smp : test::simulate_run(w, s, spec, 4)) {
      if (auto x = nav.process(smp.nav, smp.bat, s.model)) f = x;
    }
    ASSERT_TRUE(f.has_value());
    EXPECT_LT((f->estimate.delta_NE_m - spec.nav_error_NE_m).norm(), 3.0);
    const auto& t = dynamic_cast<const Tercom&>(nav.estimator());
    EXPECT_EQ(t.correlation().size(), t.surface_cells().size());
  }
}

}  // namespace
}  // namespace terrlab::nav
