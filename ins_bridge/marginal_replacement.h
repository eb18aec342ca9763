#pragma once

/// Taking an estimator's posterior as the INS's own horizontal position (feedback coupling, issue 14):
/// the Gaussian marginal of z = H x is replaced by the target N(ẑ + y, P_z) while the conditional of
/// the rest of the state given z is kept (Jeffrey's rule, for Gaussians). With S = H P Hᵀ and
/// A = P Hᵀ S⁻¹:
///     dx = A y,        P' = P + A (P_z − S) Aᵀ,
/// so that H P' Hᵀ = P_z exactly, and P' is positive semi-definite because P − A S Aᵀ is the
/// conditional covariance (a Schur complement). Unlike a Kalman update, P_z may exceed S: when the
/// estimator's belief has widened (a non-Gaussian belief whose moments lost information, or a
/// restart), the INS gives that information back instead of keeping a claim nobody holds.
///
/// The statistic of the move: if the estimator's prior was the INS's own (S, ẑ), its posterior mean
/// moved by y with covariance S − P_z (the information its pings added). nis = yᵀ (S − P_z)⁺ y over
/// the directions where S − P_z is at least kMinShareOfS of S; dof = their number (0: no new
/// information, nis = 0).

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>

namespace terrlab::ins {

/// A direction counts in the statistic when the estimator's pings took at least this share of S there.
inline constexpr double kMinShareOfS = 0.01;

template <int N>
struct MarginalReplacement {
  bool ok = false;                                             ///< false: S or P_z not positive definite
  Eigen::Matrix<double, N, 1> dx = Eigen::Matrix<double, N, 1>::Zero();  ///< the state's correction
  double nis = 0;
  int dof = 0;
};

/// Replaces the marginal of z = H x in P (updated in place) and returns the correction dx to apply
/// to the state. y: target mean minus the current ẑ.
template <int N>
MarginalReplacement<N> replace_marginal(Eigen::Matrix<double, N, N>& P, const Eigen::Vector2d& y,
                                        const Eigen::Matrix<double, 2, N>& H, const Eigen::Matrix2d& P_z) {
  MarginalReplacement<N> r;
  const Eigen::Matrix<double, N, 2> PHt = P * H.transpose();
  const Eigen::Matrix2d S = 0.5 * (H * PHt + (H * PHt).transpose());
  const Eigen::LLT<Eigen::Matrix2d> llt(S);
  if (!y.allFinite() || !P_z.allFinite() || llt.info() != Eigen::Success || P_z.llt().info() != Eigen::Success) {
    return r;
  }
  const Eigen::Matrix<double, N, 2> A = llt.solve(PHt.transpose()).transpose();
  r.dx = A * y;
  P += A * (P_z - S) * A.transpose();
  P = (0.5 * (P + P.transpose())).eval();
  // Directions the estimator's pings informed: S − P_z at least 1 % of S along them (as the increments'
  // aiding.min_gain); below that, the difference is the estimator's and the INS's drift models and
  // moments disagreeing in the last digits, not information, and its NIS would be noise over noise.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(S - P_z);
  for (int i = 0; i < 2; ++i) {
    const double lambda = es.eigenvalues()(i);
    const Eigen::Vector2d u = es.eigenvectors().col(i);
    if (!(lambda > kMinShareOfS * u.dot(S * u))) continue;
    const double u_y = u.dot(y);
    r.nis += u_y * u_y / lambda;
    ++r.dof;
  }
  r.ok = true;
  return r;
}

}  // namespace terrlab::ins
