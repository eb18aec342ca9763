/// TERCOM: the two covariance variants agree with the PMF's covariance where their assumptions
/// hold (uniform prior over the window, uncorrelated Gaussian beams, no drift, a large batch).
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <gtest/gtest.h>

#include "terrain_nav/pmf_2d.h"
#include "terrain_nav/tercom.h"
#include "terrain_nav/terrain_navigator.h"
#include "tests/terrain_nav/nav_sim.h"

namespace terrlab::nav {
namespace {

struct Sigmas {
  Eigen::Vector2d pmf, pdf, ml, truth;  ///< north/east 1-sigma; truth: ML theory with the truth's gradients
  Eigen::Vector2d error_pdf, error_pmf;
  double fix_to_pmf_m = 0;  ///< TERCOM's (MAD) fix to the PMF's estimate
};

/// One large batch (6 pings of a 32-beam multibeam) on a 5 m DTM of the 5 m fractal truth with
/// 0.3 m node noise; the three covariances from a uniform prior over a +-15 m window, 0.25 m cells.
Sigmas covariances(std::uint64_t dtm_seed, std::uint64_t sim_seed) {
  const test::World w = test::make_world(test::Seabed::kRough, dtm_seed, 5.0, 0.3, 0.0);
  const test::SensorSim s = test::multibeam(32);
  test::RunSpec spec;
  spec.pings = 6;
  spec.nav_error_NE_m = Eigen::Vector2d(3.0, -2.0);
  const std::vector<test::Sample> samples = test::simulate_run(w, s, spec, sim_seed);
  BatchProcessor batch(6);
  std::optional<Meas> meas;
  for (const test::Sample& smp : samples) meas = batch.add(fuse_meas(smp.nav, smp.bat, s.model));
  EXPECT_TRUE(meas.has_value());

  EstimatorConfig c;
  c.name = "t";
  c.prior_std_m = 5.0;
  c.half_width_m = 15.0;
  c.cells = 121;  // 0.25 m cells
  c.map_lookup = MapLookup::kExact;
  auto run = [&](Algorithm a, TercomCovariance tc) {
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
  auto sig = [](const Estimate& e) { return Eigen::Vector2d(std::sqrt(e.cov_NE_m2(0, 0)), std::sqrt(e.cov_NE_m2(1, 1))); };
  Sigmas r;
  const Estimate pm = run(Algorithm::kPmf2d, TercomCovariance::kPdf);
  r.pmf = sig(pm);
  r.error_pmf = pm.delta_NE_m - spec.nav_error_NE_m;
  const Estimate pdf = run(Algorithm::kTercom, TercomCovariance::kPdf);
  r.pdf = sig(pdf);
  r.error_pdf = pdf.delta_NE_m - spec.nav_error_NE_m;
  r.fix_to_pmf_m = (pdf.delta_NE_m - pm.delta_NE_m).norm();
  r.ml = sig(run(Algorithm::kTercom, TercomCovariance::kMlTheory));
  // The reference the ML theory estimates: the Fisher information with the TRUE terrain's gradients
  // at the true footprints, and the filters' own beam variances.
  const terrain::NorthEast centre = w.dtm_map->frame().to_local({meas->lat_rad, meas->lon_rad});
  BeamSoA beams = make_beams(*meas, 0.0);
  terrain::OffsetGrid cells{-15.0, -15.0, 0.25, 0.25, 121, 121};
  add_cell_extent_variance(*w.dtm_map, centre, cells, beams);
  Eigen::Matrix2d info = Eigen::Matrix2d::Identity() * 3.0 / (15.0 * 15.0);
  for (std::size_t b = 0; b < beams.size(); ++b) {
    const terrain::NorthEast p{centre.north_m + spec.nav_error_NE_m.x() + beams.north_m[b],
                               centre.east_m + spec.nav_error_NE_m.y() + beams.east_m[b]};
    const terrain::MapSample t = w.truth_map->query(p), d = w.dtm_map->query(p);
    const Eigen::Vector2d g(t.ddepth_dnorth, t.ddepth_deast);
    info += g * g.transpose() / (beams.var_m2[b] + d.std_m * d.std_m);
  }
  const Eigen::Matrix2d P = info.inverse();
  r.truth = Eigen::Vector2d(std::sqrt(P(0, 0)), std::sqrt(P(1, 1)));
  std::printf("dtm %llu sim %llu: sigma N/E  PMF %.3f/%.3f  TERCOM-PDF %.3f/%.3f  TERCOM-ML %.3f/%.3f  truth-gradient theory %.3f/%.3f m; error PMF %.2f TERCOM %.2f m, fix to PMF %.2f m\n",
              static_cast<unsigned long long>(dtm_seed), static_cast<unsigned long long>(sim_seed), r.pmf.x(), r.pmf.y(),
              r.pdf.x(), r.pdf.y(), r.ml.x(), r.ml.y(), r.truth.x(), r.truth.y(), r.error_pmf.norm(), r.error_pdf.norm(), r.fix_to_pmf_m);
  return r;
}

TEST(Tercom, CovarianceVariantsAgreeWithThePmf) {
  // Where their assumptions hold (uniform prior, Gaussian uncorrelated beams, no drift, a large
  // batch on well-conditioned terrain) both variants are within 30% of the PMF's sigma per axis.
  // ML theory: on every realisation. Surface as a PDF: its covariance is about TERCOM's own (MAD)
  // fix, the ML of that PDF only when the fix is at the PDF's peak; where the unweighted MAD fix
  // lies off the likelihood's peak (outside the PMF's 1-sigma radius) the variant reports the larger
  // mean squared error about its fix, by design, and is not compared.
  int pdf_compared = 0;
  Eigen::Vector2d ml_over_truth = Eigen::Vector2d::Zero();
  constexpr int kRealisations = 4;
  for (std::uint64_t k = 0; k < kRealisations; ++k) {
    const Sigmas r = covariances(5 + k, 3 + k);
    const bool fix_at_peak = r.fix_to_pmf_m < r.pmf.norm();  // inside the PMF's 1-sigma radius
    pdf_compared += fix_at_peak ? 1 : 0;
    for (int i = 0; i < 2; ++i) {
      EXPECT_NEAR(r.ml(i) / r.pmf(i), 1.0, 0.30) << "ML theory, realisation " << k << " axis " << i;
      if (fix_at_peak) {
        EXPECT_NEAR(r.pdf(i) / r.pmf(i), 1.0, 0.30) << "surface PDF, realisation " << k << " axis " << i;
      }
    }
    ml_over_truth += r.ml.cwiseQuotient(r.truth) / kRealisations;
  }
  EXPECT_GE(pdf_compared, 1);
  // On average the ML theory from the noisy DTM (gradient noise removed) estimates the Fisher
  // information of the true terrain; without the removal it was 0.45-0.65x.
  EXPECT_NEAR(ml_over_truth.x(), 1.0, 0.25);
  EXPECT_NEAR(ml_over_truth.y(), 1.0, 0.25);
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

// ---- Issue 15: the search window on the navigation, gated by its covariance; batches not starved ----

/// One 6-ping batch of a 32-beam multibeam with the navigation `delta` off the truth, at start `start`.
Meas batch_with_error(const test::World& w, const test::SensorSim& s, const Eigen::Vector2d& delta,
                      const Eigen::Vector2d& start, std::uint64_t seed) {
  test::RunSpec spec;
  spec.pings = 6;
  spec.start_NE_m = start;
  spec.nav_error_NE_m = delta;
  BatchProcessor batch(6);
  std::optional<Meas> meas;
  for (const test::Sample& smp : test::simulate_run(w, s, spec, seed)) meas = batch.add(fuse_meas(smp.nav, smp.bat, s.model));
  return *meas;
}

EstimatorConfig gated_tercom() {
  EstimatorConfig c;
  c.name = "t";
  c.algorithm = Algorithm::kTercom;
  c.prior_std_m = 30;
  c.half_width_m = 100;
  c.cells = 101;  // 2 m cells at the full window
  return c;
}

TEST(Tercom, WindowHalfWidthIsAGateOnTheNavigationCovariance) {
  const EstimatorConfig c = gated_tercom();  // gate_k 4, floor 30 m, cap 100 m
  std::unique_ptr<Estimator> e = make_estimator(c);
  auto& t = dynamic_cast<Tercom&>(*e);
  EXPECT_DOUBLE_EQ(t.window_half_width_m(), 100.0);  // no navigation covariance yet: the whole window
  t.set_navigation_covariance(Eigen::Matrix2d::Identity() * 400.0);
  EXPECT_NEAR(t.window_half_width_m(), 80.0, 1e-9);  // 4 x 20 m
  t.set_navigation_covariance(Eigen::Vector2d(25.0, 400.0).asDiagonal());
  EXPECT_NEAR(t.window_half_width_m(), 80.0, 1e-9);  // the largest sigma
  Eigen::Matrix2d rotated;
  rotated << 212.5, 187.5, 187.5, 212.5;  // eigenvalues 400 and 25
  t.set_navigation_covariance(rotated);
  EXPECT_NEAR(t.window_half_width_m(), 80.0, 1e-9);
  t.set_navigation_covariance(Eigen::Matrix2d::Identity() * 1.0);
  EXPECT_DOUBLE_EQ(t.window_half_width_m(), 30.0);  // an overconfident navigation: the floor
  t.set_navigation_covariance(Eigen::Matrix2d::Identity() * 1e4);
  EXPECT_DOUBLE_EQ(t.window_half_width_m(), 100.0);  // capped by grid.half_width_m
}

TEST(Tercom, WindowIsCentredOnTheNavigationEvenAfterAFalseFix) {
  const test::World w = test::make_world(test::Seabed::kRough, 7);
  const test::SensorSim s = test::multibeam(32);
  std::unique_ptr<Estimator> e = make_estimator(gated_tercom());
  auto& t = dynamic_cast<Tercom&>(*e);
  e->reset(Prior{Eigen::Vector2d::Zero(), Eigen::Matrix2d::Identity() * 900.0, 1.0});
  // A fix 90 m north of the navigation (false for the next batch: the navigation was corrected since).
  ASSERT_TRUE(e->update(batch_with_error(w, s, {90.0, 0.0}, {-300.0, -300.0}, 1), *w.dtm_map).applied);
  EXPECT_LT((e->estimate().delta_NE_m - Eigen::Vector2d(90.0, 0.0)).norm(), 3.0);
  // The next batch: the truth 60 m south of the navigation, which claims 20 m. A window about the last
  // fix (+-100 m about 90 m north) does not even hold the truth; about the navigation (+-80 m) it does.
  t.set_navigation_covariance(Eigen::Matrix2d::Identity() * 400.0);
  ASSERT_TRUE(e->update(batch_with_error(w, s, {-60.0, 0.0}, {-250.0, -250.0}, 2), *w.dtm_map).applied);
  EXPECT_DOUBLE_EQ(t.surface_cells().north0_m, -80.0);
  EXPECT_DOUBLE_EQ(t.surface_cells().east0_m, -80.0);
  EXPECT_NEAR(t.surface_cells().north0_m + (t.surface_cells().n_north - 1) * t.surface_cells().dnorth_m, 80.0, 1e-9);
  EXPECT_LT((e->estimate().delta_NE_m - Eigen::Vector2d(-60.0, 0.0)).norm(), 3.0);
  // A navigation jump moves the fix with the navigation error, never the window: the next batch gives
  // exactly what a TERCOM that never saw the earlier batches gives.
  e->navigation_jump(Eigen::Vector2d(10.0, 0.0));
  const Meas third = batch_with_error(w, s, {5.0, 5.0}, {-200.0, -200.0}, 3);
  ASSERT_TRUE(e->update(third, *w.dtm_map).applied);
  EXPECT_DOUBLE_EQ(t.surface_cells().north0_m, -80.0);
  std::unique_ptr<Estimator> fresh = make_estimator(gated_tercom());
  fresh->reset(Prior{Eigen::Vector2d::Zero(), Eigen::Matrix2d::Identity() * 900.0, 1.0});
  fresh->set_navigation_covariance(Eigen::Matrix2d::Identity() * 400.0);
  ASSERT_TRUE(fresh->update(third, *w.dtm_map).applied);
  EXPECT_EQ(e->estimate().delta_NE_m, fresh->estimate().delta_NE_m);
  EXPECT_EQ(e->estimate().cov_NE_m2, fresh->estimate().cov_NE_m2);
}

TEST(Tercom, DecimationMemoryDoesNotReachIntoThePreviousBatch) {
  // A slow vehicle (0.2 m/s) and a spatial memory far longer than a batch (1000 s, 10 m): every batch
  // covers the footprints of the one before. Each batch must still keep as many beams as the first (with
  // the memory reaching back, the second and later batches kept none and gave no fix).
  const test::World w = test::make_world(test::Seabed::kRough, 8);
  const test::SensorSim s = test::multibeam(32);
  test::RunSpec spec;
  spec.pings = 40;
  spec.speed_mps = 0.2;
  spec.nav_error_NE_m = Eigen::Vector2d(12.0, -9.0);
  EstimatorConfig c = gated_tercom();
  c.batch_pings = 10;
  c.decimation = {0.0, 10.0, 1000.0};
  TerrainNavigator nav(c, w.dtm_map);
  std::vector<std::size_t> beams;
  for (const test::Sample& smp : test::simulate_run(w, s, spec, 9)) {
    if (auto f = nav.process(smp.nav, smp.bat, s.model); f && f->updated) beams.push_back(f->estimate.beams_used);
  }
  ASSERT_EQ(beams.size(), 4U);
  EXPECT_GT(beams[0], 8U);
  for (std::size_t b : beams) EXPECT_GE(b * 10, beams[0] * 8) << b << " beams against " << beams[0];
  ASSERT_EQ(nav.beams_used_by_sensor().size(), 1U);
  EXPECT_EQ(nav.beams_used_by_sensor()[0].first, "sim");
}

TEST(Tercom, BatchesByDistanceRun) {
  const test::World w = test::make_world(test::Seabed::kRough, 9);
  const test::SensorSim s = test::multibeam(32);
  test::RunSpec spec;
  spec.pings = 60;  // 2 m/s at 1 Hz: 118 m
  EstimatorConfig c = gated_tercom();
  c.batch_distance_m = 30.0;
  TerrainNavigator nav(c, w.dtm_map);
  std::vector<int> pings;
  for (const test::Sample& smp : test::simulate_run(w, s, spec, 10)) {
    if (auto f = nav.process(smp.nav, smp.bat, s.model); f && f->updated) {
      pings.push_back(1);
      EXPECT_LT((f->estimate.delta_NE_m - spec.nav_error_NE_m).norm(), 3.0);
    }
  }
  EXPECT_EQ(pings.size(), 3U);  // 16 pings (30 m) a batch: 3 of 60 pings
}

}  // namespace
}  // namespace terrlab::nav
