/// The referee's synthetic linear-Gaussian check (issue 13): a track and estimates whose errors are drawn
/// from exactly known covariances, through the same evaluation as a run (errors against truth, per-run
/// summary, ensemble over seeds), no DDS. An honest covariance lands in the ensemble band at about 95 % of
/// the epochs and over chi-square(2) at 0.999 in about 0.1 % of them; halved it is flagged overconfident,
/// doubled conservative. The errors are correlated in time (AR(1), lag-1 0.5) as a filter's are: the
/// ensemble test does not care, a single run's time average would.
#include "scenarios/runner/ensemble_nees.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <Eigen/Cholesky>
#include <nlohmann/json.hpp>

#include "common/core/random_stream.h"
#include "common/core/wgs84.h"
#include "scenarios/runner/evaluation.h"
#include "scenarios/runner/commands/montecarlo_command.h"

namespace terrlab::eval {
namespace {

const geo::GeoPoint kOrigin{0.64, -2.13};
constexpr int kEpochs = 4000;  // 1 s apart
constexpr double kDepth = 50.0;

struct SyntheticRun {
  std::vector<ErrorSample> errors;
};

/// A vehicle going east at 1.5 m/s; the estimate is the truth plus e_k = rho e_{k-1} + sqrt(1-rho^2) L w_k
/// (marginal covariance P = L L^T exactly); it claims claimed_scale * P.
SyntheticRun synthetic_run(uint64_t seed, double claimed_scale) {
  Eigen::Matrix2d P;
  P << 9.0, 3.0, 3.0, 4.0;
  const Eigen::Matrix2d L = P.llt().matrixL();
  constexpr double rho = 0.5;
  RandomStream draws(seed, "test/ensemble_errors");
  std::vector<TruthSample> truth;
  std::vector<EstimateSample> est;
  Eigen::Vector2d e = L * Eigen::Vector2d(draws.normal(), draws.normal());
  for (int k = 0; k < kEpochs; ++k) {
    const auto t_ns = int64_t{k} * 1'000'000'000;
    const auto p = geo::offset(kOrigin, 0.0, 1.5 * k, -kDepth);
    TruthSample s_true;
    s_true.stamp = SimTime(t_ns);
    s_true.lat_rad = p.lat_rad;
    s_true.lon_rad = p.lon_rad;
    s_true.depth_m = kDepth;
    truth.push_back(s_true);
    if (k > 0) e = rho * e + std::sqrt(1 - rho * rho) * (L * Eigen::Vector2d(draws.normal(), draws.normal()));
    const auto q = geo::offset(p, e.x(), e.y(), -kDepth);
    EstimateSample s;
    s.t_ns = t_ns;
    s.lat_rad = q.lat_rad;
    s.lon_rad = q.lon_rad;
    s.depth_m = kDepth;
    s.cov_NE_m2 = claimed_scale * P;
    est.push_back(s);
  }
  return {errors_against_truth(truth, est)};
}

std::vector<RunEpoch> epochs_of(const SyntheticRun& r) {
  std::vector<RunEpoch> out;
  for (const auto& e : r.errors) out.push_back({e.t_ns, e.nees, e.horizontal_m});
  return out;
}

struct Campaign {
  EnsembleNees ensemble;
  double mean_over_999_pct = 0;
};

Campaign campaign(double claimed_scale, int seeds = 50) {
  std::vector<std::vector<RunEpoch>> runs;
  Campaign c;
  EvaluationConfig config;
  config.burn_in_s = 0;
  for (int s = 1; s <= seeds; ++s) {
    const auto r = synthetic_run(static_cast<uint64_t>(s), claimed_scale);
    c.mean_over_999_pct += summarize(r.errors, config).nees_over_999_pct / seeds;
    runs.push_back(epochs_of(r));
  }
  c.ensemble = ensemble_nees(runs, 100.0);
  return c;
}

TEST(EnsembleNees, BandIsChiSquareOfTwoMOverM) {
  double lo = 0, hi = 0;
  ensemble_band(1, lo, hi);  // M = 1: chi-square(2) itself
  EXPECT_NEAR(lo, kNees2Low, 1e-9);
  EXPECT_NEAR(hi, kNees2High, 1e-9);
  ensemble_band(50, lo, hi);  // chi-square(100): 74.222 and 129.561 (tables)
  EXPECT_NEAR(lo * 50, 74.2219, 1e-3);
  EXPECT_NEAR(hi * 50, 129.5612, 1e-3);
}

TEST(EnsembleNees, HonestCovarianceLandsInTheBandAndRarelyOverTheTail) {
  const auto c = campaign(1.0);
  EXPECT_EQ(c.ensemble.runs, 50u);
  EXPECT_EQ(c.ensemble.all.epochs, static_cast<std::size_t>(kEpochs));
  std::printf("honest: ensemble within %.2f %%, above %.2f %%, below %.2f %%; per-run over 13.8: %.3f %%\n",
              c.ensemble.all.within_pct, c.ensemble.all.above_pct, c.ensemble.all.below_pct, c.mean_over_999_pct);
  EXPECT_NEAR(c.ensemble.all.within_pct, 95.0, 2.0);
  EXPECT_NEAR(c.mean_over_999_pct, 0.1, 0.05);
  EXPECT_EQ(c.ensemble.after.epochs, static_cast<std::size_t>(kEpochs - 100));
}

TEST(EnsembleNees, HalvedCovarianceIsFlaggedOverconfident) {
  const auto c = campaign(0.5);
  EXPECT_GT(c.ensemble.all.above_pct, 50.0);
  EXPECT_GT(c.mean_over_999_pct, 1.0);
}

TEST(EnsembleNees, DoubledCovarianceIsFlaggedConservative) {
  const auto c = campaign(2.0);
  EXPECT_GT(c.ensemble.all.below_pct, 50.0);
  EXPECT_LT(c.ensemble.all.above_pct, 1.0);
}

TEST(EnsembleNees, EpochsMissingFromARunOrUndefinedAreLeftOut) {
  std::vector<std::vector<RunEpoch>> runs = {{{0, 1.0, 1}, {1, 2.0, 1}, {2, 2.0, 1}},
                                             {{0, 3.0, 2}, {2, std::nan(""), 1}},
                                             {{0, 2.0, 3}, {1, 2.0, 1}, {2, 2.0, 1}}};
  const auto e = ensemble_nees(runs, 0);
  ASSERT_EQ(e.epochs.size(), 1u);
  EXPECT_NEAR(e.epochs[0].nees_mean, 2.0, 1e-12);
  EXPECT_NEAR(e.epochs[0].rms_m, std::sqrt((1.0 + 4.0 + 9.0) / 3.0), 1e-12);
  EXPECT_TRUE(ensemble_nees({runs[0]}, 0).epochs.empty());  // one run is no ensemble
}

TEST(EnsembleNees, FixesAtDifferentStampsInDifferentSeedsMeetInBins) {
  // Three seeds with fixes about every 10 s, shifted by a skipped ping in two of them: no stamp is common,
  // every 10 s bin holds one fix of each (the second fix of seed 3 in bin 10-20 s replaces its first).
  std::vector<std::vector<RunEpoch>> runs = {
      {{1'000'000'000, 1.0, 1}, {11'000'000'000, 2.0, 1}, {21'000'000'000, 3.0, 1}},
      {{1'500'000'000, 1.0, 1}, {11'500'000'000, 2.0, 1}, {21'500'000'000, 3.0, 1}},
      {{2'000'000'000, 1.0, 1}, {12'000'000'000, 9.0, 1}, {19'000'000'000, 2.0, 1}, {29'000'000'000, 3.0, 1}}};
  EXPECT_TRUE(ensemble_nees(runs, 0).epochs.empty());
  EXPECT_NEAR(median_spacing_s(runs), 10.0, 1e-12);
  const auto e = ensemble_nees(runs, 0, 10.0);
  ASSERT_EQ(e.epochs.size(), 3u);
  EXPECT_EQ(e.epochs[1].t_ns, 10'000'000'000);
  EXPECT_NEAR(e.epochs[1].nees_mean, 2.0, 1e-12);
  EXPECT_NEAR(e.epochs[2].nees_mean, 3.0, 1e-12);
}

namespace fs = std::filesystem;

/// A run folder as terrlab run leaves it: metrics.json and the CSV files the ensemble reads.
void write_run(const fs::path& dir, uint64_t seed, double claimed_scale) {
  fs::create_directories(dir);
  const auto r = synthetic_run(seed, claimed_scale);
  std::ofstream nav(dir / "nav.csv");
  nav << "t_s,lat_deg,north_error_m,east_error_m,horizontal_error_m,nees\n";
  std::ofstream fix(dir / "fix_pmf.csv");
  fix << "t_s,status,horizontal_error_m,nees\n";
  for (const auto& e : r.errors) {
    const double t = static_cast<double>(e.t_ns) * 1e-9;
    nav << t << ",1," << e.north_m << ',' << e.east_m << ',' << e.horizontal_m << ',' << e.nees << '\n';
    nav << t + 0.5 << ",1,,,,\n";  // between whole seconds (and outside the truth: empty cells)
    if (e.t_ns % 2'000'000'000 == 0) fix << t << ",converged," << e.horizontal_m << ",nan\n";
  }
  EvaluationConfig config;
  config.burn_in_s = 100;
  const auto m = summarize(r.errors, config);
  nlohmann::json j;
  j["run"] = {{"seed", seed}, {"ok", true}, {"rtf", 10.0}, {"evaluation", {{"burn_in_s", 100.0}}}};
  j["ins"] = {{"rms_after_burn_in_m", m.rms_after_burn_in_m}, {"nees_over_999_pct", m.nees_over_999_pct},
              {"final_horizontal_error_m", m.final_horizontal_error_m}, {"convergence_time_s", nullptr}};
  j["estimators"]["pmf"] = {{"rms_after_burn_in_m", 1.0}, {"fixes", 2000}};
  std::ofstream(dir / "metrics.json") << j.dump();
}

TEST(EnsembleNees, CampaignSummaryCarriesTheEnsembleAndEveryMetricsSpread) {
  const fs::path dir = fs::temp_directory_path() / "terrlab_ensemble_campaign";
  fs::remove_all(dir);
  std::vector<fs::path> files;
  for (uint64_t s = 1; s <= 10; ++s) {
    write_run(dir / ("run-" + std::to_string(s)), s, 0.5);
    files.push_back(dir / ("run-" + std::to_string(s)) / "metrics.json");
  }
  const auto c = nlohmann::json::parse(runner::summarize_campaign(files, 50.0, dir));
  const auto& ins = c["navigators"]["ins"];
  EXPECT_EQ(ins["ensemble_runs"].get<int>(), 10);
  EXPECT_EQ(ins["ensemble_epochs"].get<int>(), kEpochs);  // whole seconds only
  EXPECT_GT(ins["ensemble_nees_above_pct"].get<double>(), 50.0);  // halved covariance
  EXPECT_EQ(ins["ensemble_after_burn_in"]["epochs"].get<int>(), kEpochs - 100);
  EXPECT_EQ(ins["rms_after_burn_in_m"]["n"].get<int>(), 10);
  EXPECT_TRUE(ins["nees_over_999_pct"]["mean"].is_number());
  // Every fix with an undefined NEES: no ensemble epoch, said as such.
  EXPECT_EQ(c["navigators"]["pmf"]["ensemble_epochs"].get<int>(), 0);
  EXPECT_TRUE(c["navigators"]["pmf"]["ensemble_nees_within_95_pct"].is_null());
  EXPECT_TRUE(fs::exists(dir / "ensemble_ins.csv"));
  // Deterministic: the same files give the same bytes.
  EXPECT_EQ(runner::summarize_campaign(files, 50.0, dir), runner::summarize_campaign(files, 50.0, dir));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace terrlab::eval
