#pragma once

/// Frames and attitude (DESIGN.md §3).
///
/// - N: local level, x north, y east, z down.
/// - B: body, x forward, y starboard, z down.
/// - BM: body yawed with the vehicle but roll/pitch compensated (z down, x along the heading).
///
/// `R_A_C` rotates coordinates from frame C to frame A: v_A = R_A_C · v_C. Attitude is the
/// aerospace ZYX sequence (heading ψ about z, then pitch θ about the new y, then roll φ about the
/// new x), so R_N_B = Rz(ψ) · Ry(θ) · Rx(φ) = R_N_BM(ψ) · R_BM_B(φ, θ). Positive pitch is nose up,
/// positive roll is starboard down, heading is clockwise from north. Angles in radians.

#include <numbers>

#include <Eigen/Core>

namespace terrlab {

inline constexpr double kDegToRad = std::numbers::pi / 180.0;
inline constexpr double kRadToDeg = 180.0 / std::numbers::pi;

/// Degrees (YAML keys ending in _deg) to radians, and back.
constexpr double deg_to_rad(double deg) { return deg * kDegToRad; }
constexpr double rad_to_deg(double rad) { return rad * kRadToDeg; }

/// Roll, pitch, heading of the ZYX sequence (radians).
struct Euler {
  double roll = 0;
  double pitch = 0;
  double heading = 0;
};

/// Angle wrapped to (-π, π]. NaN and infinities give NaN.
double wrap_pi(double angle);
/// Angle wrapped to [0, 2π) (e.g. a heading for display). NaN and infinities give NaN.
double wrap_two_pi(double angle);

/// Elementary rotations: the matrix R_A_C for a frame C rotated by `angle` about A's x, y or z axis.
Eigen::Matrix3d rot_x(double angle);
Eigen::Matrix3d rot_y(double angle);
Eigen::Matrix3d rot_z(double angle);

/// R_N_B = Rz(heading) · Ry(pitch) · Rx(roll): body to local level.
Eigen::Matrix3d R_N_B_from_euler(double roll, double pitch, double heading);
inline Eigen::Matrix3d R_N_B_from_euler(const Euler& e) {
  return R_N_B_from_euler(e.roll, e.pitch, e.heading);
}

/// Inverse of R_N_B_from_euler for a rotation matrix: roll and heading in (-π, π], pitch in
/// [-π/2, π/2]. At pitch ±π/2 (gimbal lock) only roll ∓ heading is defined; roll is set to 0.
Euler euler_from_R_N_B(const Eigen::Matrix3d& R_N_B);

/// R_BM_B = Ry(pitch) · Rx(roll): body to the roll/pitch-compensated body frame.
Eigen::Matrix3d R_BM_B(double roll, double pitch);
/// R_N_BM = Rz(heading): roll/pitch-compensated body frame to local level.
Eigen::Matrix3d R_N_BM(double heading);

/// Skew-symmetric (cross-product) matrix: skew(a) · b == a × b.
Eigen::Matrix3d skew(const Eigen::Vector3d& v);

/// Whether R is orthonormal with determinant +1 to within `tol` (max abs element of RᵀR − I).
bool is_rotation(const Eigen::Matrix3d& R, double tol = 1e-9);

}  // namespace terrlab
