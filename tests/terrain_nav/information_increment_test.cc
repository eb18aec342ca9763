// The equivalent measurement of a recursive filter's update (information_increment.h): in the
// linear-Gaussian case it gives back exactly the measurement that made the update.
#include "terrain_nav/information_increment.h"

#include <gtest/gtest.h>

#include <Eigen/LU>

namespace terrlab::nav {
namespace {

/// Kalman update of (x, P) with z = H x + v, v ~ N(0, R).
template <int M>
void kalman(Eigen::Vector2d& x, Eigen::Matrix2d& P, const Eigen::Matrix<double, M, 2>& H, const Eigen::Matrix<double, M, 1>& z,
            const Eigen::Matrix<double, M, M>& R) {
  const Eigen::Matrix<double, M, M> S = H * P * H.transpose() + R;
  const Eigen::Matrix<double, 2, M> K = P * H.transpose() * S.inverse();
  x += K * (z - H * x);
  P = (Eigen::Matrix2d::Identity() - K * H) * P;
}

TEST(InformationIncrement, TwoDimensionalMeasurementIsRecoveredExactly) {
  Eigen::Vector2d x(3.0, -2.0);
  Eigen::Matrix2d P{{25.0, 4.0}, {4.0, 16.0}};
  const Eigen::Vector2d x_pred = x;
  const Eigen::Matrix2d P_pred = P;
  const Eigen::Matrix2d R{{4.0, -1.0}, {-1.0, 9.0}};
  const Eigen::Vector2d z(1.0, 1.5);
  kalman<2>(x, P, Eigen::Matrix2d::Identity(), z, R);
  InformationAccumulator acc;
  ASSERT_TRUE(acc.add(x_pred, P_pred, x, P));
  const auto inc = acc.take(P, 0.01);
  ASSERT_TRUE(inc);
  EXPECT_EQ(inc->rank, 2);
  EXPECT_LT((inc->info_NE_per_m2 - R.inverse()).norm(), 1e-12);
  EXPECT_LT((inc->delta_NE_m - z).norm(), 1e-10);
  EXPECT_EQ(inc->info_NE_per_m2(0, 1), inc->info_NE_per_m2(1, 0));
  EXPECT_FALSE(acc.take(P, 0.01)) << "taken once, nothing is left";
}

TEST(InformationIncrement, BeamAlongASlopeGivesOneDirection) {
  // A plane of gradient g: a beam measures g.delta (one direction only).
  const Eigen::Matrix<double, 1, 2> g(0.06, 0.08);
  Eigen::Vector2d x = Eigen::Vector2d::Zero();
  Eigen::Matrix2d P = Eigen::Matrix2d::Identity() * 100.0;
  const Eigen::Vector2d x_pred = x;
  const Eigen::Matrix2d P_pred = P;
  const double r = 0.25, z = 1.3;
  kalman<1>(x, P, g, Eigen::Matrix<double, 1, 1>(z), Eigen::Matrix<double, 1, 1>(r));
  InformationAccumulator acc;
  ASSERT_TRUE(acc.add(x_pred, P_pred, x, P));
  const auto inc = acc.take(P, 0.01);
  ASSERT_TRUE(inc);
  EXPECT_EQ(inc->rank, 1);
  EXPECT_LT((inc->info_NE_per_m2 - g.transpose() * g / r).norm(), 1e-9);
  EXPECT_NEAR(g.dot(inc->delta_NE_m.transpose()), z, 1e-9) << "the measured g.delta";
}

TEST(InformationIncrement, SmallGainsWaitAndAJumpMovesWhatIsKept) {
  InformationAccumulator acc;
  Eigen::Vector2d x(0.5, 0.5);
  Eigen::Matrix2d P = Eigen::Matrix2d::Identity();  // already well known: 1 m
  const Eigen::Matrix<double, 1, 2> h(1.0, 0.0);
  const double r = 400.0;  // a weak measurement: 0.25 % of the information
  Eigen::Vector2d xp = x;
  Eigen::Matrix2d Pp = P;
  kalman<1>(x, P, h, Eigen::Matrix<double, 1, 1>(2.0), Eigen::Matrix<double, 1, 1>(r));
  ASSERT_TRUE(acc.add(xp, Pp, x, P));
  EXPECT_FALSE(acc.take(P, 0.01)) << "below 1 % of the posterior information: kept";
  // The navigation jumps by +1 m north: every delta moves by -1 m, the measured value too.
  acc.navigation_jump(Eigen::Vector2d(1.0, 0.0));
  const auto inc = acc.take(P, 0.0);
  ASSERT_TRUE(inc);
  EXPECT_NEAR(inc->delta_NE_m.x(), 2.0 - 1.0, 1e-9);
  EXPECT_NEAR(inc->info_NE_per_m2(0, 0), 1.0 / r, 1e-12);
}

TEST(InformationIncrement, LostInformationOffsetsLaterGains) {
  // A belief that widens (moments of a non-Gaussian PDF) loses information; the next gain makes it up
  // before anything is published: the sum over updates telescopes.
  InformationAccumulator acc;
  const Eigen::Vector2d x = Eigen::Vector2d::Zero();
  const Eigen::Matrix2d P1 = Eigen::Matrix2d::Identity() * 4.0, P2 = Eigen::Matrix2d::Identity() * 5.0,
                        P3 = Eigen::Matrix2d::Identity() * 2.0;
  ASSERT_TRUE(acc.add(x, P1, x, P2));
  EXPECT_FALSE(acc.take(P2, 0.0));
  ASSERT_TRUE(acc.add(x, P2, x, P3));
  const auto inc = acc.take(P3, 0.0);
  ASSERT_TRUE(inc);
  EXPECT_NEAR(inc->info_NE_per_m2(0, 0), 1.0 / 2.0 - 1.0 / 4.0, 1e-12);
  EXPECT_FALSE(acc.add(x, Eigen::Matrix2d::Zero(), x, P3)) << "a singular moment is refused";
}

TEST(InformationIncrement, SymmetricByConstruction) {
  Eigen::Matrix2d a{{2.0, 1.0 + 2.2e-16}, {1.0, 3.0}};
  const Eigen::Matrix2d s = symmetric(a);
  EXPECT_EQ(s(0, 1), s(1, 0));
}

}  // namespace
}  // namespace terrlab::nav
