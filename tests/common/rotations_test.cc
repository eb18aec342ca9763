#include "common/core/rotations.h"

#include <cmath>
#include <numbers>

#include <Eigen/Dense>
#include <gtest/gtest.h>

namespace terrlab {
namespace {

constexpr double kPi = std::numbers::pi;

void expect_vec_near(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double tol = 1e-12) {
  EXPECT_LT((a - b).cwiseAbs().maxCoeff(), tol) << "got " << a.transpose() << ", want "
                                                << b.transpose();
}

TEST(RotationsTest, KnownRotationsMapBodyAxesIntoN) {
  const Eigen::Vector3d fwd(1, 0, 0), stbd(0, 1, 0), down(0, 0, 1);
  // Heading east: forward points east.
  expect_vec_near(R_N_B_from_euler(0, 0, kPi / 2) * fwd, Eigen::Vector3d(0, 1, 0));
  // Heading west: starboard points north.
  expect_vec_near(R_N_B_from_euler(0, 0, -kPi / 2) * stbd, Eigen::Vector3d(1, 0, 0));
  // Nose up 90°: forward points up (−z in N).
  expect_vec_near(R_N_B_from_euler(0, kPi / 2, 0) * fwd, Eigen::Vector3d(0, 0, -1));
  // Starboard down 90°: starboard points down.
  expect_vec_near(R_N_B_from_euler(kPi / 2, 0, 0) * stbd, Eigen::Vector3d(0, 0, 1));
  // Body down stays down at zero roll and pitch, whatever the heading.
  expect_vec_near(R_N_B_from_euler(0, 0, 1.234) * down, down);
  // ZYX order: heading is applied last (outermost).
  const double r = 0.1, p = 0.2, h = 0.3;
  const Eigen::Matrix3d expected =
      (Eigen::AngleAxisd(h, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(p, Eigen::Vector3d::UnitY()) *
       Eigen::AngleAxisd(r, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  EXPECT_LT((R_N_B_from_euler(r, p, h) - expected).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(RotationsTest, FactorsThroughBM) {
  for (double r : {-0.7, 0.0, 0.4}) {
    for (double p : {-1.2, 0.1, 0.9}) {
      for (double h : {-3.0, 0.5, 2.9}) {
        const Eigen::Matrix3d R = R_N_BM(h) * R_BM_B(r, p);
        EXPECT_LT((R - R_N_B_from_euler(r, p, h)).cwiseAbs().maxCoeff(), 1e-15);
        // BM is level: its z axis is N's z axis.
        expect_vec_near(R_N_BM(h) * Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitZ());
      }
    }
  }
}

TEST(RotationsTest, EulerRoundTripAndOrthonormality) {
  int n = 0;
  for (double r = -kPi + 0.05; r < kPi; r += 0.37) {
    for (double p = -kPi / 2 + 0.01; p < kPi / 2; p += 0.21) {
      for (double h = -kPi + 0.02; h < kPi; h += 0.41) {
        const Eigen::Matrix3d R = R_N_B_from_euler(r, p, h);
        ASSERT_TRUE(is_rotation(R, 1e-14));
        const Euler e = euler_from_R_N_B(R);
        EXPECT_NEAR(e.roll, r, 1e-10);
        EXPECT_NEAR(e.pitch, p, 1e-10);
        EXPECT_NEAR(e.heading, h, 1e-10);
        EXPECT_LT((R_N_B_from_euler(e) - R).cwiseAbs().maxCoeff(), 1e-14);
        ++n;
      }
    }
  }
  EXPECT_GT(n, 1000);
}

TEST(RotationsTest, EulerOutOfRangeInputsComeBackWrapped) {
  const Euler e = euler_from_R_N_B(R_N_B_from_euler(0.3, 0.2, 2 * kPi + 0.5));
  EXPECT_NEAR(e.heading, 0.5, 1e-12);
  // Heading 270° comes back as -90°.
  EXPECT_NEAR(euler_from_R_N_B(R_N_B_from_euler(0, 0, 1.5 * kPi)).heading, -kPi / 2, 1e-12);
  // Pitch beyond 90° is the same attitude as (roll + π, π − pitch, heading + π).
  const Eigen::Matrix3d R = R_N_B_from_euler(0.1, 2.0, 0.3);
  const Euler f = euler_from_R_N_B(R);
  EXPECT_LE(std::abs(f.pitch), kPi / 2);
  EXPECT_LT((R_N_B_from_euler(f) - R).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(RotationsTest, GimbalLockKeepsTheRotation) {
  for (double p : {kPi / 2, -kPi / 2}) {
    const Eigen::Matrix3d R = R_N_B_from_euler(0.4, p, 1.1);
    const Euler e = euler_from_R_N_B(R);
    EXPECT_EQ(e.roll, 0.0);
    EXPECT_NEAR(e.pitch, p, 1e-12);
    EXPECT_LT((R_N_B_from_euler(e) - R).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(RotationsTest, WrapPi) {
  EXPECT_EQ(wrap_pi(0.0), 0.0);
  EXPECT_EQ(wrap_pi(kPi), kPi);
  EXPECT_EQ(wrap_pi(-kPi), kPi);  // the interval is (-π, π]
  EXPECT_NEAR(wrap_pi(3 * kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap_pi(1.5 * kPi), -0.5 * kPi, 1e-12);
  EXPECT_NEAR(wrap_pi(-1.5 * kPi), 0.5 * kPi, 1e-12);
  EXPECT_NEAR(wrap_pi(100.0), 100.0 - 32 * kPi, 1e-12);
  for (double a = -50; a < 50; a += 0.173) {
    const double w = wrap_pi(a);
    EXPECT_GT(w, -kPi);
    EXPECT_LE(w, kPi);
    EXPECT_NEAR(std::remainder(w - a, 2 * kPi), 0.0, 1e-12);
  }
  EXPECT_TRUE(std::isnan(wrap_pi(std::nan(""))));
  EXPECT_TRUE(std::isnan(wrap_pi(HUGE_VAL)));
  EXPECT_NEAR(wrap_two_pi(-0.5), 2 * kPi - 0.5, 1e-12);
  EXPECT_EQ(wrap_two_pi(0.0), 0.0);
  EXPECT_LT(wrap_two_pi(-1e-300), 2 * kPi);
  EXPECT_NEAR(wrap_two_pi(7.0), 7.0 - 2 * kPi, 1e-12);
}

TEST(RotationsTest, SkewIsTheCrossProduct) {
  const Eigen::Vector3d a(0.3, -1.2, 2.5), b(-0.7, 0.4, 1.9);
  expect_vec_near(skew(a) * b, a.cross(b), 1e-15);
  EXPECT_LT((skew(a) + skew(a).transpose()).cwiseAbs().maxCoeff(), 1e-15);
  // First-order rotation: R(δθ) ≈ I + [δθ]×.
  const Eigen::Vector3d d(1e-6, -2e-6, 3e-6);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(d.norm(), d.normalized()).toRotationMatrix();
  EXPECT_LT((R - (Eigen::Matrix3d::Identity() + skew(d))).cwiseAbs().maxCoeff(), 1e-11);
}

TEST(RotationsTest, IsRotationRejectsReflectionsAndScales) {
  EXPECT_TRUE(is_rotation(Eigen::Matrix3d::Identity()));
  EXPECT_FALSE(is_rotation(-Eigen::Matrix3d::Identity()));
  EXPECT_FALSE(is_rotation(1.001 * Eigen::Matrix3d::Identity()));
  EXPECT_DOUBLE_EQ(deg_to_rad(180.0), kPi);
  EXPECT_DOUBLE_EQ(rad_to_deg(kPi / 2), 90.0);
}

}  // namespace
}  // namespace terrlab
