/// The PMF prediction equals the Kalman prediction P + Q in a linear-Gaussian case, for the
/// separable and FFT convolutions and for every grid filter through the Estimator interface.
#include <gtest/gtest.h>

#include "terrain_nav/drift_convolution.h"
#include "terrain_nav/estimator.h"
#include "terrain_nav/point_mass_grid.h"

namespace terrlab::nav {
namespace {

Eigen::Matrix2d grid_cov(const PointMassGrid& g) { return g.covariance(g.mean()); }

TEST(DriftConvolution, SeparableEqualsKalmanPrediction) {
  for (double q : {0.3, 2.5, 30.0}) {  // below and above one cell
    PointMassGrid g;
    g.layout(Eigen::Vector2d::Zero(), 200.0, 201);
    const Eigen::Matrix2d P{{400.0, 0.0}, {0.0, 225.0}};
    g.set_gaussian(Eigen::Vector2d::Zero(), P);
    const Eigen::Matrix2d P0 = grid_cov(g);
    const Eigen::Matrix2d Q{{q * q, 0.0}, {0.0, 0.5 * q * q}};
    g.convolve(Q, DriftConvolution::kSeparable);
    EXPECT_LT((grid_cov(g) - (P0 + Q)).norm(), 1e-3 * (P0 + Q).norm()) << "q " << q;
    EXPECT_NEAR(g.mean().norm(), 0.0, 1e-9);
  }
}

TEST(DriftConvolution, FftEqualsKalmanPredictionWithCorrelatedDrift) {
  PointMassGrid g;
  g.layout(Eigen::Vector2d(10.0, -5.0), 200.0, 161);
  const Eigen::Matrix2d P{{300.0, 100.0}, {100.0, 200.0}};
  g.set_gaussian(Eigen::Vector2d(10.0, -5.0), P);
  const Eigen::Matrix2d P0 = grid_cov(g);
  const Eigen::Matrix2d Q{{100.0, 60.0}, {60.0, 80.0}};
  g.convolve(Q, DriftConvolution::kAuto);  // correlated: FFT
  EXPECT_LT((grid_cov(g) - (P0 + Q)).norm(), 5e-3 * (P0 + Q).norm()) << grid_cov(g) << "\n" << P0 + Q;
  EXPECT_NEAR((g.mean() - Eigen::Vector2d(10.0, -5.0)).norm(), 0.0, 1e-6);
}

TEST(DriftConvolution, SmallCorrelatedDriftsAddUpToTheirSum) {
  PointMassGrid g;
  g.layout(Eigen::Vector2d::Zero(), 100.0, 101);
  g.set_gaussian(Eigen::Vector2d::Zero(), Eigen::Matrix2d::Identity() * 100.0);
  const Eigen::Matrix2d P0 = grid_cov(g);
  const Eigen::Matrix2d Q{{0.2, 0.05}, {0.05, 0.2}};
  for (int i = 0; i < 20; ++i) g.convolve(Q, DriftConvolution::kFft);
  EXPECT_LT((grid_cov(g) - (P0 + 20 * Q)).norm(), 1e-2 * (P0 + 20 * Q).norm());
}

// A drift under one cell is applied at once, on the mass itself: held back until it spanned a cell, the
// updates in between multiplied their likelihood onto a prior too narrow (Monterey: PMF NEES 13 where the
// model of each update was right). From all mass on one cell, the spread after one prediction is Q.
TEST(DriftConvolution, SmallCorrelatedDriftWidensTheMassAtOnceWithItsCovariance) {
  for (const Eigen::Matrix2d& Q : {Eigen::Matrix2d{{0.3, 0.1}, {0.1, 0.2}}, Eigen::Matrix2d{{0.3, -0.2}, {-0.2, 0.25}},
                                   Eigen::Matrix2d{{2.5, 0.4}, {0.4, 0.6}}}) {
    PointMassGrid g;
    g.layout(Eigen::Vector2d::Zero(), 20.0, 41);  // 1 m cells
    g.mass[g.mass.size() / 2] = 1.0;
    g.convolve(Q, DriftConvolution::kAuto);
    EXPECT_LT((grid_cov(g) - Q).norm(), 1e-12) << grid_cov(g) << "\nvs\n" << Q;
    EXPECT_LT(g.mean().norm(), 1e-12);
  }
}

// A correlation stronger than a 3 x 3 kernel holds per pass is clipped: the marginal variances stay exact.
TEST(DriftConvolution, TooStrongASmallCorrelationKeepsTheMarginals) {
  PointMassGrid g;
  g.layout(Eigen::Vector2d::Zero(), 20.0, 41);
  g.mass[g.mass.size() / 2] = 1.0;
  const Eigen::Matrix2d Q{{0.8, 0.1}, {0.1, 0.02}};
  g.convolve(Q, DriftConvolution::kAuto);
  const Eigen::Matrix2d P = grid_cov(g);
  EXPECT_NEAR(P(0, 0), 0.8, 1e-12);
  EXPECT_NEAR(P(1, 1), 0.02, 1e-12);
  EXPECT_NEAR(P(0, 1), 0.02, 1e-12);  // min(q_nn, q_ee) for the single pass
}

class GridPrediction : public ::testing::TestWithParam<Algorithm> {};

TEST_P(GridPrediction, EstimatorPredictEqualsKalman) {
  EstimatorConfig c;
  c.name = "kalman";
  c.algorithm = GetParam();
  c.prior_std_m = 20.0;
  c.half_width_m = 200.0;
  c.cells = 161;
  c.adaptive_cells = 161;
  auto est = make_estimator(c);
  Prior prior;
  prior.cov_NE_m2 = Eigen::Matrix2d{{400.0, 0.0}, {0.0, 400.0}};
  est->reset(prior);
  const Eigen::Matrix2d P0 = est->estimate().cov_NE_m2;
  const Eigen::Matrix3d Q = Eigen::Vector3d(150.0, 60.0, 0.0).asDiagonal();
  est->predict(Q);
  const Eigen::Matrix2d P1 = est->estimate().cov_NE_m2;
  EXPECT_LT((P1 - (P0 + Q.topLeftCorner<2, 2>())).norm(), 1e-2 * P1.norm()) << P1 << "\nvs\n" << P0 + Q.topLeftCorner<2, 2>();
}

INSTANTIATE_TEST_SUITE_P(Grids, GridPrediction,
                         ::testing::Values(Algorithm::kPmf2d, Algorithm::kPmf2dAdaptive, Algorithm::kPmf3d),
                         [](const ::testing::TestParamInfo<Algorithm>& i) { return std::string(to_string(i.param)); });

}  // namespace
}  // namespace terrlab::nav
