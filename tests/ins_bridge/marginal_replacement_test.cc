// The feedback coupling's marginal replacement (ins_bridge/marginal_replacement.h): exact properties of
// Jeffrey's rule for Gaussians, and its equivalence with a Kalman update when the target is what a
// linear measurement would give.
#include <gtest/gtest.h>

#include <limits>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "common/core/random_stream.h"
#include "ins_bridge/marginal_replacement.h"

namespace terrlab::ins {
namespace {

using Mat5 = Eigen::Matrix<double, 5, 5>;
using H25 = Eigen::Matrix<double, 2, 5>;

Mat5 random_covariance(RandomStream& rng) {
  Mat5 L;
  for (int r = 0; r < 5; ++r) {
    for (int c = 0; c < 5; ++c) L(r, c) = rng.normal(0.0, 1.0);
  }
  return L * L.transpose() + 0.1 * Mat5::Identity();
}

/// Position at a later instant: z = r + ahead * v (the INS's fix model with velocity states 2, 3).
H25 position_model(double ahead_s) {
  H25 H = H25::Zero();
  H(0, 0) = 1;
  H(1, 1) = 1;
  H(0, 2) = ahead_s;
  H(1, 3) = ahead_s;
  return H;
}

TEST(MarginalReplacement, TheMarginalBecomesTheTargetAndTheConditionalIsKept) {
  RandomStream rng(3, "test/marginal_replacement");
  for (int trial = 0; trial < 20; ++trial) {
    Mat5 P = random_covariance(rng);
    const H25 H = position_model(0.03 * trial);
    const Eigen::Vector2d y(rng.normal(0.0, 2.0), rng.normal(0.0, 2.0));
    Eigen::Matrix2d Pz;
    Pz << 0.5 + trial * 0.2, 0.1, 0.1, 0.8;  // smaller or larger than S, depending on the trial
    // The rest of the state as a complement of z: columns of N span H's null space, x = Hᵀ(HHᵀ)⁻¹z + N w.
    const Mat5 P0 = P;
    const Eigen::Matrix2d S0 = H * P0 * H.transpose();
    const Eigen::Matrix<double, 5, 2> B0 = P0 * H.transpose() * S0.inverse();  // regression of x on z
    const Mat5 C0 = P0 - B0 * S0 * B0.transpose();                            // covariance of x given z

    const MarginalReplacement<5> r = replace_marginal<5>(P, y, H, Pz);
    ASSERT_TRUE(r.ok);
    EXPECT_TRUE((H * P * H.transpose()).isApprox(Pz, 1e-10)) << "trial " << trial;
    const Eigen::Matrix<double, 5, 2> B1 = P * H.transpose() * Pz.inverse();
    EXPECT_TRUE(B1.isApprox(B0, 1e-9)) << "the regression of the state on z is kept, trial " << trial;
    EXPECT_TRUE((P - B1 * Pz * B1.transpose()).isApprox(C0, 1e-9)) << "the conditional covariance, trial " << trial;
    EXPECT_TRUE((H * r.dx).isApprox(y, 1e-10)) << "z moves to the target mean";
    EXPECT_TRUE(r.dx.isApprox(B0 * y, 1e-10));
    const Eigen::SelfAdjointEigenSolver<Mat5> es(P);
    EXPECT_GT(es.eigenvalues().minCoeff(), -1e-12);
  }
}

TEST(MarginalReplacement, EqualsAKalmanUpdateWhenTheTargetIsTheLinearPosterior) {
  RandomStream rng(4, "test/marginal_replacement");
  Mat5 P = random_covariance(rng);
  const H25 H = position_model(0.02);
  Eigen::Matrix2d R;
  R << 0.7, 0.2, 0.2, 1.5;
  const Eigen::Vector2d innovation(1.3, -0.4);
  // The Kalman filter's answer.
  const Eigen::Matrix2d S = H * P * H.transpose();
  const Eigen::Matrix<double, 5, 2> K = P * H.transpose() * (S + R).inverse();
  const Mat5 P_kf = (Mat5::Identity() - K * H) * P;
  const Eigen::Matrix<double, 5, 1> dx_kf = K * innovation;
  // The same as a replacement: the posterior of z is the target, its mean moved by S (S+R)⁻¹ innovation.
  const Eigen::Matrix2d Pz = S - S * (S + R).inverse() * S;
  const Eigen::Vector2d y = S * (S + R).inverse() * innovation;
  const MarginalReplacement<5> r = replace_marginal<5>(P, y, H, Pz);
  ASSERT_TRUE(r.ok);
  EXPECT_TRUE(P.isApprox(P_kf, 1e-9));
  EXPECT_TRUE(r.dx.isApprox(dx_kf, 1e-9));
  // The move's statistic is the Kalman NIS, with 2 degrees of freedom.
  EXPECT_EQ(r.dof, 2);
  EXPECT_NEAR(r.nis, innovation.dot((S + R).ldlt().solve(innovation)), 1e-9);
}

TEST(MarginalReplacement, AWiderTargetGivesInformationBack) {
  RandomStream rng(5, "test/marginal_replacement");
  Mat5 P = random_covariance(rng);
  const Mat5 before = P;
  const H25 H = position_model(0.0);
  const Eigen::Matrix2d Pz = 4.0 * (H * P * H.transpose());
  const MarginalReplacement<5> r = replace_marginal<5>(P, Eigen::Vector2d::Zero(), H, Pz);
  ASSERT_TRUE(r.ok);
  const Eigen::SelfAdjointEigenSolver<Mat5> es(P - before);
  EXPECT_GT(es.eigenvalues().minCoeff(), -1e-10) << "no direction becomes more certain";
  EXPECT_GT(es.eigenvalues().maxCoeff(), 0.1);
  EXPECT_EQ(r.dof, 0) << "no new information: nothing to test";
  EXPECT_EQ(r.nis, 0.0);
}

TEST(MarginalReplacement, RefusesATargetThatIsNotACovariance) {
  RandomStream rng(6, "test/marginal_replacement");
  Mat5 P = random_covariance(rng);
  const Mat5 before = P;
  Eigen::Matrix2d Pz;
  Pz << 1.0, 2.0, 2.0, 1.0;  // indefinite
  EXPECT_FALSE((replace_marginal<5>(P, Eigen::Vector2d(1, 1), position_model(0), Pz).ok));
  Pz = Eigen::Matrix2d::Identity() * std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE((replace_marginal<5>(P, Eigen::Vector2d(1, 1), position_model(0), Pz).ok));
  EXPECT_EQ(P, before) << "a refused target leaves the covariance as it was";
}

}  // namespace
}  // namespace terrlab::ins
