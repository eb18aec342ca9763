#include "common/core/rotations.h"

#include <cmath>

#include <Eigen/Dense>

namespace terrlab {

double wrap_pi(double angle) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  if (!std::isfinite(angle)) return std::nan("");
  double a = std::remainder(angle, kTwoPi);  // [-π, π]
  if (a <= -std::numbers::pi) a += kTwoPi;
  return a;
}

double wrap_two_pi(double angle) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  if (!std::isfinite(angle)) return std::nan("");
  double a = std::fmod(angle, kTwoPi);  // (-2π, 2π)
  if (a < 0) a += kTwoPi;
  if (a >= kTwoPi) a = 0.0;  // -tiny + 2π rounds to 2π
  return a;
}

Eigen::Matrix3d rot_x(double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  Eigen::Matrix3d R;
  R << 1, 0, 0, 0, c, -s, 0, s, c;
  return R;
}

Eigen::Matrix3d rot_y(double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  Eigen::Matrix3d R;
  R << c, 0, s, 0, 1, 0, -s, 0, c;
  return R;
}

Eigen::Matrix3d rot_z(double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  Eigen::Matrix3d R;
  R << c, -s, 0, s, c, 0, 0, 0, 1;
  return R;
}

Eigen::Matrix3d R_N_B_from_euler(double roll, double pitch, double heading) {
  return rot_z(heading) * rot_y(pitch) * rot_x(roll);
}

Euler euler_from_R_N_B(const Eigen::Matrix3d& R) {
  Euler e;
  const double cos_pitch = std::hypot(R(2, 1), R(2, 2));
  e.pitch = std::atan2(-R(2, 0), cos_pitch);
  if (cos_pitch > 1e-10) {
    e.roll = std::atan2(R(2, 1), R(2, 2));
    e.heading = std::atan2(R(1, 0), R(0, 0));
  } else {
    // Gimbal lock: R(0,1) = -sin(ψ ∓ φ), R(1,1) = cos(ψ ∓ φ) at θ = ±π/2; take φ = 0.
    e.roll = 0.0;
    e.heading = std::atan2(-R(0, 1), R(1, 1));
  }
  e.roll = wrap_pi(e.roll);
  e.heading = wrap_pi(e.heading);
  return e;
}

Eigen::Matrix3d R_BM_B(double roll, double pitch) { return rot_y(pitch) * rot_x(roll); }

Eigen::Matrix3d R_N_BM(double heading) { return rot_z(heading); }

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

bool is_rotation(const Eigen::Matrix3d& R, double tol) {
  if (!R.allFinite()) return false;
  const double ortho = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  return ortho <= tol && std::abs(R.determinant() - 1.0) <= tol;
}

}  // namespace terrlab
