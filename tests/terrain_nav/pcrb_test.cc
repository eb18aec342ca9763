/// The posterior Cramér-Rao bound (terrain_nav/pcrb.h): on an inclined plane with known slope and
/// noise it is the closed-form Fisher information result (without drift: P0^-1 + N M g g^T / sigma^2;
/// with drift: the scalar Riccati steady state along the slope and a random walk across it); on flat
/// terrain it grows without bound (only the prior and the drift); it uses the estimator's beams
/// (time decimation, batches) and says when it cannot be computed.
#include <array>
#include <cmath>
#include <memory>
#include <vector>

#include <Eigen/LU>
#include <gtest/gtest.h>

#include "common/terrain/grid.h"
#include "common/terrain/make_map.h"
#include "common/core/random_stream.h"
#include "terrain_nav/pcrb.h"
#include "terrain_nav/terrain_navigator.h"
#include "tests/terrain_nav/nav_sim.h"

namespace terrlab::nav {
namespace {

constexpr double kNodeStd = 0.5;      // DTM node std (one common error: the Map's std_m is exactly this)
constexpr double kSensorStd = 0.3;    // depth std of each beam
constexpr double kNavDepthStd = 0.1;  // vehicle depth std
constexpr double kPriorStd = 50.0;

const terrain::GeoPoint kOrigin{terrain::deg_to_rad(59.5), terrain::deg_to_rad(10.5)};

/// A 4 km x 4 km DTM at 10 m: depth = 100 + slope_n * north + slope_e * east.
std::shared_ptr<const terrain::Map> plane_map(double slope_n, double slope_e) {
  terrain::GridGeometry g;
  g.north0_m = -2000;
  g.east0_m = -2000;
  g.dnorth_m = g.deast_m = 10;
  g.rows = g.cols = 401;
  auto grid = std::make_shared<terrain::Grid>(terrain::LocalFrame(kOrigin), g);
  for (int r = 0; r < g.rows; ++r) {
    for (int c = 0; c < g.cols; ++c) {
      const terrain::NorthEast p = grid->node_position(r, c);
      grid->set_depth_m(r, c, static_cast<float>(100.0 + slope_n * p.north_m + slope_e * p.east_m));
    }
  }
  grid->set_uniform_node_std_m(static_cast<float>(kNodeStd));
  return terrain::make_map(grid, terrain::Interpolation::kBilinear, terrain::MapErrorModel{1.0, 0.0});
}

struct Input {
  Nav nav;
  Bat bat;
  terrain::NorthEast p_true;
};

/// Pings at 1 Hz of 4 beams (VECTOR_BM, 10 m ahead/behind and to each side, 20 m down) from a vehicle
/// running north at 1.5 m/s from (-500, -300), navigation 30 m south and 20 m east of the truth.
std::vector<Input> run(const terrain::Map& map, int pings) {
  std::vector<Input> out;
  const Eigen::Matrix3d cov = Eigen::Vector3d(0.01, 0.01, kSensorStd * kSensorStd).asDiagonal();
  for (int k = 0; k < pings; ++k) {
    Input in;
    in.p_true = {-500.0 + 1.5 * k, -300.0};
    const terrain::GeoPoint g = map.frame().to_geodetic({in.p_true.north_m - 30.0, in.p_true.east_m + 20.0});
    in.nav.stamp_ns = static_cast<std::int64_t>(k) * 1'000'000'000 + 1;
    in.nav.lat_rad = g.lat_rad;
    in.nav.lon_rad = g.lon_rad;
    in.nav.depth_m = 80.0;
    in.nav.depth_std_m = kNavDepthStd;
    in.nav.cov_NE_m2 = Eigen::Matrix2d::Identity() * 400.0;
    in.bat.stamp_ns = in.nav.stamp_ns;
    in.bat.sensor = "dvl";
    in.bat.geometry = BeamGeometry::kVectorBM;
    for (const Eigen::Vector2d& o : {Eigen::Vector2d(10, 10), Eigen::Vector2d(10, -10), Eigen::Vector2d(-10, 10),
                                     Eigen::Vector2d(-10, -10)}) {
      BatBeam b;
      b.triple = Eigen::Vector3d(o.x(), o.y(), 20.0);
      b.cov_m2 = cov;
      in.bat.beams.push_back(b);
    }
    out.push_back(in);
  }
  return out;
}

EstimatorConfig config(double drift_std) {
  EstimatorConfig c;
  c.name = "pmf";
  c.prior_std_m = kPriorStd;
  c.half_width_m = 200.0;
  c.drift_std_m_per_sqrt_s = drift_std;
  c.extra_std_m = 0.4;
  // The recursion against analytic Fisher information of independent beams: the axis model (the sensor
  // model makes the vehicle depth a level common to a ping, tested in SensorModelsDepthErrorAsACommonLevel).
  c.measurement_model = MeasurementModel::kAxis;
  return c;
}

std::vector<PcrbEpoch> bound(const EstimatorConfig& c, std::shared_ptr<const terrain::Map> map, int pings) {
  PcrbTracker tracker(c, map);
  std::vector<PcrbEpoch> out;
  for (const Input& in : run(*map, pings)) {
    if (auto e = tracker.process(in.nav, in.bat, SensorModel{}, in.p_true)) out.push_back(*e);
  }
  EXPECT_TRUE(tracker.computable()) << tracker.problem();
  return out;
}

/// sigma^2 of one beam: sensor + vehicle depth (eq. 5), the DTM (eq. 6), the extra noise.
double beam_var(const EstimatorConfig& c) {
  return kSensorStd * kSensorStd + kNavDepthStd * kNavDepthStd + kNodeStd * kNodeStd + c.extra_std_m * c.extra_std_m;
}

void expect_within_1_pct(double got, double want, const char* what) {
  EXPECT_NEAR(got, want, 0.01 * std::abs(want)) << what;
}

TEST(PcrbRecursion, IsTheKalmanCovarianceOfALinearGaussianRandomWalk) {
  PcrbRecursion r;
  ASSERT_TRUE(r.reset(Eigen::Matrix3d::Identity() * 4.0));
  r.predict(Eigen::Matrix3d::Identity() * 1.0);  // P = 5
  Eigen::Matrix3d Jz = Eigen::Matrix3d::Zero();
  Jz(0, 0) = 1.0 / 5.0;  // one measurement of x_n with variance 5
  r.update(Jz);
  EXPECT_NEAR(r.bound()(0, 0), 2.5, 1e-12);
  EXPECT_NEAR(r.bound()(1, 1), 5.0, 1e-12);
  EXPECT_FALSE(r.reset(Eigen::Matrix3d::Zero()));
}

TEST(Pcrb, InclinedPlaneWithoutDriftIsTheFisherInformation) {
  const Eigen::Vector2d g(0.05, -0.03);
  const auto map = plane_map(g.x(), g.y());
  const EstimatorConfig c = config(0.0);
  const int pings = 300;
  const auto epochs = bound(c, map, pings);
  ASSERT_EQ(epochs.size(), static_cast<std::size_t>(pings));
  const Eigen::Matrix2d J = Eigen::Matrix2d::Identity() / (kPriorStd * kPriorStd) + pings * 4.0 * g * g.transpose() / beam_var(c);
  const Eigen::Matrix2d want = J.inverse();
  const Eigen::Matrix2d& got = epochs.back().bound_NE_m2;
  expect_within_1_pct(got(0, 0), want(0, 0), "nn");
  expect_within_1_pct(got(0, 1), want(0, 1), "ne");
  expect_within_1_pct(got(1, 1), want(1, 1), "ee");
  EXPECT_EQ(epochs.back().beams, 4U);
  // Along the slope the bound is small, across it only the prior.
  const Eigen::Vector2d u = g.normalized(), v(-u.y(), u.x());
  expect_within_1_pct(u.dot(got * u), 1.0 / (1.0 / (kPriorStd * kPriorStd) + pings * 4.0 * g.squaredNorm() / beam_var(c)), "along");
  expect_within_1_pct(v.dot(got * v), kPriorStd * kPriorStd, "across");
}

TEST(Pcrb, InclinedPlaneWithDriftReachesTheRiccatiSteadyState) {
  const Eigen::Vector2d g(0.08, 0.06);
  const auto map = plane_map(g.x(), g.y());
  const double drift = 0.5;  // m / sqrt(s), 1 s between pings
  const EstimatorConfig c = config(drift);
  const int pings = 600;
  const auto epochs = bound(c, map, pings);
  ASSERT_EQ(epochs.size(), static_cast<std::size_t>(pings));
  const double q = drift * drift;
  const double a = 4.0 * g.squaredNorm() / beam_var(c);
  // J = (J^-1 + q)^-1 + a  <=>  q J^2 - a q J - a = 0.
  const double J_inf = a / 2.0 + std::sqrt(a * a / 4.0 + a / q);
  const Eigen::Vector2d u = g.normalized(), v(-u.y(), u.x());
  const Eigen::Matrix2d& got = epochs.back().bound_NE_m2;
  expect_within_1_pct(u.dot(got * u), 1.0 / J_inf, "along the slope");
  expect_within_1_pct(v.dot(got * v), kPriorStd * kPriorStd + (pings - 1) * q, "across the slope");
}

TEST(Pcrb, ThreeDFiltersPayForTheUnknownDepthBias) {
  // pmf3d: the state holds the depth bias (prior 2 m), measured with every beam: h = [g_n, g_e, 1].
  const Eigen::Vector3d h(0.05, -0.03, 1.0);
  const auto map = plane_map(h.x(), h.y());
  EstimatorConfig c = config(0.0);
  c.algorithm = Algorithm::kPmf3d;
  c.prior_depth_std_m = 2.0;
  const int pings = 300;
  const auto epochs = bound(c, map, pings);
  ASSERT_EQ(epochs.size(), static_cast<std::size_t>(pings));
  Eigen::Matrix3d J = Eigen::Vector3d(1.0 / (kPriorStd * kPriorStd), 1.0 / (kPriorStd * kPriorStd), 0.25).asDiagonal();
  J += pings * 4.0 * h * h.transpose() / beam_var(c);
  const Eigen::Matrix2d want = J.inverse().topLeftCorner<2, 2>();
  const Eigen::Matrix2d& got = epochs.back().bound_NE_m2;
  expect_within_1_pct(got(0, 0), want(0, 0), "nn");
  expect_within_1_pct(got(0, 1), want(0, 1), "ne");
  expect_within_1_pct(got(1, 1), want(1, 1), "ee");
  // Worse than the 2D filter's bound, which knows the depth.
  EXPECT_GT(got.trace(), bound(config(0.0), map, pings).back().bound_NE_m2.trace());
}

TEST(Pcrb, StudentTBeamsCarryTheirFisherInformation) {
  // A Student-t of scale sigma and nu degrees of freedom: (nu + 1) / ((nu + 3) sigma^2) a beam.
  const Eigen::Vector2d g(0.05, -0.03);
  const auto map = plane_map(g.x(), g.y());
  EstimatorConfig c = config(0.0);
  c.pdf = MeasurementPdf::kStudentT;
  c.student_nu = 4.0;
  const int pings = 300;
  const double a = 5.0 / 7.0 * pings * 4.0 * g.squaredNorm() / beam_var(c);
  const Eigen::Vector2d u = g.normalized();
  expect_within_1_pct(u.dot(bound(c, map, pings).back().bound_NE_m2 * u), 1.0 / (1.0 / (kPriorStd * kPriorStd) + a), "along");
}

TEST(Pcrb, FlatTerrainGrowsWithoutBoundByTheDriftAlone) {
  const auto map = plane_map(0.0, 0.0);
  const double drift = 0.2;
  const int pings = 3600;
  const auto epochs = bound(config(drift), map, pings);
  ASSERT_EQ(epochs.size(), static_cast<std::size_t>(pings));
  double last = 0.0;
  for (std::size_t k = 0; k < epochs.size(); k += 100) {
    const double var = kPriorStd * kPriorStd + static_cast<double>(k) * drift * drift;
    EXPECT_NEAR(epochs[k].bound_NE_m2(0, 0), var, 1e-6 * var);
    EXPECT_NEAR(epochs[k].bound_NE_m2(1, 1), var, 1e-6 * var);
    EXPECT_GT(epochs[k].bound_NE_m2.trace(), last);
    last = epochs[k].bound_NE_m2.trace();
  }
  // Linear growth in time: no information ever arrives.
  const double per_s = (epochs.back().bound_NE_m2.trace() - epochs.front().bound_NE_m2.trace()) / (pings - 1);
  EXPECT_NEAR(per_s, 2 * drift * drift, 1e-9);
}

TEST(Pcrb, NodeNoiseOfTheDtmIsVarianceNotSlope) {
  // A flat seabed whose DTM carries 0.5 m node noise: the noisy slopes are no information. With the
  // noise-free DTM as gradient map the bound is the flat terrain's (prior and drift), the noise only in
  // the variance; with the noisy DTM's own slopes it would be a fraction of it.
  terrain::GridGeometry g;
  g.north0_m = g.east0_m = -2000;
  g.dnorth_m = g.deast_m = 10;
  g.rows = g.cols = 401;
  auto noisy = std::make_shared<terrain::Grid>(terrain::LocalFrame(kOrigin), g);
  RandomStream draws(3, "test/pcrb_node_noise");
  for (int r = 0; r < g.rows; ++r) {
    for (int c = 0; c < g.cols; ++c) noisy->set_depth_m(r, c, static_cast<float>(100.0 + draws.normal(0.0, 0.5)));
  }
  noisy->set_uniform_node_std_m(static_cast<float>(kNodeStd));
  const std::shared_ptr<const terrain::Map> noisy_map =
      terrain::make_map(noisy, terrain::Interpolation::kBilinear, terrain::MapErrorModel{1.0, 0.0});
  const auto clean_map = plane_map(0.0, 0.0);
  const auto c = config(0.2);
  PcrbTracker honest(c, noisy_map, clean_map), fooled(c, noisy_map);
  std::optional<PcrbEpoch> a, b;
  for (const Input& in : run(*clean_map, 600)) {
    if (auto e = honest.process(in.nav, in.bat, SensorModel{}, in.p_true)) a = e;
    if (auto e = fooled.process(in.nav, in.bat, SensorModel{}, in.p_true)) b = e;
  }
  ASSERT_TRUE(a && b);
  const double var = kPriorStd * kPriorStd + 599 * 0.2 * 0.2;
  EXPECT_NEAR(a->bound_NE_m2(0, 0), var, 1e-6 * var);
  EXPECT_LT(b->bound_NE_m2(0, 0), 0.5 * var) << "the noisy slopes would have claimed information";
}

TEST(Pcrb, RelativeProfilesOnAPlaneCarryNoInformation) {
  // A plane shifted sideways is the same plane lowered: with the level removed nothing is left.
  const auto map = plane_map(0.05, 0.05);
  EstimatorConfig c = config(0.1);
  c.profile = ProfileMode::kRelativeMean;
  const auto epochs = bound(c, map, 100);
  ASSERT_FALSE(epochs.empty());
  EXPECT_NEAR(epochs.back().bound_NE_m2(0, 0), kPriorStd * kPriorStd + 99 * 0.01, 1e-6);
}

TEST(Pcrb, PriorFromNavUsesTheNavigationCovarianceAtTheFirstPing) {
  const auto map = plane_map(0.0, 0.0);
  EstimatorConfig c = config(0.0);
  c.prior_from_nav = true;
  const auto epochs = bound(c, map, 3);
  ASSERT_EQ(epochs.size(), 3U);
  EXPECT_NEAR(epochs.back().bound_NE_m2(0, 0), 400.0, 1e-9);
}

TEST(Pcrb, UsesTheEstimatorsDecimationAndBatches) {
  const Eigen::Vector2d g(0.05, -0.03);
  const auto map = plane_map(g.x(), g.y());
  const EstimatorConfig recursive = config(0.0);
  EstimatorConfig decimated = recursive;
  decimated.decimation.min_interval_s = 2.0;  // every other ping
  EstimatorConfig batched = recursive;
  batched.batch_pings = 5;
  const auto r = bound(recursive, map, 100), d = bound(decimated, map, 100), b = bound(batched, map, 100);
  EXPECT_EQ(d.size(), 50U);
  ASSERT_EQ(b.size(), 20U);
  EXPECT_EQ(b.back().beams, 20U);
  // Without drift a batch holds the same information as its pings one by one.
  EXPECT_NEAR(b.back().bound_NE_m2(0, 0), r.back().bound_NE_m2(0, 0), 1e-9 * r.back().bound_NE_m2(0, 0));
  const Eigen::Matrix2d J = Eigen::Matrix2d::Identity() / (kPriorStd * kPriorStd) + 50 * 4.0 * g * g.transpose() / beam_var(recursive);
  expect_within_1_pct(d.back().bound_NE_m2(0, 0), J.inverse()(0, 0), "decimated nn");
  // Spatial decimation: the 4 beams of a ping are 20 m apart; at 25 m only one survives per ping and
  // consecutive pings (1.5 m apart) are thinned too.
  EstimatorConfig spaced = recursive;
  spaced.decimation.min_spacing_m = 25.0;
  const auto s = bound(spaced, map, 100);
  ASSERT_FALSE(s.empty());
  EXPECT_LT(s.size(), 100U);
  EXPECT_GT(s.back().bound_NE_m2.trace(), r.back().bound_NE_m2.trace());
}

/// The plane's Map with its gradient withheld (a plug-in without the optional gradient).
class NoGradientMap final : public terrain::Map {
 public:
  explicit NoGradientMap(std::shared_ptr<const terrain::Map> m) : m_(std::move(m)) {}
  std::string_view name() const override { return "no-gradient"; }
  const terrain::LocalFrame& frame() const override { return m_->frame(); }
  terrain::NorthEastBounds coverage() const override { return m_->coverage(); }
  terrain::MapSample query(const terrain::NorthEast& p, terrain::MapFields f) const override {
    terrain::MapSample s = m_->query(p, f);
    s.ddepth_dnorth = s.ddepth_deast = terrain::MapSample::kNaN;
    return s;
  }
  void query_batch(std::span<const terrain::NorthEast> pts, terrain::MapFields f, terrain::MapSamples& out) const override {
    m_->query_batch(pts, f, out);
    std::fill(out.ddepth_dnorth.begin(), out.ddepth_dnorth.end(), terrain::MapSample::kNaN);
  }
  void query_offsets(const terrain::NorthEast& c, const terrain::OffsetGrid& o, terrain::MapFields f,
                     terrain::MapSamples& out) const override {
    m_->query_offsets(c, o, f, out);
    std::fill(out.ddepth_dnorth.begin(), out.ddepth_dnorth.end(), terrain::MapSample::kNaN);
  }

 private:
  std::shared_ptr<const terrain::Map> m_;
};

TEST(Pcrb, WithoutAGradientTheBoundIsNotComputable) {
  const auto plane = plane_map(0.05, 0.0);
  const auto map = std::make_shared<NoGradientMap>(plane);
  PcrbTracker tracker(config(0.1), map);
  std::size_t epochs = 0;
  for (const Input& in : run(*plane, 10)) epochs += tracker.process(in.nav, in.bat, SensorModel{}, in.p_true) ? 1 : 0;
  EXPECT_EQ(epochs, 0U);
  EXPECT_FALSE(tracker.computable());
  EXPECT_NE(tracker.problem().find("no gradient"), std::string::npos) << tracker.problem();
}

TEST(Pcrb, FootprintsOffTheMapGiveNoInformation) {
  const auto map = plane_map(0.05, 0.05);
  PcrbTracker tracker(config(0.0), map);
  Input in = run(*map, 1).front();
  in.p_true = {5000.0, 5000.0};  // outside the 4 km DTM
  const auto e = tracker.process(in.nav, in.bat, SensorModel{}, in.p_true);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->beams, 0U);
  EXPECT_EQ(tracker.off_map_beams(), 4U);
  EXPECT_NEAR(e->bound_NE_m2(0, 0), kPriorStd * kPriorStd, 1e-9);
}

/// The pings of run() with each beam's depth read off `map` at its true footprint plus a Gaussian error of
/// std `scale` times the one the estimator claims (beam_var): what a sensor whose errors the model knows
/// (scale 1) or underrates (scale 2) reports.
std::vector<Input> run_with_errors(const terrain::Map& map, const EstimatorConfig& c, int pings, double scale,
                                   std::uint64_t seed) {
  RandomStream rng(seed, "pcrb_test/calibration");
  std::vector<Input> out = run(map, pings);
  for (Input& in : out) {
    for (BatBeam& b : in.bat.beams) {
      const terrain::MapSample s = map.query(terrain::NorthEast{in.p_true.north_m + b.triple.x(), in.p_true.east_m + b.triple.y()},
                                             terrain::MapFields::kDepth);
      b.triple.z() = s.depth_m - in.nav.depth_m + scale * std::sqrt(beam_var(c)) * rng.normal();
    }
  }
  return out;
}

struct Calibration {
  double nis = 0, dof = 0;
  std::array<double, kSlopeBins> z2{};
  std::array<std::size_t, kSlopeBins> beams{};
};

Calibration calibrate(const EstimatorConfig& c, std::shared_ptr<const terrain::Map> map, double scale) {
  PcrbTracker tracker(c, map);
  Calibration out;
  for (const Input& in : run_with_errors(*map, c, 500, scale, 7)) {
    if (auto e = tracker.process(in.nav, in.bat, SensorModel{}, in.p_true)) {
      out.nis += e->nis_at_truth;
      out.dof += e->nis_dof;
      for (int k = 0; k < kSlopeBins; ++k) {
        out.z2[k] += e->z2_sum[k];
        out.beams[k] += e->z2_beams[k];
      }
    }
  }
  return out;
}

// At the truth, beams whose errors have the variance the estimator claims give e^T R^-1 e of mean dof
// (2000 beams: the mean NIS per dof is 1 +- 0.032); beams twice as noisy as claimed give 4.
TEST(PcrbCalibration, BeamsWithTheClaimedVarianceGiveANisOfOnePerDegreeOfFreedom) {
  const auto map = plane_map(0.05, -0.03);
  const EstimatorConfig c = config(0.3);
  const Calibration honest = calibrate(c, map, 1.0);
  EXPECT_EQ(honest.dof, 2000.0);
  EXPECT_NEAR(honest.nis / honest.dof, 1.0, 0.1);
  const Calibration underrated = calibrate(c, map, 2.0);
  EXPECT_NEAR(underrated.nis / underrated.dof, 4.0, 0.4);
  // Slope 0.058: every beam in the bin under 0.1, with the same mean.
  EXPECT_EQ(honest.beams[0], 2000U);
  EXPECT_EQ(honest.beams[1] + honest.beams[2], 0U);
  EXPECT_NEAR(honest.z2[0] / honest.beams[0], honest.nis / honest.dof, 1e-9);
}

// A relative profile fits each update's level: one degree of freedom less an update, and a depth error
// common to the whole run is no error of the model.
TEST(PcrbCalibration, RelativeProfilesSpendADegreeOfFreedomOnTheLevel) {
  const auto map = plane_map(0.2, 0.1);
  EstimatorConfig c = config(0.3);
  c.profile = ProfileMode::kRelativeMean;
  const Calibration rel = calibrate(c, map, 1.0);
  EXPECT_EQ(rel.dof, 1500.0);
  EXPECT_NEAR(rel.nis / rel.dof, 1.0, 0.1);
  EXPECT_EQ(rel.beams[1], 2000U);  // slope 0.22
}

TEST(Pcrb, SameInputSameBits) {
  const auto map = plane_map(0.03, 0.07);
  const auto a = bound(config(0.3), map, 200), b = bound(config(0.3), map, 200);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].stamp_ns, b[k].stamp_ns);
    EXPECT_TRUE((a[k].bound_NE_m2.array() == b[k].bound_NE_m2.array()).all());
  }
}


TEST(Pcrb, IsBelowThePmfsErrorOverAMonteCarlo) {
  // The setting of nees_monte_carlo_test (rough relief, DVL, 60 pings, decimated PMF, 20 seeds of DTM noise,
  // navigation error from the 25 m prior, start and sensor noise): the PMF's RMS error over the seeds must
  // not beat the bound (up to the Monte Carlo's own spread: 20 seeds x 2 axes, about 11 % in RMS).
  constexpr int kSeeds = 20;
  EstimatorConfig c;
  c.name = "pmf2d";
  c.prior_std_m = 25.0;
  c.half_width_m = 90.0;
  c.cells = 73;
  c.extra_std_m = 0.2;
  c.decimation = {0.0, 10.0, 60.0};
  double err2 = 0.0, bound2 = 0.0;
  for (int seed = 0; seed < kSeeds; ++seed) {
    const test::World w = test::make_world(test::Seabed::kRough, 1000 + seed);
    const test::SensorSim s = test::dvl();
    const test::RunSpec spec = test::monte_carlo_run(seed, c.prior_std_m);
    TerrainNavigator nav(c, w.dtm_map);
    PcrbTracker pcrb(c, w.dtm_map);
    std::optional<Fix> f;
    std::optional<PcrbEpoch> b;
    for (const test::Sample& smp : test::simulate_run(w, s, spec, 500 + seed)) {
      const terrain::NorthEast n = w.dtm_map->frame().to_local({smp.nav.lat_rad, smp.nav.lon_rad});
      const terrain::NorthEast p_true{n.north_m + smp.true_delta_NE_m.x(), n.east_m + smp.true_delta_NE_m.y()};
      if (auto x = nav.process(smp.nav, smp.bat, s.model)) f = x;
      if (auto x = pcrb.process(smp.nav, smp.bat, s.model, p_true)) b = x;
    }
    ASSERT_TRUE(f && b);
    EXPECT_EQ(f->stamp_ns, b->stamp_ns) << "seed " << seed << ": the bound's last update is the estimator's";
    err2 += (f->estimate.delta_NE_m - spec.nav_error_NE_m).squaredNorm() / kSeeds;
    bound2 += b->bound_NE_m2.trace() / kSeeds;
  }
  const double rms = std::sqrt(err2), pcrb = std::sqrt(bound2);
  std::printf("[ PCRB ] PMF rms error %.2f m, PCRB %.2f m, efficiency %.2f\n", rms, pcrb, rms / pcrb);
  EXPECT_GT(rms, 0.8 * pcrb);
  EXPECT_LT(rms, 5.0 * pcrb);
}

}  // namespace
}  // namespace terrlab::nav
