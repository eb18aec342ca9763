/// Contract over every estimator (STYLE.md §4): one parameterised suite, the same synthetic
/// truth, DTM and pings for all; only the configuration differs.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "common/terrain/make_map.h"
#include "terrain_nav/estimator.h"
#include "terrain_nav/terrain_navigator.h"
#include "tests/terrain_nav/nav_sim.h"

namespace terrlab::nav {
namespace {

using test::Seabed;

struct Case {
  std::string label;
  EstimatorConfig config;
  int dvl_batch = 1;  ///< TERCOM needs a profile: pings a batch with the 4-beam DVL
  int mbe_batch = 1;  ///< and more than one across-track line with the multibeam
  bool three_d() const { return config.algorithm == Algorithm::kPmf3d || config.algorithm == Algorithm::kPf3d; }
  bool grid() const { return config.algorithm != Algorithm::kPf2d && config.algorithm != Algorithm::kPf3d; }
};

EstimatorConfig base(const std::string& name, Algorithm a) {
  EstimatorConfig c;
  c.name = name;
  c.algorithm = a;
  c.seed = 42;
  c.prior_std_m = 100.0;
  c.half_width_m = 320.0;
  c.cells = 161;
  c.depth_cells = 17;
  c.depth_half_width_m = 8.0;
  c.particles = 5000;
  c.drift_std_m_per_sqrt_s = 0.05;
  return c;
}

std::vector<Case> cases() {
  std::vector<Case> v;
  v.push_back({"pmf2d", base("pmf2d", Algorithm::kPmf2d)});
  Case heavy{"pmf2d_student_t_ml_fft", base("pmf2d_t", Algorithm::kPmf2d)};
  heavy.config.pdf = MeasurementPdf::kStudentT;
  heavy.config.estimate = PointEstimate::kMl;
  heavy.config.convolution = DriftConvolution::kFft;
  v.push_back(heavy);
  v.push_back({"pmf2d_adaptive", base("pmf2d_adaptive", Algorithm::kPmf2dAdaptive)});
  v.push_back({"pmf3d", base("pmf3d", Algorithm::kPmf3d)});
  Case t{"tercom_mad_pdf", base("tercom", Algorithm::kTercom), 20, 4};
  v.push_back(t);
  Case t2{"tercom_msd_ml_theory", base("tercom2", Algorithm::kTercom), 20, 4};
  t2.config.tercom_metric = TercomMetric::kMsd;
  t2.config.tercom_covariance = TercomCovariance::kMlTheory;
  v.push_back(t2);
  v.push_back({"pf2d", base("pf2d", Algorithm::kPf2d)});
  Case p3{"pf3d", base("pf3d", Algorithm::kPf3d)};
  p3.config.particles = 10000;
  v.push_back(p3);
  return v;
}

struct RunResult {
  Fix last;
  bool any_fix = false;
  double error_m = 1e9;
  bool overconfident_false_fix = false;  ///< some fix with 1-sigma < 5 m and error > 20 m
  Counters counters;
};

RunResult run(const Case& c, const test::World& w, const test::SensorSim& s, const test::RunSpec& spec,
              EstimatorConfig cfg, std::uint64_t seed = 1) {
  TerrainNavigator nav(cfg, w.dtm_map);
  RunResult r;
  for (const test::Sample& smp : test::simulate_run(w, s, spec, seed)) {
    const std::optional<Fix> f = nav.process(smp.nav, smp.bat, s.model);
    if (!f) continue;
    r.any_fix = true;
    r.last = *f;
    const double err = (f->estimate.delta_NE_m - smp.true_delta_NE_m).norm();
    const double sigma = std::sqrt(f->estimate.cov_NE_m2.eigenvalues().real().maxCoeff());
    if (f->updated && sigma < 5.0 && err > 20.0) r.overconfident_false_fix = true;
    r.error_m = err;
  }
  (void)c;
  r.counters = nav.counters();
  return r;
}

void PrintTo(const Case& c, std::ostream* os) { *os << c.label; }

class EstimatorContract : public ::testing::TestWithParam<Case> {
 protected:
  static const test::World& rough() {
    static const test::World w = test::make_world(Seabed::kRough, 11);
    return w;
  }
  static const test::World& flat() {
    static const test::World w = test::make_world(Seabed::kFlat, 11);
    return w;
  }
  EstimatorConfig dvl_config() const {
    EstimatorConfig c = GetParam().config;
    c.batch_pings = GetParam().dvl_batch;
    return c;
  }
};

TEST_P(EstimatorContract, ConvergesFrom100mPriorWithDvl) {
  test::RunSpec spec;
  spec.pings = 100;
  const RunResult r = run(GetParam(), rough(), test::dvl(), spec, dvl_config());
  ASSERT_TRUE(r.any_fix);
  const double sigma = std::sqrt(r.last.estimate.cov_NE_m2.eigenvalues().real().maxCoeff());
  std::printf("[ dvl ] %-22s error %.2f m, 1-sigma %.2f m, status %s\n", GetParam().label.c_str(), r.error_m, sigma,
              to_string(r.last.estimate.status));
  EXPECT_LT(r.error_m, 10.0);
  EXPECT_LT(sigma, 15.0);
  EXPECT_EQ(r.last.estimate.status, FixStatus::kConverged);
}

TEST_P(EstimatorContract, ConvergesFrom100mPriorWithMultibeam) {
  test::RunSpec spec;
  spec.pings = 12;
  EstimatorConfig cfg = GetParam().config;
  cfg.batch_pings = GetParam().mbe_batch;
  const RunResult r = run(GetParam(), rough(), test::multibeam(64), spec, cfg);
  ASSERT_TRUE(r.any_fix);
  const double sigma = std::sqrt(r.last.estimate.cov_NE_m2.eigenvalues().real().maxCoeff());
  std::printf("[ mbe ] %-22s error %.2f m, 1-sigma %.2f m, status %s\n", GetParam().label.c_str(), r.error_m, sigma,
              to_string(r.last.estimate.status));
  EXPECT_LT(r.error_m, 6.0);
  EXPECT_EQ(r.last.estimate.status, FixStatus::kConverged);
}

TEST_P(EstimatorContract, WeightsAndDensityAreNormalised) {
  test::RunSpec spec;
  spec.pings = 20;
  EstimatorConfig cfg = dvl_config();
  TerrainNavigator nav(cfg, rough().dtm_map);
  const test::SensorSim s = test::dvl();
  for (const test::Sample& smp : test::simulate_run(rough(), s, spec, 2)) {
    nav.process(smp.nav, smp.bat, s.model);
    const Snapshot snap = nav.estimator().snapshot();
    double sum = 0;
    if (snap.is_grid) {
      for (float d : snap.density) sum += d * snap.cells.dnorth_m * snap.cells.deast_m;
      EXPECT_EQ(snap.density.size(), static_cast<std::size_t>(snap.cells.n_north * snap.cells.n_east));
    } else {
      for (float w : snap.weight) sum += w;
      EXPECT_EQ(snap.weight.size(), snap.north_m.size());
    }
    ASSERT_NEAR(sum, 1.0, 1e-4);
  }
}

TEST_P(EstimatorContract, RelativeModeIsImmuneToAConstantDepthBias) {
  test::RunSpec spec;
  spec.pings = 12;
  spec.nav_depth_error_m = 6.0;
  EstimatorConfig rel = GetParam().config, abs = GetParam().config;
  rel.batch_pings = abs.batch_pings = GetParam().mbe_batch;
  rel.profile = ProfileMode::kRelativeMean;
  const RunResult rr = run(GetParam(), rough(), test::multibeam(64), spec, rel);
  const RunResult ra = run(GetParam(), rough(), test::multibeam(64), spec, abs);
  std::printf("[ bias 6 m ] %-22s relative error %.2f m, absolute error %.2f m (status %s)\n", GetParam().label.c_str(),
              rr.error_m, ra.error_m, to_string(ra.last.estimate.status));
  EXPECT_LT(rr.error_m, 6.0);
  if (!GetParam().three_d()) {
    // A 2D filter in absolute mode has no way to explain 6 m: it is pulled off or declares divergence.
    EXPECT_TRUE(ra.error_m > 3.0 * rr.error_m + 5.0 || ra.last.estimate.status == FixStatus::kDiverged);
  } else {
    EXPECT_LT(ra.error_m, 6.0);  // the depth state absorbs the bias
  }
}

TEST_P(EstimatorContract, DepthBiasEstimateRecoversAnInjectedBias) {
  test::RunSpec spec;
  spec.pings = 12;
  spec.nav_depth_error_m = 3.0;
  EstimatorConfig cfg = GetParam().config;
  cfg.batch_pings = GetParam().mbe_batch;
  if (!GetParam().three_d()) cfg.profile = ProfileMode::kRelativeMean;
  const RunResult r = run(GetParam(), rough(), test::multibeam(64), spec, cfg);
  std::printf("[ bias 3 m ] %-22s estimate %.3f +- %.3f m, fix depth %.2f m\n", GetParam().label.c_str(),
              r.last.estimate.depth_bias_m, r.last.estimate.depth_bias_std_m, r.last.depth_m);
  EXPECT_NEAR(r.last.estimate.depth_bias_m, 3.0, 0.5);
  EXPECT_GT(r.last.estimate.depth_bias_std_m, 0.0);
  if (GetParam().three_d()) {
    EXPECT_NEAR(r.last.depth_m, spec.depth_m, 0.5);  // vehicle depth corrected
  }
}

TEST_P(EstimatorContract, NoOverconfidentFalseFixOnAFlatPlain) {
  test::RunSpec spec;
  spec.pings = 60;
  const RunResult r = run(GetParam(), flat(), test::dvl(), spec, dvl_config());
  const double sigma = std::sqrt(r.last.estimate.cov_NE_m2.eigenvalues().real().maxCoeff());
  std::printf("[ flat ] %-22s error %.1f m, 1-sigma %.1f m\n", GetParam().label.c_str(), r.error_m, sigma);
  EXPECT_FALSE(r.overconfident_false_fix);
  EXPECT_NE(r.last.estimate.status, FixStatus::kConverged);
}

TEST_P(EstimatorContract, BadInputIsSkippedCountedAndSurvived) {
  test::RunSpec spec;
  spec.pings = 100;
  EstimatorConfig cfg = dvl_config();
  TerrainNavigator nav(cfg, rough().dtm_map);
  const test::SensorSim s = test::dvl();
  std::vector<test::Sample> run_samples = test::simulate_run(rough(), s, spec, 1);
  std::optional<Fix> last;
  std::size_t injected_nan = 0, injected_invalid = 0, injected_old = 0, injected_off = 0;
  for (std::size_t k = 0; k < run_samples.size(); ++k) {
    test::Sample smp = run_samples[k];
    if (k % 17 == 5) {  // all beams invalid
      for (BatBeam& b : smp.bat.beams) b.valid = false;
      ++injected_invalid;
    } else if (k % 17 == 9) {  // NaN in Nav
      smp.nav.attitude.pitch = std::nan("");
      ++injected_nan;
    } else if (k % 17 == 13 && k > 0) {  // the same sensor's ping again at the previous stamp, or older
      smp.nav.stamp_ns = smp.bat.stamp_ns = run_samples[k - 1].bat.stamp_ns - (k % 2 ? 0 : 500);
      ++injected_old;
    } else if (k % 17 == 15) {  // another sensor at the same stamp is fine
      test::Sample other = smp;
      other.bat.sensor = "other";
      nav.process(smp.nav, smp.bat, s.model);
      smp = other;
    }
    const std::optional<Fix> f = nav.process(smp.nav, smp.bat, s.model);
    if (f) last = f;
    if (f && k >= 40 && injected_off == 0) {  // right after a batch: a whole batch far off the map
      test::Sample off = run_samples[k];
      const terrain::GeoPoint g = rough().dtm_map->frame().to_geodetic({20000.0, 20000.0});
      off.nav.lat_rad = g.lat_rad;
      off.nav.lon_rad = g.lon_rad;
      ++injected_off;
      for (int i = 0; i < cfg.batch_pings; ++i) {
        off.nav.stamp_ns = off.bat.stamp_ns = smp.bat.stamp_ns + 1 + i;
        if (auto fo = nav.process(off.nav, off.bat, s.model)) {
          EXPECT_FALSE(fo->updated);
          EXPECT_EQ(fo->estimate.status, FixStatus::kNoCoverage);
        }
      }
      run_samples[k + 1].nav.stamp_ns += 1000;  // stays after the off-map pings
      run_samples[k + 1].bat.stamp_ns += 1000;
    }
  }
  const Counters c = nav.counters();
  EXPECT_EQ(c.skipped_no_valid_beams, injected_invalid);
  EXPECT_EQ(c.skipped_bad_nav, injected_nan);
  EXPECT_EQ(c.skipped_out_of_order, injected_old);
  EXPECT_EQ(c.skipped_off_map, injected_off);
  ASSERT_TRUE(last.has_value());
  const double err = (last->estimate.delta_NE_m - spec.nav_error_NE_m).norm();
  EXPECT_LT(err, 10.0) << "the filter keeps running after bad input";
}

TEST_P(EstimatorContract, BeamsOverDtmHolesAreSkippedCountedAndNeverFused) {
  // Two 30 m holes in the DTM (land, survey gaps): one on the true track, one on the navigated one.
  const test::World& w = rough();
  auto holed = std::make_shared<terrain::Grid>(*w.dtm);
  for (int r = 0; r < holed->rows(); ++r) {
    for (int c = 0; c < holed->cols(); ++c) {
      const terrain::NorthEast p = holed->node_position(r, c);
      if (std::hypot(p.north_m + 230.0, p.east_m + 230.0) < 30.0 || std::hypot(p.north_m + 290.0, p.east_m + 160.0) < 30.0) {
        holed->set_depth_m(r, c, terrain::Grid::kNoData);
      }
    }
  }
  test::World h = w;
  h.dtm = holed;
  h.dtm_map = terrain::make_map(holed, terrain::Interpolation::kBilinear, terrain::MapErrorModel{0.0, 0.0});
  test::RunSpec spec;
  spec.pings = 100;
  const RunResult r = run(GetParam(), h, test::dvl(), spec, dvl_config());
  ASSERT_TRUE(r.any_fix);
  std::printf("[holes] %-22s error %.2f m, %zu beams in DTM holes, %zu updates\n", GetParam().label.c_str(), r.error_m,
              r.counters.beams_in_dtm_holes, r.counters.updates);
  EXPECT_GT(r.counters.beams_in_dtm_holes, 0U);
  EXPECT_TRUE(r.last.estimate.delta_NE_m.allFinite());
  EXPECT_TRUE(r.last.estimate.cov_NE_m2.allFinite());
  EXPECT_LT(r.error_m, 15.0);
  // Without holes nothing is counted.
  EXPECT_EQ(run(GetParam(), w, test::dvl(), spec, dvl_config()).counters.beams_in_dtm_holes, 0U);
}

TEST_P(EstimatorContract, BeamsOffTheDtmEdgeAreSkippedAndCounted) {
  // The track runs off the DTM's north-east corner (the map ends at 1500 m): beams off the edge are
  // skipped like beams in holes and counted apart; nothing is read there.
  test::RunSpec spec;
  spec.start_NE_m = {1400.0, 1400.0};  // 141 m north and east in 100 pings: the last ~30 off the map
  spec.nav_error_NE_m = {20.0, 20.0};
  spec.pings = 100;
  const RunResult r = run(GetParam(), rough(), test::dvl(), spec, dvl_config());
  ASSERT_TRUE(r.any_fix);
  std::printf("[edge] %-22s %zu beams off the DTM, %zu in holes, %zu updates, %zu skipped off map\n",
              GetParam().label.c_str(), r.counters.beams_off_dtm, r.counters.beams_in_dtm_holes, r.counters.updates,
              r.counters.skipped_off_map);
  EXPECT_GT(r.counters.beams_off_dtm, 0U);
  EXPECT_EQ(r.counters.beams_in_dtm_holes, 0U);
  EXPECT_TRUE(r.last.estimate.delta_NE_m.allFinite());
  EXPECT_TRUE(r.last.estimate.cov_NE_m2.allFinite());
  // Inside the map nothing is counted.
  EXPECT_EQ(run(GetParam(), rough(), test::dvl(), test::RunSpec{}, dvl_config()).counters.beams_off_dtm, 0U);
}

TEST_P(EstimatorContract, FollowsANavigationJump) {
  // Midway the INS takes a fix and its solution jumps by J: later Nav is p_nav + J, so the true
  // error becomes delta - J; the engine is told and the belief must follow.
  test::RunSpec spec;
  spec.pings = 100;
  EstimatorConfig cfg = dvl_config();
  TerrainNavigator nav(cfg, rough().dtm_map);
  const test::SensorSim s = test::dvl();
  const Eigen::Vector2d jump(30.0, -20.0);
  const terrain::LocalFrame& frame = rough().dtm_map->frame();
  std::optional<Fix> last;
  int k = 0;
  for (test::Sample smp : test::simulate_run(rough(), s, spec, 1)) {
    if (k == 55) nav.navigation_jump(jump);
    if (k >= 55) {
      const terrain::NorthEast p = frame.to_local({smp.nav.lat_rad, smp.nav.lon_rad});
      const terrain::GeoPoint g = frame.to_geodetic({p.north_m + jump.x(), p.east_m + jump.y()});
      smp.nav.lat_rad = g.lat_rad;
      smp.nav.lon_rad = g.lon_rad;
    }
    if (auto f = nav.process(smp.nav, smp.bat, s.model)) last = f;
    ++k;
  }
  ASSERT_TRUE(last.has_value());
  EXPECT_LT((last->estimate.delta_NE_m - (spec.nav_error_NE_m - jump)).norm(), 10.0);
  EXPECT_EQ(last->estimate.status, FixStatus::kConverged);
}

TEST_P(EstimatorContract, LostFilterReinitialisesFromTheNavigation) {
  if (GetParam().config.algorithm == Algorithm::kTercom) GTEST_SKIP() << "TERCOM is memoryless: nothing to restart";
  // A prior 3 m wide about the wrong place (the truth is 92 m off) while the navigation honestly claims
  // 100 m: the fit stays poor until the health check restarts the filter from the navigation's covariance.
  test::RunSpec spec;
  spec.pings = 150;
  EstimatorConfig cfg = dvl_config();
  cfg.prior_std_m = 3.0;
  const RunResult lost_for_good = [&] {
    EstimatorConfig off = cfg;
    off.health_reinitialise = false;
    return run(GetParam(), rough(), test::dvl(), spec, off);
  }();
  const RunResult r = run(GetParam(), rough(), test::dvl(), spec, cfg);
  std::cout << GetParam().label << ": without the health check " << lost_for_good.error_m << " m off; with it "
            << r.error_m << " m after " << r.last.reinitialisations << " restart(s)\n";
  // The full-window PMFs also recover alone (every cell's mass underflows, Bayes restarts from a uniform
  // window); the adaptive PMF and the particle filters stay lost (40-80 m) without the restart.
  if (GetParam().config.algorithm == Algorithm::kPmf2dAdaptive || !GetParam().grid()) {
    EXPECT_GT(lost_for_good.error_m, 30.0) << "precondition: the filter is lost";
  }
  // Where the filter recovers alone before the health window fills (pmf3d with the sensor beam model:
  // 3.8 m), no restart is owed; where it stays lost without the check, the check must restart it.
  if (lost_for_good.error_m > 15.0) {
    EXPECT_GE(r.last.reinitialisations, 1u);
  }
  EXPECT_LT(r.error_m, 15.0);
  EXPECT_EQ(lost_for_good.last.reinitialisations, 0u);
}

TEST_P(EstimatorContract, UnderFeedbackALostFilterRestartsAsWideAsItsFirstPrior) {
  if (GetParam().config.algorithm == Algorithm::kTercom) GTEST_SKIP() << "TERCOM is memoryless: nothing to restart";
  // An INS that takes this filter's posterior claims what the filter claims (2 m here). When the
  // navigation then jumps by 64 m unannounced, the filter is lost; restarting from the navigation's
  // covariance would restart it 2 m wide about the wrong place. It must restart from its first prior.
  test::RunSpec spec;
  spec.pings = 260;
  EstimatorConfig cfg = dvl_config();
  ASSERT_EQ(cfg.aiding_fix, AidingFix::kFeedback) << "the default coupling";
  TerrainNavigator nav(cfg, rough().dtm_map);
  const terrain::LocalFrame& frame = rough().dtm_map->frame();
  const Eigen::Vector2d jump(50.0, 40.0);
  double error_m = 0;
  int k = 0;
  for (test::Sample smp : test::simulate_run(rough(), test::dvl(), spec, 1)) {
    if (k > 0) smp.nav.cov_NE_m2 = Eigen::Matrix2d::Identity() * 4.0;
    if (k >= 100) {
      const terrain::NorthEast p = frame.to_local({smp.nav.lat_rad, smp.nav.lon_rad});
      const terrain::GeoPoint g = frame.to_geodetic({p.north_m + jump.x(), p.east_m + jump.y()});
      smp.nav.lat_rad = g.lat_rad;
      smp.nav.lon_rad = g.lon_rad;
      smp.true_delta_NE_m -= jump;
    }
    if (auto f = nav.process(smp.nav, smp.bat, test::dvl().model)) error_m = (f->estimate.delta_NE_m - smp.true_delta_NE_m).norm();
    ++k;
  }
  std::cout << GetParam().label << ": " << error_m << " m off at the end after " << nav.reinitialisations() << " restart(s)\n";
  EXPECT_GE(nav.reinitialisations(), 1u);
  EXPECT_LT(error_m, 15.0);
}

TEST_P(EstimatorContract, SaysWhatAnAidedInsMayFuse) {
  test::RunSpec spec;
  const RunResult r = run(GetParam(), rough(), test::dvl(), spec, dvl_config());
  ASSERT_TRUE(r.any_fix);
  if (GetParam().config.algorithm == Algorithm::kTercom) {
    EXPECT_EQ(r.last.kind, FixKind::kIndependent);
    EXPECT_FALSE(r.last.increment.has_value());
  } else {
    EXPECT_EQ(r.last.kind, FixKind::kFeedback) << "the default coupling (docs/CLOSED_LOOP.md)";
    EXPECT_FALSE(r.last.increment.has_value()) << "feedback hands over the posterior, not increments";
  }
  const Eigen::Matrix2d P = r.last.cov_NED_m2.topLeftCorner<2, 2>();
  EXPECT_EQ(P(0, 1), P(1, 0)) << "symmetric by construction";
  EXPECT_LT(r.last.mass_outside_main_mode, 0.05) << "converged on rough relief: one mode";
  EXPECT_FALSE(r.last.multimodal);
}

TEST_P(EstimatorContract, PriorWiderThanTheWindowIsAConfigurationError) {
  if (!GetParam().grid()) GTEST_SKIP() << "particle filters have no window";
  EstimatorConfig cfg = GetParam().config;
  auto est = make_estimator(cfg);
  Prior prior;
  prior.cov_NE_m2 = Eigen::Matrix2d::Identity() * std::pow(cfg.half_width_m / 2.0, 2);  // 3 sigma = 1.5 window
  try {
    est->reset(prior);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("exceeds the window half width"), std::string::npos) << e.what();
  }
  cfg.half_width_m = 2.9 * cfg.prior_std_m;
  EXPECT_THROW(make_estimator(cfg), std::invalid_argument);
}

}  // namespace

INSTANTIATE_TEST_SUITE_P(All, EstimatorContract, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& i) { return i.param.label; });

}  // namespace terrlab::nav
